// swarmbox render: redraw a finished run from its folder (trajectory.csv or trajectory.h5, and
// scenario.yaml).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/figures.hpp"
#include "app/motion_outputs.hpp"
#include "app/progress.hpp"
#include "render/png.hpp"
#include "render/render.hpp"
#include "sim/base/errors.hpp"
#include "sim/recording/recording_sink.hpp"
#include "sim/run/formation_metrics.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace fs = std::filesystem;

namespace swarmbox::app {

struct RenderCommandOptions {
  std::string run_dir;
  std::string output;  ///< empty = RUN_DIR/trajectory.png
  int width = 1200;
  int height = 900;
  bool plots = false;
  bool quiet = false;
  MotionOutputOptions motion;    ///< --video, --html and their options
  std::string view;              ///< --view x0,y0,x1,y1; empty = fit the content
  std::vector<double> edges_at;  ///< --edges-at: times of extra graph snapshots, s
  bool no_crop = false;
  int density_above = render::RenderOptions{}.density_threshold;  ///< --density-above
};

namespace {

/// --view "x0,y0,x1,y1" as a box; InputError saying what is wrong.
render::Box parse_view(const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(value))
      throw InputError("render: --view " + text + ": '" + part +
                       "' is not a number (expected x0,y0,x1,y1 in metres, e.g. --view "
                       "-5,-5,20,10)");
    values.push_back(value);
    start = comma + 1;
  }
  if (values.size() != 4)
    throw InputError("render: --view " + text + ": expected 4 numbers x0,y0,x1,y1, got " +
                     std::to_string(values.size()));
  const render::Box box{values[0], values[1], values[2], values[3]};
  if (!(box.x_max > box.x_min && box.y_max > box.y_min))
    throw InputError("render: --view " + text + ": needs x1 > x0 and y1 > y0");
  return box;
}

void render_command(const RenderCommandOptions& options) {
  check_motion_options(options.motion);
  // The still's name decides its format: refuse any other before reading the run.
  if (!options.output.empty()) render::image_format_of(options.output);
  const std::optional<render::Box> view =
      options.view.empty() ? std::nullopt : std::optional<render::Box>(parse_view(options.view));
  const fs::path dir(options.run_dir);
  if (!fs::is_directory(dir))
    throw InputError(options.run_dir +
                     ": no such run folder (expected the output folder of "
                     "`swarmbox run`, with trajectory.csv or trajectory.h5 and scenario.yaml)");
  // trajectory.h5 (record.format: hdf5) when there is one, else trajectory.csv.
  const fs::path h5 = dir / trajectory_file_name(RecordFormat::hdf5);
  const fs::path trajectory =
      fs::is_regular_file(h5) ? h5 : dir / trajectory_file_name(RecordFormat::csv);
  for (const fs::path& file : {trajectory, dir / "scenario.yaml"})
    if (!fs::is_regular_file(file))
      throw InputError(file.string() + ": missing; is " + options.run_dir +
                       " the output folder of `swarmbox run`?");
  const Scenario scenario = load_scenario_file((dir / "scenario.yaml").string());
  Recording recording = read_recording(trajectory.string());
  const std::vector<int> expected_ids = scenario.record.robots;
  if (recording.robot_ids != expected_ids ||
      (expected_ids.empty() && recording.robot_count != scenario.robot_count()))
    throw InputError(trajectory.string() + ": has " + std::to_string(recording.robot_count) +
                     " robots but scenario.yaml records " +
                     std::to_string(expected_ids.empty() ? scenario.robot_count()
                                                         : static_cast<int>(expected_ids.size())));
  // Recomputed from the poses, so that either file form draws the same; a subset's is the one
  // the run computed over all robots (trajectory.h5 has it).
  if (recording.robot_ids.empty() || recording.formation_error.size() != recording.time.size())
    recording.formation_error = formation_error_series(scenario, recording);
  Metrics metrics;
  const ConvergenceCriteria criteria = convergence_criteria(scenario);
  metrics.tolerance = criteria.tolerance;
  metrics.heading_tolerance = criteria.heading_tolerance;
  metrics.speed_tolerance = criteria.speed_tolerance;
  metrics.convergence_time = convergence_time(scenario, recording, criteria);

  check_overlay_times(options.edges_at, recording);

  render::RenderOptions render_options;
  render_options.width = options.width;
  render_options.height = options.height;
  render_options.plots = options.plots;
  render_options.view = view;
  render_options.crop_to_content = !options.no_crop;
  render_options.density_threshold = options.density_above;
  const render::RenderScene scene = render_scene_of(scenario, metrics);
  if (options.motion.any()) {
    write_motion_outputs(options.motion, scenario, recording, scene);
    // A video or a page alone is asked for: the PNG only with -o or --plots.
    if (options.output.empty() && !options.plots) return;
  }
  const std::string out =
      options.output.empty() ? (dir / "trajectory.png").string() : options.output;
  render::RenderScene still = scene;
  add_graph_overlays(still, scenario, recording, options.edges_at, render_options);
  // One progress bar over the figures: the trajectory map, then the two time series.
  ProgressBar bar("figures", options.quiet);
  const double share = options.plots ? 1.0 / 3.0 : 1.0;
  if (bar.enabled())
    render_options.progress = [&bar, share](double f) { bar.update(share * f, "trajectory"); };
  render::render_trajectory_png(recording, still, render_options, out);
  if (!options.plots) bar.finish();
  if (!options.quiet && !options.plots) std::printf("wrote %s\n", out.c_str());
  if (options.plots) {
    const std::string folder = fs::path(out).parent_path().empty()
                                   ? std::string(".")
                                   : fs::path(out).parent_path().string();
    if (bar.enabled())
      render_options.progress = [&bar, share](double f) {
        bar.update(share + (1.0 - share) * f, "time series");
      };
    const render::TimeSeriesFiles files =
        render::render_time_series_pngs(recording, scene, render_options, folder);
    bar.finish();
    if (!options.quiet) std::printf("wrote %s\n", out.c_str());
    if (!options.quiet)
      for (const std::string& path : files.written) std::printf("wrote %s\n", path.c_str());
    for (const std::string& why : files.skipped) std::fprintf(stderr, "note: %s\n", why.c_str());
  }
}

}  // namespace

