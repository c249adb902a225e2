#pragma once
// Image files in, as the trackers take them: 8-bit grey vpImage.

#include <opencv2/core.hpp>
#include <visp3/core/vpImage.h>

#include <string>

namespace platoon {

/// Reads an image file as 8-bit grey (colour converted). libpng and libjpeg report a damaged file
/// on stderr; that is silenced, the caller says it instead. Returns an empty Mat when the file is
/// missing or cannot be decoded.
cv::Mat readGreyImage(const std::string& path);

/// Copies an 8-bit one-channel Mat into `I`, resized to the Mat's size.
void toVispImage(const cv::Mat& grey, vpImage<unsigned char>& I);

}  // namespace platoon
