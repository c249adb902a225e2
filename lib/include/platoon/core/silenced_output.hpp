#pragma once
// Third-party code that talks on the process's standard streams (vpXmlParserCamera on stdout,
// libpng through OpenCV's decoders on stderr) must stay out of our terminal and our
// machine-readable output. While a SilencedOutput lives, whatever is written to that stream is
// discarded, at both levels it can take: the C++ stream objects (std::cout, or std::cerr and
// std::clog), whichever buffer they write to, and the file descriptor, which C stdio and write(2)
// reach. Redirecting a descriptor acts process-wide: wrap one call, on the thread that makes it.

#include <ostream>
#include <streambuf>

namespace platoon {

enum class StdStream { out, err };

class SilencedOutput {
 public:
  explicit SilencedOutput(StdStream stream);
  ~SilencedOutput();  ///< restores the stream
  SilencedOutput(const SilencedOutput&) = delete;
  SilencedOutput& operator=(const SilencedOutput&) = delete;

 private:
  struct Discard : std::streambuf {
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
  };
  Discard discard_;
  std::ostream* streams_[2]{nullptr, nullptr};      // the C++ streams on that descriptor
  std::streambuf* buffers_[2]{nullptr, nullptr};    // their own buffers, put back at the end
  int fd_;          // STDOUT_FILENO or STDERR_FILENO
  int saved_{-1};   // the original descriptor, -1 if the redirection could not be made
};

}  // namespace platoon
