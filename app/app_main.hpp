#pragma once
// The one way out of every app: a main runs its body through runMain, which turns whatever is
// thrown into one line on stderr, "<app>: error: <message>", and an exit code. Input and usage
// errors (bad options, bad files, bad values) exit with kInputError; anything else is a bug and
// exits with kInternalError, its message saying "internal error".

#include <CLI/CLI.hpp>

#include "platoon/io/output/video_options.hpp"

#include <exception>
#include <functional>
#include <optional>
#include <string>

namespace platoon::app {

constexpr int kInputError = 2;
constexpr int kInternalError = 1;

/// How an app ends with an exception in flight.
struct ExitReport {
  int code{kInternalError};  ///< kInputError or kInternalError
  std::string message;       ///< one line, without the "<app>: error: " prefix
};

/// Classifies an exception: platoon::ConfigError, CLI11 parse errors, yaml-cpp exceptions,
/// cv::Exception (raised on bad input data) and std::invalid_argument / std::out_of_range (from
/// number parsing) are input errors; everything else is an internal error.
ExitReport reportException(const std::exception_ptr& e);

/// Checks for number options that, unlike CLI::PositiveNumber and CLI::Range, refuse nan and inf
/// and read the text in full ("0.3x" is an error).
extern const CLI::Validator FiniteNumber;
extern const CLI::Validator PositiveFinite;
extern const CLI::Validator NonNegativeFinite;

/// Parses the command line, with a --version flag added ("<app name> <platoon version>"). --help and
/// --version print and give their exit code (0); a bad option throws CLI::ParseError, for runMain
/// to report.
std::optional<int> parseCommandLine(CLI::App& cli, int argc, char** argv);

/// The installed data (scenarios, textures, sequences) and the shipped camera files:
/// $PLATOON_DATA_DIR when set, else <directory of this executable>/../share/platoon/data. The build
/// tree has the same layout (<build>/share/platoon links to the sources' data/ and calib/), so an
/// installed binary and a built one find theirs the same way. @throws ConfigError naming where it
/// looked.
std::string dataDir();

/// --video FILE (what the video shows: `what`) with --video-fps, --video-speed and --video-stills,
/// which need it. Returns the --video option.
CLI::Option* addVideoOptions(CLI::App& app, platoon::VideoOptions& video, const std::string& what);

/// Runs `body` and returns its exit code, or reports what it threw on stderr as one line.
int runMain(const char* app_name, const std::function<int()>& body) noexcept;

}  // namespace platoon::app
