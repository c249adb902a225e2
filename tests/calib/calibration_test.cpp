// platoon-calibrate's engine on synthetic views: a chessboard rendered as a textured plane with a
// known camera, then warped by radial distortion. Checks what the tool recovers, what the files it
// writes reproject, and that they load back unchanged.
#include "platoon/io/runners/calibration_run.hpp"

#include <unistd.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "platoon/calib/patterns.hpp"
#include "platoon/calib/synthetic_views.hpp"
#include "platoon/camera/camera_file.hpp"
#include "platoon/core/config_error.hpp"
#include "test_helpers.hpp"

namespace fs = std::filesystem;
using namespace platoon;

namespace {

const SyntheticCamera kCam;  // px 400, py 402, u0 322.3, v0 238.6, k1 = kud = -0.12
const CalibrationTarget kTarget{PatternType::chessboard, cv::Size(9, 6), 0.03};
const double kPx = kCam.px, kPy = kCam.py, kU0 = kCam.u0, kV0 = kCam.v0, kK1 = kCam.k1;

struct Views {
  fs::path dir;
  std::vector<vpHomogeneousMatrix> poses;
  Views()
      : dir(fs::temp_directory_path() / ("platoon-calib-" + std::to_string(::getpid()))), poses(syntheticBoardPoses()) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "view-%02zu.png", k);
      cv::imwrite((dir / name).string(), renderChessboardView(kTarget, kCam, poses[k]));
    }
  }
  ~Views() { fs::remove_all(dir); }
};

const Views& views() {
  static const Views v;
  return v;
}

CalibrateOptions options(const fs::path& out) {
  CalibrateOptions o;
  o.input = views().dir.string();
  o.target = kTarget;
  o.xml_out = (out / "camera.xml").string();
  o.yaml_out = (out / "camera.yml").string();
  o.marker_size_m = 0.16;
  o.range_m = 2.0;
  return o;
}

}  // namespace

