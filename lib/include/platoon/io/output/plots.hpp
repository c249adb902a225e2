#pragma once
// The paper's figures (Figs. 3-6) as PNG, drawn by gnuplot (pngcairo, headless) from log.csv:
//   fig_distance_errors.png  e_d of every follower inside its funnel (Fig. 3)
//   fig_heading_errors.png   e_beta of every follower inside its funnel, in degrees (Fig. 4)
//   fig_distances.png        d of every follower with d_col and d_con (Fig. 5)
//   fig_trajectories.png     x-y paths of the leader and the followers (Fig. 6)
// The gnuplot script is kept next to them (figures.gp) so a user can restyle and re-run it.

#include <string>

#include "platoon/io/formats/scenario.hpp"

namespace platoon {

struct PlotResult {
  bool ok{false};
  std::string message;  ///< why it failed (gnuplot missing, gnuplot error), empty when ok
};

std::string paperFiguresScript(const Scenario& scenario, const std::string& log_file = "log.csv");

/// Writes figures.gp into `dir` and runs gnuplot there; gnuplot's own output goes to figures.log.
PlotResult plotPaperFigures(const std::string& dir, const Scenario& scenario);

/// Writes `script` as `dir`/figures.gp and runs gnuplot on it in `dir`.
PlotResult runGnuplot(const std::string& dir, const std::string& script);

}  // namespace platoon
