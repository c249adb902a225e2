// Fuzz target: an OpenCV calibration YAML through loadCameraFile's OpenCV branch
// (cv::FileStorage, camera_matrix, distortion_coefficients, image size).

#include <cstddef>
#include <cstdint>

#include "memory_file.hpp"
#include "platoon/camera/camera_file.hpp"
#include "platoon/core/config_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static platoon::fuzz::MemoryFile file;
  try {
    platoon::loadCameraFileAs(file.assign(data, size), platoon::CameraFileFormat::opencv_yaml, "");
  } catch (const platoon::ConfigError&) {
  }
  return 0;
}
