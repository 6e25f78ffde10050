#include "dem/h5md_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "core/detail/hdf5_library.hpp"

namespace anomdiff::dem {

namespace {

using core::detail::hdf5;

struct Row {
  std::int64_t id = 0;
  double t = 0, x = 0, y = 0;
};

// One row "id,t,x,y" of our own CSV (written by dem/silo_outputs.cpp with %.17g).
bool parse_row(std::string_view line, Row& row) {
  double v[4];
  const char* p = line.data();
  const char* end = line.data() + line.size();
  for (int i = 0; i < 4; ++i) {
    const auto [next, ec] = std::from_chars(p, end, v[i]);
    if (ec != std::errc() || (i < 3 && (next == end || *next != ','))) return false;
    p = next + (i < 3 ? 1 : 0);
  }
  if (p != end) return false;
  row = {static_cast<std::int64_t>(v[0]), v[1], v[2], v[3]};
  return static_cast<double>(row.id) == v[0];
}

// Calls f(row, line number) for every data row.
template <class F>
void for_each_row(const std::filesystem::path& csv, F&& f) {
  std::ifstream in(csv);
  if (!in) throw std::ios_base::failure("write_h5md_trajectories: cannot read " + csv.string());
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != "id,t,x,y") {
        throw std::invalid_argument(csv.string() + ":1: expected the header id,t,x,y");
      }
      continue;
    }
    Row row;
    if (!parse_row(line, row)) {
      throw std::invalid_argument(csv.string() + ":" + std::to_string(number) +
                                  ": not a row id,t,x,y");
    }
    f(row, number);
  }
  if (in.bad())
    throw std::ios_base::failure("write_h5md_trajectories: reading " + csv.string() + " failed");
}

class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid(hid_t id, Closer close, const std::string& what) : id_(id), close_(close) {
    if (id_ < 0)
      throw std::ios_base::failure("write_h5md_trajectories: HDF5 cannot create " + what);
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  ~Hid() { close_(id_); }
  operator hid_t() const noexcept { return id_; }  // NOLINT: used as the HDF5 handle it is

 private:
  hid_t id_;
  Closer close_;
};

void check(herr_t status, const std::string& what) {
  if (status < 0)
    throw std::ios_base::failure("write_h5md_trajectories: HDF5 failed to write " + what);
}

void string_attribute(hid_t where, const char* name, const std::string& value) {
  Hid type(hdf5().H5Tcopy(hdf5().c_string), hdf5().H5Tclose, "a string type");
  check(hdf5().H5Tset_size(type, value.size() + 1), name);
  Hid space(hdf5().H5Screate(H5S_SCALAR), hdf5().H5Sclose, name);
  Hid attribute(hdf5().H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT),
                hdf5().H5Aclose, name);
  check(hdf5().H5Awrite(attribute, type, value.c_str()), name);
}

void string_array_attribute(hid_t where, const char* name, const std::vector<std::string>& v) {
  std::size_t size = 0;
  for (const auto& s : v) size = std::max(size, s.size() + 1);
  std::vector<char> data(size * v.size(), '\0');
  for (std::size_t i = 0; i < v.size(); ++i) std::copy(v[i].begin(), v[i].end(), &data[i * size]);
  Hid type(hdf5().H5Tcopy(hdf5().c_string), hdf5().H5Tclose, "a string type");
  check(hdf5().H5Tset_size(type, size), name);
  const hsize_t n = v.size();
  Hid space(hdf5().H5Screate_simple(1, &n, nullptr), hdf5().H5Sclose, name);
  Hid attribute(hdf5().H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT),
                hdf5().H5Aclose, name);
  check(hdf5().H5Awrite(attribute, type, data.data()), name);
}

