#include "sim/recording/recording.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "sim/base/csv.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/message_text.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox {

const char* const kTrajectoryCsvHeader = "t,robot,x,y,theta,u,omega,mode,u_cmd,omega_cmd,slip";

const char* to_string(Mode mode) {
  return mode == Mode::avoid ? "avoid" : "formation";
}

namespace {

// Fixed precision: 1 us in time, 1 um in position, 1 urad in angle; enough for any plot or metric
// and the same bytes for the same doubles (never "-0.000000", so that sign noise never shows).
void append_value(std::string& line, double value) {
  if (!std::isfinite(value)) value = 0.0;  // unreachable: the run guards against non-finite state
  append_fixed(line, value, 6);
}

}  // namespace

void append_trajectory_csv_rows(std::string& out, double t, std::span<const RobotSample> rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RobotSample& s = rows[i];
    append_value(out, t);
    out += ',';
    out += std::to_string(i);
    for (double value : {s.x, s.y, s.theta, s.u, s.omega}) {
      out += ',';
      append_value(out, value);
    }
    out += ',';
    out += to_string(s.mode);
    for (double value : {s.u_cmd, s.omega_cmd, s.slip}) {
      out += ',';
      append_value(out, value);
    }
    out += '\n';
  }
}

void write_trajectory_csv(const Recording& recording, std::ostream& out) {
  out << kTrajectoryCsvHeader << '\n';
  std::string block;
  for (int k = 0; k < recording.sample_count(); ++k) {
    block.clear();
    append_trajectory_csv_rows(
        block, recording.time[k],
        std::span<const RobotSample>(recording.samples)
            .subspan(static_cast<std::size_t>(k) * recording.robot_count, recording.robot_count));
    out << block;
  }
}

namespace {

/// A field as shown in a one-line message: bounded, control and non-ASCII bytes escaped.
std::string shown(std::string_view field) {
  return shown_text(field);
}

double parse_number(std::string_view field, const std::string& where) {
  double value = 0.0;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  if (result.ec != std::errc() || result.ptr != field.data() + field.size() ||
      !std::isfinite(value))
    throw InputError(where + ": expected a number, got \"" + shown(field) + "\"");
  return value;
}

}  // namespace

Recording read_trajectory_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the trajectory file");
  CsvReader csv(in);
  if (csv.next() == CsvReader::Status::end)
    throw InputError(path + ":1: empty file, expected a CSV header");
  const std::vector<std::string> header(csv.fields().begin(), csv.fields().end());
  std::istringstream header_text(std::string(kTrajectoryCsvHeader) + "\n");
  const std::vector<std::string> expected = *read_csv_record(header_text);
  if (header.size() < 8)
    throw InputError(path + ":1: not a swarmbox trajectory.csv (header \"" +
                     shown(csv_record(header)) + "\")");
  for (std::size_t c = 0; c < 8; ++c)
    if (header[c] != expected[c])
      throw InputError(path + ":1: column " + std::to_string(c + 1) + " should be \"" +
                       expected[c] + "\", got \"" + shown(header[c]) + "\"");
  const bool has_extras = header.size() >= expected.size();

  Recording recording;
  std::size_t line_number = 1;
  double current_time = -1.0;
  int robot_count = -1;
  int robots_in_sample = 0;
  // A torn last line is read like any other: it is either whole but for its line end, or wrong.
  while (csv.next() != CsvReader::Status::end) {
    line_number = csv.line();
    const std::vector<std::string_view>& fields = csv.fields();
    if (fields.size() == 1 && fields[0].empty()) continue;  // a blank line
    const std::string where = path + ":" + std::to_string(line_number);
    if (fields.size() < 8)
      throw InputError(where + ": expected at least 8 fields, got " +
                       std::to_string(fields.size()));
    const double t = parse_number(fields[0], where);
    const double robot_number = parse_number(fields[1], where);
    if (robot_number != std::floor(robot_number) || robot_number < 0 || robot_number > 1e9)
      throw InputError(where + ": robot must be a whole number from 0, got " + shown(fields[1]));
    const int robot = static_cast<int>(robot_number);
    if (robot == 0) {
      // Samples are written in time order from t = 0: anything else is a damaged or foreign
      // file, which would draw a trail that jumps back in time.
      if (t < 0.0) throw InputError(where + ": t = " + shown(fields[0]) + " is negative");
      if (!recording.time.empty() && t <= recording.time.back())
        throw InputError(where + ": t = " + shown(fields[0]) +
                         " does not increase (the sample before is at t = " +
                         number_text(recording.time.back()) + ")");
      if (current_time >= 0.0 && robot_count < 0) robot_count = robots_in_sample;
      if (robot_count >= 0 && current_time >= 0.0 && robots_in_sample != robot_count)
        throw InputError(where + ": sample at t=" + number_text(current_time) + " has " +
                         std::to_string(robots_in_sample) + " robots, expected " +
                         std::to_string(robot_count));
      recording.time.push_back(t);
      current_time = t;
      robots_in_sample = 0;
    }
    if (robot != robots_in_sample)
      throw InputError(where + ": expected robot " + std::to_string(robots_in_sample) + ", got " +
                       std::to_string(robot));
    ++robots_in_sample;
    RobotSample s;
    s.x = parse_number(fields[2], where);
    s.y = parse_number(fields[3], where);
    s.theta = parse_number(fields[4], where);
    s.u = parse_number(fields[5], where);
    s.omega = parse_number(fields[6], where);
    if (fields[7] == "avoid")
      s.mode = Mode::avoid;
    else if (fields[7] == "formation")
      s.mode = Mode::formation;
    else
      throw InputError(where + ": mode must be formation or avoid, got \"" + shown(fields[7]) +
                       "\"");
    if (has_extras && fields.size() >= expected.size()) {
      s.u_cmd = parse_number(fields[8], where);
      s.omega_cmd = parse_number(fields[9], where);
      s.slip = parse_number(fields[10], where);
    }
    recording.samples.push_back(s);
  }
  if (recording.time.empty()) throw InputError(path + ": no samples in the trajectory file");
  if (robot_count < 0) robot_count = robots_in_sample;
  if (robots_in_sample != robot_count)
    throw InputError(path + ":" + std::to_string(line_number) + ": last sample is incomplete");
  recording.robot_count = robot_count;
  return recording;
}

}  // namespace swarmbox
