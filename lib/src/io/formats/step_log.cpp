#include "platoon/io/formats/step_log.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

#include "platoon/io/formats/general9.hpp"

namespace platoon {
namespace {

// Longest row: 17 numbers and the vehicle index, each with its comma, and the status text.
constexpr std::size_t kMaxRowChars = 17 * (kGeneral9Room + 1) + 21 + 2 + 32;

// Appends text to a row under construction. The numbers have 9 significant digits (sub-mm,
// sub-urad), written by formatGeneral9 (std::to_chars's text, faster): formatting is most of the
// cost of logging.
class Row {
 public:
  explicit Row(char* p) : p_(p) {}
  Row& num(double v) {
    p_ = formatGeneral9(p_, v);
    *p_++ = ',';
    return *this;
  }
  Row& num(std::size_t v) {
    p_ = std::to_chars(p_, p_ + 20, v).ptr;
    *p_++ = ',';
    return *this;
  }
  /// Text formatted once for several columns or rows (it carries its own commas).
  Row& text(const char* s, std::size_t n) {
    std::memcpy(p_, s, n);
    p_ += n;
    return *this;
  }
  Row& empty(int n = 1) {
    std::memset(p_, ',', static_cast<std::size_t>(n));
    p_ += n;
    return *this;
  }
  char* pos() const { return p_; }
  char* end(const char* last) {
    const std::size_t n = std::strlen(last);
    std::memcpy(p_, last, n);
    p_[n] = '\n';
    return p_ + n + 1;
  }

 private:
  char* p_;
};

// The text of one number with its comma, kept to be written again.
struct NumberText {
  char chars[kGeneral9Room + 1];
  std::size_t size;
  explicit NumberText(double v) : size(static_cast<std::size_t>(formatGeneral9(chars, v) - chars) + 1) {
    chars[size - 1] = ',';
  }
};

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

const char* statusText(const FollowerStep& s) {
  return s.mode == FollowerMode::tracking ? toString(s.ppc.status) : toString(s.mode);
}

StepLogWriter::StepLogWriter(std::ostream& out, const PpcController& controller) : out_(out), controller_(controller) {
  out_ << "t,follower,x,y,phi,d,beta,d_meas,beta_meas,e_d,e_beta,e_d_lower,e_d_upper,"
          "e_beta_lower,e_beta_upper,v,omega,visible,status\n";
}

// Rows are handed to the stream in blocks of about this size: std::filebuf sends a write of 1 KiB or
// more straight to the kernel, so one step's rows at a time would cost a system call per step.
constexpr std::size_t kBlockChars = std::size_t{64} << 10;

StepLogWriter::~StepLogWriter() { flush(); }

void StepLogWriter::flush() {
  if (pending_ == 0) return;
  out_.write(buf_.data(), static_cast<std::streamsize>(pending_));
  pending_ = 0;
}

void StepLogWriter::write(const PlatoonStep& step) {
  buf_.resize(std::max(buf_.size(), pending_ + (step.followers.size() + 1) * kMaxRowChars));
  char* p = buf_.data() + pending_;

  // t and the four funnel columns are the same on every row of the step: formatted once.
  const NumberText t(step.t);
  const FunnelBounds fd = controller_.funnelD().at(step.t);
  const FunnelBounds fb = controller_.funnelBeta().at(step.t);
  char funnels[4 * (kGeneral9Room + 1)];
  const auto funnels_size =
      static_cast<std::size_t>(Row(funnels).num(fd.lower).num(fd.upper).num(fb.lower).num(fb.upper).pos() - funnels);

  p = Row(p)
          .text(t.chars, t.size)
          .num(std::size_t{0})
          .num(step.leader.x)
          .num(step.leader.y)
          .num(step.leader.phi)
          .empty(10)
          .num(step.leader_command.v)
          .num(step.leader_command.omega)
          .empty()
          .end("leader");

  const double d_des = controller_.spec().d_des;
  for (const FollowerStep& s : step.followers) {
    const NumberText d(s.truth.range), beta(s.truth.bearing);  // beta is also the e_beta column
    Row r(p);
    r.text(t.chars, t.size)
        .num(s.follower)
        .num(s.pose.x)
        .num(s.pose.y)
        .num(s.pose.phi)
        .text(d.chars, d.size)
        .text(beta.chars, beta.size);
    if (!s.measured.visible)
      r.empty(2);
    else {  // an exact sensor measures the truth: its text is already there
      if (sameBits(s.measured.range, s.truth.range))
        r.text(d.chars, d.size);
      else
        r.num(s.measured.range);
      if (sameBits(s.measured.bearing, s.truth.bearing))
        r.text(beta.chars, beta.size);
      else
        r.num(s.measured.bearing);
    }
    p = r.num(s.truth.range - d_des)
            .text(beta.chars, beta.size)
            .text(funnels, funnels_size)
            .num(s.command.v)
            .num(s.command.omega)
            .num(std::size_t{s.measured.visible ? 1u : 0u})
            .end(statusText(s));
  }
  pending_ = static_cast<std::size_t>(p - buf_.data());
  if (pending_ >= kBlockChars) flush();
}

}  // namespace platoon
