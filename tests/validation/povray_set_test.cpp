// The POV-Ray validation set itself (data/validation/povray/, made by make_povray_set.cpp and
// render_povray_set.sh): enough frames, the shipped frames are what the shipped scenes render to, and
// the ground truth agrees with what vpDetectorAprilTag sees on the noise-free tag frames. The trackers'
// targets on it are in povray_targets_test.cpp.

#include <gtest/gtest.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPoint.h>
#include <visp3/detection/vpDetectorAprilTag.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "platoon/core/stats.hpp"
#include "platoon/io/formats/grey_image.hpp"
#include "platoon/io/runners/labelled_dataset.hpp"
#include "povray_scene.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kSet = std::string(PLATOON_DATA_DIR) + "/validation/povray/";

TEST(PovraySet, HasEnoughFullyInViewFrames) {
  const auto sphere = platoon::loadLabelledDataset(kSet + "sphere", "povray");
  const auto tag = platoon::loadLabelledDataset(kSet + "apriltag", "povray");
  auto in_view = [](const platoon::LabelledDataset& s) {
    return std::count_if(s.frames.begin(), s.frames.end(), [](const auto& f) { return f.fully_in_view; });
  };
  EXPECT_GE(in_view(sphere), 40);
  EXPECT_GE(in_view(tag), 90);
  EXPECT_NEAR(tag.camera.cam.get_u0(), 319.5, 1e-12);
  EXPECT_NEAR(tag.camera.cam.get_px(), 320.0, 1e-12);
}

// The ground truth seen through ViSP: on each noise-free, fully-in-view tag frame, the corners
// vpDetectorAprilTag finds (its +0.5 px convention undone) lie where the truth (d, beta, yaw and the
// mounts, through our mounting code) projects the black square's corners. sRGB encoding shrinks the
// black square by a few tenths of a pixel on every side, which leaves the mean of the four corners in
// place; the detector misplaces a corner now and then (a textured painting right behind the plate).
// A wrong truth would move them all.
TEST(PovraySet, GroundTruthMatchesTheTagCornersViSPSees) {
  const auto set = platoon::loadLabelledDataset(kSet + "apriltag", "povray");
  std::vector<double> centre_errors, corner_errors;  // per frame: corners' mean, worst corner [px]
  for (const auto& f : set.frames) {
    if (!f.fully_in_view) continue;
    const cv::Mat img = platoon::readGreyImage(f.image_path);
    ASSERT_FALSE(img.empty()) << f.image_path;
    vpImage<unsigned char> I;
    platoon::toVispImage(img, I);
    vpDetectorAprilTag detector;
    detector.detect(I);
    const platoon::Pose2 pred{f.range_m * std::cos(f.bearing_rad), f.range_m * std::sin(f.bearing_rad), f.yaw_rad};
    // The truth's tag pose in ViSP's tag frame: tagPoseFromVisp is a half turn, its own inverse.
    const vpHomogeneousMatrix cMo_visp =
        platoon::tagPoseFromVisp(platoon::markerInCamera({}, pred, f.camera_mount, f.marker));
    const std::vector<int> ids = detector.getTagsId();
    // Corner k of getPolygon() is point k of getTagsPoints3D(), ViSP's own pairing.
    const auto corners3d = detector.getTagsPoints3D(ids, {{-1, f.marker.tag_size_m}});
    for (std::size_t k = 0; k < detector.getNbObjects(); ++k) {
      if (detector.getMessage(k) != "36h11 id: 0") continue;
      const std::vector<vpImagePoint> polygon = detector.getPolygon(k);
      ASSERT_EQ(polygon.size(), 4u);
      ASSERT_EQ(corners3d[k].size(), 4u);
      double worst = 0, du = 0, dv = 0;
      for (std::size_t c = 0; c < 4; ++c) {
        const vpPoint& o = corners3d[k][c];
        const vpColVector q = cMo_visp * vpColVector{o.get_oX(), o.get_oY(), o.get_oZ(), 1.0};
        double u = 0, v = 0;
        vpMeterPixelConversion::convertPoint(set.camera.cam, q[0] / q[2], q[1] / q[2], u, v);
        const double eu = polygon[c].get_u() - 0.5 - u, ev = polygon[c].get_v() - 0.5 - v;
        worst = std::max(worst, std::hypot(eu, ev)), du += eu / 4, dv += ev / 4;
      }
      corner_errors.push_back(worst);
      centre_errors.push_back(std::hypot(du, dv));
    }
  }
  ASSERT_GE(centre_errors.size(), 85u);
  std::sort(centre_errors.begin(), centre_errors.end());
  std::sort(corner_errors.begin(), corner_errors.end());
  const std::size_t n = centre_errors.size();
  EXPECT_LT(centre_errors[n / 2], 0.1);
  EXPECT_LT(centre_errors[n * 95 / 100], 0.3);
  EXPECT_LT(corner_errors[n / 2], 0.6);
  EXPECT_LT(corner_errors[n * 95 / 100], 1.0);
}

// The vpDetectorAprilTag baseline of platoon-accuracy --dataset is ViSP's detector, wired right
// (tag size, camera, frame flip, mounts): on a noise-free set frame it reads the truth within 1 %.
TEST(PovraySet, TheViSPBaselineReadsANoiseFreeTagFrame) {
  auto set = platoon::loadLabelledDataset(kSet + "apriltag", "povray");
  const auto frame = std::find_if(set.frames.begin(), set.frames.end(),
                                  [](const auto& f) { return fs::path(f.image_path).filename() == "frame_0001.png"; });
  ASSERT_NE(frame, set.frames.end());
  ASSERT_TRUE(frame->fully_in_view);
  set.frames = {*frame};
  const auto run = platoon::runOnDataset(set, platoon::DatasetDetector::visp_tag_defaults, {}, 0.0, 1);
  ASSERT_EQ(run.samples.size(), 1u);
  const auto& m = run.samples[0].measured;
  ASSERT_TRUE(m.valid()) << platoon::toString(m.status);
  EXPECT_NEAR(m.range, frame->range_m, 0.01 * frame->range_m);
  EXPECT_NEAR(m.bearing, frame->bearing_rad, 0.005);
}

// The shipped PNG is what POV-Ray renders from the shipped scene (one frame, re-rendered at test time).
TEST(PovraySet, AShippedFrameIsWhatItsSceneRenders) {
  const platoon::test::TempDir tmp("povray-rerender");
  const fs::path& dir = tmp.path();
  const fs::path src = fs::path(kSet) / "apriltag";
  for (const char* f : {"frame_0001.pov", "room.inc", "tag36h11_00000.png", "tag36h11_00001.png", "tag36h11_00002.png"})
    fs::copy_file(src / f, dir / f);
  const std::string cmd = "cd " + dir.string() + " && " + PLATOON_POVRAY + " +Iframe_0001.pov +Oout.png " +
                          povset::povRenderOptions(povset::PovCamera{}) + " +L. >render.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  cv::Mat fresh = cv::imread((dir / "out.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(fresh.type(), CV_16UC1);
  fresh.convertTo(fresh, CV_8U, 255.0 / 65535.0);
  const cv::Mat shipped = cv::imread((src / "frame_0001.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(shipped.size(), fresh.size());
  cv::Mat diff;
  cv::absdiff(fresh, shipped, diff);
  double max_diff = 0;
  cv::minMaxLoc(diff, nullptr, &max_diff);
  EXPECT_LE(max_diff, 1.0);
  EXPECT_LT(cv::mean(diff)[0], 0.01);
}

}  // namespace
