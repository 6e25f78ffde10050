// A resume continues only the streams its checkpoint wrote (dem/silo_outputs.hpp, issue 14
// item 1): a .part file cut shorter than the checkpoint's length, or changed within it, is
// refused naming the file, and the file is left as it was (never padded with NUL bytes); an
// intact one longer than the checkpoint (written after it) is cut back to the checkpoint.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "dem/checkpoint.hpp"
#include "dem/silo_outputs.hpp"

namespace anomdiff::dem {
namespace {

namespace fs = std::filesystem;

class ResumeStreams : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("anomdiff_resume_streams_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_.output.lammps_dump = false;
    SiloOutputs out(dir_, config_);
    out.start();
    out.append_energy_rows("0,0,1.5\n0.01,0,1.25\n");
    state_ = out.checkpoint_state();
    out.append_energy_rows("0.02,0,1\n");  // after the checkpoint: a resume drops it
    (void)out.checkpoint_state();          // flushed to the file
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path energy() const { return dir_ / "kinetic_energy.csv.part"; }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  fs::path dir_;
  SiloConfig config_;
  SiloOutputs::State state_;
};

TEST_F(ResumeStreams, IntactStreamIsCutBackToTheCheckpoint) {
  SiloOutputs out(dir_, config_);
  EXPECT_EQ(out.verify_streams(state_), "");
  out.resume(state_);
  EXPECT_EQ(read(energy()), "t,phase,ke_per_grain\n0,0,1.5\n0.01,0,1.25\n");
}

TEST_F(ResumeStreams, TruncatedStreamIsRefusedAndNotPadded) {
  fs::resize_file(energy(), 10);
  SiloOutputs out(dir_, config_);
  const std::string why = out.verify_streams(state_);
  EXPECT_NE(why.find("kinetic_energy.csv.part holds 10 bytes"), std::string::npos) << why;
  try {
    out.resume(state_);
    FAIL() << "a stream cut short was continued";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kinetic_energy.csv.part"), std::string::npos);
  }
  EXPECT_EQ(fs::file_size(energy()), 10u);  // the old resume padded it with NULs
}

TEST_F(ResumeStreams, ChangedStreamIsRefusedByItsChecksum) {
  {
    std::fstream f(energy(), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(22);
    f.put('9');  // "0,0,1.5" -> "9,0,1.5": the same length
  }
  SiloOutputs out(dir_, config_);
  EXPECT_NE(out.verify_streams(state_).find("checksum"), std::string::npos);
  EXPECT_THROW(out.resume(state_), std::invalid_argument);
}

TEST_F(ResumeStreams, ChecksumsSurviveTheCheckpointFile) {
  Checkpoint c;
  c.outputs = state_;
  const std::optional<Checkpoint> back = deserialize(serialize(c));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->outputs.file_hashes, state_.file_hashes);
  EXPECT_EQ(back->outputs.file_sizes, state_.file_sizes);
}

// A checkpoint whose checksum holds but whose parts do not fit together (forged, or a future
// writer's bug) is refused, not restored: the fuzzer (tests/fuzz/checkpoint_fuzzer.cpp) found
// that trailing bytes and a "settled" byte of 2 were accepted.
std::string with_checksum(std::string body) {  // the FNV-1a 64 frame of dem/checkpoint.cpp
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : body) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  body.append(reinterpret_cast<const char*>(&h), sizeof h);
  return body;
}

TEST(CheckpointParts, InconsistentOrTrailingBytesAreRefused) {
  Checkpoint c;
  c.simulation.particles.x = {0.0, 1.0};  // the other arrays empty: they do not fit together
  const std::string bytes = serialize(c);
  EXPECT_FALSE(deserialize(bytes).has_value());
  Checkpoint ok;
  const std::string good = serialize(ok);
  ASSERT_TRUE(deserialize(good).has_value());
  const std::string body = good.substr(0, good.size() - 8);
  EXPECT_TRUE(deserialize(with_checksum(body)).has_value());
  EXPECT_FALSE(deserialize(with_checksum(body + "x")).has_value());
}

}  // namespace
}  // namespace anomdiff::dem
