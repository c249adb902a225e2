// Simulator throughput with the ideal sensor, in follower-steps per second (items/s): the paper
// scenario, 7 followers, with and without writing log.csv rows (through a std::ofstream, as the app
// does, to /dev/null: the stream's buffering counts, the disk's speed does not).
#include <benchmark/benchmark.h>

#include <fstream>

#include "platoon/io/formats/scenario.hpp"
#include "platoon/io/formats/step_log.hpp"
#include "platoon/sim/ideal_sensor.hpp"
#include "platoon/sim/run_metrics.hpp"

namespace {

const platoon::Scenario& paper() {
  static const platoon::Scenario sc = platoon::loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml");
  return sc;
}

void BM_SimulatorThroughput(benchmark::State& state) {
  const bool with_log = state.range(0) != 0;
  const platoon::Scenario& sc = paper();
  std::size_t follower_steps = 0;
  for (auto _ : state) {
    platoon::PlatoonSimulation sim(sc.sim, platoon::makeLeaderManeuver(sc),
                                   std::make_shared<platoon::IdealSensor>(sc.camera));
    platoon::RunMetricsAccumulator metrics(sim.controller(), sc.sim.followers, 12.0);
    metrics.reserve(sim.totalSteps() * sc.sim.followers);
    std::ofstream sink("/dev/null", std::ios::binary);  // as the app writes log.csv, short of the disk
    platoon::StepLogWriter log(sink, sim.controller());
    while (!sim.done()) {
      const platoon::PlatoonStep& s = sim.step();
      metrics.add(s);
      if (with_log) log.write(s);
    }
    log.flush();
    follower_steps += sim.totalSteps() * sc.sim.followers;
    benchmark::DoNotOptimize(metrics.metrics().funnel_violations);
  }
  state.SetItemsProcessed(static_cast<int64_t>(follower_steps));
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * sc.sim.duration_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatorThroughput)->Arg(0)->Arg(1)->ArgName("log")->Unit(benchmark::kMillisecond);

}  // namespace
