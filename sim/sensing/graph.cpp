#include "sim/sensing/graph.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <utility>

#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox {

namespace {
constexpr int kMaxNearest = 64;
/// Fewer k-nearest rows than this per thread are searched on the calling thread alone.
constexpr std::size_t kMinRowsPerThread = 512;
/// Rows of at most this many neighbours are picked from the candidate lists without branches.
constexpr int kMaxBranchless = 8;
/// Room a robot has for what a rebuild gathers (three candidate lists' worth).
constexpr std::size_t wide_slots_for(int k) {
  return 3 * (4 * static_cast<std::size_t>(k) + 8);
}

__extension__ typedef unsigned __int128 RankKey;

/// (distance^2, index) as one number that orders as SpatialGrid::nearest ranks: a square is a
/// non-negative double, whose bits order as its values do.
inline RankKey rank_key(double d2, int j) {
  return (static_cast<RankKey>(std::bit_cast<std::uint64_t>(d2)) << 32) |
         static_cast<std::uint32_t>(j);
}

/// The K best of `list` (count >= K distinct robots) by rank_key, into row, without a branch
/// on the data: each candidate goes through a fixed merge into the sorted best K (slot s
/// becomes the middle of best[s - 1], the candidate and best[s]).
template <int K>
void select_nearest(const Eigen::Vector2d* positions, const Eigen::Vector2d& p, const int* list,
                    int count, int* row) {
  RankKey best[K];
  for (int s = 0; s < K; ++s) best[s] = ~RankKey{0};
  for (int c = 0; c < count; ++c) {
    const int j = list[c];
    const RankKey key = rank_key((positions[j] - p).squaredNorm(), j);
    for (int s = K - 1; s > 0; --s) {
      const RankKey low = std::min(key, best[s]);
      best[s] = std::max(best[s - 1], low);
    }
    best[0] = std::min(key, best[0]);
  }
  for (int s = 0; s < K; ++s) row[s] = static_cast<int>(static_cast<std::uint32_t>(best[s]));
}

using SelectNearest = void (*)(const Eigen::Vector2d*, const Eigen::Vector2d&, const int*, int,
                               int*);

template <int... K>
constexpr SelectNearest select_for(int k, std::integer_sequence<int, K...>) {
  SelectNearest chosen = nullptr;
  ((k == K + 1 ? (chosen = &select_nearest<K + 1>, 0) : 0), ...);
  return chosen;
}
}  // namespace

