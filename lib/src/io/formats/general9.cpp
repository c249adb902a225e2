#include "platoon/io/formats/general9.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace platoon {
namespace {

// 10^0 .. 10^22: every one exact in a double, so a * 10^s and a / 10^s round once.
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// a 10^s for |s| <= 22, rounded once.
double scaled(double a, int s) { return s >= 0 ? a * kPow10[s] : a / kPow10[-s]; }

// The eight decimal digits of n < 1e8 as one word, the first digit in the lowest byte (so that
// storing the word writes them in order): split into 4 + 4, 2 + 2 and 1 + 1 digit lanes at once.
std::uint64_t eightDigitValues(std::uint32_t n) {
  std::uint64_t x = (n / 10000u) | (static_cast<std::uint64_t>(n % 10000u) << 32);
  const std::uint64_t hundreds = ((x * 10486u) >> 20) & 0x0000007F0000007Full;  // lane / 100, lanes < 1e4
  x = hundreds | ((x - hundreds * 100u) << 16);
  const std::uint64_t tens = ((x * 103u) >> 10) & 0x000F000F000F000Full;  // lane / 10, lanes < 100
  return tens | ((x - tens * 10u) << 8);
}

void store(char* at, std::uint64_t word) { std::memcpy(at, &word, sizeof word); }

char* fallback(char* first, double value) {
  return std::to_chars(first, first + kGeneral9Room, value, std::chars_format::general, 9).ptr;
}

}  // namespace

char* formatGeneral9(char* first, double value) {
  const double a = std::fabs(value);
  if (a == 0.0) {
    if (std::signbit(value)) *first++ = '-';
    *first++ = '0';
    return first;
  }
  if (!(a >= 1e-13 && a < 1e22)) return fallback(first, value);  // also NaN and inf

  // Decimal exponent e with 10^e <= a < 10^(e+1): log10(2) ~ 1233 / 4096 from the binary exponent
  // gives e or e - 1; the scaled value y = a 10^(8 - e) then lies in [1e8, 1e9) or is one decade off.
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof a);
  const int e2 = static_cast<int>(bits >> 52) - 1023;  // floor(log2 a): a is normal here
  int e = (e2 * 1233) >> 12;
  double y = scaled(a, 8 - e);
  if (y >= 1e9) y = scaled(a, 8 - ++e);
  if (y < 1e8) y = scaled(a, 8 - --e);

  // y is within half an ulp (<= 6e-8 below 2^30) of the exact a 10^(8 - e): it rounds like the exact
  // value unless its fraction is that close to 1/2.
  auto n = static_cast<std::uint32_t>(y);
  const double fraction = y - n;
  if (std::fabs(fraction - 0.5) <= 1e-6) return fallback(first, value);
  if (fraction > 0.5) ++n;
  if (n == 1000000000u) {  // rounded up to the next decade
    n = 100000000u;
    ++e;
  }

  // The digits d0 d1 .. d8: d0 apart, d1..d8 in one word; trailing zeros are the word's high zero bytes.
  const char d0 = static_cast<char>('0' + n / 100000000u);
  const std::uint64_t values = eightDigitValues(n % 100000000u);
  const std::uint64_t chars = values + 0x3030303030303030ull;
  const int count = values == 0 ? 1 : 9 - __builtin_clzll(values) / 8;  // significant digits

  // Stores only (no byte is read back): words may run past the text's end, into the caller's room.
  if (value < 0.0) *first++ = '-';
  if (e >= 0 && e < 9) {  // fixed notation, e + 1 digits before the point
    first[0] = d0;
    store(first + 1, chars);
    if (count <= e + 1) return first + e + 1;
    store(first + e + 2, chars >> (8 * e));  // the digits after the point, one place on
    first[e + 1] = '.';
    return first + count + 1;
  }
  if (e >= -4 && e < 0) {                 // fixed notation: 0.000ddd
    store(first, 0x3030303030302E30ull);  // "0.000000"
    char* digits = first + 1 - e;
    digits[0] = d0;
    store(digits + 1, chars);
    return digits + count;
  }
  first[0] = d0;  // exponent notation: d.dddddddde+XX
  char* exponent = first + 1;
  if (count > 1) {
    first[1] = '.';
    store(first + 2, chars);
    exponent = first + count + 1;
  }
  exponent[0] = 'e';
  exponent[1] = e < 0 ? '-' : '+';
  const int magnitude = e < 0 ? -e : e;  // <= 22 here
  exponent[2] = static_cast<char>('0' + magnitude / 10);
  exponent[3] = static_cast<char>('0' + magnitude % 10);
  return exponent + 4;
}

}  // namespace platoon
