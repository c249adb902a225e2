#include <visp3/core/vpMeterPixelConversion.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "platoon/camera/camera_file.hpp"
#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {
const std::string kCalib = std::string(PLATOON_SOURCE_DIR) + "/calib/camera-90deg.xml";
}

TEST(CameraModel, DefaultFileIsThe90DegreeCamera) {
  std::ostringstream captured;
  std::streambuf* saved = std::cout.rdbuf(captured.rdbuf());
  const CameraModel c = loadCameraXml(kCalib, "camera-90deg");
  std::cout.rdbuf(saved);
  EXPECT_EQ(captured.str(), "") << "ViSP chatter leaked to stdout";
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_DOUBLE_EQ(c.cam.get_px(), 320.0);
  EXPECT_DOUBLE_EQ(c.cam.get_py(), 320.0);
  EXPECT_DOUBLE_EQ(c.cam.get_u0(), 320.0);
  EXPECT_DOUBLE_EQ(c.cam.get_v0(), 240.0);
  EXPECT_NEAR(rad2deg(c.horizontalAov()), 90.0, 0.01);
  const CameraModel d = defaultCamera();
  EXPECT_DOUBLE_EQ(d.cam.get_px(), c.cam.get_px());
  EXPECT_DOUBLE_EQ(d.cam.get_u0(), c.cam.get_u0());

  const CameraModel with = loadCameraXml(kCalib, "camera-90deg", true);
  EXPECT_EQ(with.cam.get_projModel(), vpCameraParameters::perspectiveProjWithDistortion);
  EXPECT_DOUBLE_EQ(with.cam.get_kud(), 0.0);
}

TEST(CameraModel, LoadErrorsNameFileAndCamera) {
  auto what = [](const std::string& path, const std::string& name) {
    try {
      loadCameraXml(path, name);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(what("/nonexistent.xml", "x"), "/nonexistent.xml: cannot open camera file");
  EXPECT_NE(what(kCalib, "nope").find("camera 'nope': not found"), std::string::npos);
  const auto bad = std::filesystem::temp_directory_path() / "platoon-bad-camera.xml";
  std::ofstream(bad) << "<root><camera><name>x</name>";
  EXPECT_NE(what(bad.string(), "x").find(bad.string() + ": camera 'x':"), std::string::npos);
  std::filesystem::remove(bad);
}

TEST(CameraModel, TheOnlyCameraInAFileIsUsedWhateverItsName) {
  const auto path = (std::filesystem::temp_directory_path() / "platoon-one-camera.xml").string();
  writeCameraXml(path, {{"Camera", 300.0}});  // ViSP's own default name
  EXPECT_EQ(selectCameraInXml(path, ""), "Camera");
  EXPECT_DOUBLE_EQ(loadCameraXml(path, "").cam.get_px(), 300.0);
  const CameraFile f = loadCameraFile(path, "");
  EXPECT_EQ(f.name, "Camera");
  EXPECT_DOUBLE_EQ(f.pinhole.cam.get_px(), 300.0);
  EXPECT_DOUBLE_EQ(loadCameraXml(path, "Camera").cam.get_px(), 300.0);
  // A name given must be there; the error says what is.
  try {
    loadCameraXml(path, "front");
    ADD_FAILURE() << "a wrong name was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": camera 'front': not found; the file holds 'Camera'");
  }
  std::filesystem::remove(path);
}

TEST(CameraModel, SeveralCamerasNeedANameAndTheErrorListsThem) {
  const auto path = (std::filesystem::temp_directory_path() / "platoon-two-cameras.xml").string();
  writeCameraXml(path, {{"left", 300.0}, {"right", 400.0}});
  EXPECT_DOUBLE_EQ(loadCameraXml(path, "left").cam.get_px(), 300.0);
  EXPECT_DOUBLE_EQ(loadCameraFile(path, "right").pinhole.cam.get_px(), 400.0);
  for (const std::string name : {"", "centre"}) {
    try {
      loadCameraFile(path, name);
      ADD_FAILURE() << "camera '" << name << "' accepted";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(name.empty() ? "camera: 2 cameras in the file ('left', 'right')"
                                       : "camera 'centre': not found; the file holds 'left', 'right'"),
                std::string::npos)
          << what;
    }
  }
  std::filesystem::remove(path);
}

TEST(CameraModel, ViSPParserChatterStaysOffStdout) {
  // vpXmlParserCamera prints each camera it meets ("Found camera with name ...") on stdout.
  testing::internal::CaptureStdout();
  std::cout << "before ";
  loadCameraFile(kCalib, "");
  std::cout << "after";
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "before after");
}

