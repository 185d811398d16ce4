// The app's bridge from a sweep's SweepSummary to the renderer's sweep plots (render/ never
// sees the plan or the results): DIR/plot_<metric>.png per chosen metric.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "render/draw_list.hpp"
#include "render/font.hpp"
#include "render/raster.hpp"
#include "render/render_scene.hpp"
#include "render/sweep_plot.hpp"
#include "sim/sweep/sweep_plan.hpp"
#include "sim/sweep/sweep_summary.hpp"

namespace swarmbox::app {

/// "formation_error [m]": the metric with its unit (none for counts and flags).
std::string metric_axis_label(const std::string& metric);

/// Two swept numeric keys: the first along x, the second along y, each cell the mean over
/// seeds of metric `metric` (an index into summary.metric_names).
render::HeatmapData sweep_heatmap(const SweepPlan& plan, const SweepSummary& summary,
                                  std::size_t metric, const std::string& title);

/// One swept numeric key: the mean over seeds and its min..max.
render::LineData sweep_line_plot(const SweepPlan& plan, const SweepSummary& summary,
                                 std::size_t metric, const std::string& title);

struct SweepPlotFiles {
  std::vector<std::string> written;  ///< paths of the PNGs written
  std::string skipped;               ///< empty, or one line saying why no plot was drawn
};

/// Writes DIR/plot_<metric>.png for each of `metrics` (names from metric_names()) as the plan's
/// sweep_plot_kind() says, titled by sweep_plot_title(). Throws RenderError. With `threads` > 1
/// a plot's PNG is compressed on a second thread while the next one is drawn (the same files).
SweepPlotFiles write_sweep_plots(const std::string& dir, const SweepPlan& plan,
                                 const SweepSummary& summary,
                                 const std::vector<std::string>& metrics,
                                 const render::RenderOptions& options = {}, int threads = 1);

/// The sweep plots of one sweep, drawn with one font and one off-screen GL context (they have
/// one size): making the context (a buffer of the plot's size times the supersampling, and
/// the GL driver's own) is about half the plots' cost, and prepare() pays it before the
/// results exist. The context belongs to the thread that calls prepare() and write().
class SweepPlotter {
 public:
  explicit SweepPlotter(render::RenderOptions options = {});
  ~SweepPlotter();
  SweepPlotter(const SweepPlotter&) = delete;
  SweepPlotter& operator=(const SweepPlotter&) = delete;

  /// Loads the font and makes the context (of the size of the first plot's frame, drawn with
  /// no values yet), so that write() only draws; does nothing for a plan without plots. Never
  /// throws: a problem (no font, no GL) is write()'s to report.
  void prepare(const SweepPlan& plan, const std::vector<std::string>& metrics);

  /// What write_sweep_plots() does, with this plotter's font and context.
  SweepPlotFiles write(const std::string& dir, const SweepPlan& plan, const SweepSummary& summary,
                       const std::vector<std::string>& metrics, int threads = 1);

 private:
  render::DrawList draw_list(const SweepPlan& plan, const SweepSummary& summary, std::size_t metric,
                             const std::string& title);

  render::RenderOptions options_;
  std::optional<render::Font> font_;
  render::Rasterizer rasterize_;
};

/// "paper/fig3 (physics=kinematic) — formation_error, mean over 2 seeds": the scenario as given
/// (a file by its stem), the --set overrides shared by every run, the metric and the seeds
/// ("formation_error (1 seed)" for one).
std::string sweep_plot_title(const SweepPlan& plan, const std::string& metric);

}  // namespace swarmbox::app
