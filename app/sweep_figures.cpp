#include "app/sweep_figures.hpp"

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "render/font.hpp"
#include "render/png.hpp"
#include "render/raster.hpp"

namespace swarmbox::app {

namespace {

double number_of(const std::string& value) {
  // sweep_plot_kind() has checked that every swept value is a number.
  return std::strtod(value.c_str(), nullptr);
}

std::vector<double> numbers_of(const std::vector<std::string>& values) {
  std::vector<double> numbers;
  for (const auto& value : values) numbers.push_back(number_of(value));
  return numbers;
}

std::string seeds_text(int seeds) {
  return std::to_string(seeds) + (seeds == 1 ? " seed" : " seeds");
}

/// What the hatched cells mean, from why the points in `points` have no value.
std::string missing_text(const std::string& metric, const std::vector<const GridPoint*>& points,
                         std::size_t m) {
  bool failed = false, null = false, not_run = false;
  for (const GridPoint* point : points) {
    if (point->metrics[m].count > 0) continue;
    if (point->runs == 0)
      not_run = true;
    else if (point->failed == point->runs)
      failed = true;
    else
      null = true;
  }
  std::string reasons;
  const auto add = [&reasons](const std::string& reason) {
    reasons += (reasons.empty() ? "" : ", ") + reason;
  };
  if (failed) add("runs failed");
  if (null) add(metric == "convergence_time" ? "never converged" : metric + " null");
  if (not_run) add("not run");
  return "no value (" + reasons + ")";
}

}  // namespace

std::string sweep_plot_title(const SweepPlan& plan, const std::string& metric) {
  const std::filesystem::path scenario(plan.request.scenario);
  const auto extension = scenario.extension();
  std::string title = extension == ".yaml" || extension == ".yml" ? scenario.stem().string()
                                                                  : plan.request.scenario;
  std::string sets;
  for (const auto& set : plan.request.sets) sets += (sets.empty() ? "" : ", ") + override_text(set);
  if (!sets.empty()) title += " (" + sets + ")";
  const int seeds = plan.request.seeds;
  return title + " \xE2\x80\x94 " + metric +
         (seeds == 1 ? std::string(" (1 seed)") : ", mean over " + seeds_text(seeds));
}

std::string metric_axis_label(const std::string& metric) {
  static const std::map<std::string, std::string> units{
      {"formation_error", "m"},  {"heading_error", "rad"}, {"convergence_time", "s"},
      {"tolerance", "m"},        {"min_separation", "m"},  {"time_in_avoidance", "robot\xC2\xB7s"},
      {"centroid_speed", "m/s"}, {"max_slip", "m/s"},      {"min_clearance", "m"},
  };
  if (metric == "converged") return "converged (fraction of runs)";
  const auto unit = units.find(metric);
  return unit == units.end() ? metric : metric + " [" + unit->second + "]";
}

render::HeatmapData sweep_heatmap(const SweepPlan& plan, const SweepSummary& summary,
                                  std::size_t metric, const std::string& title) {
  const auto& params = plan.request.params;
  render::HeatmapData data;
  data.title = title;
  data.x_label = params.at(0).path;
  data.y_label = params.at(1).path;
  data.value_label = metric_axis_label(summary.metric_names.at(metric));
  data.xs = numbers_of(params[0].values);
  data.ys = numbers_of(params[1].values);
  data.values.resize(data.xs.size() * data.ys.size());
  std::map<std::string, std::size_t> x_index, y_index;
  for (std::size_t i = 0; i < params[0].values.size(); ++i) x_index[params[0].values[i]] = i;
  for (std::size_t j = 0; j < params[1].values.size(); ++j) y_index[params[1].values[j]] = j;
  std::vector<const GridPoint*> points;
  for (const GridPoint& point : summary.points) {
    const MetricSpread& spread = point.metrics.at(metric);
    const std::size_t i = x_index.at(point.values.at(0));
    const std::size_t j = y_index.at(point.values.at(1));
    if (spread.count > 0) data.values[j * data.xs.size() + i] = spread.mean;
    points.push_back(&point);
  }
  data.missing_label = missing_text(summary.metric_names[metric], points, metric);
  return data;
}

render::LineData sweep_line_plot(const SweepPlan& plan, const SweepSummary& summary,
                                 std::size_t metric, const std::string& title) {
  render::LineData data;
  data.title = title;
  data.x_label = plan.request.params.at(0).path;
  data.y_label = metric_axis_label(summary.metric_names.at(metric));
  const int seeds = plan.request.seeds;
  data.mean_label = seeds == 1 ? "value (1 seed)" : "mean over " + seeds_text(seeds);
  data.spread_label = "min\xE2\x80\x93max over " + seeds_text(seeds);
  std::vector<const GridPoint*> points;
  for (const GridPoint& point : summary.points) {
    const MetricSpread& spread = point.metrics.at(metric);
    render::LinePoint p;
    p.x = number_of(point.values.at(0));
    if (spread.count > 0) p.mean = spread.mean;
    if (spread.count > 0 && seeds > 1) {
      p.min = spread.min;
      p.max = spread.max;
    }
    data.points.push_back(p);
    points.push_back(&point);
  }
  data.missing_label = missing_text(summary.metric_names[metric], points, metric);
  return data;
}

SweepPlotter::SweepPlotter(render::RenderOptions options) : options_(std::move(options)) {}
SweepPlotter::~SweepPlotter() = default;

render::DrawList SweepPlotter::draw_list(const SweepPlan& plan, const SweepSummary& summary,
                                         std::size_t metric, const std::string& title) {
  if (!font_) font_.emplace(render::find_font(options_.font_path));
  return sweep_plot_kind(plan) == SweepPlotKind::heatmap
             ? render::build_heatmap(sweep_heatmap(plan, summary, metric, title), options_, *font_)
             : render::build_line_plot(sweep_line_plot(plan, summary, metric, title), options_,
                                       *font_);
}

void SweepPlotter::prepare(const SweepPlan& plan, const std::vector<std::string>& metrics) {
  if (sweep_plot_kind(plan) == SweepPlotKind::none) return;
  for (const auto& metric : metrics) {
    const auto index = metric_index(metric);
    if (!index) continue;
    try {
      // The first plot's frame with no values has the plots' size, so their context.
      const SweepSummary nothing_yet = summarize_sweep(plan, {});
      const render::DrawList list = draw_list(plan, nothing_yet, *index, metric);
      rasterize_.prepare(list.width, list.height, options_.supersample);
    } catch (const std::exception&) {
      // write() meets the same problem again and reports it.
    }
    return;
  }
}

SweepPlotFiles write_sweep_plots(const std::string& dir, const SweepPlan& plan,
                                 const SweepSummary& summary,
                                 const std::vector<std::string>& metrics,
                                 const render::RenderOptions& options, int threads) {
  SweepPlotter plotter(options);
  return plotter.write(dir, plan, summary, metrics, threads);
}

SweepPlotFiles SweepPlotter::write(const std::string& dir, const SweepPlan& plan,
                                   const SweepSummary& summary,
                                   const std::vector<std::string>& metrics, int threads) {
  SweepPlotFiles files;
  const auto kind = sweep_plot_kind(plan);
  const auto& params = plan.request.params;
  if (kind == SweepPlotKind::none) {
    if (params.empty()) {
      files.skipped = "no plots: no key is swept (a line plot needs one numeric --param)";
    } else if (params.size() > 2) {
      files.skipped = "no plots: " + std::to_string(params.size()) +
                      " keys are swept (a heatmap shows two numeric keys, a line plot one)";
    } else {
      for (const auto& param : params)
        for (const auto& value : param.values) {
          char* end = nullptr;
          std::strtod(value.c_str(), &end);
          if (files.skipped.empty() && (value.empty() || *end != '\0'))
            files.skipped = "no plots: " + param.path + " takes the non-numeric value \"" + value +
                            "\" (plots need numeric swept values)";
        }
      if (files.skipped.empty()) files.skipped = "no plots: the swept values are not all numbers";
    }
    return files;
  }
  // What render_heatmap_png / render_line_plot_png do, with one font and one GL context for all
  // the plots (they have one size): making an off-screen context is most of a plot's cost.
  // With `threads` > 1, each PNG is compressed and written on a thread of its own, started as
  // soon as its plot is rasterized, while the next plot is rasterized and the earlier ones are
  // still being compressed (stb's compression is most of a plot's time; the GL context stays on
  // this thread: one context at a time). The first error of a plot, in plot order, is thrown.
  struct Encoder {
    std::thread thread;
    std::exception_ptr error;
  };
  std::vector<std::unique_ptr<Encoder>> encoders;
  const auto join_encoders = [&encoders] {
    for (auto& encoder : encoders)
      if (encoder->thread.joinable()) encoder->thread.join();
  };
  struct JoinAtExit {
    const decltype(join_encoders)& join;
    ~JoinAtExit() { join(); }
  } join_at_exit{join_encoders};
  for (const auto& metric : metrics) {
    const auto index = metric_index(metric);
    if (!index) continue;  // the command line checks --plot
    const std::string path = (std::filesystem::path(dir) / ("plot_" + metric + ".png")).string();
    const render::DrawList list = draw_list(plan, summary, *index, sweep_plot_title(plan, metric));
    render::Image image = rasterize_(list, *font_, options_.supersample);
    if (threads > 1) {
      auto& encoder = *encoders.emplace_back(std::make_unique<Encoder>());
      encoder.thread = std::thread([&encoder, path, image = std::move(image)] {
        try {
          render::write_png(image, path);
        } catch (...) {
          encoder.error = std::current_exception();
        }
      });
    } else {
      render::write_png(image, path);
    }
    files.written.push_back(path);
  }
  join_encoders();
  for (const auto& encoder : encoders)
    if (encoder->error) std::rethrow_exception(encoder->error);
  return files;
}

}  // namespace swarmbox::app
