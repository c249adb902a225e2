#include "platoon/io/grey_image.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>

#include "platoon/core/silenced_output.hpp"

namespace platoon {

cv::Mat readGreyImage(const std::string& path) {
  const SilencedOutput quiet(StdStream::err);
  return cv::imread(path, cv::IMREAD_GRAYSCALE);
}

void toVispImage(const cv::Mat& grey, vpImage<unsigned char>& I) {
  CV_Assert(grey.type() == CV_8UC1);
  I.resize(static_cast<unsigned>(grey.rows), static_cast<unsigned>(grey.cols));
  for (int r = 0; r < grey.rows; ++r) std::copy_n(grey.ptr<unsigned char>(r), grey.cols, I[static_cast<unsigned>(r)]);
}

}  // namespace platoon
