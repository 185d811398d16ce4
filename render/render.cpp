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
  Image image =
      rasterize(build_phase_plot(recording, scene, options, font), font, options.supersample);
  if (options.progress) options.progress(0.95);
  return image;
}

void render_trajectory_png(const Recording& recording, const RenderScene& scene,
                           const RenderOptions& options, const std::string& path) {
  image_format_of(path);  // refuse a name that is neither .png nor .jpg before drawing
  write_image(render_trajectory_image(recording, scene, options), path);
  if (options.progress) options.progress(1.0);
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
  Image image =
      rasterize(build_headings_plot(recording, scene, options, font), font, options.supersample);
  if (options.progress) options.progress(0.95);
  return image;
}

TimeSeriesFiles render_time_series_pngs(const Recording& recording, const RenderScene& scene,
                                        const RenderOptions& options, const std::string& folder) {
  const std::filesystem::path dir(folder);
  TimeSeriesFiles files;
  // The progress of each plot as its share of the two.
  RenderOptions first = options, second = options;
  if (options.progress) {
    first.progress = [&options](double f) { options.progress(0.5 * f); };
    second.progress = [&options](double f) { options.progress(0.5 + 0.5 * f); };
  }
  const std::string error_path = (dir / "formation_error.png").string();
  if (recording.formation_error.empty()) {
    files.skipped.push_back(error_path + ": not drawn, the recording holds no formation_error");
  } else {
    write_png(render_formation_error_image(recording, scene, first), error_path);
    files.written.push_back(error_path);
  }
  const std::string headings_path = (dir / "headings.png").string();
  write_png(render_headings_image(recording, scene, second), headings_path);
  files.written.push_back(headings_path);
  if (options.progress) options.progress(1.0);
  return files;
}

}  // namespace swarmbox::render
