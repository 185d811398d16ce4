// The phase plot (trajectory.png) as a draw list: the paper's figure style (x-y in metres, equal
// aspect, one colour per robot, "o" at the start, footprint + heading tick and id at the end,
// avoidance stretches dashed over a light halo, obstacles filled grey, legend and title), with
// the graph's edges at the end (and at chosen times) and the final formation's hull. Above
// RenderOptions::density_threshold robots it is a density map of the time spent per area.
#pragma once

#include "render/draw_list.hpp"
#include "render/render_scene.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox::render {

/// Robot ids are written next to the final bodies up to this many robots.
inline constexpr int kMaxIdLabels = 20;

/// Throws InputError when the recording is empty or inconsistent, or the size is unusable.
DrawList build_phase_plot(const Recording& recording, const RenderScene& scene,
                          const RenderOptions& options, const TextMeasure& text);

/// Checks width/height/supersample; throws InputError naming the bad option.
void check_render_options(const RenderOptions& options);

/// Checks the recording's shape; throws InputError saying what is wrong.
void check_recording(const Recording& recording);

/// Largest distance from the body centre to the footprint outline, m (of the largest robot with
/// mixed robots).
double footprint_extent(const RenderScene& scene);

/// A robot's body (footprint polygon or circle, light fill, outline) at a pose with its heading
/// tick, world units, never smaller than `min_radius_px` at `scale` px/m. The video draws its
/// robots with it too. Robot `robot`'s own body when the scene has bodies (mixed robots), all
/// grown by one factor (that of the smallest), so their sizes compare.
void add_footprint(std::vector<Shape>& out, const RenderScene& scene, Point at, double theta,
                   double scale, double min_radius_px, Colour colour, double line_px,
                   int robot = -1);

/// Stroke width of a robot's path for a group of `robot_count`, px at ui = 1.
double path_width_px(int robot_count);

}  // namespace swarmbox::render
