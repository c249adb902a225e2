// False positives on real footage: a cluttered camera sequence without any white sphere or AprilTag
// (ViSP's model-based-tracker sequence mbt/cube: a desk with a textured cube, a cardboard tube, a
// phone, a hand; plus the Solvay 1927 photograph and the Klimt painting). Neither tracker may report
// a measurement on any frame, and the AprilTag detector may not decode any tag of any id.
// The list is data/validation/real-negatives.txt (paths relative to visp-images-data's ViSP-images).

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <fstream>
#include <string>
#include <vector>

#include "platoon/perception/marker_tracker.hpp"

namespace {

const std::string kImages = "/usr/share/visp-images-data/ViSP-images/";

std::vector<std::string> negatives() {
  std::ifstream in(std::string(PLATOON_DATA_DIR) + "/validation/real-negatives.txt");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}

/// A pinhole with a 90 deg horizontal angle of view for an image of this size.
platoon::CameraModel cameraFor(const cv::Mat& img) {
  platoon::CameraModel c;
  c.width = static_cast<unsigned>(img.cols), c.height = static_cast<unsigned>(img.rows);
  c.cam.initPersProjWithoutDistortion(0.5 * img.cols, 0.5 * img.cols, 0.5 * img.cols - 0.5, 0.5 * img.rows - 0.5);
  return c;
}

vpImage<unsigned char> toVisp(const cv::Mat& img) {
  vpImage<unsigned char> I(static_cast<unsigned>(img.rows), static_cast<unsigned>(img.cols));
  for (int r = 0; r < img.rows; ++r) std::copy_n(img.ptr<unsigned char>(r), img.cols, I[static_cast<unsigned>(r)]);
  return I;
}

TEST(RealNegatives, TheListIsThereAndReadable) {
  const auto files = negatives();
  ASSERT_GE(files.size(), 50u);
  for (const auto& f : files) EXPECT_FALSE(cv::imread(kImages + f, cv::IMREAD_GRAYSCALE).empty()) << f;
}

TEST(RealNegatives, NoTrackerReportsAMeasurementOnMarkerFreeFootage) {
  int frames = 0, sphere_valid = 0, tag_valid = 0, tags_decoded = 0;
  for (const auto& f : negatives()) {
    const cv::Mat img = cv::imread(kImages + f, cv::IMREAD_GRAYSCALE);
    if (img.empty()) continue;
    ++frames;
    const platoon::CameraModel cam = cameraFor(img);
    const vpImage<unsigned char> I = toVisp(img);
    platoon::MarkerSpec sphere;  // R = 0.05 m on the reference point
    auto st = platoon::makeTracker(cam, {}, sphere, {});
    const auto ms = st->track(I);
    if (ms.valid()) {
      ++sphere_valid;
      ADD_FAILURE() << "sphere tracker: " << f << ": d = " << ms.range << " m at (" << ms.u << ", " << ms.v << ")";
    }
    platoon::MarkerSpec tag;
    tag.type = platoon::MarkerType::apriltag;  // 36h11, 0.16 m, id 0
    auto tt = platoon::makeTracker(cam, {}, tag, {});
    const auto mt = tt->track(I);
    if (mt.valid()) {
      ++tag_valid;
      ADD_FAILURE() << "apriltag tracker: " << f << ": d = " << mt.range << " m";
    }
    // Any id: ViSP's detector as shipped, and with the tracker's decimation.
    for (float decimate : {1.0f, 2.0f}) {
      vpDetectorAprilTag detector;
      detector.setAprilTagQuadDecimate(decimate);
      detector.detect(I);
      tags_decoded += static_cast<int>(detector.getNbObjects());
      for (std::size_t k = 0; k < detector.getNbObjects(); ++k) ADD_FAILURE() << f << ": " << detector.getMessage(k);
    }
  }
  EXPECT_GE(frames, 50);
  EXPECT_EQ(sphere_valid, 0) << "of " << frames << " frames";
  EXPECT_EQ(tag_valid, 0) << "of " << frames << " frames";
  EXPECT_EQ(tags_decoded, 0) << "of " << frames << " frames";
}

}  // namespace
