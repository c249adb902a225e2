// formatGeneral9 must write exactly what std::to_chars(general, 9) writes, on every double.
#include "platoon/io/formats/general9.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

using platoon::formatGeneral9;
using platoon::kGeneral9Room;

namespace {

std::string reference(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9).ptr);
}

std::string fast(double v) {
  char buf[kGeneral9Room + 8];
  std::memset(buf, '#', sizeof buf);
  char* end = formatGeneral9(buf, v);
  EXPECT_LE(end - buf, 16) << reference(v);
  EXPECT_EQ(buf[kGeneral9Room], '#') << "wrote past kGeneral9Room for " << reference(v);
  return std::string(buf, end);
}

double fromBits(std::uint64_t bits) {
  double v = 0.0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace

TEST(FormatGeneral9, HandPickedValues) {
  EXPECT_EQ(fast(0.0), "0");
  EXPECT_EQ(fast(-0.0), "-0");
  EXPECT_EQ(fast(1.0), "1");
  EXPECT_EQ(fast(-2.5), "-2.5");
  EXPECT_EQ(fast(0.1), "0.1");
  EXPECT_EQ(fast(1.0 / 30.0), "0.0333333333");
  EXPECT_EQ(fast(123456789.0), "123456789");
  EXPECT_EQ(fast(1234567890.0), "1.23456789e+09");
  EXPECT_EQ(fast(999999999.6), "1e+09");
  EXPECT_EQ(fast(0.0001), "0.0001");
  EXPECT_EQ(fast(0.00001), "1e-05");
  EXPECT_EQ(fast(-3.14159265358979), "-3.14159265");
  EXPECT_EQ(fast(2.0000000049), "2");
  EXPECT_EQ(fast(2.0000000051), "2.00000001");
}

TEST(FormatGeneral9, SpecialValuesAsToChars) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (double v : {inf, -inf, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::lowest(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), 1e-13, 1e22, 9.99999999e21, 1e-14})
    EXPECT_EQ(fast(v), reference(v)) << reference(v);
}

TEST(FormatGeneral9, EveryDecadeAndItsEdges) {
  for (int k = -330; k <= 310; ++k) {
    const double p = std::pow(10.0, k);
    for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), 0.99999999949 * p, 0.9999999995 * p,
                     0.99999999951 * p, 1.0000000049 * p, 1.000000005 * p, 1.0000000051 * p})
      for (double s : {v, -v}) ASSERT_EQ(fast(s), reference(s)) << reference(s);
  }
}

TEST(FormatGeneral9, HalfwayCasesOfTheNinthDigit) {
  // n.5 units of the ninth digit, exact in binary or next to it: the rounding the fast path cannot decide.
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int64_t> digits(100000000, 999999999);
  std::uniform_int_distribution<int> exponent(-20, 20);
  for (int i = 0; i < 200000; ++i) {
    const double v = (static_cast<double>(digits(rng)) + 0.5) * std::pow(10.0, exponent(rng) - 8);
    for (double s : {v, std::nextafter(v, 0.0), std::nextafter(v, 1e300), -v})
      ASSERT_EQ(fast(s), reference(s)) << reference(s);
  }
}

TEST(FormatGeneral9, RandomValuesOfEveryMagnitude) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-16.0, 24.0);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 1000000; ++i) {
    const double v = unit(rng) * std::pow(10.0, exponent(rng));
    ASSERT_EQ(fast(v), reference(v)) << reference(v);
    const double any = fromBits(bits(rng));  // every finite double, NaN and inf included
    ASSERT_EQ(fast(any), reference(any)) << reference(any);
  }
}

TEST(FormatGeneral9, ShortDecimalsAndIntegers) {
  // Values a log is full of: few-digit decimals (0.75, 0.3), whole numbers, their neighbours.
  for (int n = -20000; n <= 20000; ++n)
    for (double scale : {1.0, 0.1, 0.01, 0.001, 1e-4, 1e-5, 1e4})
      for (double v : {n * scale, std::nextafter(n * scale, 1e300)}) ASSERT_EQ(fast(v), reference(v)) << reference(v);
}
