// app/sweep_figures: SweepSummary -> the renderer's heatmap / line data, cell by cell.
#include "app/sweep_figures.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "sim/sweep/sweep_results.hpp"

namespace swarmbox::app {
namespace {

/// formation_error = c + u_d + seed index / 10; convergence_time null where c = 8, u_d = 0.75;
/// every run with c = 4, u_d = 0.5 failed.
std::vector<ResultRow> rows_of(const SweepPlan& plan) {
  std::vector<ResultRow> rows;
  for (const PlannedRun& run : plan.runs) {
    const double c = std::stod(run.values[0]);
    const double u_d = run.values.size() > 1 ? std::stod(run.values[1]) : 0.0;
    if (c == 4 && u_d == 0.5) {
      rows.push_back(error_row(run, "controller: bad", 0.0));
      continue;
    }
    Metrics metrics;
    metrics.formation_error = c + u_d + run.seed_index / 10.0;
    if (!(c == 8 && u_d == 0.75)) metrics.convergence_time = 10.0;
    rows.push_back(ok_row(run, metrics, 0.0));
  }
  return rows;
}

SweepPlan plan_of(const std::vector<std::string>& params, int seeds) {
  SweepRequest request;
  request.scenario = "paper/fig3";
  request.sets = {{"physics", "kinematic"}};
  for (const auto& param : params) request.params.push_back(parse_param(param));
  request.seeds = seeds;
  return make_sweep_plan(request);
}

TEST(SweepFigures, HeatmapPutsTheFirstKeyAlongXAndAveragesOverSeeds) {
  const SweepPlan plan = plan_of({"controller.c=4,8", "controller.u_d=0.25:0.75:0.25"}, 2);
  const SweepSummary summary = summarize_sweep(plan, rows_of(plan));
  const auto data = sweep_heatmap(plan, summary, *metric_index("formation_error"), "t");
  EXPECT_EQ(data.x_label, "controller.c");
  EXPECT_EQ(data.y_label, "controller.u_d");
  EXPECT_EQ(data.value_label, "formation_error [m]");
  EXPECT_EQ(data.xs, (std::vector<double>{4, 8}));
  EXPECT_EQ(data.ys, (std::vector<double>{0.25, 0.5, 0.75}));
  ASSERT_EQ(data.values.size(), 6u);
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& value = data.values[j * 2 + i];
      if (i == 0 && j == 1) {
        EXPECT_FALSE(value) << "c = 4, u_d = 0.5 failed";
        continue;
      }
      ASSERT_TRUE(value) << i << "," << j;
      EXPECT_DOUBLE_EQ(*value, data.xs[i] + data.ys[j] + 0.05);  // mean of +0 and +0.1
    }
  EXPECT_EQ(data.missing_label, "no value (runs failed)");
  const auto times = sweep_heatmap(plan, summary, *metric_index("convergence_time"), "t");
  EXPECT_FALSE(times.values[2 * 2 + 1]);  // c = 8, u_d = 0.75 never converged
  EXPECT_EQ(times.missing_label, "no value (runs failed, never converged)");
}

TEST(SweepFigures, LinePlotHasTheMeanAndTheSpreadOverSeeds) {
  const SweepPlan plan = plan_of({"controller.c=2,4,8"}, 3);
  const SweepSummary summary = summarize_sweep(plan, rows_of(plan));
  const auto data = sweep_line_plot(plan, summary, *metric_index("formation_error"), "t");
  ASSERT_EQ(data.points.size(), 3u);
  EXPECT_EQ(data.points[1].x, 4.0);
  EXPECT_DOUBLE_EQ(*data.points[1].mean, 4.1);
  EXPECT_DOUBLE_EQ(*data.points[1].min, 4.0);
  EXPECT_DOUBLE_EQ(*data.points[1].max, 4.2);
  EXPECT_EQ(data.mean_label, "mean over 3 seeds");
  EXPECT_EQ(data.y_label, "formation_error [m]");
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(SweepFigures, APreparedPlotterWritesTheSamePlotsAsAFreshOne) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("swarmbox-sweep-plotter-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::vector<std::string> metrics{"formation_error", "convergence_time"};
  for (const auto& params :
       {std::vector<std::string>{"controller.c=4,8", "controller.u_d=0.25:0.75:0.25"},
        std::vector<std::string>{"controller.c=4,8"}}) {
    const SweepPlan plan = plan_of(params, 2);
    const SweepSummary summary = summarize_sweep(plan, rows_of(plan));
    std::filesystem::create_directories(dir / "fresh");
    std::filesystem::create_directories(dir / "prepared");
    const auto fresh = write_sweep_plots((dir / "fresh").string(), plan, summary, metrics);
    SweepPlotter plotter;
    plotter.prepare(plan, metrics);  // the context made before the values exist
    const auto prepared = plotter.write((dir / "prepared").string(), plan, summary, metrics, 2);
    ASSERT_EQ(fresh.written.size(), 2u);
    ASSERT_EQ(prepared.written.size(), 2u);
    for (const auto& metric : metrics) {
      const std::string name = "plot_" + metric + ".png";
      const std::string bytes = file_bytes(dir / "fresh" / name);
      EXPECT_GT(bytes.size(), 1000u) << name;
      EXPECT_EQ(bytes, file_bytes(dir / "prepared" / name)) << name << ", " << params.size();
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(SweepFigures, APlotThatCannotBeWrittenIsAnErrorAtAnyThreadCount) {
  // The PNGs are compressed and written on threads of their own at threads > 1: their errors
  // must still reach the caller.
  const auto missing = std::filesystem::temp_directory_path() /
                       ("swarmbox-sweep-plotter-missing-" + std::to_string(::getpid())) / "no";
  const std::vector<std::string> metrics{"formation_error", "convergence_time"};
  const SweepPlan plan = plan_of({"controller.c=4,8"}, 2);
  const SweepSummary summary = summarize_sweep(plan, rows_of(plan));
  for (const int threads : {1, 2, 3}) {
    SweepPlotter plotter;
    EXPECT_THROW(plotter.write(missing.string(), plan, summary, metrics, threads), std::exception)
        << threads << " threads";
  }
  EXPECT_FALSE(std::filesystem::exists(missing));
}

TEST(SweepFigures, TitleNamesTheScenarioTheSharedSetsAndTheSeeds) {
  EXPECT_EQ(sweep_plot_title(plan_of({"controller.c=4,8"}, 2), "formation_error"),
            "paper/fig3 (physics=kinematic) \xE2\x80\x94 formation_error, mean over 2 seeds");
  EXPECT_EQ(sweep_plot_title(plan_of({"controller.c=4,8"}, 1), "convergence_time"),
            "paper/fig3 (physics=kinematic) \xE2\x80\x94 convergence_time (1 seed)");
}

}  // namespace
}  // namespace swarmbox::app