TEST(Calibration, RecoversTheCameraFromSyntheticViews) {
  const fs::path out = views().dir / "out";
  fs::create_directories(out);
  const CalibrateOutcome c = runCalibration(options(out));
  const CalibrationResult& r = c.result;
  ASSERT_GE(r.view_names.size(), 12u);
  // Measured on these views: fx, fy 0.53 and 0.73 px off (0.13 %, 0.18 %), cx, cy 0.46 and 0.43 px,
  // RMS 0.074 px (OpenCV) and 0.076 px (ViSP with kud), kud 0.0022 off (docs/calibration.md
  // "Worked example", a similar set: RMS 0.063 / 0.065 px, kud -0.1223). Bounds at under twice those.
  EXPECT_NEAR(r.K.at<double>(0, 0), kPx, 0.0025 * kPx);
  EXPECT_NEAR(r.K.at<double>(1, 1), kPy, 0.0025 * kPy);
  EXPECT_NEAR(r.K.at<double>(0, 2), kU0, 0.85);
  EXPECT_NEAR(r.K.at<double>(1, 2), kV0, 0.85);
  EXPECT_LT(r.opencv.rms_px, 0.14);
  EXPECT_LT(r.visp_distorted_fit.rms_px, 0.14);
  EXPECT_GT(r.visp_plain_fit.rms_px, r.visp_distorted_fit.rms_px);  // the distortion is real
  EXPECT_NEAR(r.visp_distorted.get_kud(), kK1, 0.004);

  // The ViSP model as written and read back reprojects the true board corners (true poses) to
  // where the renderer put them.
  const CameraModel written = loadCameraXml((out / "camera.xml").string(), "camera", true);
  double worst = 0.0;
  for (const vpHomogeneousMatrix& cMo : views().poses)
    for (int rr = 0; rr < 6; ++rr)
      for (int cc = 0; cc < 9; ++cc) {
        // The corner's undistorted normalized coordinates, from the true camera's pinhole part.
        const cv::Point2d truth = trueCornerPixel(kTarget, kCam, cMo, cc, rr);
        SyntheticCamera pin = kCam;
        pin.k1 = 0.0;
        const cv::Point2d ideal = trueCornerPixel(kTarget, pin, cMo, cc, rr);
        double u = 0, v = 0;
        vpMeterPixelConversion::convertPoint(written.cam, (ideal.x - kU0) / kPx, (ideal.y - kV0) / kPy, u, v);
        worst = std::max(worst, std::hypot(u - truth.x, v - truth.y));
      }
  EXPECT_LT(worst, 0.5);  // measured 0.27 px
  // The true horizontal AoV: rays through the border middles, undistorted (about 82 deg). The
  // paper's beta_con = 45 deg does not fit in half of it, and the report must say so.
  auto undistort = [](double xd) {
    double x = xd;
    for (int k = 0; k < 30; ++k) x = xd / (1.0 + kK1 * x * x);
    return x;
  };
  const double aov = rad2deg(std::atan(undistort((639.5 - kU0) / kPx)) - std::atan(undistort((-0.5 - kU0) / kPx)));
  std::ifstream js(out / "calibration-report.json");
  const std::string report((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  const auto at = report.find("\"aov_horizontal_deg\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(report.substr(at + 22)), aov, 0.3);
  EXPECT_NE(c.report_text.find("does NOT fit in half the AoV"), std::string::npos) << c.report_text;
  EXPECT_TRUE(fs::exists(out / "calibration-report.json"));
  fs::remove_all(out);
}

TEST(Calibration, FilesLoadBackUnchanged) {
  const fs::path out = views().dir / "roundtrip";
  fs::create_directories(out);
  const CalibrationResult r = runCalibration(options(out)).result;
  const CameraModel plain = loadCameraXml((out / "camera.xml").string(), "camera", false);
  const CameraModel dist = loadCameraXml((out / "camera.xml").string(), "camera", true);
  EXPECT_EQ(plain.width, 640u);
  EXPECT_EQ(plain.height, 480u);
  EXPECT_DOUBLE_EQ(plain.cam.get_px(), r.visp_plain.get_px());
  EXPECT_DOUBLE_EQ(plain.cam.get_py(), r.visp_plain.get_py());
  EXPECT_DOUBLE_EQ(plain.cam.get_u0(), r.visp_plain.get_u0());
  EXPECT_DOUBLE_EQ(plain.cam.get_v0(), r.visp_plain.get_v0());
  EXPECT_DOUBLE_EQ(dist.cam.get_kud(), r.visp_distorted.get_kud());
  EXPECT_DOUBLE_EQ(dist.cam.get_kdu(), r.visp_distorted.get_kdu());
  EXPECT_DOUBLE_EQ(dist.cam.get_px(), r.visp_distorted.get_px());
  const CameraFile yml = loadCameraFile((out / "camera.yml").string(), "");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(yml.K.at<double>(i, j), r.K.at<double>(i, j));
  for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(yml.D.at<double>(k), r.D.at<double>(k));
  // The same files through platoon-track's loader.
  const CameraFile xml = loadCameraFile((out / "camera.xml").string(), "camera");
  EXPECT_TRUE(xml.distorted);
  EXPECT_DOUBLE_EQ(xml.visp.get_kud(), r.visp_distorted.get_kud());
  fs::remove_all(out);
}

TEST(Calibration, BadInputsAreClearErrors) {
  const fs::path out = views().dir / "bad";
  fs::create_directories(out);
  auto error = [&](CalibrateOptions o) {
    try {
      runCalibration(o);
    } catch (const ConfigError& e) {
      EXPECT_FALSE(fs::exists(o.xml_out)) << e.what();
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const fs::path empty = views().dir / "empty";
  fs::create_directories(empty);
  CalibrateOptions a = options(out);
  a.input = empty.string();
  EXPECT_NE(error(a).find("directory holds no image files"), std::string::npos);

  const fs::path blank = views().dir / "blank";
  fs::create_directories(blank);
  for (int k = 0; k < 6; ++k)
    cv::imwrite((blank / ("b" + std::to_string(k) + ".png")).string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)));
  CalibrateOptions b = options(out);
  b.input = blank.string();
  EXPECT_NE(error(b).find("was found in none of 6 images"), std::string::npos);

  const fs::path mixed = views().dir / "mixed";
  fs::create_directories(mixed);
  fs::copy_file(views().dir / "view-00.png", mixed / "a.png");
  cv::imwrite((mixed / "b.png").string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(90)));
  CalibrateOptions c = options(out);
  c.input = mixed.string();
  EXPECT_NE(error(c).find("b.png: image is 320x240 but the first was 640x480"), std::string::npos);

  CalibrateOptions d = options(out);
  d.target.board = cv::Size(8, 8);  // wrong board size
  EXPECT_NE(error(d).find("was found in none of 15 images"), std::string::npos);

  CalibrateOptions e = options(out);
  e.target.square_m = 0.0;
  EXPECT_NE(error(e).find("--square: must be > 0"), std::string::npos);
  e.target.square_m = -0.02;
  EXPECT_NE(error(e).find("--square: must be > 0"), std::string::npos);

  CalibrateOptions f = options(out);
  f.xml_out = "/nonexistent-dir/camera.xml";
  EXPECT_NE(error(f).find("/nonexistent-dir: directory does not exist"), std::string::npos);
  fs::remove_all(out);
}

TEST(Patterns, HaveTheirPhysicalSizeAtTheirDpi) {
  const cv::Mat board = makeTargetImage(kTarget, 300.0, 0.01);
  // 10 x 7 squares of 30 mm + 2 x 10 mm margins at 300 dpi.
  EXPECT_EQ(board.cols, static_cast<int>(std::lround(0.32 / 0.0254 * 300)));
  EXPECT_EQ(board.rows, static_cast<int>(std::lround(0.23 / 0.0254 * 300)));
  EXPECT_FALSE(detectTarget(board, kTarget).empty());  // the printed board is detectable
  const CalibrationTarget circles{PatternType::circles, cv::Size(7, 5), 0.02};
  EXPECT_FALSE(detectTarget(makeTargetImage(circles, 150.0), circles).empty());
  const CalibrationTarget acircles{PatternType::acircles, cv::Size(4, 11), 0.02};
  EXPECT_FALSE(detectTarget(makeTargetImage(acircles, 150.0), acircles).empty());
  const cv::Mat tag = makeAprilTagImage(TagFamily::tag36h11, 3, 0.16, 300.0);
  EXPECT_NEAR(tag.cols, (0.16 * 10 / 8 + 0.02) / 0.0254 * 300, 10);  // white border included
}

TEST(Patterns, BadTargetsAndHugeImagesAreRefusedBeforeAnyAllocation) {
  auto error = [](const auto& make) {
    try {
      make();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // A negative board made cv::Mat throw (an abort in platoon-calibrate).
  EXPECT_EQ(error([] {
              makeTargetImage({PatternType::chessboard, cv::Size(-5, 6), 0.025}, 300.0);
            }),
            "--board: needs 2..200 points a side (got -5x6)");
  EXPECT_EQ(error([] {
              makeTargetImage({PatternType::circles, cv::Size(7, 1), 0.025}, 300.0);
            }),
            "--board: needs 2..200 points a side (got 7x1)");
  EXPECT_EQ(error([] {
              makeTargetImage({PatternType::chessboard, cv::Size(9, 6), -0.025}, 300.0);
            }).rfind("--square: must be > 0", 0),
            0u);
  // 10 squares of 1 m at 2400 dpi: 945,000 px a side.
  EXPECT_EQ(error([] {
              makeTargetImage({PatternType::chessboard, cv::Size(9, 6), 1.0}, 2400.0);
            }).rfind("--square: the pattern would be wider than 30000 px", 0),
            0u);
  EXPECT_EQ(error([] {
              makeAprilTagImage(TagFamily::tag36h11, 0, 5.0, 2400.0);
            }).rfind("--tag-size: the pattern would be wider", 0),
            0u);
  EXPECT_EQ(error([] { makeAprilTagImage(TagFamily::tag36h11, 0, -0.1, 300.0); }), "--tag-size: must be > 0");
  // The largest board is a valid target.
  EXPECT_EQ(error([] { validateTarget({PatternType::chessboard, cv::Size(200, 200), 0.001}); }), "");
}
