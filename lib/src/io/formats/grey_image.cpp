#include "platoon/io/formats/grey_image.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "platoon/core/config_error.hpp"
#include "platoon/io/output/output_dir.hpp"

#include "platoon/core/silenced_output.hpp"

namespace platoon {

cv::Mat readGreyImage(const std::string& path, ImageFault& fault) {
  cv::Mat img;
  try {
    const SilencedOutput quiet(StdStream::err);
    img = cv::imread(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);  // ANYDEPTH: a 16-bit file stays 16-bit
  } catch (const cv::Exception&) {
    // OpenCV 4.6 checks a header's size (at most 2^20 px a side) outside its decoders' try blocks:
    // a file announcing a larger image throws from imread. It is one undecodable file like any other.
    img.release();
  }
  fault = img.empty() ? ImageFault::undecodable : img.depth() != CV_8U ? ImageFault::not_8_bit : ImageFault::none;
  return fault == ImageFault::none ? img : cv::Mat();
}

cv::Mat readGreyImage(const std::string& path) {
  ImageFault fault = ImageFault::none;
  return readGreyImage(path, fault);
}

void writeImageFile(const std::string& path, const cv::Mat& image) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext.empty() || !cv::haveImageWriter(path))
    throw ConfigError("", "cannot write an image in this format (use .png, .jpg, .pgm, .ppm or .bmp)", path);
  std::vector<unsigned char> bytes;
  if (!cv::imencode(ext, image, bytes, {cv::IMWRITE_JPEG_QUALITY, 80}))
    throw ConfigError("", "cannot encode the image", path);
  AtomicFile f(path);
  f.stream().write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  f.commit();
}

void toVispImage(const cv::Mat& grey, vpImage<unsigned char>& I) {
  CV_Assert(grey.type() == CV_8UC1);
  I.resize(static_cast<unsigned>(grey.rows), static_cast<unsigned>(grey.cols));
  for (int r = 0; r < grey.rows; ++r) std::copy_n(grey.ptr<unsigned char>(r), grey.cols, I[static_cast<unsigned>(r)]);
}

}  // namespace platoon
