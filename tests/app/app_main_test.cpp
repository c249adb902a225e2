// The one way out of every app: which exceptions are input errors (exit 2), which are bugs (exit 1),
// and that either leaves as exactly one line on stderr.
#include "app_main.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <opencv2/core.hpp>
#include <stdexcept>

#include "platoon/core/config_error.hpp"

using namespace platoon::app;

namespace {

template <typename E>
ExitReport reportOf(const E& e) {
  return reportException(std::make_exception_ptr(e));
}

}  // namespace

TEST(AppMain, InputErrorsExitWithTwo) {
  const ExitReport config = reportOf(platoon::ConfigError("k_d", "must be > 0", "s.yaml"));
  EXPECT_EQ(config.code, kInputError);
  EXPECT_EQ(config.message, "s.yaml: k_d: must be > 0");
  EXPECT_EQ(reportOf(CLI::ValidationError("--followers", "Value 0 not in range")).code, kInputError);
  try {
    YAML::Load("[1, 2");
    ADD_FAILURE() << "yaml-cpp accepted an unclosed list";
  } catch (const YAML::Exception& e) {
    const ExitReport yaml = reportOf(e);
    EXPECT_EQ(yaml.code, kInputError);
    EXPECT_NE(yaml.message.find("yaml-cpp"), std::string::npos) << yaml.message;
  }
  const ExitReport cv =
      reportOf(cv::Exception(cv::Error::StsBadSize, "negative size", "cv::Mat::create", "matrix.cpp", 1));
  EXPECT_EQ(cv.code, kInputError);
  EXPECT_EQ(cv.message, "OpenCV: negative size (in cv::Mat::create)");
  EXPECT_EQ(reportOf(std::invalid_argument("stoul")).message, "invalid value: stoul");
  EXPECT_EQ(reportOf(std::out_of_range("stoul")).code, kInputError);
}

TEST(AppMain, AnythingElseIsAnInternalError) {
  const ExitReport logic = reportOf(std::logic_error("broken invariant"));
  EXPECT_EQ(logic.code, kInternalError);
  EXPECT_EQ(logic.message, "internal error: broken invariant");
  EXPECT_EQ(reportOf(std::bad_alloc()).code, kInternalError);
  const ExitReport unknown = reportOf(42);
  EXPECT_EQ(unknown.code, kInternalError);
  EXPECT_EQ(unknown.message, "internal error: unknown exception");
}

TEST(AppMain, RunMainPrintsOneLineAndReturnsTheCode) {
  testing::internal::CaptureStderr();
  const int code = runMain("platoon-test", []() -> int { throw platoon::ConfigError("f", "first\nsecond", "x.yaml"); });
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "platoon-test: error: x.yaml: f: first second\n");
  EXPECT_EQ(code, kInputError);
  testing::internal::CaptureStderr();
  EXPECT_EQ(runMain("platoon-test", []() -> int { throw std::runtime_error("oops"); }), kInternalError);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "platoon-test: error: internal error: oops\n");
  testing::internal::CaptureStderr();
  EXPECT_EQ(runMain("platoon-test", [] { return 3; }), 3);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(AppMain, HelpIsNotAnErrorButABadOptionIs) {
  CLI::App cli{"test"};
  int n = 0;
  cli.add_option("-n", n);
  char name[] = "app", help[] = "--help", bad[] = "--bogus";
  char* with_help[] = {name, help};
  testing::internal::CaptureStdout();
  const auto done = parseCommandLine(cli, 2, with_help);
  testing::internal::GetCapturedStdout();
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(*done, 0);
  CLI::App cli2{"test"};
  char* with_bad[] = {name, bad};
  EXPECT_THROW(parseCommandLine(cli2, 2, with_bad), CLI::ParseError);
  char* plain[] = {name};
  CLI::App cli3{"test"};
  EXPECT_FALSE(parseCommandLine(cli3, 1, plain).has_value());
}
