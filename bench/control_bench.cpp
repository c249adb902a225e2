// Cost of one PPC step per follower, against the geometric range/bearing computation every step
// also does (the in-process baseline; compare ratios, not absolute times).
#include <benchmark/benchmark.h>

#include <random>

#include "platoon/control/ppc_controller.hpp"
#include "platoon/kinematics/unicycle.hpp"

namespace {

struct Inputs {
  std::vector<double> d, beta, t;
  explicit Inputs(std::size_t n) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> ud(0.5, 1.2), ub(-0.3, 0.3), ut(0.0, 60.0);
    for (std::size_t i = 0; i < n; ++i) {
      d.push_back(ud(rng));
      beta.push_back(ub(rng));
      t.push_back(ut(rng));
    }
  }
};

void BM_Baseline_RangeBearing(benchmark::State& state) {
  const Inputs in(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const platoon::Pose2 pred{in.d[i], in.beta[i], in.t[i]};
    benchmark::DoNotOptimize(platoon::rangeBearing(platoon::Pose2{}, pred));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Baseline_RangeBearing);

void BM_PpcControllerStep(benchmark::State& state) {
  platoon::PpcGains g;
  g.bearing_step_period_s = 1.0 / 30.0;
  g.v_max = 1.2;
  g.omega_max = 5.0;
  const platoon::PpcController ppc(platoon::PpcSpec{}, g);
  const Inputs in(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ppc.compute(in.d[i], in.beta[i], in.t[i]));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PpcControllerStep);

}  // namespace
