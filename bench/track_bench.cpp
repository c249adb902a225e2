// platoon-track's throughput on the shipped AprilTag sequence (120 JPEG frames, 640x480): frames per
// second for decode + track + CSV, against decoding alone (the in-process baseline).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "platoon/io/runners/track_run.hpp"

namespace {

const std::string kSeq = std::string(PLATOON_DATA_DIR) + "/sequences/apriltag";

void BM_Baseline_DecodeSequence(benchmark::State& state) {
  for (auto _ : state)
    for (int k = 0; k < 120; ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "/follower-1/image-%06d.jpg", k);
      benchmark::DoNotOptimize(cv::imread(kSeq + name, cv::IMREAD_GRAYSCALE).data);
    }
  state.SetItemsProcessed(state.iterations() * 120);
}
BENCHMARK(BM_Baseline_DecodeSequence)->Unit(benchmark::kMillisecond);

void BM_TrackSequence(benchmark::State& state) {
  platoon::TrackOptions o;
  o.input = kSeq + "/follower-1/image-%06d.jpg";
  o.camera_file = kSeq + "/camera.xml";
  o.marker.type = platoon::MarkerType::apriltag;
  o.fps = 15;
  o.plots = false;
  o.force = true;
  o.output_dir = (std::filesystem::temp_directory_path() / "platoon-track-bench").string();
  for (auto _ : state) benchmark::DoNotOptimize(platoon::runTrack(o).frames);
  state.SetItemsProcessed(state.iterations() * 120);
  std::filesystem::remove_all(o.output_dir);
}
BENCHMARK(BM_TrackSequence)->Unit(benchmark::kMillisecond);

}  // namespace
