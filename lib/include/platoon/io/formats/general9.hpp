#pragma once
// Decimal text of a double with 9 significant digits, the precision of log.csv (sub-mm, sub-urad).
// The text is exactly std::to_chars(first, last, value, std::chars_format::general, 9)'s (printf's
// "%.9g"): rounded to nearest, trailing zeros dropped, the exponent form outside
// 1e-4 <= |value| < 1e9. It is several times faster for the values a simulation logs: one scaling
// by an exact power of ten instead of exact multi-precision arithmetic. Where that scaling cannot
// decide the rounding (a value within 1e-6 of a half unit of the ninth digit), and for values
// outside [1e-13, 1e22), zero aside, it falls back to std::to_chars.

namespace platoon {

/// Room formatGeneral9 needs at `first`. The text itself has at most 16 characters
/// ("-1.23456789e-308"), but whole 8-byte words are stored, some past the text's end.
constexpr int kGeneral9Room = 24;

/// Writes the text of `value` at `first` (kGeneral9Room bytes) and returns the text's end.
char* formatGeneral9(char* first, double value);

}  // namespace platoon