TEST(CameraModel, StdoutComesBackWhenViSPThrowsWhileSilenced) {
  // A px that is not a number makes vpXmlParserCamera throw inside the silenced call.
  const auto path = std::filesystem::temp_directory_path() / "platoon-camera-px-abc.xml";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<root><camera><name>c</name><image_width>640</image_width>"
                         "<image_height>480</image_height><model><type>perspectiveProjWithoutDistortion</type>"
                         "<px>abc</px><py>320</py><u0>320</u0><v0>240</v0></model></camera></root>\n";
  testing::internal::CaptureStdout();
  try {
    loadCameraXml(path.string(), "c");
    ADD_FAILURE() << "px abc accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": camera 'c': not a readable ViSP camera file", 0), 0u)
        << e.what();
  }
  std::cout << "after";
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "after");
  std::filesystem::remove(path);
}

TEST(CameraFile, ABrokenDistortionModelIsAnErrorNotThePlainModel) {
  const auto path = std::filesystem::temp_directory_path() / "platoon-camera-bad-kud.xml";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<root><camera><name>c</name><image_width>640</image_width>"
                         "<image_height>480</image_height><model><type>perspectiveProjWithoutDistortion</type>"
                         "<px>320</px><py>320</py><u0>320</u0><v0>240</v0></model><model>"
                         "<type>perspectiveProjWithDistortion</type><px>0</px><py>320</py><u0>320</u0><v0>240</v0>"
                         "<kud>0.1</kud><kdu>-0.1</kdu></model></camera></root>\n";
  try {
    loadCameraFile(path.string(), "");
    ADD_FAILURE() << "the plain model was used in place of the broken distortion model";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": camera 'c': ", 0), 0u) << e.what();
  }
  std::filesystem::remove(path);
  const CameraFile plain = loadCameraFile(kCalib, "");  // both models, kud = kdu = 0
  EXPECT_FALSE(plain.distorted);
  EXPECT_EQ(plain.visp.get_projModel(), vpCameraParameters::perspectiveProjWithDistortion);
}

namespace {

// An OpenCV calibration YAML with the given camera_matrix and image_width entries.
std::string openCvYaml(const std::string& matrix, const std::string& width = "640") {
  return "%YAML:1.0\n---\nimage_width: " + width + "\nimage_height: 480\ncamera_matrix: " + matrix +
         "\ndistortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n   data: [ 0., 0., 0., 0., 0. "
         "]\n";
}

const char* kGoodMatrix =
    "!!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 400., 0., 320., 0., 400., 240., 0., 0., 1. ]";

}  // namespace

TEST(CameraFile, OpenCvYamlErrorsNameTheKey) {
  const auto path = (std::filesystem::temp_directory_path() / "platoon-camera-bad.yml").string();
  auto what = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      loadCameraFile(path, "");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(what(openCvYaml(kGoodMatrix)), "");
  // Fewer numbers than rows x cols: OpenCV threw from outside any handler, an abort.
  EXPECT_EQ(what(openCvYaml("!!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1., 2. ]"))
                .rfind(path + ": camera_matrix: malformed matrix", 0),
            0u);
  EXPECT_EQ(what(openCvYaml("!!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: q\n   data: [ 1. ]"))
                .rfind(path + ": camera_matrix: malformed matrix", 0),
            0u);
  EXPECT_EQ(what(openCvYaml("[ 1, 2, 3 ]")),
            path + ": camera_matrix: expected an opencv-matrix (rows, cols, dt, data)");
  EXPECT_EQ(what(openCvYaml(kGoodMatrix, "abc")), path + ": image_width: expected a whole number");
  EXPECT_EQ(what(openCvYaml(kGoodMatrix, "99999")), path + ": image_width: image size must be at most 32768");
  EXPECT_EQ(what(openCvYaml("!!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ .nan, 0., 320., 0., 400., "
                            "240., 0., 0., 1. ]")),
            path + ": camera_matrix: must be finite");
  std::filesystem::remove(path);
}

TEST(CameraModel, SeesInsideViewAndRangeOnly) {
  const CameraModel c = defaultCamera();
  EXPECT_TRUE(c.sees(0.0, 0.0, 1.0));
  EXPECT_FALSE(c.sees(0.0, 0.0, 2.0));   // at range
  EXPECT_FALSE(c.sees(0.0, 0.0, -1.0));  // behind
  EXPECT_TRUE(c.sees(0.99, 0.0, 1.0));   // 44.7 deg
  EXPECT_FALSE(c.sees(1.01, 0.0, 1.0));  // 45.3 deg
  EXPECT_FALSE(c.sees(0.0, 0.8, 1.0));   // below the image (v = 496)
  EXPECT_FALSE(c.sees(1.3, 0.0, 1.6));   // in view (u = 580), but hypot(X, Z) = 2.06 > 2 m
  EXPECT_TRUE(c.sees(1.2, 0.0, 1.55));   // hypot = 1.96
}

