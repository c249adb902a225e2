#include "platoon/io/sources/image_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "platoon/core/config_error.hpp"
#include "platoon/core/silenced_output.hpp"
#include "platoon/io/formats/grey_image.hpp"

namespace fs = std::filesystem;

namespace platoon {
namespace {

bool isImageFile(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".pgm" || e == ".ppm" || e == ".bmp";
}

std::string regexEscape(const std::string& s) {
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(s, special, R"(\$&)");
}

}  // namespace

ImageSequence::ImageSequence(const std::string& input, unsigned w, unsigned h) : width_(w), height_(h) {
  std::error_code ec;
  const auto pct = input.find('%');
  if (pct != std::string::npos) {
    // printf pattern: one %d / %0Nd conversion in the file name.
    kind_ = "pattern";
    const fs::path pattern(input);
    const fs::path dir = pattern.has_parent_path() ? pattern.parent_path() : fs::path(".");
    const std::string name = pattern.filename().string();
    static const std::regex conv(R"(%(0?)(\d*)d)");
    std::smatch m;
    if (!std::regex_search(name, m, conv) || m.suffix().str().find('%') != std::string::npos ||
        m.prefix().str().find('%') != std::string::npos)
      throw ConfigError("", "a pattern needs exactly one %d or %0Nd in the file name (and no other %)", input);
    const std::string digits =
        m[2].str().empty() ? "\\d+" : (m[1].str().empty() ? " *\\d+" : "\\d{" + m[2].str() + "}");
    const std::regex file_re(regexEscape(m.prefix().str()) + "(" + digits + ")" + regexEscape(m.suffix().str()));
    std::map<std::size_t, std::string> found;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      std::smatch fm;
      const std::string fn = e.path().filename().string();
      if (!std::regex_match(fn, fm, file_re)) continue;
      const std::string index = fm[1].str().substr(fm[1].str().find_first_not_of(' '));
      if (index.size() > kMaxIndexDigits)
        throw ConfigError("",
                          "frame index has " + std::to_string(index.size()) + " digits, at most " +
                              std::to_string(kMaxIndexDigits) + " are read",
                          e.path().string());
      found[std::stoul(index)] = e.path().string();
    }
    if (found.empty()) throw ConfigError("", "no file matches the pattern", input);
    for (auto it = std::next(found.begin()); it != found.end(); ++it) {
      const auto prev = std::prev(it);
      if (it->first - prev->first > kMaxIndexGap)
        throw ConfigError("",
                          "frame index " + std::to_string(it->first) + " is " +
                              std::to_string(it->first - prev->first) + " after the previous file's (" +
                              fs::path(prev->second).filename().string() + "); a pattern allows a step of at most " +
                              std::to_string(kMaxIndexGap) + " (a stray file?)",
                          it->second);
    }
    for (std::size_t i = found.begin()->first; i <= found.rbegin()->first; ++i) {
      const auto it = found.find(i);
      entries_.push_back(Entry{i, it == found.end() ? std::string() : it->second});
    }
  } else if (fs::is_directory(input, ec)) {
    kind_ = "directory";
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(input, ec))
      if (e.is_regular_file() && isImageFile(e.path())) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw ConfigError("", "directory holds no image files (png, jpg, pgm, ppm, bmp)", input);
    for (std::size_t i = 0; i < files.size(); ++i) entries_.push_back(Entry{i, files[i]});
  } else if (fs::is_regular_file(input, ec)) {
    kind_ = "video";
    {
      const SilencedOutput quiet(StdStream::err);  // each videoio backend that fails says so on stderr
      video_ = std::make_unique<cv::VideoCapture>(input);
    }
    if (!video_->isOpened()) throw ConfigError("", "cannot open as a video (and it is no pattern or directory)", input);
    const double n = video_->get(cv::CAP_PROP_FRAME_COUNT);
    video_frames_ = n > 0 ? static_cast<std::size_t>(n) : 0;
  } else {
    throw ConfigError("", "no such file, directory or pattern", input);
  }
}

std::size_t ImageSequence::size() const { return video_ ? video_frames_ : entries_.size(); }

std::vector<std::size_t> ImageSequence::indices() const {
  std::vector<std::size_t> out;
  for (const Entry& e : entries_) out.push_back(e.index);
  return out;
}

std::string ImageSequence::fileOf(std::size_t index) const {
  // A pattern's and a directory's indices are consecutive from the first entry's.
  if (entries_.empty() || index < entries_.front().index || index - entries_.front().index >= entries_.size())
    return {};
  return entries_[index - entries_.front().index].path;
}

bool ImageSequence::next(SequenceFrame& f) {
  cv::Mat img;
  f.reason.clear();
  if (video_) {
    cv::Mat raw;
    bool got = false;
    {
      const SilencedOutput quiet(StdStream::err);  // the decoder's complaints: a damaged frame ends the video
      got = video_->read(raw);
    }
    if (!got || raw.empty()) return false;
    f.index = pos_++;
    f.file.clear();
    if (raw.depth() != CV_8U || (raw.channels() != 1 && raw.channels() != 3 && raw.channels() != 4)) {
      f.status = FrameStatus::wrong_depth;
      f.reason = "video frame is not 8-bit grey, BGR or BGRA";
      return true;
    }
    if (raw.channels() == 1)
      img = raw;
    else
      cv::cvtColor(raw, img, raw.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  } else {
    if (pos_ >= entries_.size()) return false;
    const Entry& e = entries_[pos_++];
    f.index = e.index;
    f.file = e.path.empty() ? std::string() : fs::path(e.path).filename().string();
    if (e.path.empty()) {
      f.status = FrameStatus::missing;
      f.reason = "no file for this index";
      return true;
    }
    ImageFault fault = ImageFault::none;
    img = readGreyImage(e.path, fault);  // a damaged file: the status says it
    if (fault == ImageFault::undecodable) {
      f.status = FrameStatus::unreadable;
      f.reason = "cannot decode the file (empty, truncated or not an image)";
      return true;
    }
    if (fault == ImageFault::not_8_bit) {
      f.status = FrameStatus::wrong_depth;
      f.reason = "more than 8 bits per sample, frames must be 8-bit";
      return true;
    }
  }
  f.status = FrameStatus::ok;
  toVispImage(img, f.image);
  checkFrameSize(f, width_, height_);
  return true;
}

}  // namespace platoon