void setup_render(CLI::App& app) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* render = app.add_subcommand(
      "render",
      "Redraw a finished run's trajectory.png (and with --plots the time series) from "
      "its folder, e.g. after changing the image size; --video and --html show it in motion.");
  render->add_option("RUN_DIR", options->run_dir, "Output folder of `swarmbox run`")->required();
  render
      ->add_option("-o,--output", options->output,
                   "Image to write, its format by its name: .png or .jpg/.jpeg (default: "
                   "RUN_DIR/trajectory.png)")
      ->type_name("FILE");
  render
      ->add_option("--view", options->view,
                   "Show exactly this part of the world, m: x0,y0,x1,y1 (default: the content, "
                   "cropped)")
      ->type_name("X0,Y0,X1,Y1");
  render
      ->add_option("--edges-at", options->edges_at,
                   "Also draw the graph's edges at these times, s (comma-separated); the edges "
                   "at the end are always drawn")
      ->delimiter(',')
      ->type_name("T,...");
  render
      ->add_option("--density-above", options->density_above,
                   "Above this many robots the map is a density view and the headings plot "
                   "shows the median and percentile bands")
      ->check(CLI::Range(0, 100'000'000))
      ->type_name("N")
      ->capture_default_str();
  render->add_flag("--no-crop", options->no_crop,
                   "Keep the exact --width x --height instead of cropping the map to its content");
  render->add_option("--width", options->width, "Image width, px (video: MP4 1280, GIF 800)")
      ->check(CLI::Range(64, 16384))
      ->capture_default_str();
  render->add_option("--height", options->height, "Image height, px (video: MP4 720, GIF 450)")
      ->check(CLI::Range(64, 16384))
      ->capture_default_str();
  render->add_flag("--plots", options->plots,
                   "Also write formation_error.png and headings.png next to the output");
  render->add_flag("-q,--quiet", options->quiet, "No progress bar and no \"wrote\" lines");
  add_motion_options(*render, options->motion);
  render->callback([options, render] {
    // The video's own default size unless --width/--height are given.
    options->motion.width = render->get_option("--width")->count() > 0 ? options->width : 0;
    options->motion.height = render->get_option("--height")->count() > 0 ? options->height : 0;
    options->motion.quiet = options->quiet;
    render_command(*options);
  });
}

}  // namespace swarmbox::app