TEST(EnumNames, TagFamiliesCameraFormatsAndMarkersReadBackTheirNames) {
  for (const TagFamily f : {TagFamily::tag36h11, TagFamily::tag25h9, TagFamily::tag16h5, TagFamily::tagStandard41h12})
    EXPECT_EQ(parseTagFamily(toString(f), "marker.tag_family"), f);
  EXPECT_STREQ(toString(TagFamily::tag36h11), "36h11");
  EXPECT_STREQ(toString(TagFamily::tagStandard41h12), "standard41h12");
  for (const CameraFileFormat f : {CameraFileFormat::visp_xml, CameraFileFormat::opencv_yaml})
    EXPECT_EQ(parseCameraFileFormat(toString(f), "camera_format"), f);
  EXPECT_STREQ(toString(CameraFileFormat::visp_xml), "visp-xml");
  EXPECT_STREQ(toString(CameraFileFormat::opencv_yaml), "opencv-yaml");
  MarkerType m = MarkerType::sphere;
  EXPECT_TRUE(parseMarkerType("apriltag", m));
  EXPECT_EQ(m, MarkerType::apriltag);
  EXPECT_FALSE(parseMarkerType("Sphere", m));
  EXPECT_EQ(m, MarkerType::apriltag);
  auto error = [](const auto& parse) {
    try {
      parse();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error([] { parseTagFamily("99h1", "--tag-family"); }),
            "--tag-family: unknown AprilTag family '99h1' (36h11, 25h9, 16h5, standard41h12)");
  EXPECT_EQ(error([] { parseTagFamily("tag36h11", "marker.tag_family"); }),
            "marker.tag_family: unknown AprilTag family 'tag36h11' (36h11, 25h9, 16h5, standard41h12)");
  EXPECT_EQ(error([] { parseCameraFileFormat("xml", "camera_format"); }),
            "camera_format: unknown camera file format 'xml' (visp-xml, opencv-yaml)");
}

TEST(Mounting, DefaultMountsGiveHypotAndMinusX) {
  // docs/conventions.md "Signs": with default mounts a marker at camera (X, Y, Z) is at range hypot(X, Z) and
  // bearing atan2(-X, Z): a marker on the LEFT of the image (X < 0) has beta > 0.
  const RangeBearing rb = predecessorFromMarkerCentre(-0.3, 0.1, 1.2, CameraMount{}, MarkerSpec{});
  EXPECT_NEAR(rb.range, std::hypot(0.3, 1.2), 1e-12);
  EXPECT_NEAR(rb.bearing, std::atan2(0.3, 1.2), 1e-12);
  EXPECT_GT(rb.bearing, 0.0);
}

TEST(Mounting, MarkerFacingBackwardsIsFrontoParallelBehindIt) {
  const vpHomogeneousMatrix cMo = markerInCamera(Pose2{0, 0, 0}, Pose2{1.0, 0, 0}, CameraMount{}, MarkerSpec{});
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(cMo[r][k], r == k ? 1.0 : 0.0, 1e-15);
  EXPECT_NEAR(cMo[2][3], 1.0, 1e-15);
}

TEST(Mounting, UndoingTheMountsRecoversTheTruth) {
  // Through the camera and back, for random poses and mounts: the same d and beta as the planar
  // geometry, which is what the ideal sensor reports.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Pose2 pred{u(rng), u(rng), kPi * u(rng)};
    const Pose2 self = poseBehind(pred, RangeBearing{1.0 + 0.8 * u(rng), 0.7 * u(rng)}, 0.5 * u(rng));
    const CameraMount cam{0.2 * u(rng), 0.3 + 0.2 * u(rng)};
    MarkerSpec tag;
    tag.type = MarkerType::apriltag;
    tag.forward_m = -0.2 + 0.1 * u(rng);
    tag.height_m = 0.25 + 0.1 * u(rng);
    MarkerSpec sphere;
    sphere.height_m = 0.4 + 0.1 * u(rng);
    const RangeBearing truth = rangeBearing(self, pred);
    const RangeBearing a = predecessorFromMarker(markerInCamera(self, pred, cam, tag), cam, tag);
    EXPECT_NEAR(a.range, truth.range, 1e-12);
    EXPECT_NEAR(a.bearing, truth.bearing, 1e-12);
    const vpHomogeneousMatrix cMs = markerInCamera(self, pred, cam, sphere);
    const RangeBearing b = predecessorFromMarkerCentre(cMs[0][3], cMs[1][3], cMs[2][3], cam, sphere);
    EXPECT_NEAR(b.range, truth.range, 1e-12);
    EXPECT_NEAR(b.bearing, truth.bearing, 1e-12);
  }
}
