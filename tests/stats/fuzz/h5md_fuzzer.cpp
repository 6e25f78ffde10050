// libFuzzer target for the H5MD reader (stats/h5md_reader.hpp), structure-aware: HDF5 parses
// the container itself (a damaged HDF5 file tests HDF5, not us), so the fuzz input chooses what
// a well-formed HDF5 file holds - the particles group's name, the shapes and element types of
// position/value, position/time, position/step and id/value, and every value, including NaN,
// infinities, huge numbers, repeated and decreasing times, negative and repeated ids - writes
// it with HDF5 and reads it back. The reader must give tracks or raise std::invalid_argument
// (TrajectoryInputError, InvalidParameter); a crash, a sanitizer report, a hang or any other
// exception is a bug.
#include <hdf5.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "stats/h5md_reader.hpp"

namespace {

// The fuzz input read as a stream of choices; zeros once it is used up.
class Choices {
 public:
  Choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : byte() % n; }
  double number() {
    switch (byte() % 8) {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return (byte() & 1) ? std::numeric_limits<double>::infinity()
                            : -std::numeric_limits<double>::infinity();
      case 2:
        return (byte() & 1 ? 1.0 : -1.0) * 1e300;
      case 3: {
        double v = 0.0;
        unsigned char raw[sizeof v];
        for (unsigned char& c : raw) c = byte();
        std::memcpy(&v, raw, sizeof v);
        return v;
      }
      default:
        return static_cast<double>(static_cast<std::int8_t>(byte())) / 8.0;
    }
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

void write_dataset(hid_t where,
                   const char* name,
                   hid_t type,
                   const std::vector<hsize_t>& dims,
                   const std::vector<double>& values) {
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t set = H5Dcreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set >= 0 && !values.empty()) {
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
}

// A dataset of `count` values with dims, of a type the input picks (the reader converts or
// refuses).
void fuzzed_dataset(Choices& c, hid_t where, const char* name, std::vector<hsize_t> dims) {
  // HDF5's native type ids are run-time values (the macros call H5open).
  hid_t type = H5T_NATIVE_DOUBLE;
  switch (c.below(4)) {
    case 1:
      type = H5T_NATIVE_FLOAT;
      break;
    case 2:
      type = H5T_NATIVE_INT64;
      break;
    case 3:
      type = H5T_NATIVE_INT32;
      break;
    default:
      break;
  }
  std::size_t count = 1;
  for (hsize_t d : dims) count *= d;
  std::vector<double> values(count);
  for (double& v : values) {
    v = c.number();
    // An integer type cannot hold NaN or 1e300: HDF5 would refuse the conversion.
    if (type == H5T_NATIVE_INT64 || type == H5T_NATIVE_INT32) {
      v = v == v && v > -1e9 && v < 1e9 ? static_cast<double>(static_cast<long>(v)) : -1.0;
    }
  }
  write_dataset(where, name, type, dims, values);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Choices c(data, size);
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("anomdiff_fuzz_h5md_" + std::to_string(::getpid()) + ".h5"))
                                      .string();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) return 0;
  const hid_t particles = H5Gcreate2(file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const char* const kGroups[] = {"all", "trajectory", "other"};
  const std::size_t groups = 1 + c.below(2);
  for (std::size_t g = 0; g < groups; ++g) {
    const hid_t group =
        H5Gcreate2(particles, kGroups[c.below(3)], H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (group < 0) continue;  // the same name twice
    const hsize_t frames = c.below(6), slots = c.below(6), dim = 1 + c.below(4);
    const hid_t position = H5Gcreate2(group, "position", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::uint8_t shape = c.byte();
    if (shape & 1) {
      fuzzed_dataset(c, position, "value", {frames, slots, dim});
    } else if (shape & 2) {
      fuzzed_dataset(c, position, "value", {frames, slots});
    }
    if (shape & 4) fuzzed_dataset(c, position, "time", {frames + (shape & 16 ? 1 : 0)});
    if (shape & 8) fuzzed_dataset(c, position, "step", {frames});
    if (shape & 32) {
      const hid_t id = H5Gcreate2(group, "id", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      fuzzed_dataset(c, id, "value", {frames, slots + (shape & 64 ? 1 : 0)});
      H5Gclose(id);
    }
    H5Gclose(position);
    H5Gclose(group);
  }
  H5Gclose(particles);
  H5Fclose(file);

  anomdiff::stats::ReadOptions options;
  options.dt = 0.5;  // for files with step but no time
  options.max_jump = 5.0;
  try {
    (void)anomdiff::stats::read_h5md(path, options);
  } catch (const std::invalid_argument&) {
    // the documented answer to bad input
  }
  return 0;
}
