// The renderer's public entry points: a finished run (Recording + RenderScene) -> PNG files.
// Headless (OSMesa, no DISPLAY, no GPU), deterministic: the same input gives the same pixels.
//
//   render_trajectory_png(recording, scene, {}, "out/fig3/trajectory.png");
//   if (options.plots) render_time_series_pngs(recording, scene, options, "out/fig3");
//
// Errors: bad options or an empty/inconsistent recording throw InputError; no font, no GL
// context or an unwritable file throw RenderError (a RuntimeFailure).
#pragma once

#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/render_scene.hpp"
#include "sim/recording/recording.hpp"

namespace swarmbox::render {

/// The phase plot (x-y paths in the paper's style) as pixels.
Image render_trajectory_image(const Recording& recording, const RenderScene& scene,
                              const RenderOptions& options);

/// Writes the phase plot to `path` (trajectory.png), atomically, as PNG or JPEG by the name's
/// extension; any other extension is an InputError before anything is drawn.
void render_trajectory_png(const Recording& recording, const RenderScene& scene,
                           const RenderOptions& options, const std::string& path);

/// formation_error.png (log scale, tolerance band, convergence time) and headings.png
/// (wrapped heading per robot, reference heading, convergence time) against time.
Image render_formation_error_image(const Recording& recording, const RenderScene& scene,
                                   const RenderOptions& options);
Image render_headings_image(const Recording& recording, const RenderScene& scene,
                            const RenderOptions& options);

struct TimeSeriesFiles {
  std::vector<std::string> written;  ///< paths of the PNGs written
  std::vector<std::string> skipped;  ///< one line per plot not drawn, saying why
};

/// Writes formation_error.png and headings.png into `folder`; formation_error.png is skipped
/// (and said so) when the recording has no formation_error values.
TimeSeriesFiles render_time_series_pngs(const Recording& recording, const RenderScene& scene,
                                        const RenderOptions& options, const std::string& folder);

}  // namespace swarmbox::render
