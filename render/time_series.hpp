// Time-series figures (`--plots`): formation error on a log scale with the tolerance band and
// the convergence time, and each robot's wrapped heading with the reference heading.
#pragma once

#include "render/draw_list.hpp"
#include "render/render_scene.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox::render {

/// Requires recording.formation_error to hold one value per sample (InputError otherwise).
DrawList build_formation_error_plot(const Recording& recording, const RenderScene& scene,
                                    const RenderOptions& options, const TextMeasure& text);

DrawList build_headings_plot(const Recording& recording, const RenderScene& scene,
                             const RenderOptions& options, const TextMeasure& text);

/// theta wrapped into (-pi, pi].
double wrap_angle(double theta);

}  // namespace swarmbox::render
