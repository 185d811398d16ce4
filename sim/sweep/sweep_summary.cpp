#include "sim/sweep/sweep_summary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "sim/base/csv.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox {

namespace {

std::optional<double> parse_cell(const std::string& cell) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (cell.empty() || error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

bool all_numeric(const std::vector<std::string>& values) {
  return std::all_of(values.begin(), values.end(), [](const std::string& value) {
    std::string text = value;
    if (!text.empty() && text.front() == '+') text.erase(0, 1);
    return parse_cell(text).has_value();
  });
}

}  // namespace

std::optional<double> GridPoint::fraction(std::size_t count) const {
  if (ok() == 0) return std::nullopt;
  return static_cast<double>(count) / static_cast<double>(ok());
}

SweepSummary summarize_sweep(const SweepPlan& plan, const std::vector<ResultRow>& rows) {
  SweepSummary summary;
  for (const auto& param : plan.request.params) summary.keys.push_back(param.path);
  summary.metric_names = metric_names();
  const std::size_t metric_count = summary.metric_names.size();
  const std::size_t converged_at = *metric_index("converged");
  const std::size_t robot_contacts_at = *metric_index("robot_contacts");
  const std::size_t obstacle_contacts_at = *metric_index("obstacle_contacts");
  // A pass test on a cell: the metric is present and equal to `wanted`.
  auto is = [](const ResultRow& row, std::size_t at, double wanted) {
    if (at >= row.metrics.size()) return false;
    const auto value = parse_cell(row.metrics[at]);
    return value && *value == wanted;
  };

  // Grid points in plan order: runs are grouped by their point, seeds innermost.
  std::map<std::vector<std::string>, std::size_t> point_of;
  for (const auto& run : plan.runs) {
    if (point_of.emplace(run.values, summary.points.size()).second)
      summary.points.push_back({run.values, 0, 0, std::vector<MetricSpread>(metric_count)});
  }
  std::vector<std::vector<double>> sums(summary.points.size(), std::vector<double>(metric_count));
  for (const auto& row : rows) {
    const auto found = point_of.find(row.values);
    if (found == point_of.end()) continue;
    auto& point = summary.points[found->second];
    ++point.runs;
    if (!row.ok) {
      ++point.failed;
      continue;
    }
    for (std::size_t m = 0; m < metric_count && m < row.metrics.size(); ++m) {
      const auto value = parse_cell(row.metrics[m]);
      if (!value) continue;
      auto& spread = point.metrics[m];
      spread.min = spread.count ? std::min(spread.min, *value) : *value;
      spread.max = spread.count ? std::max(spread.max, *value) : *value;
      ++spread.count;
      sums[found->second][m] += *value;
    }
    const bool converged = is(row, converged_at, 1.0);
    const bool contact_free = is(row, robot_contacts_at, 0.0) && is(row, obstacle_contacts_at, 0.0);
    point.converged += converged ? 1 : 0;
    point.contact_free += contact_free ? 1 : 0;
    point.passed += converged && contact_free ? 1 : 0;
  }
  for (std::size_t p = 0; p < summary.points.size(); ++p)
    for (std::size_t m = 0; m < metric_count; ++m) {
      auto& spread = summary.points[p].metrics[m];
      if (spread.count) spread.mean = sums[p][m] / static_cast<double>(spread.count);
    }
  return summary;
}

std::string sweep_summary_csv(const SweepSummary& summary) {
  std::vector<std::string> header = summary.keys;
  header.emplace_back("runs");
  header.emplace_back("failed");
  for (const char* name : {"converged_fraction", "contact_free_fraction", "passed_fraction"})
    header.emplace_back(name);
  for (const auto& name : summary.metric_names)
    for (const char* part : {"_count", "_mean", "_min", "_max"}) header.push_back(name + part);
  std::ostringstream out;
  out << csv_record(header) << '\n';
  for (const auto& point : summary.points) {
    std::vector<std::string> fields = point.values;
    fields.push_back(std::to_string(point.runs));
    fields.push_back(std::to_string(point.failed));
    for (const std::size_t count : {point.converged, point.contact_free, point.passed}) {
      const auto fraction = point.fraction(count);
      fields.push_back(fraction ? shortest_number(*fraction) : std::string());
    }
    for (const auto& spread : point.metrics) {
      fields.push_back(std::to_string(spread.count));
      for (double value : {spread.mean, spread.min, spread.max})
        fields.push_back(spread.count ? shortest_number(value) : std::string());
    }
    out << csv_record(fields) << '\n';
  }
  return out.str();
}

std::string pass_fraction_table(const SweepSummary& summary) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string> header = summary.keys;
  for (const char* name : {"ok", "converged", "contact_free", "passed"}) header.emplace_back(name);
  lines.push_back(header);
  for (const auto& point : summary.points) {
    std::vector<std::string> line = point.values;
    line.push_back(std::to_string(point.ok()));
    for (const std::size_t count : {point.converged, point.contact_free, point.passed}) {
      const auto fraction = point.fraction(count);
      // Three decimals are enough for a glance; sweep_summary.csv has the exact value.
      line.push_back(fraction ? shortest_number(std::round(*fraction * 1000.0) / 1000.0)
                              : std::string("-"));
    }
    lines.push_back(std::move(line));
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& line : lines)
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  std::string text;
  for (const auto& line : lines) {
    std::string out;
    for (std::size_t c = 0; c < line.size(); ++c) {
      out += line[c];
      if (c + 1 < line.size()) out += std::string(width[c] - line[c].size() + 2, ' ');
    }
    text += out + '\n';
  }
  return text;
}

std::optional<std::size_t> metric_index(const std::string& metric) {
  const auto names = metric_names();
  const auto found = std::find(names.begin(), names.end(), metric);
  if (found == names.end()) return std::nullopt;
  return static_cast<std::size_t>(found - names.begin());
}

SweepPlotKind sweep_plot_kind(const SweepPlan& plan) {
  const auto& params = plan.request.params;
  const bool numeric = std::all_of(params.begin(), params.end(), [](const ParamSpec& param) {
    return all_numeric(param.values);
  });
  if (!numeric) return SweepPlotKind::none;
  if (params.size() == 1) return SweepPlotKind::line;
  if (params.size() == 2) return SweepPlotKind::heatmap;
  return SweepPlotKind::none;
}

}  // namespace swarmbox
