// The streamed recording files (recording_sink.hpp): trajectory.csv in row blocks, trajectory.h5
// as extendible HDF5 datasets appended per block of samples. The HDF5 C library is used only here
// (cmake/check_layers.cmake).
#include "sim/recording/recording_sink.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <hdf5.h>

#include "sim/base/errors.hpp"

namespace swarmbox {

const char* to_string(RecordFormat format) {
  return format == RecordFormat::hdf5 ? "hdf5" : "csv";
}

const char* trajectory_file_name(RecordFormat format) {
  return format == RecordFormat::hdf5 ? "trajectory.h5" : "trajectory.csv";
}

double disk_bytes_per_robot_sample(RecordFormat format) {
  return format == RecordFormat::hdf5 ? 20.0 : 100.0;
}

namespace {

std::string partial_name(const std::string& path) {
  return path + ".partial";
}

void remove_quietly(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

void rename_into_place(const std::string& from, const std::string& to) {
  std::error_code error;
  std::filesystem::rename(from, to, error);
  if (error) {
    remove_quietly(from);
    throw RuntimeFailure("cannot write " + to + ": " + error.message());
  }
}

// ---------------------------------------------------------------------------------------------
// trajectory.csv

constexpr std::size_t kCsvBlockBytes = 1 << 20;

class CsvSink final : public RecordingSink {
 public:
  explicit CsvSink(std::string path) : path_(std::move(path)), partial_(partial_name(path_)) {
    file_ = std::fopen(partial_.c_str(), "wb");
    if (!file_) throw RuntimeFailure("cannot write " + path_ + ": " + std::strerror(errno));
    block_.reserve(kCsvBlockBytes + (1 << 16));
    block_ = kTrajectoryCsvHeader;
    block_ += '\n';
  }
  ~CsvSink() override {
    if (file_) std::fclose(file_);
    if (!finished_) remove_quietly(partial_);
  }

  void append(double t, std::span<const RobotSample> rows,
              std::span<const RecordedEdge> /*edges*/) override {
    append_trajectory_csv_rows(block_, t, rows);
    if (block_.size() >= kCsvBlockBytes) flush();
  }

  void finish(std::span<const double> /*formation_error*/) override {
    flush();
    FILE* file = file_;
    file_ = nullptr;
    if (std::fclose(file) != 0) fail();
    rename_into_place(partial_, path_);
    finished_ = true;
  }

  const std::string& path() const override { return path_; }

 private:
  void flush() {
    if (!block_.empty() && std::fwrite(block_.data(), 1, block_.size(), file_) != block_.size())
      fail();
    block_.clear();
  }
  [[noreturn]] void fail() {
    const std::string reason = std::strerror(errno);
    throw RuntimeFailure("cannot write " + path_ + ": " + reason);
  }

  std::string path_, partial_;
  std::FILE* file_ = nullptr;
  std::string block_;
  bool finished_ = false;
};

// ---------------------------------------------------------------------------------------------
// trajectory.h5

/// HDF5 prints its own error stack to stderr by default; swarmbox reports one line instead.
void silence_hdf5() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

/// An HDF5 handle closed on scope exit.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept {
    std::swap(id_, other.id_);
    std::swap(close_, other.close_);
    return *this;
  }
  ~Handle() {
    if (id_ >= 0 && close_) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// The columns of RobotSample as [N, K] datasets (schema 2; [K, N] in schema 1), in file order.
struct Column {
  const char* name;
  double RobotSample::*field;
};
constexpr Column kColumns[] = {{"x", &RobotSample::x},
                               {"y", &RobotSample::y},
                               {"theta", &RobotSample::theta},
                               {"u", &RobotSample::u},
                               {"omega", &RobotSample::omega},
                               {"u_cmd", &RobotSample::u_cmd},
                               {"omega_cmd", &RobotSample::omega_cmd},
                               {"slip", &RobotSample::slip}};
constexpr int kColumnCount = static_cast<int>(std::size(kColumns));

/// Decimal digits of trajectory.csv's grid: 1 um, 1 urad, 1 um/s.
constexpr int kDecimals = 6;
/// Values per chunk of a [N, K] dataset (512 KiB of float32).
constexpr std::size_t kChunkElements = 1 << 17;
/// Robot-samples per streaming block: the block holds block_samples(N) samples of every robot.
constexpr std::size_t kBlockElements = 1 << 20;
constexpr hsize_t kEdgeChunk = 1 << 16;

/// `value` on trajectory.csv's grid (kDecimals decimals, rounded as std::to_chars rounds the
/// exact binary value), as the double the CSV reader gets back: q / 10^6, q a whole number.
/// Non-finite values (unreachable: the run stops at them) are 0, as in trajectory.csv.
double on_grid(double value) {
  if (!std::isfinite(value)) return 0.0;
  const double scaled = value * 1e6;
  double q = std::nearbyint(scaled);
  // Near a half the product's own rounding may decide: let the exact decimal text say.
  if (std::abs(std::abs(scaled - std::trunc(scaled)) - 0.5) < 1e-6) {
    char buffer[64];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, kDecimals);
    double text_value = 0.0;
    std::from_chars(buffer, result.ptr, text_value);
    q = std::nearbyint(text_value * 1e6);
  }
  return q / 1e6;
}

/// Back to the exact grid value: undoes the scale-offset filter's last-bit noise (schema 1) and
/// float32's rounding (schema 2; exact while |value| < 16, where half a float32 step is below
/// half the grid's 1e-6).
double snap_to_grid(double value) {
  return std::nearbyint(value * 1e6) / 1e6;
}

/// Samples per streaming block and per chunk along K: 2^20 / N, 16 to 4096 (each robot's series
/// in runs of at least 16 samples, which is what deflate finds to compress).
hsize_t block_samples(int robots) {
  const hsize_t n = static_cast<hsize_t>(std::max(1, robots));
  return std::clamp<hsize_t>(kBlockElements / n, 16, 4096);
}
/// Robots per chunk: as many as make kChunkElements values with block_samples(N) samples each.
hsize_t chunk_robots(int robots) {
  return std::clamp<hsize_t>(kChunkElements / block_samples(robots), 1,
                             static_cast<hsize_t>(std::max(1, robots)));
}

}  // namespace

double sink_buffer_bytes(RecordFormat format, int robots) {
  if (format == RecordFormat::csv) return static_cast<double>(kCsvBlockBytes) + 100.0 * robots;
  const double rows = static_cast<double>(block_samples(robots));
  return rows * robots * (kColumnCount * 4.0 + 1.0) + static_cast<double>(kEdgeChunk) * 8.0;
}

namespace {

class Hdf5Sink final : public RecordingSink {
 public:
  Hdf5Sink(std::string path, const RecordingHeader& header)
      : path_(std::move(path)),
        partial_(partial_name(path_)),
        n_(header.robot_ids.empty() ? header.scenario_robots
                                    : static_cast<int>(header.robot_ids.size())),
        edges_(header.edges),
        block_rows_(block_samples(n_)) {
    silence_hdf5();
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    file_ = Handle(H5Fcreate(partial_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    if (!file_.valid()) throw RuntimeFailure("cannot write " + path_ + ": cannot create the file");
    write_attribute_int("schema_version", kTrajectoryHdf5Schema);
    write_attribute_int("scenario_robots", header.scenario_robots);
    write_attribute_string("scenario", header.scenario);
    write_attribute_string("graph", header.graph);
    write_attribute_string("format", "swarmbox trajectory");
    std::vector<std::int32_t> ids(header.robot_ids.begin(), header.robot_ids.end());
    if (ids.empty())
      for (int i = 0; i < n_; ++i) ids.push_back(i);
    write_whole_1d("robot_ids", H5T_NATIVE_INT32, H5T_STD_I32LE, ids.data(), ids.size());

    for (const Column& column : kColumns)
      columns_.push_back(create_2d(column.name, H5T_IEEE_F32LE));
    mode_ = create_2d("mode", H5T_STD_U8LE);
    time_ = create_1d("time", H5T_IEEE_F64LE, 1024);
    if (edges_) edge_set_ = create_edges();

    buffers_.assign(static_cast<std::size_t>(kColumnCount),
                    std::vector<float>(block_rows_ * static_cast<std::size_t>(n_)));
    mode_buffer_.assign(block_rows_ * static_cast<std::size_t>(n_), 0);
    time_buffer_.reserve(block_rows_);
    edge_buffer_.reserve(kEdgeChunk);
    offsets_.reserve(static_cast<std::size_t>(std::max<std::int64_t>(0, header.expected_samples)) +
                     1);
    offsets_.push_back(0);
  }

  ~Hdf5Sink() override {
    columns_.clear();
    mode_ = Handle();
    time_ = Handle();
    edge_set_ = Handle();
    file_ = Handle();
    if (!finished_) remove_quietly(partial_);
  }

  void append(double t, std::span<const RobotSample> rows,
              std::span<const RecordedEdge> edges) override {
    // The block is robot-major, as the [N, K] datasets: robot i's sample `row` at i * rows + row.
    const std::size_t row = time_buffer_.size();
    const std::size_t stride = block_rows_;
    for (int c = 0; c < kColumnCount; ++c) {
      float* out = buffers_[static_cast<std::size_t>(c)].data() + row;
      const auto field = kColumns[c].field;
      for (int i = 0; i < n_; ++i)
        out[static_cast<std::size_t>(i) * stride] =
            static_cast<float>(on_grid(rows[static_cast<std::size_t>(i)].*field));
    }
    for (int i = 0; i < n_; ++i)
      mode_buffer_[static_cast<std::size_t>(i) * stride + row] =
          static_cast<std::uint8_t>(rows[static_cast<std::size_t>(i)].mode);
    time_buffer_.push_back(on_grid(t));
    if (edges_) {
      if (edge_buffer_.size() + edges.size() > edge_buffer_.capacity()) flush_edges();
      if (edges.size() > edge_buffer_.capacity())
        write_edges(edges);
      else
        edge_buffer_.insert(edge_buffer_.end(), edges.begin(), edges.end());
      offsets_.push_back(offsets_.back() + static_cast<std::int64_t>(edges.size()));
    }
    if (time_buffer_.size() == block_rows_) flush_samples();
  }

  void finish(std::span<const double> formation_error) override {
    flush_samples();
    if (edges_) {
      flush_edges();
      write_whole_1d("edge_offsets", H5T_NATIVE_INT64, H5T_STD_I64LE, offsets_.data(),
                     offsets_.size());
    }
    write_whole_1d("formation_error", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, formation_error.data(),
                   formation_error.size());
    columns_.clear();
    mode_ = Handle();
    time_ = Handle();
    edge_set_ = Handle();
    if (H5Fclose(file_.release()) < 0) fail("cannot close the file");
    rename_into_place(partial_, path_);
    finished_ = true;
  }

  const std::string& path() const override { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw RuntimeFailure("cannot write " + path_ + ": " + what + " (disk full?)");
  }

  void write_attribute_int(const char* name, int value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle attr(H5Acreate2(file_.get(), name, H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose);
    if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_INT, &value) < 0)
      fail(std::string("cannot write attribute ") + name);
  }

  void write_attribute_string(const char* name, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle attr(H5Acreate2(file_.get(), name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose);
    const char* text = value.c_str();
    if (!attr.valid() || H5Awrite(attr.get(), type.get(), &text) < 0)
      fail(std::string("cannot write attribute ") + name);
  }

  void write_whole_1d(const char* name, hid_t memory_type, hid_t file_type, const void* data,
                      std::size_t count) {
    const hsize_t dims[1] = {static_cast<hsize_t>(count)};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (count > 0) {
      const hsize_t chunk[1] = {std::min<hsize_t>(dims[0], 1 << 16)};
      H5Pset_chunk(dcpl.get(), 1, chunk);
      H5Pset_shuffle(dcpl.get());
      H5Pset_deflate(dcpl.get(), 4);
      H5Pset_fletcher32(dcpl.get());
    }
    Handle set(
        H5Dcreate2(file_.get(), name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
        H5Dclose);
    if (!set.valid()) fail(std::string("cannot create ") + name);
    if (count > 0 && H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail(std::string("cannot write ") + name);
  }

  /// A [N, K] dataset, K extendible: each robot's series is contiguous inside a chunk, which is
  /// what lets shuffle + deflate compress it (docs/formats.md measures the layouts).
  Handle create_2d(const char* name, hid_t file_type) {
    const hsize_t n = static_cast<hsize_t>(n_);
    const hsize_t dims[2] = {n, 0}, max_dims[2] = {n, H5S_UNLIMITED};
    Handle space(H5Screate_simple(2, dims, max_dims), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    const hsize_t chunk[2] = {chunk_robots(n_), block_rows_};
    H5Pset_chunk(dcpl.get(), 2, chunk);
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 1);
    H5Pset_fletcher32(dcpl.get());  // a damaged chunk is an error, not wrong numbers
    Handle set(
        H5Dcreate2(file_.get(), name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
        H5Dclose);
    if (!set.valid()) fail(std::string("cannot create ") + name);
    return set;
  }

  Handle create_1d(const char* name, hid_t file_type, hsize_t chunk_size) {
    const hsize_t dims[1] = {0}, max_dims[1] = {H5S_UNLIMITED};
    Handle space(H5Screate_simple(1, dims, max_dims), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    const hsize_t chunk[1] = {chunk_size};
    H5Pset_chunk(dcpl.get(), 1, chunk);
    Handle set(
        H5Dcreate2(file_.get(), name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
        H5Dclose);
    if (!set.valid()) fail(std::string("cannot create ") + name);
    return set;
  }

  Handle create_edges() {
    const hsize_t dims[2] = {0, 2}, max_dims[2] = {H5S_UNLIMITED, 2};
    Handle space(H5Screate_simple(2, dims, max_dims), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    const hsize_t chunk[2] = {kEdgeChunk, 2};
    H5Pset_chunk(dcpl.get(), 2, chunk);
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 1);
    H5Pset_fletcher32(dcpl.get());  // a damaged chunk is an error, not wrong numbers
    Handle set(H5Dcreate2(file_.get(), "edges", H5T_STD_I32LE, space.get(), H5P_DEFAULT, dcpl.get(),
                          H5P_DEFAULT),
               H5Dclose);
    if (!set.valid()) fail("cannot create edges");
    return set;
  }

  /// Appends `rows` rows of `data` to the extendible dataset `set` (its first dimension).
  void append_rows(const Handle& set, hid_t memory_type, const void* data, hsize_t rows,
                   hsize_t cols, int rank, hsize_t& length, const char* name) {
    if (rows == 0) return;
    const hsize_t new_dims[2] = {length + rows, cols};
    if (H5Dset_extent(set.get(), new_dims) < 0) fail(std::string("cannot extend ") + name);
    Handle file_space(H5Dget_space(set.get()), H5Sclose);
    const hsize_t start[2] = {length, 0}, count[2] = {rows, cols};
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    Handle memory_space(H5Screate_simple(rank, count, nullptr), H5Sclose);
    if (H5Dwrite(set.get(), memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT, data) <
        0)
      fail(std::string("cannot write ") + name);
    length += rows;
  }

  /// Appends the block's first `rows` samples (of block_rows_, robot-major) to the [N, K]
  /// dataset `set`.
  void append_samples(const Handle& set, hid_t memory_type, const void* data, hsize_t rows,
                      const char* name) {
    const hsize_t n = static_cast<hsize_t>(n_);
    const hsize_t new_dims[2] = {n, samples_written_ + rows};
    if (H5Dset_extent(set.get(), new_dims) < 0) fail(std::string("cannot extend ") + name);
    Handle file_space(H5Dget_space(set.get()), H5Sclose);
    const hsize_t start[2] = {0, samples_written_}, count[2] = {n, rows};
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hsize_t block[2] = {n, block_rows_}, origin[2] = {0, 0};
    Handle memory_space(H5Screate_simple(2, block, nullptr), H5Sclose);
    H5Sselect_hyperslab(memory_space.get(), H5S_SELECT_SET, origin, nullptr, count, nullptr);
    if (H5Dwrite(set.get(), memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT, data) <
        0)
      fail(std::string("cannot write ") + name);
  }

  void flush_samples() {
    const hsize_t rows = time_buffer_.size();
    if (rows == 0) return;
    for (int c = 0; c < kColumnCount; ++c)
      append_samples(columns_[static_cast<std::size_t>(c)], H5T_NATIVE_FLOAT,
                     buffers_[static_cast<std::size_t>(c)].data(), rows, kColumns[c].name);
    append_samples(mode_, H5T_NATIVE_UINT8, mode_buffer_.data(), rows, "mode");
    hsize_t length = samples_written_;
    append_rows(time_, H5T_NATIVE_DOUBLE, time_buffer_.data(), rows, 1, 1, length, "time");
    samples_written_ += rows;
    time_buffer_.clear();
  }

  void write_edges(std::span<const RecordedEdge> edges) {
    append_rows(edge_set_, H5T_NATIVE_INT32, edges.data(), edges.size(), 2, 2, edges_written_,
                "edges");
  }
  void flush_edges() {
    write_edges(edge_buffer_);
    edge_buffer_.clear();
  }

  std::string path_, partial_;
  int n_;
  bool edges_;
  hsize_t block_rows_;
  Handle file_;
  std::vector<Handle> columns_;
  Handle mode_, time_, edge_set_;
  std::vector<std::vector<float>> buffers_;
  std::vector<std::uint8_t> mode_buffer_;
  std::vector<double> time_buffer_;
  std::vector<RecordedEdge> edge_buffer_;
  std::vector<std::int64_t> offsets_;
  hsize_t samples_written_ = 0, edges_written_ = 0;
  bool finished_ = false;
};

// ---------------------------------------------------------------------------------------------
// Reading trajectory.h5

class Hdf5Reader {
 public:
  explicit Hdf5Reader(std::string path) : path_(std::move(path)) {
    silence_hdf5();
    if (!std::filesystem::is_regular_file(path_))
      throw InputError(path_ + ": cannot open the trajectory file");
    if (H5Fis_hdf5(path_.c_str()) <= 0)
      bad("not an HDF5 file (damaged, truncated or not written by swarmbox)");
    file_ = Handle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file_.valid()) bad("cannot be opened as HDF5 (damaged or truncated)");
  }

  [[noreturn]] void bad(const std::string& what) const { throw InputError(path_ + ": " + what); }

  bool has(const char* name) const { return H5Lexists(file_.get(), name, H5P_DEFAULT) > 0; }

  int attribute_int(const char* name) const {
    if (H5Aexists(file_.get(), name) <= 0)
      bad(std::string("no attribute ") + name + " (not a swarmbox trajectory.h5)");
    Handle attr(H5Aopen(file_.get(), name, H5P_DEFAULT), H5Aclose);
    int value = 0;
    if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_INT, &value) < 0)
      bad(std::string("cannot read attribute ") + name);
    return value;
  }

  std::string attribute_string(const char* name) const {
    if (H5Aexists(file_.get(), name) <= 0) return {};
    Handle attr(H5Aopen(file_.get(), name, H5P_DEFAULT), H5Aclose);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    char* text = nullptr;
    if (!attr.valid() || H5Aread(attr.get(), type.get(), &text) < 0)
      bad(std::string("cannot read attribute ") + name);
    std::string value = text ? text : "";
    Handle space(H5Aget_space(attr.get()), H5Sclose);
    H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, &text);
    return value;
  }

  /// The dataset's dimensions; `rank` must match.
  std::vector<hsize_t> dims(const Handle& set, int rank, const char* name) const {
    Handle space(H5Dget_space(set.get()), H5Sclose);
    if (H5Sget_simple_extent_ndims(space.get()) != rank)
      bad(std::string(name) + " should have " + std::to_string(rank) + " dimensions");
    std::vector<hsize_t> d(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
    return d;
  }

  Handle open(const char* name) const {
    if (!has(name)) bad(std::string("no dataset ") + name + " (not a swarmbox trajectory.h5)");
    Handle set(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
    if (!set.valid()) bad(std::string("cannot open dataset ") + name);
    return set;
  }

  template <typename T>
  std::vector<T> read(const char* name, hid_t memory_type, std::vector<hsize_t> expected) const {
    const Handle set = open(name);
    const std::vector<hsize_t> d = dims(set, static_cast<int>(expected.size()), name);
    std::size_t count = 1;
    for (std::size_t r = 0; r < d.size(); ++r) {
      if (d[r] != expected[r])
        bad(std::string(name) + " has " + std::to_string(d[r]) + " entries in dimension " +
            std::to_string(r + 1) + ", expected " + std::to_string(expected[r]) +
            " (damaged or truncated)");
      count *= d[r];
    }
    std::vector<T> values(count);
    if (count > 0 &&
        H5Dread(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      bad(std::string("cannot read ") + name + " (damaged or truncated)");
    return values;
  }

  hsize_t length(const char* name, int rank) const {
    const Handle set = open(name);
    return dims(set, rank, name)[0];
  }

 private:
  std::string path_;
  Handle file_;
};

}  // namespace

std::unique_ptr<RecordingSink> open_csv_sink(const std::string& path) {
  return std::make_unique<CsvSink>(path);
}

std::unique_ptr<RecordingSink> open_hdf5_sink(const std::string& path,
                                              const RecordingHeader& header) {
  return std::make_unique<Hdf5Sink>(path, header);
}

std::unique_ptr<RecordingSink> open_sink(RecordFormat format, const std::string& path,
                                         const RecordingHeader& header) {
  if (format == RecordFormat::hdf5) return open_hdf5_sink(path, header);
  if (!header.robot_ids.empty())
    throw InputError("record.robots: trajectory.csv records all robots; use record.format: hdf5");
  return open_csv_sink(path);
}

void write_recording(RecordingSink& sink, const Recording& recording) {
  const std::span<const RobotSample> all(recording.samples);
  const auto n = static_cast<std::size_t>(recording.robot_count);
  for (int k = 0; k < recording.sample_count(); ++k)
    sink.append(recording.time[static_cast<std::size_t>(k)],
                all.subspan(static_cast<std::size_t>(k) * n, n),
                recording.has_edges() ? recording.edges_of(k) : std::span<const RecordedEdge>{});
  sink.finish(recording.formation_error);
}

Recording read_trajectory_hdf5(const std::string& path, RecordingHeader* header) {
  const Hdf5Reader file(path);
  const int schema = file.attribute_int("schema_version");
  if (schema < 1 || schema > kTrajectoryHdf5Schema)
    file.bad("schema_version " + std::to_string(schema) + " is not one this swarmbox reads (1 to " +
             std::to_string(kTrajectoryHdf5Schema) + ")");
  const int scenario_robots = file.attribute_int("scenario_robots");
  const hsize_t k = file.length("time", 1);
  if (k == 0) file.bad("no samples in the trajectory file");
  const std::vector<std::int32_t> ids =
      file.read<std::int32_t>("robot_ids", H5T_NATIVE_INT32, {file.length("robot_ids", 1)});
  const hsize_t n = ids.size();
  if (n == 0) file.bad("robot_ids is empty");
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] < 0 || ids[i] >= scenario_robots || (i > 0 && ids[i] <= ids[i - 1]))
      file.bad("robot_ids must rise from 0 to scenario_robots - 1 = " +
               std::to_string(scenario_robots - 1) + ", got " + std::to_string(ids[i]) +
               " at entry " + std::to_string(i));

  Recording r;
  r.robot_count = static_cast<int>(n);
  r.time = file.read<double>("time", H5T_NATIVE_DOUBLE, {k});
  for (std::size_t s = 0; s < r.time.size(); ++s)
    if (!std::isfinite(r.time[s]) || r.time[s] < 0.0 || (s > 0 && r.time[s] <= r.time[s - 1]))
      file.bad("time[" + std::to_string(s) + "] does not increase from 0");
  if (static_cast<int>(n) != scenario_robots || ids.back() != scenario_robots - 1 ||
      ids.front() != 0)
    r.robot_ids.assign(ids.begin(), ids.end());
  r.samples.resize(static_cast<std::size_t>(k * n));
  // Schema 1: [K, N] float64 (sample-major, as r.samples); schema 2: [N, K] float32.
  const bool robot_major = schema >= 2;
  const std::vector<hsize_t> shape =
      robot_major ? std::vector<hsize_t>{n, k} : std::vector<hsize_t>{k, n};
  // Entry e of a dataset is sample (e / n, e % n) [K, N] or (e % k, e / k) [N, K].
  const auto sample_of = [&](std::size_t e) -> std::size_t {
    return robot_major ? (e % k) * n + e / k : e;
  };
  for (const Column& column : kColumns) {
    const std::vector<double> values = file.read<double>(column.name, H5T_NATIVE_DOUBLE, shape);
    for (std::size_t e = 0; e < values.size(); ++e) {
      const std::size_t at = sample_of(e);
      if (!std::isfinite(values[e]))
        file.bad(std::string(column.name) + " has a non-finite value at sample " +
                 std::to_string(at / n) + ", robot " + std::to_string(at % n));
      r.samples[at].*column.field = snap_to_grid(values[e]);
    }
  }
  const std::vector<std::uint8_t> modes = file.read<std::uint8_t>("mode", H5T_NATIVE_UINT8, shape);
  for (std::size_t e = 0; e < modes.size(); ++e) {
    const std::size_t at = sample_of(e);
    if (modes[e] > 1)
      file.bad("mode must be 0 (formation) or 1 (avoid), got " + std::to_string(modes[e]) +
               " at sample " + std::to_string(at / n));
    r.samples[at].mode = static_cast<Mode>(modes[e]);
  }
  if (file.has("formation_error"))
    r.formation_error = file.read<double>("formation_error", H5T_NATIVE_DOUBLE, {k});
  else
    file.bad("no dataset formation_error (the run did not finish writing it)");
  if (file.has("edge_offsets")) {
    r.edge_offsets = file.read<std::int64_t>("edge_offsets", H5T_NATIVE_INT64, {k + 1});
    const hsize_t e = file.length("edges", 2);
    for (std::size_t s = 0; s < r.edge_offsets.size(); ++s)
      if ((s == 0 && r.edge_offsets[0] != 0) ||
          (s > 0 && r.edge_offsets[s] < r.edge_offsets[s - 1]) ||
          r.edge_offsets[s] > static_cast<std::int64_t>(e))
        file.bad("edge_offsets[" + std::to_string(s) + "] is out of order or beyond edges");
    if (r.edge_offsets.back() != static_cast<std::int64_t>(e))
      file.bad("edge_offsets ends at " + std::to_string(r.edge_offsets.back()) + " but edges has " +
               std::to_string(e) + " rows");
    const std::vector<std::int32_t> flat =
        file.read<std::int32_t>("edges", H5T_NATIVE_INT32, {e, 2});
    r.edges.resize(static_cast<std::size_t>(e));
    for (std::size_t i = 0; i < r.edges.size(); ++i) {
      r.edges[i] = {flat[2 * i], flat[2 * i + 1]};
      for (const std::int32_t robot : r.edges[i])
        if (robot < 0 || robot >= scenario_robots)
          file.bad("edges[" + std::to_string(i) + "] names robot " + std::to_string(robot) +
                   ", not in the scenario");
    }
  }
  if (header) {
    header->scenario = file.attribute_string("scenario");
    header->graph = file.attribute_string("graph");
    header->scenario_robots = scenario_robots;
    header->robot_ids = r.robot_ids;
    header->edges = r.has_edges();
  }
  return r;
}

Recording read_recording(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".h5") return read_trajectory_hdf5(path);
  return read_trajectory_csv(path);
}

}  // namespace swarmbox
