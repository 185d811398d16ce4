// Recording: what a run leaves behind, sampled every `record.every` seconds. It is plain data so
// that render/ can draw it without linking the physics; trajectory.csv is its file form.
#pragma once

#include <cstdint>
#include <iosfwd>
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

struct Recording {
  int robot_count = 0;
  std::vector<double> time;             ///< s, one entry per sample
  std::vector<RobotSample> samples;     ///< sample-major: samples[k * robot_count + i]
  std::vector<double> formation_error;  ///< m, one entry per sample (may be empty when read back)

  int sample_count() const { return static_cast<int>(time.size()); }
  const RobotSample& at(int sample, int robot) const {
    return samples[static_cast<std::size_t>(sample) * robot_count + robot];
  }
};

/// Header of trajectory.csv: the columns of docs/formats.md, in order.
extern const char* const kTrajectoryCsvHeader;

/// Writes trajectory.csv (long format, one row per robot per sample). Fixed-precision decimal
/// output, so the same Recording always gives the same bytes.
void write_trajectory_csv(const Recording& recording, std::ostream& out);

/// Reads a trajectory.csv written by write_trajectory_csv. Throws InputError naming file:line.
Recording read_trajectory_csv(const std::string& path);

}  // namespace swarmbox
