#include "sim/sweep/sweep_results.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include "sim/base/atomic_file.hpp"
#include "sim/base/csv.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/message_text.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox {

namespace {

/// A whole field that is a finite number in from_chars' syntax (no spaces, no "nan").
bool parse_finite(const std::string& text) {
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() &&
         std::isfinite(value);
}

std::string format_wall(double seconds) {
  return shortest_number(std::round(seconds * 1e6) / 1e6);
}

/// A row's metric cells: summary.json's metrics (metric_fields), then min_clearance, which
/// summary.json has only with mixed robots (robots.groups) and a row has as an empty cell
/// otherwise, so that a sweep over radii can compare surface gaps.
std::vector<MetricField> row_fields(const Metrics& metrics) {
  std::vector<MetricField> fields = metric_fields(metrics);
  fields.push_back({"min_clearance", metrics.min_clearance});
  return fields;
}

}  // namespace

std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  for (const auto& field : row_fields(Metrics{})) names.push_back(field.name);
  return names;
}

std::vector<std::string> results_header(const SweepPlan& plan) {
  std::vector<std::string> header{"run_id"};
  for (const auto& param : plan.request.params) header.push_back(param.path);
  header.push_back("seed");
  for (auto& name : metric_names()) header.push_back(std::move(name));
  for (const char* name : {"wall_seconds", "status", "error"}) header.emplace_back(name);
  return header;
}

ResultRow ok_row(const PlannedRun& run, const Metrics& metrics, double wall_seconds) {
  ResultRow row{run.id, run.values, std::to_string(run.seed), {}, format_wall(wall_seconds),
                true,   {}};
  for (const auto& field : row_fields(metrics))
    row.metrics.push_back(field.value ? shortest_number(*field.value) : std::string());
  return row;
}

ResultRow error_row(const PlannedRun& run, const std::string& message, double wall_seconds) {
  ResultRow row{run.id,
                run.values,
                std::to_string(run.seed),
                std::vector<std::string>(metric_names().size()),
                format_wall(wall_seconds),
                false,
                {}};
  for (char c : message) {
    if (c == '\r') continue;
    row.error += c == '\n' ? std::string("; ") : std::string(1, c);
  }
  if (row.error.empty()) row.error = "unknown error";
  return row;
}

std::string result_record(const ResultRow& row) {
  std::vector<std::string> fields{row.run_id};
  fields.insert(fields.end(), row.values.begin(), row.values.end());
  fields.push_back(row.seed);
  fields.insert(fields.end(), row.metrics.begin(), row.metrics.end());
  fields.push_back(row.wall_seconds);
  fields.emplace_back(row.ok ? "ok" : "error");
  fields.push_back(row.error);
  return csv_record(fields);
}

std::vector<ResultRow> read_results(const std::string& path, const SweepPlan& plan) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  const auto header = results_header(plan);
  CsvReader csv(in);
  // The header is written whole (atomically) before any run starts, so a file without one is
  // damaged, not a sweep with no rows yet.
  if (csv.next() != CsvReader::Status::record)
    throw InputError(path + ":1: no whole header line (the file is empty or cut off; a sweep " +
                     "writes its header before any run): the file is damaged; remove it and " +
                     "run the sweep again");
  if (!std::equal(csv.fields().begin(), csv.fields().end(), header.begin(), header.end()))
    throw InputError(path + ":1: the header does not match this sweep's plan (expected " +
                     csv_record(header) + ")");
  std::map<std::string, const PlannedRun*> by_id;
  for (const auto& run : plan.runs) by_id[run.id] = &run;
  const std::size_t key_count = plan.request.params.size();
  const std::size_t metric_count = metric_names().size();
  std::map<std::string, std::size_t> seen;
  std::vector<ResultRow> rows;
  std::size_t record_number = 1;
  // A torn last record is a run cut off while its row was being written: not a row. But rows
  // never span lines (error texts are one line), so a record that does is a quote never closed,
  // which swallowed the rows after it: damage, not a tear.
  for (CsvReader::Status read; (read = csv.next()) != CsvReader::Status::end;) {
    ++record_number;
    const std::string where =
        path + ":" + std::to_string(csv.line()) + ": record " + std::to_string(record_number);
    const bool spans_lines = std::any_of(csv.fields().begin(), csv.fields().end(),
                                         [](std::string_view f) { return f.find('\n') != f.npos; });
    if (spans_lines)
      throw InputError(where + ": a quoted field that is never closed (or holds a line end) " +
                       "runs over the following lines: the file is damaged");
    if (read == CsvReader::Status::torn) break;
    const std::vector<std::string> fields(csv.fields().begin(), csv.fields().end());
    if (fields.size() == 1 && fields.front().empty()) continue;  // blank line
    if (fields.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) + " fields, got " +
                       std::to_string(fields.size()));
    ResultRow row;
    auto field = fields.begin();
    row.run_id = *field++;
    row.values.assign(field, field + static_cast<std::ptrdiff_t>(key_count));
    field += static_cast<std::ptrdiff_t>(key_count);
    row.seed = *field++;
    row.metrics.assign(field, field + static_cast<std::ptrdiff_t>(metric_count));
    field += static_cast<std::ptrdiff_t>(metric_count);
    row.wall_seconds = *field++;
    const std::string status = *field++;
    row.error = *field++;
    if (status != "ok" && status != "error")
      throw InputError(where + ": status must be ok or error, got " + quoted_text(status));
    // What --merge copies and the summary averages must be numbers: a "nan" or a stray byte is
    // damage, not a metric.
    const auto names = metric_names();
    for (std::size_t m = 0; m < metric_count; ++m)
      if (!row.metrics[m].empty() && !parse_finite(row.metrics[m]))
        throw InputError(where + ": " + names[m] + ": expected a finite number or nothing, got " +
                         quoted_text(row.metrics[m]));
    if (!parse_finite(row.wall_seconds))
      throw InputError(where + ": wall_seconds: expected a finite number, got " +
                       quoted_text(row.wall_seconds));
    row.ok = status == "ok";
    const auto run = by_id.find(row.run_id);
    if (run == by_id.end())
      throw InputError(where + ": run id " + quoted_text(row.run_id) +
                       " is not in this sweep's plan");
    if (row.values != run->second->values || row.seed != std::to_string(run->second->seed))
      throw InputError(where + ": run " + row.run_id +
                       " has other swept values or seed than this sweep's plan");
    if (const auto [it, fresh] = seen.emplace(row.run_id, record_number); !fresh)
      throw InputError(where + ": run " + row.run_id + " appears twice (first in record " +
                       std::to_string(it->second) + ")");
    rows.push_back(std::move(row));
  }
  return rows;
}

void write_results(const std::string& path, const SweepPlan& plan,
                   const std::vector<ResultRow>& rows) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << csv_record(results_header(plan)) << '\n';
    for (const auto& row : rows) out << result_record(row) << '\n';
  });
}

}  // namespace swarmbox
