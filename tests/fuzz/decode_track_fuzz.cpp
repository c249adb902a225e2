// Fuzz target: arbitrary bytes as an image file, decoded as platoon-track decodes a frame
// (readGreyImage: OpenCV's decoders, by content), then through each tracker.

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include <unistd.h>

#include "memory_file.hpp"
#include "platoon/io/formats/grey_image.hpp"
#include "trackers.hpp"

namespace {
// Frames larger than this are decoded but not tracked: tracking time grows with the frame, and
// the trackers get arbitrary frames of every size up to it from pixels_track_fuzz too.
constexpr int kMaxTrackedPixels = 640 * 480;
}  // namespace

// OpenCV reads its decoder limit once, when it is loaded. A header may announce 2^30 pixels
// (OpenCV's default limit), whose buffer alone exceeds libFuzzer's 2 GB memory limit: lower the
// limit to 2^24 pixels and start again with it.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** argv) {
  if (std::getenv("OPENCV_IO_MAX_IMAGE_PIXELS") == nullptr) {
    ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "16777216", 1);
    ::execv("/proc/self/exe", *argv);
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static platoon::fuzz::MemoryFile file;
  const cv::Mat grey = platoon::readGreyImage(file.assign(data, size));
  if (grey.empty() || grey.total() > static_cast<std::size_t>(kMaxTrackedPixels)) return 0;
  vpImage<unsigned char> I;
  platoon::toVispImage(grey, I);
  platoon::fuzz::trackWithEach(I);
  return 0;
}
