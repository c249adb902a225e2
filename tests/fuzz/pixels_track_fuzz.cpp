// Fuzz target: each tracker on arbitrary pixels. Input: one byte for the width (1 to 160 px), one
// for the height (1 to 120 px), then the grey levels row by row, repeated to fill the frame (zeros
// if none). At most 160 x 120, so that the trackers run some 100 times a second under ASan.

#include <cstddef>
#include <cstdint>

#include "trackers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const unsigned width = 1u + data[0] % 160u, height = 1u + data[1] % 120u;
  vpImage<unsigned char> I(height, width, 0);
  const std::uint8_t* pixels = data + 2;
  const std::size_t n = size - 2;
  if (n > 0)
    for (std::size_t k = 0; k < I.getSize(); ++k) I.bitmap[k] = pixels[k % n];
  platoon::fuzz::trackWithEach(I);
  return 0;
}