CommunicationGraph::CommunicationGraph(const Scenario& scenario)
    : kind_(scenario.graph.kind),
      robot_count_(scenario.robot_count()),
      k_(scenario.graph.k),
      disk_radius_(scenario.graph.radius),
      default_c_(scenario.controller.c),
      default_spacing_(std::sqrt(scenario.controller.c)) {
  const int n = robot_count_;
  offsets_.assign(n + 1, 0);
  switch (kind_) {
    case GraphKind::complete:
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j)
          if (j != i) targets_.push_back(j);
        offsets_[i + 1] = static_cast<int>(targets_.size());
      }
      edge_c_.assign(targets_.size(), default_c_);
      break;
    case GraphKind::ring:
      for (int i = 0; i < n; ++i) {
        if (n > 1) targets_.push_back((i + 1) % n);
        offsets_[i + 1] = static_cast<int>(targets_.size());
      }
      edge_c_.assign(targets_.size(), default_c_);
      break;
    case GraphKind::edges: {
      std::vector<Edge> edges = scenario.graph.edges;
      if (scenario.graph.undirected)
        for (const Edge& e : scenario.graph.edges) edges.push_back({e.j, e.i, e.spacing});
      for (const Edge& e : edges)
        if (e.i < 0 || e.i >= n || e.j < 0 || e.j >= n || e.i == e.j)
          throw InputError("graph.edges: edge [" + std::to_string(e.i) + ", " +
                           std::to_string(e.j) + "] does not join two different robots of 0.." +
                           std::to_string(n - 1));
      std::stable_sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
        return a.i < b.i || (a.i == b.i && a.j < b.j);
      });
      // A repeated edge keeps its first spacing: it is one edge, not two.
      edges.erase(
          std::unique(edges.begin(), edges.end(),
                      [](const Edge& a, const Edge& b) { return a.i == b.i && a.j == b.j; }),
          edges.end());
      for (const Edge& e : edges) {
        targets_.push_back(e.j);
        edge_c_.push_back(std::isnan(e.spacing) ? default_c_ : e.spacing * e.spacing);
        edge_spacing_.push_back(std::isnan(e.spacing) ? default_spacing_ : e.spacing);
        offsets_[e.i + 1] = static_cast<int>(targets_.size());
      }
      for (int i = 0; i < n; ++i) offsets_[i + 1] = std::max(offsets_[i + 1], offsets_[i]);
      break;
    }
    case GraphKind::k_nearest:
      if (k_ < 1 || k_ > kMaxNearest)
        throw InputError("graph.k_nearest: expected a whole number from 1 to " +
                         std::to_string(kMaxNearest) + ", got " + std::to_string(k_));
      k_ = std::min(k_, std::max(0, n - 1));
      targets_.resize(static_cast<std::size_t>(n) * k_);
      edge_c_.assign(targets_.size(), default_c_);
      for (int i = 0; i <= n; ++i) offsets_[i] = i * k_;
      scratch_.resize(kMaxNearest);
      if (k_ >= 1 && k_ <= kMaxBranchless) {  // (rebuild_candidates' gathering, made once here)
        wide_.resize(static_cast<std::size_t>(n) * wide_slots_for(k_));
        wide_count_.resize(static_cast<std::size_t>(n));
        wide_reach_.resize(static_cast<std::size_t>(n));
      }
      break;
    case GraphKind::disk:
      targets_.reserve(static_cast<std::size_t>(n) * 8);
      edge_c_.reserve(static_cast<std::size_t>(n) * 8);
      edge_spacing_.reserve(static_cast<std::size_t>(n) * 8);
      break;
  }
  if (kind_ != GraphKind::edges) edge_spacing_.assign(edge_c_.size(), default_spacing_);
  // Static rows never change; a k-nearest row has k; a disk may one day hold every other robot.
  if (kind_ == GraphKind::disk) {
    most_neighbours_ = static_cast<std::size_t>(std::max(0, n - 1));
  } else {
    for (int i = 0; i < n; ++i)
      most_neighbours_ =
          std::max(most_neighbours_, static_cast<std::size_t>(offsets_[i + 1] - offsets_[i]));
  }
  if (time_varying()) {
    std::vector<Eigen::Vector2d> positions;
    for (const Pose& p : scenario.poses) positions.emplace_back(p.x, p.y);
    update(positions);
  }
}

void CommunicationGraph::update(std::span<const Eigen::Vector2d> positions) {
  if (!time_varying()) return;
  const int n = robot_count_;
  if (kind_ == GraphKind::k_nearest) {
    // Robots move little in a step, so the grid is searched only every few steps: each robot
    // then lists every robot within its k-th distance + 4 skin, and while no robot has moved
    // more than `skin` since, its k nearest (ties included) are all in its list -- the list's
    // k-th best is at most 2 skin farther than at the rebuild, and a robot that near now was at
    // most 2 skin farther then. So each row is the one a search from scratch gives.
    bool reuse = candidates_ready_;
    if (reuse) {
      const double limit2 = skin_ * skin_;
      for (int i = 0; i < n && reuse; ++i)
        reuse = (positions[i] - anchor_[static_cast<std::size_t>(i)]).squaredNorm() <= limit2;
    }
    if (!reuse) {
      rebuild_candidates(positions);
      return;
    }
    if (any_overflow_) grid_.build(positions);
    const SelectNearest select = select_for(k_, std::make_integer_sequence<int, kMaxBranchless>{});
    const auto rows = [&](std::size_t /*block*/, std::size_t first, std::size_t last) {
      int hint[kMaxNearest];
      double best_d2[kMaxNearest];
      for (int i = static_cast<int>(first); i < static_cast<int>(last); ++i) {
        int* row = targets_.data() + offsets_[i];
        const int count = candidate_count_[static_cast<std::size_t>(i)];
        if (count < 0) {
          std::copy(row, row + k_, hint);
          grid_.nearest(i, k_, {row, static_cast<std::size_t>(k_)},
                        {hint, static_cast<std::size_t>(k_)});
          continue;
        }
        // The k best of the list by (distance^2, index), as SpatialGrid::nearest ranks them.
        const Eigen::Vector2d& p = positions[i];
        const int* list = candidates_.data() + static_cast<std::size_t>(i) * slots_;
        if (select && count >= k_) {
          select(positions.data(), p, list, count, row);
          continue;
        }
        int found = 0;
        for (int c = 0; c < count; ++c) {
          const int j = list[c];
          const double d2 = (positions[j] - p).squaredNorm();
          if (found == k_ && (d2 > best_d2[k_ - 1] || (d2 == best_d2[k_ - 1] && j > row[k_ - 1])))
            continue;
          int slot = found < k_ ? found++ : k_ - 1;
          while (slot > 0 &&
                 (best_d2[slot - 1] > d2 || (best_d2[slot - 1] == d2 && row[slot - 1] > j))) {
            best_d2[slot] = best_d2[slot - 1];
            row[slot] = row[slot - 1];
            --slot;
          }
          best_d2[slot] = d2;
          row[slot] = j;
        }
      }
    };
    for_blocks(pool_, static_cast<std::size_t>(n), kMinRowsPerThread, rows);
    return;
  }
  grid_.build(positions);
  targets_.clear();
  offsets_[0] = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t row_start = targets_.size();
    grid_.for_each_within(i, disk_radius_, [&](int j) { targets_.push_back(j); });
    std::sort(targets_.begin() + static_cast<std::ptrdiff_t>(row_start), targets_.end());
    offsets_[i + 1] = static_cast<int>(targets_.size());
  }
  edge_c_.assign(targets_.size(), default_c_);
  edge_spacing_.assign(targets_.size(), default_spacing_);
}

