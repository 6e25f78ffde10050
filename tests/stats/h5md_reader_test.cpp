#include "stats/h5md_reader.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "stats/input_error.hpp"

namespace anomdiff::stats {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Layout {
  bool h5md_group = true;
  std::vector<hsize_t> shape;    // of position/value
  std::vector<double> position;  // row-major
  std::vector<double> time;      // empty: none
  std::vector<double> step;      // empty: none
  std::vector<long long> ids;    // empty: no id element
};

void dataset(hid_t where,
             const char* name,
             hid_t type,
             const std::vector<hsize_t>& shape,
             const void* data) {
  const hid_t space = H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
  const hid_t d = H5Dcreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(d);
  H5Sclose(space);
}

// A minimal H5MD file written with the HDF5 C API (an independent writer from dem's).
void write_h5md(const fs::path& path, const Layout& l) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (l.h5md_group) H5Gclose(H5Gcreate2(f, "h5md", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t pos = H5Gcreate2(f, "particles/beads/position", lcpl, H5P_DEFAULT, H5P_DEFAULT);
  dataset(pos, "value", H5T_NATIVE_DOUBLE, l.shape, l.position.data());
  if (!l.time.empty()) dataset(pos, "time", H5T_NATIVE_DOUBLE, {l.time.size()}, l.time.data());
  if (!l.step.empty()) dataset(pos, "step", H5T_NATIVE_DOUBLE, {l.step.size()}, l.step.data());
  if (!l.ids.empty()) {
    const hid_t id = H5Gcreate2(f, "particles/beads/id", lcpl, H5P_DEFAULT, H5P_DEFAULT);
    dataset(id, "value", H5T_NATIVE_LLONG, {l.shape[0], l.shape[1]}, l.ids.data());
    H5Gclose(id);
  }
  H5Gclose(pos);
  H5Pclose(lcpl);
  H5Fclose(f);
}

class H5mdReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("anomdiff-h5md-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    file_ = dir_ / "f.h5";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string error_of(const Layout& l, ReadOptions options = {}) {
    write_h5md(file_, l);
    try {
      (void)read_trajectories(file_, options);
    } catch (const TrajectoryInputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_, file_;
};

// Three frames of two slots in 3D; slot 2 is empty (NaN) in the first frame.
Layout three_frames() {
  Layout l;
  l.shape = {3, 2, 3};
  l.position = {0.0, 1.0, 9, kNaN, kNaN, kNaN,  //
                0.5, 1.5, 9, 4.0,  5.0,  9,     //
                1.0, 1.0, 9, 4.5,  5.5,  9};
  l.time = {0.0, 0.25, 0.5};
  return l;
}

TEST_F(H5mdReaderTest, ReadsThePositionTimeSeriesAsOurCsvWouldGiveIt) {
  write_h5md(file_, three_frames());
  EXPECT_TRUE(is_hdf5_file(file_));
  ReadSummary summary;
  const TrackSet s = read_trajectories(file_, {}, &summary);  // detected by the signature
  std::istringstream csv(
      "id,t,x,y\n1,0,0,1\n1,0.25,0.5,1.5\n2,0.25,4,5\n1,0.5,1,1\n2,0.5,4.5,5.5\n");
  const TrackSet expected = read_trajectories(csv, "c.csv", {});
  EXPECT_EQ(summary.format, TrajectoryFormat::kH5md);
  EXPECT_EQ(summary.samples_read, 5);
  ASSERT_EQ(s.tracks.size(), expected.tracks.size());
  EXPECT_EQ(s.frame_dt, 0.25);
  for (std::size_t i = 0; i < s.tracks.size(); ++i) {
    EXPECT_EQ(s.tracks[i].id, expected.tracks[i].id);
    EXPECT_EQ(s.tracks[i].first_frame, expected.tracks[i].first_frame);
    EXPECT_EQ(s.tracks[i].x, expected.tracks[i].x);
    EXPECT_EQ(s.tracks[i].y, expected.tracks[i].y);
  }
}

TEST_F(H5mdReaderTest, IdsAndStepsTimesDt) {
  Layout l = three_frames();
  l.time.clear();
  l.step = {10, 20, 30};
  l.ids = {42, -1, 42, 7, 42, 7};  // -1: the empty slot
  ReadOptions options;
  options.dt = 0.01;
  write_h5md(file_, l);
  const TrackSet s = read_trajectories(file_, options);
  ASSERT_EQ(s.tracks.size(), 2u);
  EXPECT_EQ(s.tracks[0].id, 7);
  EXPECT_EQ(s.tracks[1].id, 42);
  EXPECT_DOUBLE_EQ(s.frame_dt, 0.1);
}

TEST_F(H5mdReaderTest, LayoutErrorsNameTheFileAndValueErrorsTheFrame) {
  const std::string f = file_.string();
  Layout l = three_frames();
  l.h5md_group = false;
  EXPECT_EQ(error_of(l), f + ": an HDF5 file without the /h5md group: not H5MD");
  l = three_frames();
  l.shape = {3, 6};
  EXPECT_EQ(error_of(l), f + ": particles/beads/position/value must have the shape "
                             "[frames][particles][2 or 3]");
  l = three_frames();
  l.time.clear();
  EXPECT_EQ(error_of(l), f + ": particles/beads/position has neither time nor step");
  l = three_frames();
  l.time = {0.0, 0.25};
  EXPECT_EQ(error_of(l), f + ": particles/beads/position/time must have one value per frame (3)");
  l = three_frames();
  l.position[6] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of(l), f + ":frame 2: particle 1: the position is infinite");
  l = three_frames();
  l.position[10] = -1e101;
  EXPECT_EQ(error_of(l), f + ":frame 2: particle 2: a coordinate beyond 1e100 in magnitude");
  l = three_frames();
  l.time[2] = 0.25;  // the collector's duplicate (id, t), located at the frame
  EXPECT_NE(error_of(l).find(f + ":3: duplicated (id, t) = (1, 0.25)"), std::string::npos);
  std::ofstream(file_, std::ios::binary) << "\x89HDF\r\n\x1a\nnot really";
  try {
    (void)read_trajectories(file_, {});
    ADD_FAILURE() << "no error";
  } catch (const TrajectoryInputError& e) {
    EXPECT_EQ(std::string(e.what()), f + ": not a readable HDF5 file");
  }
}

}  // namespace
}  // namespace anomdiff::stats
