// platoon_sim: the platoon's world as a ROS node. The followers are platoon_follower nodes; this
// node renders what each camera sees, moves every vehicle with the commands it receives, and
// writes the same log.csv and summary.json as platoon-sim.
//   out, per follower i: /robotI/camera/image_raw + camera_info (image_transport), and per vehicle
//        /robotI/ground_truth (geometry_msgs/PoseStamped in "world", i = 0 the leader); /clock
//   in,  per follower i: /robotI/cmd_vel (geometry_msgs/Twist), /robotI/measurement and
//        /robotI/funnel (what it measured and decided, for the log)
// Modes (~lockstep):
//   true  (default) after publishing frame k it waits for every follower's answer to that frame
//         (its command, measurement and funnel state) before moving anyone: a run is deterministic
//   false free running at ~real_time_factor (1 = real time): each vehicle applies the last command
//         it received, as a real robot would
// Private parameters: ~scenario, ~output (results directory, default results/ros-<scenario>),
// ~force, ~plots, ~lockstep, ~real_time_factor, ~reply_timeout_s (lockstep: wall time a follower
// may take, default 10), ~connect_timeout_s (wall time to wait for every follower to connect,
// default 30), ~outage_follower with ~outage_from_s and ~outage_to_s (a camera outage [s], see
// ModeOptions); any other is a scenario key, as for platoon_follower. The sensor is always `image`.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app_main.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/io/output/output_dir.hpp"
#include "platoon/io/runners/experiment.hpp"
#include "platoon_ros/conversions.hpp"
#include "platoon_ros/parameters.hpp"

namespace {

using namespace platoon;

struct ModeOptions {
  bool lockstep{true};
  double real_time_factor{1.0};
  double reply_timeout_s{10.0};
  /// A camera outage, to see a follower's watchdog at work: follower outage_follower's images are
  /// not published for outage_from_s <= t < outage_to_s (0 = none), nor waited for in lockstep.
  std::size_t outage_follower{0};
  double outage_from_s{0.0}, outage_to_s{0.0};
  bool dark(std::size_t follower, double t) const {
    return follower == outage_follower && t >= outage_from_s && t < outage_to_s;
  }
};

/// The followers as nodes: one camera out, one command (and its report) back per frame.
class RemoteFleet final : public FollowerFleet {
 public:
  RemoteFleet(::ros::NodeHandle& nh, std::shared_ptr<ImageSensor> camera, std::size_t followers, ModeOptions mode)
      : camera_(std::move(camera)), mode_(mode), it_(nh), links_(followers) {
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 1);
    for (std::size_t k = 0; k <= followers; ++k)
      truth_pubs_.push_back(nh.advertise<geometry_msgs::PoseStamped>(rosmsg::robotNamespace(k) + "/ground_truth", 10));
    for (std::size_t i = 1; i <= followers; ++i) {
      Link& l = links_[i - 1];
      const std::string ns = rosmsg::robotNamespace(i);
      l.frame_id = rosmsg::cameraFrameId(i);
      // The image and its camera_info apart (not one CameraPublisher): the follower's exact-time
      // sync needs both connected before frame 0, and only separate publishers can tell.
      l.image_pub = it_.advertise(ns + "/camera/image_raw", 5);
      l.info_pub = nh.advertise<sensor_msgs::CameraInfo>(ns + "/camera/camera_info", 5);
      l.cmd_sub = subscribeDropping<geometry_msgs::Twist>(nh, ns + "/cmd_vel", [&l](const geometry_msgs::Twist& m) {
        l.command = rosmsg::fromTwist(m);
        ++l.commands;
      });
      l.measurement_sub = subscribeDropping<diagnostic_msgs::DiagnosticArray>(
          nh, ns + "/measurement", [&l](const diagnostic_msgs::DiagnosticArray& m) {
            rosmsg::readMeasurement(m, l.report);
            l.measurement = m.header;
          });
      l.funnel_sub = subscribeDropping<diagnostic_msgs::DiagnosticArray>(
          nh, ns + "/funnel", [&l](const diagnostic_msgs::DiagnosticArray& m) {
            rosmsg::readFunnel(m, l.report);
            l.funnel = m.header;
          });
    }
  }

