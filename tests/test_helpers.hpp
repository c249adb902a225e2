#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "platoon/core/types.hpp"

// Shared assertions, so tests read like the equations they check.
#define EXPECT_FINITE(x) EXPECT_TRUE(std::isfinite(x)) << #x " = " << (x)
#define EXPECT_POSE_NEAR(a, b, tol)                                        \
  do {                                                                     \
    EXPECT_NEAR((a).x, (b).x, tol);                                        \
    EXPECT_NEAR((a).y, (b).y, tol);                                        \
    EXPECT_NEAR(platoon::wrapAngle((a).phi - (b).phi), 0.0, tol) << "phi"; \
  } while (0)

// A ViSP camera XML with one 640 x 480 pinhole camera (px = py, u0 = 320, v0 = 240) per
// (name, px) entry, laid out as vpXmlParserCamera writes it.
inline void writeCameraXml(const std::string& path, const std::vector<std::pair<std::string, double>>& cameras) {
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<root>\n";
  for (const auto& [name, px] : cameras)
    out << "  <camera>\n    <!--Name of the camera-->\n    <name>" << name << "</name>\n"
        << "    <image_width>640</image_width>\n    <image_height>480</image_height>\n"
        << "    <model>\n      <type>perspectiveProjWithoutDistortion</type>\n      <px>" << px << "</px>\n"
        << "      <py>" << px << "</py>\n      <u0>320</u0>\n      <v0>240</v0>\n    </model>\n  </camera>\n";
  out << "</root>\n";
}
