// Follow an AprilTag in a video: every frame goes tracker -> (d, beta) -> PPC -> (v, omega).
//
//   tracker:  the tag's corners -> its pose cMo (ViSP's virtual visual servoing) -> the tag centre in
//             the follower's body frame p -> d = |p|, beta = atan2(p_y, p_x) (beta > 0: to the left)
//   law:      e_d = d - d_des, e_beta = beta, xi = e / rho(t), eps = ln((1 + xi/Ml) / (1 - xi/Mu)),
//             v = k_d eps_d, omega = k_beta r_beta eps_beta / rho_beta; a lost tag holds the last
//             command for hold_s, then stops (the marker-loss policy)
//
// Usage: follow_tag_video VIDEO CAMERA_FILE [TAG_SIZE_M] [FPS]
//   VIDEO        what cv::VideoCapture opens: a video file, or frames as a pattern (dir/image-%06d.jpg)
//   CAMERA_FILE  a ViSP camera XML or an OpenCV calibration YAML; frames are undistorted with it
//   TAG_SIZE_M   the black square's side [m], default 0.16; the tag id followed is 0
#include <platoon/camera/camera_file.hpp>
#include <platoon/control/follower_controller.hpp>
#include <platoon/core/config_error.hpp>
#include <platoon/perception/marker_tracker.hpp>

#include <visp3/core/vpImageConvert.h>

#include <cstdio>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

int main(int argc, char** argv) {
  using namespace platoon;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s VIDEO CAMERA_FILE [TAG_SIZE_M] [FPS]\n", argv[0]);
    return 2;
  }
  try {
    const CameraFile camera = loadCameraFile(argv[2], "");
    const Undistorter undistorter(camera);
    MarkerSpec marker;
    marker.type = MarkerType::apriltag;
    marker.tag_size_m = argc > 3 ? std::atof(argv[3]) : 0.16;
    const double fps = argc > 4 ? std::atof(argv[4]) : 30.0;
    const auto tracker = makeTracker(camera.pinhole, CameraMount{}, marker, TrackerOptions{});
    FollowerController follower(PpcSpec{}, PpcGains{}, MarkerLossParams{});

    cv::VideoCapture video(argv[1]);
    if (!video.isOpened()) throw ConfigError("", "cannot open as a video", argv[1]);
    cv::Mat frame, grey;
    vpImage<unsigned char> raw, I;
    for (int k = 0; video.read(frame); ++k) {
      if (frame.channels() == 1)
        grey = frame;
      else
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
      vpImageConvert::convert(grey, raw);
      undistorter.apply(raw, I);
      const MarkerMeasurement m = tracker->track(I);
      const FollowerDecision decision = follower.decide(Measurement{m.valid(), m.range, m.bearing}, k / fps);
      std::printf("frame %3d  %-17s d = %.3f m  beta = %+6.2f deg  ->  v = %.3f m/s  omega = %+.4f rad/s\n", k,
                  toString(m.status), m.range, rad2deg(m.bearing), decision.command.v, decision.command.omega);
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
    return 2;
  } catch (const vpException& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.getStringMessage().c_str());
    return 2;
  } catch (const cv::Exception& e) {
    std::fprintf(stderr, "%s: error: OpenCV: %s\n", argv[0], e.err.c_str());
    return 2;
  }
  return 0;
}
