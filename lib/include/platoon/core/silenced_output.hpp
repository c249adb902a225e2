#pragma once
// Third-party code that talks on the process's standard streams (vpXmlParserCamera on stdout,
// libpng through OpenCV's decoders on stderr) must stay out of our terminal and our
// machine-readable output. While a SilencedOutput lives, whatever is written to that stream is
// discarded, at both levels it can take: the C++ stream objects (std::cout, or std::cerr and
// std::clog), whichever buffer they write to, and the file descriptor, which C stdio and write(2)
// reach. Redirecting a descriptor acts process-wide, so instances nest: the first one alive on a
// stream redirects it, the last one to end restores it (a lock guards that count, so instances on
// several threads nest the same way; the stream stays silent until the last ends).

namespace platoon {

enum class StdStream { out, err };

class SilencedOutput {
 public:
  explicit SilencedOutput(StdStream stream);
  ~SilencedOutput();  ///< restores the stream when this is the last instance on it
  SilencedOutput(const SilencedOutput&) = delete;
  SilencedOutput& operator=(const SilencedOutput&) = delete;

 private:
  StdStream stream_;
};

}  // namespace platoon
