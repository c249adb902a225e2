#pragma once
// A recorded camera sequence, frame by frame, from
//   - a printf pattern ("frames/image-%04d.png"): every index from the first to the last file that
//     exists; an index in between without a file comes back as `missing`;
//   - a directory: its image files (png, jpg, jpeg, pgm, ppm, bmp), sorted by name;
//   - a video file (OpenCV videoio).
// A file that cannot be decoded comes back as `unreadable`, one of another size than expected as
// `wrong_size`; the sequence goes on.

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <visp3/core/vpImage.h>

#include <memory>
#include <string>
#include <vector>

namespace platoon {

enum class FrameStatus { ok, unreadable, missing, wrong_size };
const char* toString(FrameStatus status);

struct SequenceFrame {
  std::size_t index{0};       ///< frame number (the pattern's index, or the position in the list)
  std::string file;           ///< file name (empty for a video)
  FrameStatus status{FrameStatus::ok};
  std::string reason;         ///< why not ok
  vpImage<unsigned char> image;  ///< grey, valid when ok
};

class ImageSequence {
 public:
  /// @param expected_width, expected_height frames of another size are `wrong_size` (0 = any)
  /// @throws ConfigError naming INPUT if it matches nothing or cannot be opened.
  ImageSequence(const std::string& input, unsigned expected_width = 0, unsigned expected_height = 0);

  /// Next frame; false at the end.
  bool next(SequenceFrame& frame);
  std::size_t size() const;     ///< number of frames (0 if unknown, e.g. some videos)
  const std::string& kind() const { return kind_; }  ///< "pattern", "directory" or "video"

 private:
  struct Entry {
    std::size_t index;
    std::string path;  // empty = missing
  };
  std::string kind_;
  std::vector<Entry> entries_;
  std::size_t pos_{0};
  std::unique_ptr<cv::VideoCapture> video_;
  std::size_t video_frames_{0};
  unsigned width_, height_;
};

}  // namespace platoon
