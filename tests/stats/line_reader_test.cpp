#include "stats/line_reader.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace anomdiff::stats {
namespace {

std::vector<std::string> lines_of(const std::string& text,
                                  std::size_t chunk,
                                  bool* unterminated = nullptr) {
  std::istringstream in(text);
  LineReader r(in, chunk);
  std::vector<std::string> out;
  std::string_view line;
  while (r.next(line)) {
    out.emplace_back(line);
    EXPECT_EQ(r.line_number(), static_cast<long>(out.size()));
    if (unterminated != nullptr) *unterminated = r.last_line_unterminated();
  }
  return out;
}

TEST(LineReader, GivesTheSameLinesForEveryChunkSize) {
  // Chunk boundaries fall inside lines, on "\r\n" pairs and on newlines for some size below.
  const std::string text = "id,t,x,y\r\n1,0,0.5,2\n\n22,1,3,4\r\nlast line without newline";
  const std::vector<std::string> expected = {"id,t,x,y", "1,0,0.5,2", "", "22,1,3,4",
                                             "last line without newline"};
  for (std::size_t chunk : {1, 2, 3, 5, 7, 16, 4096, 1 << 20}) {
    bool unterminated = false;
    EXPECT_EQ(lines_of(text, chunk, &unterminated), expected) << "chunk " << chunk;
    EXPECT_TRUE(unterminated) << "chunk " << chunk;
  }
}

TEST(LineReader, ReportsATerminatedLastLineAsSuch) {
  bool unterminated = true;
  EXPECT_EQ(lines_of("a\nb\n", 2, &unterminated), (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(unterminated);
  EXPECT_TRUE(lines_of("", 3).empty());
}

TEST(LineReader, StreamsALongInputAcrossGrowingChunks) {
  std::string text;
  for (int i = 0; i < 100000; ++i) text += std::to_string(i) + "\n";
  const std::vector<std::string> lines = lines_of(text, 1 << 16);
  ASSERT_EQ(lines.size(), 100000u);
  EXPECT_EQ(lines[99999], "99999");
  EXPECT_EQ(lines[4321], "4321");
}

}  // namespace
}  // namespace anomdiff::stats

namespace anomdiff::stats {
namespace {

TEST(LineReader, NextBatchGivesTheLinesNextGivesWithTheirNumbers) {
  std::string text;
  for (int i = 0; i < 500; ++i) text += "row " + std::to_string(i) + (i % 7 == 0 ? "\r\n" : "\n");
  text += "cut";
  for (std::size_t chunk : {std::size_t{5}, std::size_t{64}, std::size_t{1} << 20}) {
    std::istringstream in(text);
    LineReader r(in, chunk);
    EXPECT_EQ(r.input_size(), text.size());
    std::vector<std::string> got;
    std::vector<std::string_view> batch;
    for (;;) {
      batch.clear();
      if (!r.next_batch(37, batch)) break;
      ASSERT_LE(batch.size(), 37u);
      for (std::string_view v : batch) got.emplace_back(v);
      EXPECT_EQ(r.line_number(), static_cast<long>(got.size()));
      EXPECT_EQ(r.last_line_unterminated(), got.back() == "cut");
    }
    EXPECT_EQ(got, lines_of(text, chunk)) << "chunk " << chunk;
    EXPECT_EQ(r.bytes_consumed(), text.size());
  }
}

}  // namespace
}  // namespace anomdiff::stats

namespace anomdiff::stats {
namespace {

// The bound on a line (reliability issue, item 6): a line of the limit passes, one byte more
// throws LineTooLong naming the line, whether it ends with a newline or the input ends.
TEST(LineReader, RefusesALineLongerThanItsBound) {
  for (std::size_t chunk : {std::size_t{7}, std::size_t{64}, std::size_t{1} << 20}) {
    const std::string ok(100, 'a');
    {
      std::istringstream in("x\n" + ok + "\n" + ok);
      LineReader r(in, chunk, 100);
      std::string_view line;
      ASSERT_TRUE(r.next(line));
      ASSERT_TRUE(r.next(line));
      EXPECT_EQ(line.size(), 100u);
      ASSERT_TRUE(r.next(line));
      EXPECT_EQ(line.size(), 100u);
    }
    for (const std::string& tail : {std::string("\n"), std::string()}) {
      std::istringstream in("x\n" + ok + "a" + tail);
      LineReader r(in, chunk, 100);
      std::string_view line;
      ASSERT_TRUE(r.next(line));
      try {
        (void)r.next(line);
        ADD_FAILURE() << "no LineTooLong, chunk " << chunk;
      } catch (const LineTooLong& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.limit(), 100u);
      }
    }
  }
}

// A line over the bound inside a buffered batch is refused as such too (it was handed out and
// refused later as a bad field): the batch ends before it, and the next call throws naming it.
TEST(LineReader, NextBatchStopsBeforeALineLongerThanItsBound) {
  const std::string text = "a\nb\n" + std::string(101, 'c') + "\nd\n";
  std::istringstream in(text);
  LineReader r(in, std::size_t{1} << 20, 100);  // the whole input in one chunk
  std::vector<std::string_view> batch;
  ASSERT_TRUE(r.next_batch(10, batch));
  EXPECT_EQ(batch, (std::vector<std::string_view>{"a", "b"}));
  batch.clear();
  try {
    (void)r.next_batch(10, batch);
    ADD_FAILURE() << "no LineTooLong";
  } catch (const LineTooLong& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
}  // namespace anomdiff::stats
