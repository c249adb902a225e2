#include "platoon/io/sources/frame_source.hpp"

namespace platoon {

const char* toString(FrameStatus s) {
  switch (s) {
    case FrameStatus::ok: return "ok";
    case FrameStatus::unreadable: return "unreadable";
    case FrameStatus::missing: return "missing";
    case FrameStatus::wrong_size: return "wrong_size";
    case FrameStatus::wrong_depth: return "wrong_depth";
  }
  return "unknown";
}

void checkFrameSize(SequenceFrame& f, unsigned width, unsigned height) {
  if (f.status != FrameStatus::ok) return;
  const unsigned w = f.image.getWidth(), h = f.image.getHeight();
  if ((width && w != width) || (height && h != height)) {
    f.status = FrameStatus::wrong_size;
    f.reason = std::to_string(w) + "x" + std::to_string(h) + " but the camera is " + std::to_string(width) + "x" +
               std::to_string(height);
  }
}

}  // namespace platoon
