#include "stats/input_source.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "stats/input_error.hpp"
#include "stats/trajectory_reader.hpp"

namespace anomdiff::stats {
namespace {

namespace fs = std::filesystem;

const std::string kCsv =
    "id,t,x,y\n1,0,0.0,0.0\n2,0,5.0,5.0\n1,0.5,0.1,0.2\n2,0.5,5.5,4.5\n1,1.0,0.3,0.1\n"
    "2,1.0,6.0,4.0\n";

// A gzip member of `text` (zlib's deflate with gzip framing, as gzip(1) writes).
std::string gzip(const std::string& text) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&z, text.size()) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

class InputSourceTest : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  std::string error_of(const fs::path& p) {
    try {
      (void)read_trajectories(p, {});
    } catch (const TrajectoryInputError& e) {
      return e.what();
    }
    return "";
  }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("anomdiff-input-source-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

void expect_same_tracks(const TrackSet& a, const TrackSet& b) {
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  EXPECT_EQ(a.n_frames, b.n_frames);
  EXPECT_EQ(a.frame_dt, b.frame_dt);
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].id, b.tracks[i].id);
    EXPECT_EQ(a.tracks[i].x, b.tracks[i].x);
    EXPECT_EQ(a.tracks[i].y, b.tracks[i].y);
  }
}

TEST_F(InputSourceTest, GzipIsRecognisedByItsBytesAndReadsAsThePlainText) {
  const TrackSet plain = read_trajectories(write("plain.csv", kCsv), {});
  for (const char* name : {"tracks.csv.gz", "no_suffix.csv"}) {
    const fs::path p = write(name, gzip(kCsv));
    InputSource source(p);
    EXPECT_TRUE(source.gzip());
    ReadSummary summary;
    expect_same_tracks(read_trajectories(p, {}, &summary), plain);
    EXPECT_EQ(summary.lines, 7);  // lines of the decompressed text
  }
}

TEST_F(InputSourceTest, ConcatenatedMembersReadAsOneText) {
  const std::size_t cut = kCsv.find("1,0.5");
  const fs::path p = write("two.gz", gzip(kCsv.substr(0, cut)) + gzip(kCsv.substr(cut)));
  expect_same_tracks(read_trajectories(p, {}), read_trajectories(write("p.csv", kCsv), {}));
}

TEST_F(InputSourceTest, LargerThanOneBlockStreams) {
  // 60000 rows (~1.5 MB decompressed): several 256 KiB blocks in and out.
  std::ostringstream text;
  text << "id,t,x,y\n";
  for (int k = 0; k < 3000; ++k) {
    for (int id = 1; id <= 20; ++id) text << id << ',' << k << ',' << id + 0.001 * k << ",0.5\n";
  }
  ReadSummary summary;
  const TrackSet s = read_trajectories(write("big.gz", gzip(text.str())), {}, &summary);
  EXPECT_EQ(summary.samples_read, 60000);
  ASSERT_EQ(s.tracks.size(), 20u);
  EXPECT_EQ(s.tracks[19].x.back(), 20 + 0.001 * 2999);
}

TEST_F(InputSourceTest, TruncatedAndCorruptGzipAreNamedErrors) {
  const std::string packed = gzip(kCsv);
  EXPECT_EQ(error_of(write("cut.gz", packed.substr(0, packed.size() - 12))),
            (dir_ / "cut.gz").string() +
                ": truncated gzip data: the compressed stream ends before its end marker (an "
                "interrupted copy?)");
  std::string damaged = packed;
  damaged[damaged.size() - 6] ^= 0x55;  // the CRC-32 of the trailer
  EXPECT_NE(error_of(write("crc.gz", damaged)).find("corrupt gzip data"), std::string::npos);
  EXPECT_NE(error_of(write("junk.gz", std::string("\x1f\x8b") + "not deflate data at all"))
                .find("corrupt gzip data"),
            std::string::npos);
}

TEST_F(InputSourceTest, PlainFilesKeepTheirSizeAndStdinHasAName) {
  InputSource source(write("plain.csv", kCsv));
  EXPECT_FALSE(source.gzip());
  std::string all((std::istreambuf_iterator<char>(source.stream())), {});
  EXPECT_EQ(all, kCsv);  // the magic-byte probe gave nothing away
  EXPECT_TRUE(is_standard_input("-"));
  EXPECT_FALSE(is_standard_input("./-"));
  EXPECT_THROW(InputSource(dir_ / "missing.csv"), std::ios_base::failure);
}

}  // namespace
}  // namespace anomdiff::stats
