// The project's one number parser (core/number_parsing.hpp): whole tokens only, '+' allowed,
// each failure told apart.
#include "core/number_parsing.hpp"

#include <gtest/gtest.h>

#include <string>

namespace anomdiff::core {
namespace {

TEST(NumberParsing, ReadsWholeDecimalTokens) {
  EXPECT_EQ(parse_double("1").value, 1.0);
  EXPECT_EQ(parse_double("-2.5e-3").value, -2.5e-3);
  EXPECT_EQ(parse_double("+4").value, 4.0);
  EXPECT_EQ(parse_double("+4").error, NumberError::kNone);
}

TEST(NumberParsing, TellsEachFailureApart) {
  EXPECT_EQ(parse_double("").error, NumberError::kEmpty);
  EXPECT_EQ(parse_double("+").error, NumberError::kEmpty);
  EXPECT_EQ(parse_double("1.5x").error, NumberError::kNotANumber);
  EXPECT_EQ(parse_double(" 1").error, NumberError::kNotANumber);  // callers trim
  EXPECT_EQ(parse_double(std::string("1\0002", 3)).error, NumberError::kNotANumber);
  EXPECT_EQ(parse_double("1e999").error, NumberError::kOutOfRange);
  EXPECT_EQ(parse_double("1e-999").error, NumberError::kOutOfRange);
  EXPECT_EQ(parse_double("nan").error, NumberError::kNotFinite);
  EXPECT_EQ(parse_double("-inf").error, NumberError::kNotFinite);
}

}  // namespace
}  // namespace anomdiff::core