  /// Lockstep: wall time from a step's frames out to every follower's answer in [ms], per step.
  std::vector<double>& roundTripMs() { return round_trip_ms_; }

  /// Waits until every follower listens to its camera and publishes its answers.
  void waitForFollowers(double timeout_s) {
    const ::ros::SteadyTime until = ::ros::SteadyTime::now() + ::ros::WallDuration(timeout_s);
    for (;;) {
      std::size_t ready = 0;
      for (const Link& l : links_)
        ready += l.image_pub.getNumSubscribers() > 0 && l.info_pub.getNumSubscribers() > 0 &&
                 l.cmd_sub.getNumPublishers() > 0 && l.measurement_sub.getNumPublishers() > 0 &&
                 l.funnel_sub.getNumPublishers() > 0;
      if (ready == links_.size()) return;
      if (!::ros::ok()) throw std::runtime_error("interrupted while waiting for the followers");
      if (::ros::SteadyTime::now() > until)
        throw ConfigError("~connect_timeout_s", std::to_string(links_.size() - ready) + " of " +
                                                    std::to_string(links_.size()) + " followers not connected after " +
                                                    std::to_string(timeout_s) +
                                                    " s (start one platoon_follower per /robotN)");
      ::ros::spinOnce();
      ::ros::WallDuration(0.01).sleep();
    }
  }

  void decide(const std::vector<Pose2>& poses, const std::vector<Command>& commands, double t,
              std::vector<FollowerStep>& steps) override {
    if (!mode_.lockstep) pace(t);
    std_msgs::Header header;
    header.stamp = rosmsg::simStamp(t);
    rosgraph_msgs::Clock clock;
    clock.clock = header.stamp;
    clock_pub_.publish(clock);
    header.frame_id = "world";
    for (std::size_t k = 0; k < poses.size(); ++k) truth_pubs_[k].publish(rosmsg::toPoseMsg(poses[k], header));
    for (FollowerStep& f : steps) {
      Link& l = links_[f.follower - 1];
      l.waited = !mode_.dark(f.follower, t);
      if (!l.waited) continue;
      std_msgs::Header h = header;
      h.frame_id = l.frame_id;
      const vpImage<unsigned char>& I = camera_->render(poses, commands, f.follower);
      l.commands_before = l.commands;
      l.info_pub.publish(rosmsg::toCameraInfo(camera_->config().camera, h));
      l.image_pub.publish(rosmsg::toImageMsg(I, h));
    }
    if (mode_.lockstep) {
      const ::ros::SteadyTime sent = ::ros::SteadyTime::now();
      waitForAnswers(header.stamp, t);
      round_trip_ms_.push_back((::ros::SteadyTime::now() - sent).toSec() * 1e3);
    } else {
      ::ros::spinOnce();
    }
    for (FollowerStep& f : steps) {
      const Link& l = links_[f.follower - 1];
      f.measured = l.waited ? l.report.measured : Measurement{};  // a dark camera measured nothing
      f.ppc = l.report.decision.ppc;
      f.mode = l.report.decision.mode;
      f.command = l.command;  // what the vehicle received and applies, not what it reported
    }
  }

 private:
  struct Link {
    std::string frame_id;
    image_transport::Publisher image_pub;
    ::ros::Publisher info_pub;
    ::ros::Subscriber cmd_sub, measurement_sub, funnel_sub;
    bool waited{true};  // this frame was published: lockstep waits for its answer
    Command command{};  // the last cmd_vel (zero before the first)
    std::size_t commands{0}, commands_before{0};
    rosmsg::ReportedStep report;           // from the last measurement and funnel messages
    std_msgs::Header measurement, funnel;  // of the last measurement and funnel messages
  };

