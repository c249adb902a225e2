// Calibrating 15 synthetic 640x480 chessboard views (detection + the three model fits), against
// detecting the board in them only (the in-process baseline).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "platoon/calib/synthetic_views.hpp"
#include "platoon/io/runners/calibration_run.hpp"

namespace {

const platoon::CalibrationTarget kTarget{platoon::PatternType::chessboard, cv::Size(9, 6), 0.03};

const std::filesystem::path& viewsDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / "platoon-calib-bench";
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    const auto poses = platoon::syntheticBoardPoses();
    for (std::size_t k = 0; k < poses.size(); ++k)
      cv::imwrite((d / ("view-" + std::to_string(10 + k) + ".png")).string(),
                  platoon::renderChessboardView(kTarget, platoon::SyntheticCamera{}, poses[k]));
    return d;
  }();
  return dir;
}

void BM_Baseline_DetectBoards(benchmark::State& state) {
  std::vector<cv::Mat> views;
  for (const auto& e : std::filesystem::directory_iterator(viewsDir()))
    if (e.path().extension() == ".png") views.push_back(cv::imread(e.path().string(), cv::IMREAD_GRAYSCALE));
  for (auto _ : state)
    for (const cv::Mat& v : views) benchmark::DoNotOptimize(platoon::detectTarget(v, kTarget).size());
}
BENCHMARK(BM_Baseline_DetectBoards)->Unit(benchmark::kMillisecond);

void BM_Calibrate15Views(benchmark::State& state) {
  platoon::CalibrateOptions o;
  o.input = viewsDir().string();
  o.target = kTarget;
  o.xml_out = (std::filesystem::temp_directory_path() / "platoon-calib-bench-camera.xml").string();
  o.yaml_out = (std::filesystem::temp_directory_path() / "platoon-calib-bench-camera.yml").string();
  o.force = true;
  for (auto _ : state) benchmark::DoNotOptimize(platoon::runCalibration(o).result.opencv.rms_px);
}
BENCHMARK(BM_Calibrate15Views)->Unit(benchmark::kMillisecond);

}  // namespace
