// Where a run's record stage puts its samples: a file written as the run goes (streamed), so that
// the whole Recording never has to sit in memory. Two file forms (docs/formats.md):
//   trajectory.csv - long format, one row per robot per sample (the default);
//   trajectory.h5  - HDF5, columnar: time[K], x[N,K], ..., mode[N,K], formation_error[K], the
//                    time-varying graph's edges per sample, chunked and compressed.
// Either is written under a temporary name (<file>.partial) and renamed into place by finish(),
// so a run that fails or is interrupted never leaves a file that looks complete; a sink destroyed
// without finish() removes its temporary file.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/recording/recording.hpp"

namespace swarmbox {

enum class RecordFormat : std::uint8_t { csv = 0, hdf5 = 1 };
const char* to_string(RecordFormat);
/// "trajectory.csv" or "trajectory.h5".
const char* trajectory_file_name(RecordFormat);

/// The version of trajectory.h5's layout (attribute schema_version); readers refuse newer ones.
/// 1: [K, N] float64 on the CSV's 1e-6 grid (scale-offset); 2: [N, K] float32, shuffle + deflate.
inline constexpr int kTrajectoryHdf5Schema = 2;

/// What a recording file says about its run besides the samples (trajectory.h5's attributes).
struct RecordingHeader {
  std::string scenario;               ///< scenario name
  int scenario_robots = 0;            ///< robots in the scenario (recorded or not)
  std::vector<int> robot_ids;         ///< recorded robots, ascending; empty = all
  bool edges = false;                 ///< the graph's edges are recorded per sample
  std::string graph;                  ///< graph kind, e.g. "k_nearest"
  std::int64_t expected_samples = 0;  ///< for reserving; 0 = unknown
};

class RecordingSink {
 public:
  virtual ~RecordingSink() = default;
  /// One sample: `rows` holds one entry per recorded robot (in robot_ids order), `edges` the
  /// graph's edges at this sample (ignored unless header.edges). Buffered; written per block.
  /// Throws RuntimeFailure naming the file when a write fails.
  virtual void append(double t, std::span<const RobotSample> rows,
                      std::span<const RecordedEdge> edges) = 0;
  /// The run is over: writes what is buffered and `formation_error` (one per sample, over all
  /// robots), closes the file and renames it into place.
  virtual void finish(std::span<const double> formation_error) = 0;
  /// The final name of the file.
  virtual const std::string& path() const = 0;
};

/// A streaming trajectory.csv writer: the same bytes as write_trajectory_csv. Needs all robots
/// recorded (trajectory.csv has no robot-number column for a subset).
std::unique_ptr<RecordingSink> open_csv_sink(const std::string& path);

/// A streaming trajectory.h5 writer for `header.robot_ids.size()` (or header.scenario_robots
/// when all) robots.
std::unique_ptr<RecordingSink> open_hdf5_sink(const std::string& path,
                                              const RecordingHeader& header);

std::unique_ptr<RecordingSink> open_sink(RecordFormat format, const std::string& path,
                                         const RecordingHeader& header);

/// Writes a whole in-memory Recording through `sink` and finishes it.
void write_recording(RecordingSink& sink, const Recording& recording);

/// Reads a trajectory.h5. A missing, damaged, truncated or foreign file throws InputError with one
/// line saying which file and what is wrong.
Recording read_trajectory_hdf5(const std::string& path, RecordingHeader* header = nullptr);

/// Reads either form, by the file's name (.h5 or .csv).
Recording read_recording(const std::string& path);

/// Bytes per robot per sample on disk, for the resource budget: about 100 for trajectory.csv,
/// about 20 for trajectory.h5 (compressed; docs/formats.md measured 19 without the edges, 31 with
/// a 4-nearest graph's).
double disk_bytes_per_robot_sample(RecordFormat format);

/// Bytes a streaming sink holds in memory for `robots` recorded robots (its block buffers).
double sink_buffer_bytes(RecordFormat format, int robots);

}  // namespace swarmbox
