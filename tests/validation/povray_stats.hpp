#pragma once
// The trackers on the POV-Ray validation set (data/validation/povray/), over the fully-in-view frames,
// each frame tracked on its own with sensor noise sigma = 2 (seed 1) added at load time, as
// `platoon-accuracy --dataset data/validation/povray/sphere` (or apriltag) prints them.

#include <string>

#include "platoon/sim/labelled_dataset.hpp"

namespace platoon::test {

inline AccuracyStats povrayStats(const std::string& marker) {
  const auto set = loadLabelledDataset(std::string(PLATOON_DATA_DIR) + "/validation/povray/" + marker, "povray");
  return summarize(runOnDataset(set, DatasetDetector::platoon, TrackerOptions{}, 2.0, 1).samples);
}

inline double detectedPct(const AccuracyStats& st) {
  return 100.0 * static_cast<double>(st.valid_in_view) / static_cast<double>(st.in_view);
}

}  // namespace platoon::test
