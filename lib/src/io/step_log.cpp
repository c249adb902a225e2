#include "platoon/io/step_log.hpp"

#include <charconv>
#include <string>

namespace platoon {
namespace {

// Row builder on std::to_chars: 9 significant digits (sub-mm, sub-urad), an order of magnitude
// faster than printf-style formatting, which otherwise dominates the ideal-sensor simulation.
class Row {
 public:
  explicit Row(std::string& buf) : buf_(buf) { buf_.clear(); }
  Row& num(double v) {
    char tmp[32];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 9);
    buf_.append(tmp, r.ptr);
    buf_ += ',';
    return *this;
  }
  Row& num(std::size_t v) {
    char tmp[24];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
    buf_ += ',';
    return *this;
  }
  Row& empty(int n = 1) {
    buf_.append(static_cast<std::size_t>(n), ',');
    return *this;
  }
  void end(const char* last, std::ostream& out) {
    buf_ += last;
    buf_ += '\n';
    out.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
  }

 private:
  std::string& buf_;
};

}  // namespace

const char* statusText(const FollowerStep& s) {
  return s.mode == FollowerMode::tracking ? toString(s.ppc.status) : toString(s.mode);
}

StepLogWriter::StepLogWriter(std::ostream& out, const PpcController& controller)
    : out_(out), controller_(controller) {
  out_ << "t,follower,x,y,phi,d,beta,d_meas,beta_meas,e_d,e_beta,e_d_lower,e_d_upper,"
          "e_beta_lower,e_beta_upper,v,omega,visible,status\n";
}

void StepLogWriter::write(const PlatoonStep& step) {
  const double t = step.t;
  Row(buf_).num(t).num(std::size_t{0}).num(step.leader.x).num(step.leader.y).num(step.leader.phi)
      .empty(10).num(step.leader_command.v).num(step.leader_command.omega).empty().end("leader", out_);

  const Funnel& fd = controller_.funnelD();
  const Funnel& fb = controller_.funnelBeta();
  const double d_lo = fd.lower(t), d_hi = fd.upper(t), b_lo = fb.lower(t), b_hi = fb.upper(t);
  const double d_des = controller_.spec().d_des;
  for (const FollowerStep& s : step.followers) {
    Row r(buf_);
    r.num(t).num(s.follower).num(s.pose.x).num(s.pose.y).num(s.pose.phi).num(s.truth.range).num(s.truth.bearing);
    if (s.measured.visible)
      r.num(s.measured.range).num(s.measured.bearing);
    else
      r.empty(2);
    r.num(s.truth.range - d_des).num(s.truth.bearing).num(d_lo).num(d_hi).num(b_lo).num(b_hi).num(s.command.v)
        .num(s.command.omega).num(std::size_t{s.measured.visible ? 1u : 0u}).end(statusText(s), out_);
  }
}

}  // namespace platoon
