// Recording: what a run leaves behind, sampled every `record.every` seconds. It is plain data so
// that render/ can draw it without linking the physics; trajectory.csv and trajectory.h5 are its
// file forms (docs/formats.md). A run can also stream it to disk sample by sample through a
// RecordingSink (recording_sink.hpp), so that a big run never holds it whole in memory.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace swarmbox {

enum class Mode : std::uint8_t { formation = 0, avoid = 1 };
const char* to_string(Mode);

struct RobotSample {
  double x = 0.0;      ///< m
  double y = 0.0;      ///< m
  double theta = 0.0;  ///< rad, unwrapped as integrated
  double u = 0.0;      ///< achieved forward speed, m/s
  double omega = 0.0;  ///< achieved turn rate, rad/s
  Mode mode = Mode::formation;
  double u_cmd = 0.0;      ///< commanded forward speed (law output), m/s
  double omega_cmd = 0.0;  ///< commanded turn rate (law output), rad/s
  double slip = 0.0;       ///< lateral (sideways) speed at the body centre, m/s
};

/// A directed graph edge as recorded: robot `from` hears robot `to` (scenario robot numbers).
using RecordedEdge = std::array<std::int32_t, 2>;

struct Recording {
  int robot_count = 0;                  ///< recorded robots (all of the scenario's, or a subset)
  std::vector<double> time;             ///< s, one entry per sample
  std::vector<RobotSample> samples;     ///< sample-major: samples[k * robot_count + i]
  std::vector<double> formation_error;  ///< m, one entry per sample (may be empty when read back)
  /// The scenario's number of recorded robot i (record.robots), ascending; empty = robot i is
  /// robot i (all robots recorded).
  std::vector<int> robot_ids;
  /// The time-varying graph (k_nearest, disk) at every sample, compressed rows: the edges of
  /// sample k are edges[edge_offsets[k] .. edge_offsets[k + 1]). Empty when not recorded (a
  /// static graph, or trajectory.csv, which has no room for it).
  std::vector<std::int64_t> edge_offsets;
  std::vector<RecordedEdge> edges;

  int sample_count() const { return static_cast<int>(time.size()); }
  const RobotSample& at(int sample, int robot) const {
    return samples[static_cast<std::size_t>(sample) * robot_count + robot];
  }
  bool has_edges() const { return !edge_offsets.empty(); }
  /// The scenario's number of recorded robot i.
  int robot_id(int i) const {
    return robot_ids.empty() ? i : robot_ids[static_cast<std::size_t>(i)];
  }
  std::span<const RecordedEdge> edges_of(int sample) const {
    const auto k = static_cast<std::size_t>(sample);
    return {edges.data() + edge_offsets[k], edges.data() + edge_offsets[k + 1]};
  }
};

/// Header of trajectory.csv: the columns of docs/formats.md, in order.
extern const char* const kTrajectoryCsvHeader;

/// Writes trajectory.csv (long format, one row per robot per sample). Fixed-precision decimal
/// output, so the same Recording always gives the same bytes.
void write_trajectory_csv(const Recording& recording, std::ostream& out);

/// Appends the rows of one sample (robots 0, 1, ...) in trajectory.csv's form to `out`.
void append_trajectory_csv_rows(std::string& out, double t, std::span<const RobotSample> rows);

/// Reads a trajectory.csv written by write_trajectory_csv. Throws InputError naming file:line.
Recording read_trajectory_csv(const std::string& path);

}  // namespace swarmbox
