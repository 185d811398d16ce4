// swarmbox render: redraw a finished run from its folder (trajectory.csv + scenario.yaml).
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/commands.hpp"
#include "app/figures.hpp"
#include "app/motion_outputs.hpp"
#include "render/render.hpp"
#include "sim/base/errors.hpp"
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
  MotionOutputOptions motion;  ///< --video, --html and their options
};

namespace {

void render_command(const RenderCommandOptions& options) {
  check_motion_options(options.motion);
  const fs::path dir(options.run_dir);
  if (!fs::is_directory(dir))
    throw InputError(options.run_dir +
                     ": no such run folder (expected the output folder of "
                     "`swarmbox run`, with trajectory.csv and scenario.yaml)");
  for (const char* file : {"trajectory.csv", "scenario.yaml"})
    if (!fs::is_regular_file(dir / file))
      throw InputError((dir / file).string() + ": missing; is " + options.run_dir +
                       " the output folder of `swarmbox run`?");
  const Scenario scenario = load_scenario_file((dir / "scenario.yaml").string());
  Recording recording = read_trajectory_csv((dir / "trajectory.csv").string());
  if (recording.robot_count != scenario.robot_count())
    throw InputError((dir / "trajectory.csv").string() + ": has " +
                     std::to_string(recording.robot_count) + " robots but scenario.yaml has " +
                     std::to_string(scenario.robot_count()));
  recording.formation_error = formation_error_series(scenario, recording);
  Metrics metrics;
  const ConvergenceCriteria criteria = convergence_criteria(scenario);
  metrics.tolerance = criteria.tolerance;
  metrics.heading_tolerance = criteria.heading_tolerance;
  metrics.speed_tolerance = criteria.speed_tolerance;
  metrics.convergence_time = convergence_time(scenario, recording, criteria);

  render::RenderOptions render_options;
  render_options.width = options.width;
  render_options.height = options.height;
  render_options.plots = options.plots;
  const render::RenderScene scene = render_scene_of(scenario, metrics);
  if (options.motion.any()) {
    write_motion_outputs(options.motion, scenario, recording, scene);
    // A video or a page alone is asked for: the PNG only with -o or --plots.
    if (options.output.empty() && !options.plots) return;
  }
  const std::string out =
      options.output.empty() ? (dir / "trajectory.png").string() : options.output;
  render::render_trajectory_png(recording, scene, render_options, out);
  if (!options.quiet) std::printf("wrote %s\n", out.c_str());
  if (options.plots) {
    const std::string folder = fs::path(out).parent_path().empty()
                                   ? std::string(".")
                                   : fs::path(out).parent_path().string();
    const render::TimeSeriesFiles files =
        render::render_time_series_pngs(recording, scene, render_options, folder);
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
                   "PNG file to write (default: RUN_DIR/trajectory.png)")
      ->type_name("FILE");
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
