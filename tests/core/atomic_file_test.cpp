// Where an output goes (core/atomic_file.hpp, issue 14 item 2): a regular file or a new path is
// replaced atomically; a symlink is written through (the link stays a link); a character device
// or a FIFO is written as a stream and never replaced by a regular file; a directory is refused.
// check_writable fails before any work and leaves nothing behind.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ios>
#include <string>

#include "core/atomic_file.hpp"
#include "tests/testing/temp_dir_test.hpp"

namespace anomdiff::core {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public testing::TempDirTest {};

TEST_F(AtomicFile, ReplacesARegularFile) {
  std::ofstream(dir_ / "a.json") << "old";
  write_file_atomically(dir_ / "a.json", "new");
  EXPECT_EQ(read(dir_ / "a.json"), "new");
  EXPECT_FALSE(fs::exists(dir_ / "a.json.tmp"));
}

TEST_F(AtomicFile, WritesThroughASymlink) {
  std::ofstream(dir_ / "target.json") << "old";
  fs::create_symlink("target.json", dir_ / "link.json");
  write_file_atomically(dir_ / "link.json", "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "link.json")));  // old: a regular file
  EXPECT_EQ(read(dir_ / "target.json"), "new");
}

TEST_F(AtomicFile, CreatesTheFileADanglingSymlinkNames) {
  fs::create_symlink("sub/made.json", dir_ / "link.json");
  fs::create_directories(dir_ / "sub");
  write_file_atomically(dir_ / "link.json", "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "link.json")));
  EXPECT_EQ(read(dir_ / "sub/made.json"), "new");
}

TEST_F(AtomicFile, StreamsToACharacterDeviceWithoutReplacingIt) {
  const OutputTarget t = resolve_output("/dev/null");
  EXPECT_TRUE(t.stream);
  write_file_atomically("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // A full device is an I/O error, not a success and not a regular file in its place.
  EXPECT_THROW(write_file_atomically("/dev/full", "x"), std::ios_base::failure);
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(AtomicFile, StreamsToAFifo) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_TRUE(resolve_output(fifo).stream);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST_F(AtomicFile, RefusesADirectory) {
  EXPECT_THROW((void)resolve_output(dir_), std::ios_base::failure);
  EXPECT_THROW(write_file_atomically(dir_, "x"), std::ios_base::failure);
  EXPECT_TRUE(fs::is_directory(dir_));
}

TEST_F(AtomicFile, CheckWritableFailsEarlyAndLeavesNothing) {
  EXPECT_NO_THROW(check_writable(dir_ / "out.json"));
  EXPECT_TRUE(fs::is_empty(dir_));
  EXPECT_THROW(check_writable(dir_ / "missing/out.json"), std::ios_base::failure);
  EXPECT_THROW(check_writable("/proc/anomdiff-no-such/out.json"), std::ios_base::failure);
  EXPECT_NO_THROW(check_writable_directory(dir_ / "new/deeper"));
  EXPECT_FALSE(fs::exists(dir_ / "new"));
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(check_writable_directory(dir_ / "file/sub"), std::ios_base::failure);
}

// The claim of a silo --out directory (dem/run_silo.cpp): created whole if absent, refused
// (false) and left untouched if present, no temporary file left either way.
TEST_F(AtomicFile, CreatesExclusively) {
  EXPECT_TRUE(create_file_exclusively(dir_ / "config.json", "first"));
  EXPECT_FALSE(create_file_exclusively(dir_ / "config.json", "second"));
  EXPECT_EQ(read(dir_ / "config.json"), "first");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) entries += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 1);
  EXPECT_THROW((void)create_file_exclusively(dir_ / "missing" / "config.json", "x"),
               std::ios_base::failure);
}

}  // namespace
}  // namespace anomdiff::core
