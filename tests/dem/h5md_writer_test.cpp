#include "dem/h5md_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "stats/trajectory_reader.hpp"

namespace anomdiff::dem {
namespace {

namespace fs = std::filesystem;

class H5mdWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("anomdiff-h5md-writer-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Grains enter and leave the window (id 3 only in the middle frames, id 9 from frame 2 on), as
// in a silo run's trajectories.csv.
const char* kCsv =
    "id,t,x,y\n"
    "1,0,0.5,10.25\n3,0,-1,4\n"
    "1,0.5,0.75,10\n3,0.5,-1.5,3.5\n9,0.5,2,2\n"
    "1,1,1,9.5\n3,1,-1.25,3\n9,1,2.5,1.5\n"
    "1,1.5,1.5,9\n9,1.5,3,1\n";

TEST_F(H5mdWriterTest, TheFitReaderGetsTheSameTracksFromTheH5mdAsFromTheCsv) {
  const fs::path csv = dir_ / "trajectories.csv", h5md = dir_ / "trajectories.h5md";
  std::ofstream(csv) << kCsv;
  const H5mdWriteSummary w = write_h5md_trajectories(csv, h5md, 0.5, "9.9.9");
  EXPECT_EQ(w.frames, 4);
  EXPECT_EQ(w.slots, 3);
  EXPECT_EQ(w.samples, 10);
  stats::ReadSummary from_h5md, from_csv;
  const stats::TrackSet a = stats::read_trajectories(h5md, {}, &from_h5md);
  const stats::TrackSet b = stats::read_trajectories(csv, {}, &from_csv);
  EXPECT_EQ(from_h5md.format, stats::TrajectoryFormat::kH5md);
  EXPECT_EQ(from_h5md.samples_read, from_csv.samples_read);
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  EXPECT_EQ(a.t0, b.t0);
  EXPECT_EQ(a.frame_dt, b.frame_dt);
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].id, b.tracks[i].id);
    EXPECT_EQ(a.tracks[i].first_frame, b.tracks[i].first_frame);
    EXPECT_EQ(a.tracks[i].x, b.tracks[i].x);
    EXPECT_EQ(a.tracks[i].y, b.tracks[i].y);
  }
  EXPECT_FALSE(fs::exists(h5md.string() + ".tmp." + std::to_string(::getpid())));
}

TEST_F(H5mdWriterTest, WritesTheH5mdMetadataOtherReadersLookFor) {
  const fs::path csv = dir_ / "t.csv", h5md = dir_ / "t.h5md";
  std::ofstream(csv) << kCsv;
  (void)write_h5md_trajectories(csv, h5md, 0.5, "9.9.9");
  const hid_t f = H5Fopen(h5md.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  int version[2] = {0, 0};
  const hid_t meta = H5Gopen2(f, "h5md", H5P_DEFAULT);
  const hid_t attribute = H5Aopen(meta, "version", H5P_DEFAULT);
  H5Aread(attribute, H5T_NATIVE_INT, version);
  EXPECT_EQ(version[0], 1);
  EXPECT_EQ(version[1], 1);
  const hid_t box = H5Gopen2(f, "particles/trajectory/box", H5P_DEFAULT);
  int dimension = 0;
  const hid_t dim = H5Aopen(box, "dimension", H5P_DEFAULT);
  H5Aread(dim, H5T_NATIVE_INT, &dimension);
  EXPECT_EQ(dimension, 3);  // z = 0: what MDAnalysis needs
  long long steps[4] = {};
  const hid_t step = H5Dopen2(f, "particles/trajectory/position/step", H5P_DEFAULT);
  H5Dread(step, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps);
  EXPECT_EQ(steps[3], 3);  // t = 1.5 at sample_dt = 0.5
  EXPECT_GT(H5Lexists(f, "particles/trajectory/id/time", H5P_DEFAULT), 0);
  for (hid_t h : {dim, attribute}) H5Aclose(h);
  H5Dclose(step);
  for (hid_t g : {box, meta}) H5Gclose(g);
  H5Fclose(f);
}

TEST_F(H5mdWriterTest, ABadRowIsNamedAndNoFileIsLeft) {
  const fs::path csv = dir_ / "bad.csv", h5md = dir_ / "bad.h5md";
  std::ofstream(csv) << "id,t,x,y\n1,0,0,0\n1,0.5,zero,0\n";
  try {
    (void)write_h5md_trajectories(csv, h5md, 0.5, "9.9.9");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), csv.string() + ":3: not a row id,t,x,y");
  }
  EXPECT_FALSE(fs::exists(h5md));
}

}  // namespace
}  // namespace anomdiff::dem
