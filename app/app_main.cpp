#include "app_main.hpp"

#include <yaml-cpp/exceptions.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "platoon/core/config_error.hpp"
#include "platoon/version.hpp"

namespace platoon::app {
namespace {

// The report is one line whatever the exception says.
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

CLI::Validator numberCheck(const std::string& description, bool (*accept)(double)) {
  return CLI::Validator(
      [description, accept](std::string& text) -> std::string {
        double v = 0.0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || !accept(v))
          return "must be " + description + " (got '" + text + "')";
        return {};
      },
      description);
}

}  // namespace

const CLI::Validator FiniteNumber = numberCheck("a finite number", [](double) { return true; });
const CLI::Validator PositiveFinite = numberCheck("a finite number > 0", [](double v) { return v > 0.0; });
const CLI::Validator NonNegativeFinite = numberCheck("a finite number >= 0", [](double v) { return v >= 0.0; });

ExitReport reportException(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const ConfigError& x) {
    return {kInputError, oneLine(x.what())};
  } catch (const CLI::ParseError& x) {
    return {kInputError, oneLine(x.what())};
  } catch (const YAML::Exception& x) {
    return {kInputError, oneLine(x.what())};
  } catch (const cv::Exception& x) {
    return {kInputError, oneLine("OpenCV: " + x.err + (x.func.empty() ? "" : " (in " + x.func + ")"))};
  } catch (const std::invalid_argument& x) {
    return {kInputError, oneLine(std::string("invalid value: ") + x.what())};
  } catch (const std::out_of_range& x) {
    return {kInputError, oneLine(std::string("value out of range: ") + x.what())};
  } catch (const std::exception& x) {
    return {kInternalError, oneLine(std::string("internal error: ") + x.what())};
  } catch (...) {
    return {kInternalError, "internal error: unknown exception"};
  }
}

std::optional<int> parseCommandLine(CLI::App& cli, int argc, char** argv) {
  const std::string name = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : cli.get_name();
  cli.set_version_flag("--version", name + " " + kVersion, "Print the version and exit");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) throw;
    return cli.exit(e);  // --help, --version: print, and the app is done
  }
  return std::nullopt;
}

std::string dataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("PLATOON_DATA_DIR"); env != nullptr && *env != '\0') {
    std::error_code ec;
    if (!fs::is_directory(env, ec)) throw ConfigError("PLATOON_DATA_DIR", "is not a directory", env);
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = ec ? fs::path() : exe.parent_path().parent_path() / "share" / "platoon" / "data";
  if (ec || !fs::is_directory(dir, ec))
    throw ConfigError("", "cannot find platoon's data directory (looked in " +
                              (dir.empty() ? std::string("?") : dir.string()) + "); set PLATOON_DATA_DIR");
  return dir.lexically_normal().string();
}

CLI::Option* addVideoOptions(CLI::App& app, VideoOptions& video, const std::string& what) {
  std::string formats;
  for (const std::string& f : videoFormats()) formats += (formats.empty() ? "." : " or .") + f;
  CLI::Option* file = app.add_option(
      "--video", video.path,
      "Write a video: " + what + "; 1280 x 720, with its frame index <stem>-frames.csv. This machine writes " +
          (formats.empty() ? std::string("no video format") : formats) + " (.mp4: MPEG-4 part 2, .avi: Motion JPEG)");
  app.add_option("--video-fps", video.fps, "Video frame rate [frames/s], up to 240")
      ->capture_default_str()
      ->needs(file);
  app.add_option("--video-speed", video.speed, "Run seconds per second of video (2: twice as fast as real time)")
      ->capture_default_str()
      ->needs(file);
  app.add_option("--video-stills", video.stills, "Also write this many evenly spaced frames as <stem>-still-<k>.png")
      ->needs(file);
  return file;
}

int runMain(const char* app_name, const std::function<int()>& body) noexcept {
  ExitReport report;
  try {
    return body();
  } catch (...) {
    report = reportException(std::current_exception());
  }
  std::fflush(stdout);
  std::fprintf(stderr, "%s: error: %s\n", app_name, report.message.c_str());
  return report.code;
}

}  // namespace platoon::app
