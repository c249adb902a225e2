#pragma once
// Image files in, as the trackers take them (8-bit grey vpImage), and out, atomically.

#include <visp3/core/vpImage.h>
#include <opencv2/core.hpp>

#include <string>

namespace platoon {

/// Why readGreyImage returned no image.
enum class ImageFault {
  none,
  undecodable,  ///< missing, empty, truncated, not an image format OpenCV reads, or announcing a larger image than it
                ///< allows
  not_8_bit,    ///< decodes, but with 16-bit (or float) samples: converting would guess a scale
};

/// Reads an image file as 8-bit grey (colour, palette and CMYK converted). libpng and libjpeg report
/// a damaged file on stderr; that is silenced, the caller says it instead. Returns an empty Mat, and
/// the reason in `fault`, when the file cannot be decoded or its samples are not 8-bit.
cv::Mat readGreyImage(const std::string& path, ImageFault& fault);
cv::Mat readGreyImage(const std::string& path);  ///< the same, without the reason

/// Copies an 8-bit one-channel Mat into `I`, resized to the Mat's size.
void toVispImage(const cv::Mat& grey, vpImage<unsigned char>& I);

/// Encodes `image` in the format its extension names (JPEG at quality 80) and writes it atomically
/// (output_dir.hpp).
/// @throws ConfigError naming the file if the extension names no format OpenCV writes, or on a write error.
void writeImageFile(const std::string& path, const cv::Mat& image);

}  // namespace platoon