void CommunicationGraph::rebuild_candidates(std::span<const Eigen::Vector2d> positions) {
  const int n = robot_count_;
  grid_.build(positions);
  // 1. The rows. With the rows of the last update and small k, each robot gathers every robot
  // within its old row's farthest + 4 old skins (a superset of its k nearest, ties included,
  // and most often of its new candidate list) and picks its row from those; otherwise the
  // grid's search, bounded by the old row (SpatialGrid::nearest with a hint gives the same rows
  // as a search from scratch).
  const bool hinted = rows_filled_;
  const SelectNearest select =
      hinted && candidates_ready_
          ? select_for(k_, std::make_integer_sequence<int, kMaxBranchless>{})
          : nullptr;
  const double old_skin = skin_;
  const std::size_t wide_slots = wide_slots_for(k_);
  if (select) {
    wide_.resize(static_cast<std::size_t>(n) * wide_slots);
    wide_count_.resize(static_cast<std::size_t>(n));
    wide_reach_.resize(static_cast<std::size_t>(n));
  }
  kth_distance_.resize(static_cast<std::size_t>(n));
  const auto rows = [&](std::size_t /*block*/, std::size_t first, std::size_t last) {
    int hint[kMaxNearest];
    for (int i = static_cast<int>(first); i < static_cast<int>(last); ++i) {
      int* row = targets_.data() + offsets_[i];
      const std::span<int> out(row, static_cast<std::size_t>(k_));
      const Eigen::Vector2d& p = positions[i];
      bool done = false;
      if (select) {
        const auto at = static_cast<std::size_t>(i);
        double farthest2 = 0.0;
        for (int r = 0; r < k_; ++r)
          farthest2 = std::max(farthest2, (positions[row[r]] - p).squaredNorm());
        const double reach = (std::sqrt(farthest2) + 4.0 * old_skin) * (1.0 + 1e-9) + 1e-12;
        int* list = wide_.data() + at * wide_slots;
        std::size_t count = 0;
        grid_.for_each_within(i, reach, [&](int j) {
          if (count < wide_slots) list[count] = j;
          ++count;
        });
        const bool fits = count <= wide_slots && count >= static_cast<std::size_t>(k_);
        wide_count_[at] = fits ? static_cast<int>(count) : -1;
        wide_reach_[at] = reach;
        if (fits) {
          select(positions.data(), p, list, static_cast<int>(count), row);
          done = true;
        }
      }
      if (!done) {
        if (hinted) {
          std::copy(row, row + k_, hint);
          grid_.nearest(i, k_, out, {hint, static_cast<std::size_t>(k_)});
        } else {
          grid_.nearest(i, k_, out);
        }
      }
      kth_distance_[static_cast<std::size_t>(i)] =
          k_ > 0 ? (positions[row[k_ - 1]] - p).norm() : 0.0;
    }
  };
  for_blocks(pool_, static_cast<std::size_t>(n), kMinRowsPerThread, rows);
  rows_filled_ = true;
  // 2. The candidate lists: the skin a tenth of the mean k-th distance (summed in robot order),
  // room for 4 k + 8 robots a list.
  double sum = 0.0;
  for (const double d : kth_distance_) sum += d;
  skin_ = n > 0 ? 0.1 * sum / n : 0.0;
  candidates_ready_ = k_ > 0 && skin_ > 0.0 && std::isfinite(skin_);
  if (!candidates_ready_) return;
  slots_ = 4 * static_cast<std::size_t>(k_) + 8;
  candidates_.resize(static_cast<std::size_t>(n) * slots_);
  candidate_count_.resize(static_cast<std::size_t>(n));
  anchor_.assign(positions.begin(), positions.end());
  const auto lists = [&](std::size_t /*block*/, std::size_t first, std::size_t last) {
    for (int i = static_cast<int>(first); i < static_cast<int>(last); ++i) {
      const auto at = static_cast<std::size_t>(i);
      // (slack: rounding in the distance tests can drop no robot the bound keeps)
      const double reach = (kth_distance_[at] + 4.0 * skin_) * (1.0 + 1e-9) + 1e-12;
      int* list = candidates_.data() + at * slots_;
      std::size_t count = 0;
      const auto keep = [&](int j) {
        if (count < slots_) list[count] = j;
        ++count;
      };
      if (select && wide_count_[at] >= 0 && reach <= wide_reach_[at]) {
        // The robots the gathering found within this reach, in its order: those the grid's
        // for_each_within(i, reach) visits (the same distance test), so the same list.
        const Eigen::Vector2d& p = positions[i];
        const double reach2 = reach * reach;
        const int* wide = wide_.data() + at * wide_slots;
        for (int c = 0; c < wide_count_[at]; ++c)
          if ((positions[wide[c]] - p).squaredNorm() <= reach2) keep(wide[c]);
      } else {
        grid_.for_each_within(i, reach, keep);
      }
      candidate_count_[at] = count <= slots_ ? static_cast<int>(count) : -1;
    }
  };
  for_blocks(pool_, static_cast<std::size_t>(n), kMinRowsPerThread, lists);
  any_overflow_ = std::any_of(candidate_count_.begin(), candidate_count_.end(),
                              [](int count) { return count < 0; });
}

