#pragma once
// The trackers on the POV-Ray validation set (data/validation/povray/), over the fully-in-view frames,
// each frame tracked on its own with sensor noise sigma = 2 (seed 1) added at load time, as
// `platoon-accuracy --dataset data/validation/povray/sphere` (or apriltag) prints them.

#include <gtest/gtest.h>

#include <string>

#include "platoon/io/runners/labelled_dataset.hpp"

namespace platoon::test {

inline AccuracyStats povrayStats(const std::string& marker) {
  const auto set = loadLabelledDataset(std::string(PLATOON_DATA_DIR) + "/validation/povray/" + marker, "povray");
  return summarize(runOnDataset(set, DatasetDetector::platoon, TrackerOptions{}, 2.0, 1).samples);
}

inline double detectedPct(const AccuracyStats& st) {
  return 100.0 * static_cast<double>(st.valid_in_view) / static_cast<double>(st.in_view);
}

/// Bounds on a tracker's statistics over the fully-in-view frames; no valid value may be > 10 % off.
struct StatsLimits {
  double detected_min_pct, range_median_max_pct, range_max_pct, bearing_median_max_deg, bearing_max_deg;
};

inline void expectWithin(const AccuracyStats& st, const StatsLimits& lim) {
  EXPECT_GE(detectedPct(st), lim.detected_min_pct);
  EXPECT_LE(st.range_err_median_pct, lim.range_median_max_pct);
  EXPECT_LE(st.range_err_max_pct, lim.range_max_pct);
  EXPECT_LE(st.bearing_err_median_deg, lim.bearing_median_max_deg);
  EXPECT_LE(st.bearing_err_max_deg, lim.bearing_max_deg);
  EXPECT_EQ(st.gross_errors_in_view, 0u);
}

}  // namespace platoon::test