template <class T>
void numeric_attribute(hid_t where, const char* name, hid_t type, const std::vector<T>& v) {
  const hsize_t n = v.size();
  Hid space(n == 1 ? hdf5().H5Screate(H5S_SCALAR) : hdf5().H5Screate_simple(1, &n, nullptr),
            hdf5().H5Sclose, name);
  Hid attribute(hdf5().H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT),
                hdf5().H5Aclose, name);
  check(hdf5().H5Awrite(attribute, type, v.data()), name);
}

hid_t group(hid_t where, const char* name) {
  return hdf5().H5Gcreate2(where, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
}

// A [frames][rest...] dataset, chunked one frame at a time and deflated, with a fill value.
hid_t frame_dataset(
    hid_t where, const char* name, hid_t type, std::vector<hsize_t> dims, const void* fill) {
  Hid space(hdf5().H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
            hdf5().H5Sclose, name);
  Hid properties(hdf5().H5Pcreate(hdf5().dataset_create_class), hdf5().H5Pclose, name);
  std::vector<hsize_t> chunk = dims;
  chunk[0] = 1;
  if (dims[0] > 0 && dims[1] > 0) {
    check(hdf5().H5Pset_chunk(properties, static_cast<int>(chunk.size()), chunk.data()), name);
    check(hdf5().H5Pset_deflate(properties, 4), name);
  }
  check(hdf5().H5Pset_fill_value(properties, type, fill), name);
  return hdf5().H5Dcreate2(where, name, type, space, H5P_DEFAULT, properties, H5P_DEFAULT);
}

void write_frame(
    hid_t dataset, hsize_t frame, const std::vector<hsize_t>& dims, hid_t type, const void* data) {
  Hid file_space(hdf5().H5Dget_space(dataset), hdf5().H5Sclose, "a frame");
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = frame;
  count[0] = 1;
  check(hdf5().H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(),
                                   nullptr),
        "a frame");
  Hid memory(hdf5().H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr),
             hdf5().H5Sclose, "a frame");
  check(hdf5().H5Dwrite(dataset, type, memory, file_space, H5P_DEFAULT, data), "a frame");
}

void write_vector(
    hid_t where, const char* name, hid_t type, const void* data, hsize_t n, const char* unit) {
  Hid space(hdf5().H5Screate_simple(1, &n, nullptr), hdf5().H5Sclose, name);
  Hid dataset(hdf5().H5Dcreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              hdf5().H5Dclose, name);
  if (n > 0) check(hdf5().H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
  if (unit) string_attribute(dataset, "unit", unit);
}

}  // namespace

