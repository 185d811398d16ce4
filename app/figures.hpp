// The app's bridge from a run (Scenario + RunResult, or a finished run folder) to the
// renderer's RenderScene: render/ never sees a Scenario.
#pragma once

#include <string>
#include <vector>

#include "render/render_scene.hpp"
#include "sim/recording/recording.hpp"
#include "sim/run/metrics.hpp"
#include "sim/scenario/scenario.hpp"

namespace swarmbox::app {

/// Title, footprint, obstacles (boxes as corners, arena walls as polygons), tolerance band,
/// convergence time and reference heading of the run.
render::RenderScene render_scene_of(const Scenario& scenario, const Metrics& metrics);

/// The communication graph's edges for trajectory.png: at the last sample and at the latest
/// sample at or before each of `times` (s), with the graph's name for the legend. Nothing for a
/// group above options.density_threshold (its still is a density map).
void add_graph_overlays(render::RenderScene& scene, const Scenario& scenario,
                        const Recording& recording, const std::vector<double>& times,
                        const render::RenderOptions& options);

/// Checks `times` (--edges-at) against the run: every one within [first, last sample time].
void check_overlay_times(const std::vector<double>& times, const Recording& recording);

/// trajectory.png (with the graph at the end) into `dir`, and with `plots` formation_error.png and
/// headings.png; returns the file names written (for the summary line).
std::string write_figures(const std::string& dir, const Scenario& scenario, const Metrics& metrics,
                          const Recording& recording, const render::RenderOptions& options);

}  // namespace swarmbox::app
