// The app's bridge from a run (Scenario + RunResult, or a finished run folder) to the
// renderer's RenderScene: render/ never sees a Scenario.
#pragma once

#include <string>

#include "render/render_scene.hpp"
#include "sim/recording/recording.hpp"
#include "sim/run/metrics.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox::app {

/// Title, footprint, obstacles (boxes as corners, arena walls as polygons), tolerance band,
/// convergence time and reference heading of the run.
render::RenderScene render_scene_of(const Scenario& scenario, const Metrics& metrics);

/// trajectory.png into `dir`, and with `plots` formation_error.png and headings.png; returns the
/// file names written (for the summary line).
std::string write_figures(const std::string& dir, const Scenario& scenario, const Metrics& metrics,
                          const Recording& recording, const render::RenderOptions& options);

}  // namespace swarmbox::app