H5mdWriteSummary write_h5md_trajectories(const std::filesystem::path& csv,
                                         const std::filesystem::path& h5md,
                                         double sample_dt,
                                         const std::string& creator_version) {
  // Pass 1: the grains (one slot each, in id order) and the frame times (rows are time-major).
  std::vector<std::int64_t> ids;
  std::vector<double> times;
  H5mdWriteSummary summary;
  for_each_row(csv, [&](const Row& row, long number) {
    if (times.empty() || row.t != times.back()) {
      if (!times.empty() && row.t < times.back()) {
        throw std::invalid_argument(csv.string() + ":" + std::to_string(number) +
                                    ": time goes backwards (rows must be time-major)");
      }
      times.push_back(row.t);
    }
    ids.push_back(row.id);
    ++summary.samples;
  });
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::unordered_map<std::int64_t, std::size_t> slot;
  for (std::size_t i = 0; i < ids.size(); ++i) slot.emplace(ids[i], i);
  const hsize_t frames = times.size(), slots = ids.size();
  summary.frames = static_cast<long>(frames);
  summary.slots = static_cast<long>(slots);

  const std::filesystem::path temporary = h5md.string() + ".tmp." + std::to_string(::getpid());
  struct Remove {
    const std::filesystem::path& p;
    bool keep = false;
    ~Remove() {
      std::error_code ignored;
      if (!keep) std::filesystem::remove(p, ignored);
    }
  } cleanup{temporary};
  {
    Hid file(hdf5().H5Fcreate(temporary.c_str(), core::detail::Hdf5Library::kTruncate, H5P_DEFAULT,
                              H5P_DEFAULT),
             hdf5().H5Fclose, temporary.string());
    {
      Hid meta(group(file, "h5md"), hdf5().H5Gclose, "/h5md");
      numeric_attribute(meta, "version", hdf5().native_int, std::vector<int>{1, 1});
      Hid author(group(meta, "author"), hdf5().H5Gclose, "/h5md/author");
      string_attribute(author, "name", "anomdiff silo");
      Hid creator(group(meta, "creator"), hdf5().H5Gclose, "/h5md/creator");
      string_attribute(creator, "name", "anomdiff");
      string_attribute(creator, "version", creator_version);
    }
    Hid particles(group(file, "particles"), hdf5().H5Gclose, "/particles");
    // "trajectory" and three dimensions (z = 0): MDAnalysis 2.4 opens nothing else without a
    // topology file (its H5MD reader looks for /particles/trajectory and requires dimension 3).
    Hid all(group(particles, "trajectory"), hdf5().H5Gclose, "/particles/trajectory");
    // No `unit` attributes: the values are in reduced units, dimensionless in H5MD's sense (and
    // MDAnalysis refuses unit strings it does not know); this says which.
    string_attribute(all, "reduced_units", "length d = 1 (grain diameter), time tau = sqrt(d/g)");
    {
      Hid box(group(all, "box"), hdf5().H5Gclose, "box");
      numeric_attribute(box, "dimension", hdf5().native_int, std::vector<int>{3});
      string_array_attribute(box, "boundary", {"none", "none", "none"});
    }
    Hid position(group(all, "position"), hdf5().H5Gclose, "position");
    Hid id(group(all, "id"), hdf5().H5Gclose, "id");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::int64_t absent = -1;
    Hid value(frame_dataset(position, "value", hdf5().native_double, {frames, slots, 3}, &nan),
              hdf5().H5Dclose, "position/value");
    Hid id_value(frame_dataset(id, "value", hdf5().native_int64, {frames, slots}, &absent),
                 hdf5().H5Dclose, "id/value");
    std::vector<std::int64_t> steps(frames);
    for (hsize_t k = 0; k < frames; ++k) {
      steps[k] = static_cast<std::int64_t>(std::llround(times[k] / sample_dt));
    }
    write_vector(position, "step", hdf5().native_int64, steps.data(), frames, nullptr);
    write_vector(position, "time", hdf5().native_double, times.data(), frames, nullptr);
    check(hdf5().H5Lcreate_hard(position, "step", id, "step", H5P_DEFAULT, H5P_DEFAULT), "id/step");
    check(hdf5().H5Lcreate_hard(position, "time", id, "time", H5P_DEFAULT, H5P_DEFAULT), "id/time");

    // Pass 2: a frame at a time.
    std::vector<double> xyz(slots * 3, nan);
    std::vector<std::int64_t> frame_ids(slots, absent);
    hsize_t frame = 0;
    bool any = false;
    auto flush = [&] {
      write_frame(value, frame, {frames, slots, 3}, hdf5().native_double, xyz.data());
      write_frame(id_value, frame, {frames, slots}, hdf5().native_int64, frame_ids.data());
      std::fill(xyz.begin(), xyz.end(), nan);
      std::fill(frame_ids.begin(), frame_ids.end(), absent);
    };
    for_each_row(csv, [&](const Row& row, long) {
      if (any && row.t != times[frame]) {
        flush();
        ++frame;
      }
      any = true;
      const std::size_t s = slot.at(row.id);
      xyz[3 * s] = row.x;
      xyz[3 * s + 1] = row.y;
      xyz[3 * s + 2] = 0.0;
      frame_ids[s] = row.id;
    });
    if (any) flush();
    check(hdf5().H5Fflush(file, H5F_SCOPE_GLOBAL), temporary.string());
  }
  std::filesystem::rename(temporary, h5md);
  cleanup.keep = true;
  return summary;
}

}  // namespace anomdiff::dem
