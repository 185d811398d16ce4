#include "render/render.hpp"

#include <filesystem>

#include "render/font.hpp"
#include "render/phase_plot.hpp"
#include "render/png.hpp"
#include "render/raster.hpp"
#include "render/time_series.hpp"

namespace swarmbox::render {

Image render_trajectory_image(const Recording& recording, const RenderScene& scene,
                              const RenderOptions& options) {
  const Font font(find_font(options.font_path));
  return rasterize(build_phase_plot(recording, scene, options, font), font, options.supersample);
}

void render_trajectory_png(const Recording& recording, const RenderScene& scene,
                           const RenderOptions& options, const std::string& path) {
  write_png(render_trajectory_image(recording, scene, options), path);
}

Image render_formation_error_image(const Recording& recording, const RenderScene& scene,
                                   const RenderOptions& options) {
  const Font font(find_font(options.font_path));
  return rasterize(build_formation_error_plot(recording, scene, options, font), font,
                   options.supersample);
}

Image render_headings_image(const Recording& recording, const RenderScene& scene,
                            const RenderOptions& options) {
  const Font font(find_font(options.font_path));
  return rasterize(build_headings_plot(recording, scene, options, font), font, options.supersample);
}

TimeSeriesFiles render_time_series_pngs(const Recording& recording, const RenderScene& scene,
                                        const RenderOptions& options, const std::string& folder) {
  const std::filesystem::path dir(folder);
  TimeSeriesFiles files;
  const std::string error_path = (dir / "formation_error.png").string();
  if (recording.formation_error.empty()) {
    files.skipped.push_back(error_path + ": not drawn, the recording holds no formation_error");
  } else {
    write_png(render_formation_error_image(recording, scene, options), error_path);
    files.written.push_back(error_path);
  }
  const std::string headings_path = (dir / "headings.png").string();
  write_png(render_headings_image(recording, scene, options), headings_path);
  files.written.push_back(headings_path);
  return files;
}

}  // namespace swarmbox::render