  // A malformed message is reported and dropped: one bad publisher does not end the run.
  template <typename Msg, typename OnMessage>
  static ::ros::Subscriber subscribeDropping(::ros::NodeHandle& nh, const std::string& topic, OnMessage on_message) {
    return nh.subscribe<Msg>(topic, 10, [topic, on_message](const boost::shared_ptr<const Msg>& m) {
      try {
        on_message(*m);
      } catch (const ConfigError& e) {
        ROS_WARN_THROTTLE(1.0, "platoon_sim: %s: message dropped: %s", topic.c_str(), e.what());
      }
    });
  }

  // The follower's answer to this frame: its measurement and funnel state carry the frame's stamp
  // and camera frame_id (the watchdog's carry no frame_id), and the last cmd_vel is the command the
  // funnel state reports, bit for bit (cmd_vel has no stamp to match).
  static bool answered(const Link& l, const ::ros::Time& stamp) {
    if (!l.waited) return true;
    const Command& reported = l.report.decision.command;
    return l.commands > l.commands_before && l.measurement.stamp == stamp && l.funnel.stamp == stamp &&
           l.measurement.frame_id == l.frame_id && l.funnel.frame_id == l.frame_id && l.command.v == reported.v &&
           l.command.omega == reported.omega;
  }

  void waitForAnswers(const ::ros::Time& stamp, double t) {
    const ::ros::SteadyTime until = ::ros::SteadyTime::now() + ::ros::WallDuration(mode_.reply_timeout_s);
    for (;;) {
      ::ros::spinOnce();
      if (std::all_of(links_.begin(), links_.end(), [&](const Link& l) { return answered(l, stamp); })) return;
      if (!::ros::ok()) throw std::runtime_error("interrupted");
      if (::ros::SteadyTime::now() > until) {
        std::string missing;
        for (std::size_t i = 0; i < links_.size(); ++i)
          if (!answered(links_[i], stamp)) missing += (missing.empty() ? "" : ", ") + rosmsg::robotNamespace(i + 1);
        throw std::runtime_error("lockstep: no answer to the frame at t = " + std::to_string(t) + " s within " +
                                 std::to_string(mode_.reply_timeout_s) + " s from " + missing);
      }
      ::ros::WallDuration(0.0002).sleep();
    }
  }

  // Free running: frame k goes out at wall time start + t_k / real_time_factor.
  // On the monotonic clock: a wall-clock step (NTP) must not stall or rush the run.
  void pace(double t) {
    if (start_.isZero()) start_ = ::ros::SteadyTime::now();
    const ::ros::SteadyTime due = start_ + ::ros::WallDuration(t / mode_.real_time_factor);
    while (::ros::SteadyTime::now() < due && ::ros::ok()) {
      ::ros::spinOnce();
      // At most 1 ms, and never a negative duration: the time may pass `due` after the check, and a
      // negative WallDuration sleeps for ever (ros_wallsleep takes unsigned seconds).
      const double left = (due - ::ros::SteadyTime::now()).toSec();
      if (left > 0.0) ::ros::WallDuration(std::min(0.001, left)).sleep();
    }
  }

  std::shared_ptr<ImageSensor> camera_;
  ModeOptions mode_;
  image_transport::ImageTransport it_;
  ::ros::Publisher clock_pub_;
  std::vector<::ros::Publisher> truth_pubs_;
  std::vector<Link> links_;  // [i - 1] for follower i; never resized, the callbacks hold references
  ::ros::SteadyTime start_;
  std::vector<double> round_trip_ms_;
};