namespace {

std::vector<bool> reachable(const std::vector<std::vector<int>>& adjacency, int start) {
  std::vector<bool> seen(adjacency.size(), false);
  std::vector<int> stack{start};
  seen[start] = true;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int w : adjacency[v])
      if (!seen[w]) {
        seen[w] = true;
        stack.push_back(w);
      }
  }
  return seen;
}

bool all_of(const std::vector<bool>& v) {
  return std::all_of(v.begin(), v.end(), [](bool b) { return b; });
}

}  // namespace

GraphReport analyse_graph(const Scenario& scenario) {
  const CommunicationGraph graph(scenario);
  const int n = graph.robot_count();
  GraphReport report;
  report.time_varying = graph.time_varying();
  report.edges = graph.edge_count();
  std::vector<int> in_degree(n, 0);
  // Information flows from j to i along (i hears j): direction j -> i.
  std::vector<std::vector<int>> flow(n), reverse(n), both(n);
  for (int i = 0; i < n; ++i)
    for (int j : graph.neighbours(i)) {
      ++in_degree[j];
      flow[j].push_back(i);
      reverse[i].push_back(j);
      both[i].push_back(j);
      both[j].push_back(i);
    }
  report.balanced = true;
  for (int i = 0; i < n; ++i)
    if (static_cast<int>(graph.neighbours(i).size()) != in_degree[i]) report.balanced = false;
  if (n <= 1) {
    report.strongly_connected = report.weakly_connected = true;
  } else {
    report.strongly_connected = all_of(reachable(flow, 0)) && all_of(reachable(reverse, 0));
    report.weakly_connected = all_of(reachable(both, 0));
  }
  return report;
}

