// Fuzz target: a ViSP camera XML through loadCameraFile's ViSP branch (vpXmlParserCamera, the
// camera selection, the distortion model and its fallback to the plain one), the way
// platoon-track --camera reads it: the file's only camera, and a camera named "Camera".
// ViSP's console output is silenced by the loader itself.

#include <cstddef>
#include <cstdint>

#include "memory_file.hpp"
#include "platoon/camera/camera_file.hpp"
#include "platoon/core/config_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static platoon::fuzz::MemoryFile file;
  const std::string& path = file.assign(data, size);
  for (const char* name : {"", "Camera"}) {
    try {
      platoon::loadCameraFileAs(path, platoon::CameraFileFormat::visp_xml, name);
    } catch (const platoon::ConfigError&) {
    }
  }
  return 0;
}