int run() {
  ::ros::NodeHandle nh, pnh("~");
  static const std::vector<std::string> own{
      "scenario",        "output",           "force",           "plots",
      "lockstep",        "real_time_factor", "reply_timeout_s", "connect_timeout_s",
      "outage_follower", "outage_from_s",    "outage_to_s"};
  const Scenario sc =
      rosmsg::loadScenarioFromParameters(pnh, own, app::dataDir() + "/scenarios/paper.yaml", {"sensor=image"});
  const std::string& scenario_file = sc.source;

  ModeOptions mode;
  pnh.param("lockstep", mode.lockstep, true);
  pnh.param("real_time_factor", mode.real_time_factor, 1.0);
  pnh.param("reply_timeout_s", mode.reply_timeout_s, 10.0);
  int outage_follower = 0;
  pnh.param("outage_follower", outage_follower, 0);
  pnh.param("outage_from_s", mode.outage_from_s, 0.0);
  pnh.param("outage_to_s", mode.outage_to_s, 0.0);
  if (outage_follower < 0 || static_cast<std::size_t>(outage_follower) > sc.sim.followers)
    throw ConfigError("~outage_follower", "must be a follower 1.." + std::to_string(sc.sim.followers) + " (0: none)");
  mode.outage_follower = static_cast<std::size_t>(outage_follower);
  double connect_timeout_s = 30.0;
  pnh.param("connect_timeout_s", connect_timeout_s, 30.0);
  if (!(mode.real_time_factor > 0.0 && std::isfinite(mode.real_time_factor)))
    throw ConfigError("~real_time_factor", "must be a finite number > 0");
  if (!(mode.reply_timeout_s > 0.0 && std::isfinite(mode.reply_timeout_s)))
    throw ConfigError("~reply_timeout_s", "must be a finite number > 0 [s]");

  ExperimentOptions opt;
  pnh.param<std::string>("output", opt.output_dir,
                         "results/ros-" + std::filesystem::path(scenario_file).stem().string());
  pnh.param("force", opt.force, false);
  pnh.param("plots", opt.plots, false);
  ::ros::SteadyTime last_report = ::ros::SteadyTime::now();
  opt.progress = [&](double fraction, double t) {  // about once a simulated second; reported every 5 s
    if ((::ros::SteadyTime::now() - last_report).toSec() < 5.0 && fraction < 1.0) return;
    last_report = ::ros::SteadyTime::now();
    ROS_INFO("platoon_sim: %5.1f%%  t = %.1f / %.1f s", 100.0 * fraction, t, sc.sim.duration_s);
  };

  auto camera = std::dynamic_pointer_cast<ImageSensor>(std::shared_ptr<Sensor>(makeSensor(sc)));
  auto fleet = std::make_unique<RemoteFleet>(nh, camera, sc.sim.followers, mode);
  RemoteFleet& remote = *fleet;
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), std::move(fleet));
  checkOutputDir(opt.output_dir, opt.force);  // before waiting for anyone
  ROS_INFO("platoon_sim: %zu followers, %.1f s, %s; waiting for the followers", sc.sim.followers, sc.sim.duration_s,
           mode.lockstep ? "lockstep" : "free running");
  remote.waitForFollowers(connect_timeout_s);
  ROS_INFO("platoon_sim: all %zu followers connected, running", sc.sim.followers);
  const ExperimentResult res = runExperiment(sc, sim, camera.get(), opt);

  const RunMetrics& m = res.metrics;
  std::cout << "followers           " << sc.sim.followers << ", " << sc.sim.duration_s << " s at "
            << sc.sim.control_rate_hz << " Hz over ROS (" << (mode.lockstep ? "lockstep" : "free running") << ")\n"
            << "funnel violations   " << m.funnel_violations << "\n"
            << "collisions          " << m.collisions << "\n"
            << "connectivity breaks " << m.connectivity_breaks << "\n"
            << "nan commands        " << m.nan_commands << "\n"
            << "frames lost         " << m.frames_marker_lost << " of " << m.follower_steps << "\n"
            << "real-time factor    " << res.timing.real_time_factor << "\n";
  if (mode.lockstep)
    std::cout << "lockstep round trip " << rosmsg::percentile(remote.roundTripMs(), 50.0) << " ms median, "
              << rosmsg::percentile(remote.roundTripMs(), 99.0)
              << " ms p99 (frames out -> every follower's answer in, per step)\n";
  std::cout << "results             " << opt.output_dir << "/ (log.csv, summary.json, scenario.yaml)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ::ros::init(argc, argv, "platoon_sim");
  return platoon::app::runMain("platoon_sim", run);
}
