// The law table (controller.hpp): one function-local table, filled with the paper's laws on
// first use (register_paper_laws, through register_law like any other law), then with whatever
// a program registers. No static initialisers: a static library's linker may drop those.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/controller.hpp"
#include "controllers/paper_laws.hpp"

namespace swarmbox {

namespace {

struct Table {
  // unique_ptr: rows keep their address (ParameterValues points at its row) as the table grows.
  std::vector<std::unique_ptr<const LawDefinition>> rows;
};

/// The table being filled with the paper's laws, on the thread that fills it (register_law
/// called from register_paper_laws must not wait for the table's own initialisation).
thread_local Table* filling = nullptr;

Table& table() {
  static Table* const instance = [] {
    static Table storage;
    filling = &storage;
    register_paper_laws();
    filling = nullptr;
    return &storage;
  }();
  return *instance;
}

bool is_identifier(std::string_view name) {
  if (name.empty() || name.front() < 'a' || name.front() > 'z') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

bool within(const ParameterSpec& p, double value) {
  if (!std::isfinite(value)) return false;
  const bool above = p.min_open ? value > p.min : value >= p.min;
  const bool below = p.max_open ? value < p.max : value <= p.max;
  return above && below;
}

/// Why this parameter spec is unusable, or "" when it is fine.
std::string parameter_problem(const ParameterSpec& p) {
  using Kind = ParameterSpec::Kind;
  if (!is_identifier(p.name)) return "is not a plain identifier ([a-z][a-z0-9_]*)";
  for (std::string_view common : kCommonControllerKeys)
    if (p.name == common) return "is a common controller key (law, c, spacing, sensing)";
  if (p.description.empty()) return "has no description";
  if (std::isnan(p.min) || std::isnan(p.max) || p.min > p.max) return "has min > max";
  switch (p.kind) {
    case Kind::number:
    case Kind::angle:
      if (!within(p, p.default_value)) return "has a default outside its limits";
      break;
    case Kind::integer:
      if (!within(p, p.default_value) || p.default_value != std::floor(p.default_value))
        return "has a default that is not a whole number within its limits";
      break;
    case Kind::boolean:
      if (p.default_value != 0.0 && p.default_value != 1.0) return "has a default other than 0/1";
      break;
    case Kind::choice:
      if (p.choices.empty()) return "is a choice without choices";
      if (p.default_value < 0.0 || p.default_value != std::floor(p.default_value) ||
          p.default_value >= static_cast<double>(p.choices.size()))
        return "has a default that is not the index of one of its choices";
      for (const std::string& choice : p.choices)
        if (choice.empty()) return "has an empty choice";
      break;
    case Kind::optional_number:
      if (!std::isnan(p.default_value) && !within(p, p.default_value))
        return "has a default that is neither absent (NaN) nor within its limits";
      break;
  }
  return {};
}

/// Why this row cannot be registered, or "" when it is complete.
std::string row_problem(const LawDefinition& law, const Table& table) {
  if (!is_identifier(law.name)) return "the name is not a plain identifier ([a-z][a-z0-9_]*)";
  for (const auto& row : table.rows)
    if (row->name == law.name) return "a law of this name is registered already";
  if (law.description.empty()) return "no description";
  if (!law.frame) return "no frame (inertial or local)";
  if (!law.error_kind) return "no error_kind (how formation_error is measured)";
  if (!law.heading_reference) return "no heading_reference (HeadingReference::Kind::none if free)";
  if (!law.make) return "no factory (make)";
  if (!law.default_tolerance) return "no default_tolerance rule";
  if (law.error_kind == FormationErrorKind::edge_spacing && !law.uses_spacing)
    return "an edge_spacing formation error needs uses_spacing (it measures edges against "
           "their spacing)";
  for (std::size_t k = 0; k < law.parameters.size(); ++k) {
    const ParameterSpec& p = law.parameters[k];
    if (const std::string why = parameter_problem(p); !why.empty())
      return "parameter `" + p.name + "` " + why;
    for (std::size_t other = 0; other < k; ++other)
      if (law.parameters[other].name == p.name) return "parameter `" + p.name + "` appears twice";
  }
  const HeadingReference& h = *law.heading_reference;
  if (h.kind == HeadingReference::Kind::fixed && !std::isfinite(h.value))
    return "a fixed heading reference that is not finite";
  if (h.kind == HeadingReference::Kind::parameter) {
    const auto p = std::find_if(law.parameters.begin(), law.parameters.end(),
                                [&](const ParameterSpec& s) { return s.name == h.parameter; });
    if (p == law.parameters.end() || p->kind != ParameterSpec::Kind::angle)
      return "the heading reference `" + h.parameter + "` is not one of its angle parameters";
  }
  if (!law.travel_speed_parameter.empty()) {
    const auto p =
        std::find_if(law.parameters.begin(), law.parameters.end(),
                     [&](const ParameterSpec& s) { return s.name == law.travel_speed_parameter; });
    if (p == law.parameters.end() || p->kind != ParameterSpec::Kind::number)
      return "the travel speed `" + law.travel_speed_parameter +
             "` is not one of its number parameters";
    if (h.kind == HeadingReference::Kind::none)
      return "a travel speed without a heading reference (travel is judged on heading too)";
  }
  return {};
}

}  // namespace

ParameterValues::ParameterValues(const LawDefinition& law) : law_(&law) {
  values_.reserve(law.parameters.size());
  for (const ParameterSpec& p : law.parameters) values_.push_back(p.default_value);
}

std::size_t ParameterValues::index_of(std::string_view name) const {
  const auto& parameters = law_->parameters;
  for (std::size_t k = 0; k < parameters.size(); ++k)
    if (parameters[k].name == name) return k;
  throw std::out_of_range("law " + law_->name + " has no parameter `" + std::string(name) + "`");
}

bool ParameterValues::has(std::string_view name) const {
  return std::any_of(law_->parameters.begin(), law_->parameters.end(),
                     [&](const ParameterSpec& p) { return p.name == name; });
}

const ParameterSpec& ParameterValues::spec(std::string_view name) const {
  return law_->parameters[index_of(name)];
}

double ParameterValues::number(std::string_view name) const {
  return values_[index_of(name)];
}

bool ParameterValues::flag(std::string_view name) const {
  return values_[index_of(name)] != 0.0;
}

std::size_t ParameterValues::choice(std::string_view name) const {
  return static_cast<std::size_t>(values_[index_of(name)]);
}

const std::string& ParameterValues::choice_name(std::string_view name) const {
  const std::size_t k = index_of(name);
  return law_->parameters[k].choices.at(static_cast<std::size_t>(values_[k]));
}

std::optional<double> ParameterValues::optional_number(std::string_view name) const {
  const double value = values_[index_of(name)];
  if (std::isnan(value)) return std::nullopt;
  return value;
}

void ParameterValues::set(std::string_view name, double value) {
  values_[index_of(name)] = value;
}

void ParameterValues::set_choice(std::string_view name, std::string_view choice) {
  const std::size_t k = index_of(name);
  const auto& choices = law_->parameters[k].choices;
  const auto at = std::find(choices.begin(), choices.end(), choice);
  if (at == choices.end())
    throw std::out_of_range("parameter `" + std::string(name) + "` of law " + law_->name +
                            " has no choice `" + std::string(choice) + "`");
  values_[k] = static_cast<double>(at - choices.begin());
}

bool operator==(const ParameterValues& a, const ParameterValues& b) {
  if (a.law_ != b.law_ || a.values_.size() != b.values_.size()) return false;
  for (std::size_t k = 0; k < a.values_.size(); ++k)
    if (!(a.values_[k] == b.values_[k] || (std::isnan(a.values_[k]) && std::isnan(b.values_[k]))))
      return false;
  return true;
}

std::string law_label(const LawDefinition& law) {
  return law.equation.empty() ? law.name : law.name + " " + law.equation;
}

std::optional<double> heading_reference(const ParameterValues& values) {
  const HeadingReference& h = *values.law().heading_reference;
  switch (h.kind) {
    case HeadingReference::Kind::none:
      return std::nullopt;
    case HeadingReference::Kind::fixed:
      return h.value;
    case HeadingReference::Kind::parameter:
      return values.number(h.parameter);
  }
  return std::nullopt;
}

std::optional<double> travel_speed(const ParameterValues& values) {
  const std::string& name = values.law().travel_speed_parameter;
  if (name.empty()) return std::nullopt;
  return std::abs(values.number(name));
}

void register_law(LawDefinition law) {
  Table& into = filling ? *filling : table();
  if (const std::string why = row_problem(law, into); !why.empty())
    throw std::invalid_argument("register_law(" + law.name + "): " + why);
  into.rows.push_back(std::make_unique<const LawDefinition>(std::move(law)));
}

const LawDefinition* find_law(std::string_view name) {
  for (const auto& row : table().rows)
    if (row->name == name) return row.get();
  return nullptr;
}

std::vector<const LawDefinition*> registered_laws() {
  std::vector<const LawDefinition*> laws;
  for (const auto& row : table().rows) laws.push_back(row.get());
  return laws;
}

}  // namespace swarmbox
