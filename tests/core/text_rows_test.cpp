// core/text_rows.hpp writes what printf's "%.Ng" and "%lld" write, character for character:
// the silo's trajectory files (dem/silo_outputs.cpp) must not change with the formatter.
#include "core/text_rows.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace anomdiff::core {
namespace {

std::string printf_g(double v, int precision) {
  char s[64];
  std::snprintf(s, sizeof s, "%.*g", precision, v);
  return s;
}

TEST(TextRows, NumbersAreWhatPrintfWrites) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.5,
                                1e-5,  // %g switches to the exponent below 1e-4 ...
                                1e-4,
                                9.9999999995e9,  // ... and at 10^precision, after rounding
                                1e10,
                                123456789012.0,
                                5e-324,  // the smallest subnormal
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                0.1 + 0.2,
                                2.5,  // ties: printf rounds the exact binary value, to even here
                                0.125};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> position(-30.0, 100.0);
  std::uniform_int_distribution<int> exponent(-320, 308);
  for (int k = 0; k < 20000; ++k) values.push_back(position(rng));
  for (int k = 0; k < 20000; ++k) values.push_back(std::ldexp(position(rng), exponent(rng) / 4));
  for (const int precision : {1, 6, 10, 17}) {
    for (const double v : values) {
      TextRows rows;
      rows.number(v, precision);
      ASSERT_EQ(rows.view(), printf_g(v, precision)) << "precision " << precision;
    }
  }
}

TEST(TextRows, IntegersAndRowsAreWhatPrintfWrites) {
  for (const long long v : {0LL, 7LL, -7LL, 1234567890123LL, LLONG_MAX, LLONG_MIN}) {
    TextRows rows;
    rows.integer(v);
    char s[32];
    std::snprintf(s, sizeof s, "%lld", v);
    EXPECT_EQ(rows.view(), s);
  }
  TextRows rows;
  rows.integer(42).text(',').number(0.25, 10).text(" end").text('\n');
  EXPECT_EQ(rows.view(), "42,0.25 end\n");
}

TEST(TextRows, GrowsPastItsFirstBufferAndStartsAgainAfterWriting) {
  TextRows rows;
  std::string expected;
  for (int k = 0; k < 2000; ++k) {  // ~ 2000 x 20 characters: several growths of 4096
    rows.number(k * 1.1, 17).text('\n');
    expected += printf_g(k * 1.1, 17) + "\n";
  }
  EXPECT_EQ(rows.view(), expected);
  std::FILE* sink = std::tmpfile();
  ASSERT_NE(sink, nullptr);
  rows.write_to(sink);
  EXPECT_EQ(std::ftell(sink), static_cast<long>(expected.size()));
  EXPECT_TRUE(rows.view().empty());
  std::fclose(sink);
}

}  // namespace
}  // namespace anomdiff::core
