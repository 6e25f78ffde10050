#include "stats/h5md_reader.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "core/detail/hdf5_library.hpp"
#include "stats/input_error.hpp"
#include "stats/input_source.hpp"
#include "stats/number_parsing.hpp"
#include "stats/sample_collector.hpp"
#include "stats/trajectory_stream.hpp"

namespace anomdiff::stats {

namespace {

using core::detail::hdf5;

constexpr std::string_view kSignature = "\x89HDF\r\n\x1a\n";

// An HDF5 identifier closed by its destructor (H5Fclose, H5Gclose, ...).
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  [[nodiscard]] hid_t get() const noexcept { return id_; }
  [[nodiscard]] bool valid() const noexcept { return id_ >= 0; }

 private:
  hid_t id_;
  Closer close_;
};

// Switches HDF5's automatic error printing off for the reader's lifetime (errors are reported
// in our one-line form instead).
class QuietHdf5 {
 public:
  QuietHdf5() {
    hdf5().H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    hdf5().H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;
  ~QuietHdf5() { hdf5().H5Eset_auto2(H5E_DEFAULT, function_, data_); }

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

bool exists(hid_t location, const std::string& path) {
  // Each component in turn: H5Lexists fails on a missing intermediate group.
  std::size_t from = 0;
  while (from <= path.size()) {
    const std::size_t slash = path.find('/', from);
    const std::string prefix = path.substr(0, slash);
    if (hdf5().H5Lexists(location, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) break;
    from = slash + 1;
  }
  return true;
}

std::vector<hsize_t> extent(hid_t dataset) {
  Handle space(hdf5().H5Dget_space(dataset), hdf5().H5Sclose);
  const int rank = hdf5().H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(rank > 0 ? static_cast<std::size_t>(rank) : 0);
  if (rank > 0) hdf5().H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

class H5mdReader {
 public:
  // With a stream, the samples go there (SampleCollector::stream_to) and read() returns no tracks.
  H5mdReader(const std::filesystem::path& path,
             const ReadOptions& options,
             detail::SampleStream* stream = nullptr)
      : source_(path.string()), options_(options), stream_(stream) {}

  // `summary` is cleared first: it describes this read only.
  TrackSet read(ReadSummary& summary) {
    summary = ReadSummary{};
    const QuietHdf5 quiet;
    Handle file(hdf5().H5Fopen(source_.c_str(), core::detail::Hdf5Library::kReadOnly, H5P_DEFAULT),
                hdf5().H5Fclose);
    if (!file.valid()) layout_error("not a readable HDF5 file");
    if (!exists(file.get(), "h5md")) layout_error("an HDF5 file without the /h5md group: not H5MD");
    const std::string group = particles_group(file.get());
    const std::string base = "particles/" + group;
    Handle position(hdf5().H5Dopen2(file.get(), (base + "/position/value").c_str(), H5P_DEFAULT),
                    hdf5().H5Dclose);
    if (!position.valid()) layout_error(base + "/position/value cannot be opened");
    const std::vector<hsize_t> dims = extent(position.get());
    if (dims.size() != 3 || (dims[2] != 2 && dims[2] != 3)) {
      layout_error(base + "/position/value must have the shape [frames][particles][2 or 3]");
    }
    const hsize_t frames = dims[0], slots = dims[1], dim = dims[2];
    const std::vector<double> times = frame_times(file.get(), base + "/position", frames);
    std::optional<Handle> ids;
    if (exists(file.get(), base + "/id/value")) {
      ids.emplace(hdf5().H5Dopen2(file.get(), (base + "/id/value").c_str(), H5P_DEFAULT),
                  hdf5().H5Dclose);
      const std::vector<hsize_t> id_dims =
          ids->valid() ? extent(ids->get()) : std::vector<hsize_t>{};
      if (id_dims.size() != 2 || id_dims[0] != frames || id_dims[1] != slots) {
        layout_error(base + "/id/value must have the shape [frames][particles] of position");
      }
    }

    summary.format = TrajectoryFormat::kH5md;
    detail::SampleCollector collector(source_, options_);
    collector.expect_samples_per_particle(static_cast<std::size_t>(frames));
    collector.stream_to(stream_);
    std::vector<double> xyz(static_cast<std::size_t>(slots * dim));
    std::vector<long long> id(static_cast<std::size_t>(slots));
    for (hsize_t k = 0; k < frames; ++k) {
      read_frame(position.get(), k, {slots, dim}, hdf5().native_double, xyz.data());
      if (ids) read_frame(ids->get(), k, {slots}, hdf5().native_llong, id.data());
      const long frame_number = static_cast<long>(k) + 1;
      for (hsize_t s = 0; s < slots; ++s) {
        const double x = xyz[s * dim], y = xyz[s * dim + 1];
        const long long particle = ids ? id[s] : static_cast<long long>(s) + 1;
        // An empty slot: a negative id, or no position (NaN, the writers' fill value).
        if (particle < 0 || std::isnan(x) || std::isnan(y)) continue;
        if (!std::isfinite(x) || !std::isfinite(y)) {
          throw TrajectoryInputError(
              frame_source(frame_number), 0,
              "particle " + std::to_string(particle) + ": the position is infinite");
        }
        // The text readers' bound (stats/number_parsing.hpp): squares and sums stay finite.
        if (std::abs(x) > kMaxInputMagnitude || std::abs(y) > kMaxInputMagnitude) {
          throw TrajectoryInputError(
              frame_source(frame_number), 0,
              "particle " + std::to_string(particle) + ": a coordinate beyond 1e100 in magnitude");
        }
        // The collector's messages name a line: for H5MD it is the frame (1-based).
        collector.add(static_cast<long>(particle), times[k], x, y, frame_number);
      }
    }
    summary.lines = static_cast<long>(frames);
    if (stream_ != nullptr) {
      collector.finish_stream(summary, static_cast<long>(frames));
      return {};
    }
    return collector.finish(summary, static_cast<long>(frames));
  }

 private:
  [[noreturn]] void layout_error(const std::string& what) const {
    throw TrajectoryInputError(source_, 0, what);
  }

  std::string frame_source(long frame) const { return source_ + ":frame " + std::to_string(frame); }

  std::string particles_group(hid_t file) const {
    if (!exists(file, "particles")) layout_error("no /particles group");
    Handle particles(hdf5().H5Gopen2(file, "particles", H5P_DEFAULT), hdf5().H5Gclose);
    H5G_info_t info{};
    hdf5().H5Gget_info(particles.get(), &info);
    std::vector<std::string> with_position;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      char name[256] = {};
      hdf5().H5Lget_name_by_idx(particles.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name,
                                sizeof name, H5P_DEFAULT);
      if (exists(particles.get(), std::string(name) + "/position/value")) {
        with_position.emplace_back(name);
      }
    }
    for (const std::string& g : with_position) {
      if (g == "all") return g;
    }
    if (with_position.size() == 1) return with_position.front();
    std::string names;
    for (const std::string& g : with_position) names += (names.empty() ? "" : ", ") + g;
    layout_error(with_position.empty()
                     ? "no /particles/<group>/position/value"
                     : "several particles groups with positions (" + names + ") and none 'all'");
  }

  // The time of each frame: position/time ([frames], or a scalar with its step), else
  // position/step times --dt.
  std::vector<double> frame_times(hid_t file, const std::string& element, hsize_t frames) const {
    for (const char* name : {"time", "step"}) {
      const std::string path = element + "/" + name;
      if (!exists(file, path)) continue;
      Handle data(hdf5().H5Dopen2(file, path.c_str(), H5P_DEFAULT), hdf5().H5Dclose);
      const std::vector<hsize_t> dims = data.valid() ? extent(data.get()) : std::vector<hsize_t>{};
      std::vector<double> values(static_cast<std::size_t>(frames));
      const double scale = std::string(name) == "step" ? options_.dt : 1.0;
      if (dims.size() == 1 && dims[0] == frames) {
        if (hdf5().H5Dread(data.get(), hdf5().native_double, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                           values.data()) < 0) {
          layout_error(path + " cannot be read");
        }
      } else if (dims.empty()) {  // fixed interval: the scalar is the step, "offset" the start
        double step = 0.0, offset = 0.0;
        if (hdf5().H5Dread(data.get(), hdf5().native_double, H5S_ALL, H5S_ALL, H5P_DEFAULT, &step) <
            0) {
          layout_error(path + " cannot be read");
        }
        if (hdf5().H5Aexists(data.get(), "offset") > 0) {
          Handle attribute(hdf5().H5Aopen(data.get(), "offset", H5P_DEFAULT), hdf5().H5Aclose);
          hdf5().H5Aread(attribute.get(), hdf5().native_double, &offset);
        }
        for (hsize_t k = 0; k < frames; ++k) values[k] = offset + step * static_cast<double>(k);
      } else {
        layout_error(path + " must have one value per frame (" + std::to_string(frames) + ")");
      }
      for (hsize_t k = 0; k < frames; ++k) {
        values[k] *= scale;
        if (!std::isfinite(values[k]) || std::abs(values[k]) > kMaxInputMagnitude) {
          throw TrajectoryInputError(
              frame_source(static_cast<long>(k) + 1), 0,
              std::string("the ") + name + " is not finite or beyond 1e100 in magnitude");
        }
      }
      return values;
    }
    layout_error(element + " has neither time nor step");
  }

  void read_frame(
      hid_t dataset, hsize_t frame, std::vector<hsize_t> shape, hid_t type, void* out) const {
    Handle file_space(hdf5().H5Dget_space(dataset), hdf5().H5Sclose);
    std::vector<hsize_t> start(shape.size() + 1, 0), count(shape.size() + 1, 1);
    start[0] = frame;
    for (std::size_t i = 0; i < shape.size(); ++i) count[i + 1] = shape[i];
    hdf5().H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr,
                               count.data(), nullptr);
    Handle memory(hdf5().H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr),
                  hdf5().H5Sclose);
    if (hdf5().H5Dread(dataset, type, memory.get(), file_space.get(), H5P_DEFAULT, out) < 0) {
      throw TrajectoryInputError(frame_source(static_cast<long>(frame) + 1), 0,
                                 "cannot be read (a damaged or truncated HDF5 file?)");
    }
  }

  std::string source_;
  const ReadOptions& options_;
  detail::SampleStream* stream_;
};

}  // namespace

bool is_hdf5_file(const std::filesystem::path& path) {
  // Only a regular file is looked into: the bytes taken from a FIFO would be lost to the reader
  // that opens it next (which then waited for a writer that had gone), and HDF5 needs to seek.
  std::error_code ec;
  return !is_standard_input(path) && std::filesystem::is_regular_file(path, ec) &&
         first_bytes(path, kSignature.size()) == kSignature;
}

TrackSet read_h5md(const std::filesystem::path& path,
                   const ReadOptions& options,
                   ReadSummary* summary) {
  validate(options);
  ReadSummary unused;
  return H5mdReader(path, options).read(summary != nullptr ? *summary : unused);
}

namespace detail {
void stream_h5md(const std::filesystem::path& path,
                 const ReadOptions& options,
                 SampleStream& stream,
                 ReadSummary& summary) {
  validate(options);
  static_cast<void>(H5mdReader(path, options, &stream).read(summary));
}
}  // namespace detail

}  // namespace anomdiff::stats
