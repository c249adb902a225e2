#pragma once
// A recorded camera sequence, frame by frame, from
//   - a printf pattern ("frames/image-%04d.png"): every index from the first to the last file that
//     exists; an index in between without a file comes back as `missing`. Consecutive files may be
//     at most kMaxIndexGap indices apart (a stray image-99999999.png next to image-0001.png is an
//     error, not 1e8 missing frames), and an index has at most kMaxIndexDigits digits;
//   - a directory: its image files (png, jpg, jpeg, pgm, ppm, bmp), sorted by name;
//   - a video file (OpenCV videoio).
// A file that cannot be decoded comes back as `unreadable`, one of another size than expected as
// `wrong_size`, one with 16-bit samples as `wrong_depth`; the sequence goes on.

#include <visp3/core/vpImage.h>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <memory>
#include <string>
#include <vector>

#include "platoon/io/sources/frame_source.hpp"

namespace platoon {

/// The largest step from one file's index to the next in a pattern (kMaxIndexGap - 1 missing frames).
constexpr std::size_t kMaxIndexGap = 1000;
/// The most digits a pattern's index may have.
constexpr std::size_t kMaxIndexDigits = 9;

class ImageSequence final : public FrameSource {
 public:
  /// @param expected_width, expected_height frames of another size are `wrong_size` (0 = any)
  /// @throws ConfigError naming INPUT if it matches nothing or cannot be opened, or naming the file
  /// whose index is too long or too far from the previous file's.
  ImageSequence(const std::string& input, unsigned expected_width = 0, unsigned expected_height = 0);

  /// Next frame; false at the end.
  bool next(SequenceFrame& frame) override;
  std::size_t size() const override;  ///< number of frames (0 if unknown, e.g. some videos)
  /// The frame numbers of a pattern or directory, in order (empty for a video: known as it is read).
  std::vector<std::size_t> indices() const;
  /// The file of frame number `index` in a pattern or directory (empty if none).
  std::string fileOf(std::size_t index) const;
  const std::string& kind() const override { return kind_; }  ///< "pattern", "directory" or "video"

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
