#include "render/motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/base/errors.hpp"

namespace swarmbox::render {

double default_speed(const Recording& recording, double max_seconds) {
  if (recording.time.size() < 2) return 1.0;
  const double duration = recording.time.back() - recording.time.front();
  return std::max(1.0, duration / max_seconds);
}

FramePlan plan_frames(const Recording& recording, double fps, double speed) {
  if (!(fps > 0.0 && fps <= 120.0))
    throw InputError("render: --fps must be in (0, 120], got " + std::to_string(fps));
  if (recording.time.empty()) throw InputError("render: the recording has no samples");
  FramePlan plan;
  plan.fps = fps;
  plan.speed = speed > 0.0 ? speed : default_speed(recording);
  const double t0 = recording.time.front(), t1 = recording.time.back();
  const double step = plan.speed / fps;  // run seconds per frame
  const auto frames = static_cast<long>(std::floor((t1 - t0) / step + 1e-9)) + 1;
  plan.samples.reserve(static_cast<std::size_t>(frames) + 1);
  for (long k = 0; k < frames; ++k) {
    const double t = t0 + static_cast<double>(k) * step;
    // The latest sample at or before t (a little slack for the rounding of recorded times).
    const auto after = std::upper_bound(recording.time.begin(), recording.time.end(), t + 1e-9);
    plan.samples.push_back(static_cast<int>(
        std::max<std::ptrdiff_t>(0, std::distance(recording.time.begin(), after) - 1)));
  }
  if (plan.samples.back() != recording.sample_count() - 1)
    plan.samples.push_back(recording.sample_count() - 1);
  return plan;
}

std::vector<GraphEdge> undirected_edges(const std::vector<std::vector<int>>& neighbours) {
  std::vector<GraphEdge> edges;
  for (std::size_t i = 0; i < neighbours.size(); ++i)
    for (int j : neighbours[i])
      if (j != static_cast<int>(i))
        edges.push_back({std::min(static_cast<int>(i), j), std::max(static_cast<int>(i), j)});
  std::sort(edges.begin(), edges.end(), [](const GraphEdge& p, const GraphEdge& q) {
    return p.a != q.a ? p.a < q.a : p.b < q.b;
  });
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace swarmbox::render