namespace {

/// Per-edge spacings no formation in the plane can hold: two spacings for one pair, or three
/// robots whose spacings break the triangle inequality (d_ij > d_ik + d_kj). Reports the first
/// few.
std::vector<std::string> spacing_warnings(const Scenario& scenario) {
  std::vector<std::string> warnings;
  const double default_spacing = std::sqrt(scenario.controller.c);
  std::map<std::pair<int, int>, double> spacing;  // (low, high) robot -> distance
  std::map<int, std::set<int>> neighbours;
  for (const Edge& edge : scenario.graph.edges) {
    if (edge.i == edge.j) continue;
    const double d = std::isnan(edge.spacing) ? default_spacing : edge.spacing;
    const std::pair<int, int> pair{std::min(edge.i, edge.j), std::max(edge.i, edge.j)};
    const auto [it, fresh] = spacing.emplace(pair, d);
    if (!fresh && std::abs(it->second - d) > 1e-9 * std::max(1.0, d) && warnings.size() < 5)
      warnings.push_back("graph.edges: robots " + std::to_string(pair.first) + " and " +
                         std::to_string(pair.second) + " are given two spacings, " +
                         number_text(it->second) + " m and " + number_text(d) +
                         " m: no formation holds both");
    neighbours[pair.first].insert(pair.second);
    neighbours[pair.second].insert(pair.first);
  }
  auto distance = [&](int a, int b) { return spacing.at({std::min(a, b), std::max(a, b)}); };
  for (const auto& [pair, d_ab] : spacing) {
    const auto [a, b] = pair;
    for (const int k : neighbours[a]) {
      if (k <= b || !neighbours[b].count(k) || warnings.size() >= 5) continue;
      const double sides[3] = {d_ab, distance(a, k), distance(b, k)};
      const double longest = std::max({sides[0], sides[1], sides[2]});
      const double others = sides[0] + sides[1] + sides[2] - longest;
      if (longest > others * (1.0 + 1e-9))
        warnings.push_back("graph.edges: the spacings of robots " + std::to_string(a) + ", " +
                           std::to_string(b) + " and " + std::to_string(k) + " (" +
                           number_text(sides[0]) + ", " + number_text(sides[1]) + " and " +
                           number_text(sides[2]) +
                           " m) break the triangle inequality: no formation in the plane holds "
                           "them, so the robots will settle in a compromise shape");
    }
  }
  return warnings;
}

}  // namespace

std::vector<std::string> feasibility_warnings(const Scenario& scenario, const GraphReport& report) {
  std::vector<std::string> warnings;
  const int n = scenario.robot_count();
  const std::string when = report.time_varying ? " at the initial poses" : "";
  if (!report.balanced)
    warnings.push_back("graph is not balanced" + when +
                       " (in-degree != out-degree somewhere): Assumption 1 of the paper does not "
                       "hold, so its stability proof does not apply");
  if (!report.strongly_connected)
    warnings.push_back("graph is not strongly connected" + when +
                       ": some robots cannot hear (even indirectly) others, so the group need not "
                       "agree on one formation");
  if (report.time_varying)
    warnings.push_back("graph." + std::string(to_string(scenario.graph.kind)) +
                       " is time-varying; the paper's analysis assumes a static graph");
  // A law that holds one spacing on every edge it senses (its row's uses_spacing; with nearest
  // sensing it senses no graph edges).
  const LawDefinition& law = scenario.controller.law();
  const bool one_spacing = law.uses_spacing && scenario.controller.sensing == Sensing::graph;
  if (one_spacing && scenario.graph.kind == GraphKind::complete && n > 3)
    warnings.push_back("a complete graph of " + std::to_string(n) +
                       " robots cannot hold one spacing sqrt(c) on every edge in the plane (at "
                       "most 3 robots can be pairwise equidistant): law " +
                       law.name +
                       " will settle in a frustrated shape; use a ring or explicit edges "
                       "(docs/reproduction.md #4)");
  // Noise that cannot act (docs/noise.md).
  if (scenario.sensor.noise_std > 0.0 && !scenario.avoidance.enabled)
    warnings.push_back(
        "sensor.noise_std perturbs only the obstacle ray scan, which is cast only with "
        "avoidance.enabled: here it changes nothing (noise.range_std and noise.bearing_std "
        "perturb what robots measure of their neighbours)");
  const bool hears_nobody =
      n < 2 || (scenario.controller.sensing == Sensing::graph && report.edges == 0);
  if (hears_nobody && (scenario.comm.any() || scenario.noise.neighbours()))
    warnings.push_back(std::string(scenario.comm.any() ? "comm" : "noise.range_std/bearing_std") +
                       " settings act on neighbour information, but no robot hears another" + when +
                       ": they change nothing here");
  if (scenario.noise.heading_std > 0.0 && law.frame == ObservationFrame::local)
    warnings.push_back("noise.heading_std perturbs a robot's own heading, which law " + law.name +
                       " (local frame) does not observe: it changes nothing here");
  if (one_spacing && scenario.graph.kind == GraphKind::edges)
    for (std::string& warning : spacing_warnings(scenario)) warnings.push_back(std::move(warning));
  return warnings;
}

}  // namespace swarmbox
