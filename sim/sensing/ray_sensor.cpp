// The sensor casts its own rays against sim/geometry's convex pieces instead of calling
// b2World::RayCast: a uniform grid of the static obstacle pieces, built once, tells which pieces
// lie within range of a robot; a robot with none (and no robot nearby when detect_robots) casts
// nothing. test_ray_sensor checks every hit against Box2D's own RayCast.
#include "sim/sensing/ray_sensor.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "sim/base/random.hpp"
#include "sim/base/worker_pool.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/scenario/scenario_geometry.hpp"

namespace swarmbox {

namespace {

using Eigen::Vector2d;

/// Fewer robots than this per thread are scanned on the calling thread alone.
constexpr std::size_t kMinRobotsPerThread = 256;

/// What a beam's nearest entry is (Scratch::hit; 0 = nothing yet).
constexpr std::uint8_t kObstacle = 1;
constexpr std::uint8_t kRobot = 2;

double box_distance(const Aabb& box, const Vector2d& p) {
  const Vector2d outside = (box.min - p).cwiseMax(p - box.max).cwiseMax(Vector2d::Zero());
  return outside.norm();
}

}  // namespace

double ray_angle(const SensorSpec& sensor, int ray) {
  constexpr double kFullCircle = 2.0 * std::numbers::pi;
  if (sensor.fov >= kFullCircle - 1e-12) return kFullCircle * ray / sensor.rays;
  if (sensor.rays == 1) return 0.0;
  return -0.5 * sensor.fov + sensor.fov * ray / (sensor.rays - 1);
}

struct RaySensor::Impl {
  SensorSpec spec;
  std::uint64_t seed = 0;
  double robot_radius = 0.0;        ///< the largest robot radius, m
  std::vector<double> robot_radii;  ///< each robot's radius (robots.groups); empty = robot_radius
  std::vector<ConvexPiece> pieces;
  PieceGrid grid;
  /// Which pieces a robot might see, by the cell it stands in: a grid of cells about a range
  /// wide over the pieces' bounds grown by the range, each listing (in increasing order) every
  /// piece whose bounds, grown by the range and a margin, meet the cell grown by the margin. So
  /// a robot's list holds every piece whose bounds overlap its range box [p - range, p + range],
  /// in the order PieceGrid::query returns them, and the same test then keeps the same pieces;
  /// a robot off the grid sees none. One cell lookup a robot instead of the query's four cells,
  /// sort and allocation checks (most robots of a large swarm have no obstacle in range).
  /// Not built (reach_cells empty: PieceGrid::query) for a range that is not finite or when it
  /// would take too much memory.
  struct Reach {
    Vector2d origin{0.0, 0.0};
    double inverse_cell = 0.0;
    int cells_x = 0, cells_y = 0;
    std::vector<std::int32_t> start;  // CSR offsets, cells_x * cells_y + 1
    std::vector<std::int32_t> items;  // piece indices, increasing within a cell
  } reach;
  std::vector<Vector2d> directions;      ///< body-frame beam directions
  std::unique_ptr<WorkerPool> own_pool;  ///< set_thread_count's pool
  WorkerPool* pool = nullptr;            ///< the pool scans are split over (none: one thread)

  /// One thread's scratch space, kept from scan to scan (no allocation once warm).
  struct Scratch {
    std::vector<int> candidates;
    std::vector<const ConvexPiece*> shapes;  // obstacle pieces within range
    std::vector<Vector2d> others;            // other robots' centres within range
    std::vector<double> other_radii;         // and their radii
    std::vector<std::int32_t> other_ids;     // and their ids
    std::vector<std::int32_t> hit_id;        // per beam: the robot its nearest entry is, or -1
    std::vector<Vector2d> world_directions;  // beams of the current robot
    std::vector<double> nearest;             // per beam: nearest entry so far, m
    std::vector<std::uint8_t> hit;           // per beam: something was hit
  };
  std::vector<Scratch> scratch{1};

  // Robots as sensed shapes (detect_robots): their centres, indexed again every scan.
  std::vector<Vector2d> robot_centres;
  SpatialGrid robot_grid;

  void index_robots(std::span<const RobotState> robots) {
    robot_centres.resize(robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) robot_centres[i] = {robots[i].x, robots[i].y};
    robot_grid.build(robot_centres);
  }

  /// Calls visit(k) for every beam k (world direction beams[k], unit) that could meet a circle
  /// of radius `bound` around `center`, seen from p (a few beams more at the sector's edges is
  /// fine: each is then tried exactly). A beam meets the circle only if its angle to the centre
  /// is at most asin(bound / distance), i.e. beam . (center - p) >= sqrt(distance^2 - bound^2):
  /// one dot product a beam instead of atan2, asin and remainder for the sector's edges. The
  /// slack (1e-7 rad of angle, as the angular sector had) keeps every beam it kept.
  template <typename Visit>
  static void for_each_beam_near(std::span<const Vector2d> beams, const Vector2d& p,
                                 const Vector2d& center, double bound, Visit&& visit) {
    const Vector2d to_center = center - p;
    const double distance2 = to_center.squaredNorm();
    const std::size_t rays = beams.size();
    const double distance = std::sqrt(distance2);
    if (distance <= bound * (1.0 + 1e-9) || rays == 1) {
      for (std::size_t k = 0; k < rays; ++k) visit(k);
      return;
    }
    constexpr double kMargin = 1e-7;  // rad: beams on the sector edge are always tried
    const double least = std::sqrt(std::max(0.0, distance2 - bound * bound)) - kMargin * distance;
    for (std::size_t k = 0; k < rays; ++k)
      if (beams[k].dot(to_center) >= least) visit(k);
  }

  /// Builds `reach` (see there) for these pieces and range.
  void build_reach() {
    const double range = spec.range;
    if (pieces.empty() || !std::isfinite(range) || range < 0.0) return;
    Aabb all = pieces[0].bounds;
    for (const ConvexPiece& piece : pieces) {
      all.min = all.min.cwiseMin(piece.bounds.min);
      all.max = all.max.cwiseMax(piece.bounds.max);
    }
    // The margin dwarfs the rounding of any coordinate here (and of a robot's cell index).
    const double scale =
        std::max({1.0, range, all.min.cwiseAbs().maxCoeff(), all.max.cwiseAbs().maxCoeff()});
    const double margin = 1e-6 * scale;
    if (!std::isfinite(margin)) return;
    const double grow = range + 2.0 * margin;
    const Vector2d lo = all.min - Vector2d(grow, grow), hi = all.max + Vector2d(grow, grow);
    const Vector2d extent = hi - lo;
    constexpr double kMaxCells = 1 << 22;
    double cell = std::max(range, 1e-3);
    while ((std::floor(extent.x() / cell) + 1) * (std::floor(extent.y() / cell) + 1) > kMaxCells)
      cell *= 2.0;
    Reach r;
    r.origin = lo;
    r.inverse_cell = 1.0 / cell;
    r.cells_x = static_cast<int>(std::floor(extent.x() / cell)) + 1;
    r.cells_y = static_cast<int>(std::floor(extent.y() / cell)) + 1;
    const auto span_of = [&](double from, double to, double origin, int cells) {
      const int a = std::clamp(static_cast<int>(std::floor((from - origin) / cell)), 0, cells - 1);
      const int b = std::clamp(static_cast<int>(std::floor((to - origin) / cell)), 0, cells - 1);
      return std::pair<int, int>(a, b);
    };
    // Piece i's cells: those its bounds grown by range + margin meet, grown by the margin.
    const auto for_each_cell = [&](const ConvexPiece& piece, auto&& visit) {
      const Vector2d a = piece.bounds.min - Vector2d(grow, grow);
      const Vector2d b = piece.bounds.max + Vector2d(grow, grow);
      const auto [x0, x1] = span_of(a.x(), b.x(), r.origin.x(), r.cells_x);
      const auto [y0, y1] = span_of(a.y(), b.y(), r.origin.y(), r.cells_y);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) visit(static_cast<std::size_t>(y) * r.cells_x + x);
    };
    r.start.assign(static_cast<std::size_t>(r.cells_x) * r.cells_y + 1, 0);
    std::size_t entries = 0;
    constexpr std::size_t kMaxEntries = std::size_t{1} << 22;
    for (const ConvexPiece& piece : pieces)
      for_each_cell(piece, [&](std::size_t c) {
        ++r.start[c + 1];
        ++entries;
      });
    if (entries > kMaxEntries) return;  // (PieceGrid::query instead)
    for (std::size_t c = 1; c < r.start.size(); ++c) r.start[c] += r.start[c - 1];
    r.items.resize(entries);
    std::vector<std::int32_t> fill(r.start.begin(), r.start.end() - 1);
    for (std::size_t i = 0; i < pieces.size(); ++i)  // (increasing within every cell)
      for_each_cell(pieces[i], [&](std::size_t c) {
        r.items[static_cast<std::size_t>(fill[c]++)] = static_cast<std::int32_t>(i);
      });
    reach = std::move(r);
  }

  /// The pieces whose bounds overlap `box` (p's range box), in increasing order, into `out`:
  /// PieceGrid::query's answer, from reach's cell of p when there is one.
  void pieces_near(const Vector2d& p, const Aabb& box, std::vector<int>& out) const {
    if (reach.start.empty()) {
      grid.query(box, out);
      return;
    }
    const double fx = std::floor((p.x() - reach.origin.x()) * reach.inverse_cell);
    const double fy = std::floor((p.y() - reach.origin.y()) * reach.inverse_cell);
    if (!(fx >= 0.0 && fy >= 0.0 && fx < reach.cells_x && fy < reach.cells_y)) return;
    const std::size_t c = static_cast<std::size_t>(fy) * static_cast<std::size_t>(reach.cells_x) +
                          static_cast<std::size_t>(fx);
    for (std::int32_t k = reach.start[c]; k < reach.start[c + 1]; ++k) {
      const std::int32_t piece = reach.items[static_cast<std::size_t>(k)];
      if (pieces[static_cast<std::size_t>(piece)].bounds.overlaps(box)) out.push_back(piece);
    }
  }

  /// Scans robots [first, last) with the scratch space `space`.
  void scan_range(std::span<const RobotState> robots, std::int64_t step, std::size_t first,
                  std::size_t last, std::span<ObstacleReading> out, std::span<double> ranges,
                  std::span<std::uint8_t> robot_hits, std::span<std::int32_t> robot_ids,
                  Scratch& space) const {
    std::vector<int>& candidates = space.candidates;
    std::vector<const ConvexPiece*>& shapes = space.shapes;
    std::vector<Vector2d>& others = space.others;
    std::vector<double>& other_radii = space.other_radii;
    std::vector<std::int32_t>& other_ids = space.other_ids;
    std::vector<std::int32_t>& hit_id = space.hit_id;
    std::vector<Vector2d>& world_directions = space.world_directions;
    std::vector<double>& nearest = space.nearest;
    std::vector<std::uint8_t>& hit = space.hit;  // 0 nothing, kObstacle, kRobot
    const double range = spec.range;
    for (std::size_t i = first; i < last; ++i) {
      const RobotState& robot = robots[i];
      const Vector2d p(robot.x, robot.y);
      shapes.clear();
      others.clear();
      other_radii.clear();
      other_ids.clear();
      candidates.clear();
      pieces_near(p, {p - Vector2d(range, range), p + Vector2d(range, range)}, candidates);
      for (int c : candidates) {
        const ConvexPiece& piece = pieces[static_cast<std::size_t>(c)];
        if (box_distance(piece.bounds, p) > range) continue;
        if ((piece.center - p).norm() - piece.radius > range) continue;
        shapes.push_back(&piece);
      }
      if (spec.detect_robots) {
        // Every robot whose circle comes within range; the grid's radius has a little slack so
        // that rounding cannot drop one the exact test below keeps.
        const double reach = (range + robot_radius) * (1.0 + 1e-9);
        robot_grid.for_each_within(static_cast<int>(i), reach, [&](int j) {
          const Vector2d& q = robot_centres[static_cast<std::size_t>(j)];
          const double r =
              robot_radii.empty() ? robot_radius : robot_radii[static_cast<std::size_t>(j)];
          if ((q - p).norm() - r <= range) {
            others.push_back(q);
            other_radii.push_back(r);
            other_ids.push_back(static_cast<std::int32_t>(j));
          }
        });
      }
      ObstacleReading reading;
      double* beam_ranges = ranges.empty() ? nullptr : ranges.data() + i * directions.size();
      if (beam_ranges)
        std::fill_n(beam_ranges, directions.size(), std::numeric_limits<double>::infinity());
      std::uint8_t* beam_robots =
          robot_hits.empty() ? nullptr : robot_hits.data() + i * directions.size();
      if (beam_robots) std::fill_n(beam_robots, directions.size(), std::uint8_t{0});
      std::int32_t* beam_ids =
          robot_ids.empty() ? nullptr : robot_ids.data() + i * directions.size();
      if (beam_ids) std::fill_n(beam_ids, directions.size(), std::int32_t{-1});
      if (!shapes.empty() || !others.empty()) {
        const double c = std::cos(robot.theta), s = std::sin(robot.theta);
        const std::size_t rays = directions.size();
        world_directions.resize(rays);
        nearest.assign(rays, range);
        hit.assign(rays, 0);
        if (beam_ids) hit_id.assign(rays, -1);
        for (std::size_t k = 0; k < rays; ++k) {
          const Vector2d& local = directions[k];
          world_directions[k] = {c * local.x() - s * local.y(), s * local.x() + c * local.y()};
        }
        // Each shape is tried only by the beams inside the angular sector of its bounding
        // circle; the nearest entry of each beam is then the same as trying every shape.
        // (kind: what the beam's nearest entry so far is, an obstacle or a robot.)
        auto cast = [&](const Vector2d& center, double bound, std::uint8_t kind, std::int32_t id,
                        auto&& entry) {
          for_each_beam_near(world_directions, p, center, bound, [&](std::size_t k) {
            if (const auto t = entry(world_directions[k], nearest[k])) {
              nearest[k] = *t;
              hit[k] = kind;
              if (beam_ids) hit_id[k] = id;
            }
          });
        };
        for (const ConvexPiece* shape : shapes)
          cast(shape->center, shape->radius, kObstacle, -1,
               [&](const Vector2d& direction, double limit) {
                 return ray_entry_distance(*shape, p, direction, limit);
               });
        for (std::size_t o = 0; o < others.size(); ++o) {
          const Vector2d& other = others[o];
          const double r = other_radii[o];
          cast(other, r, kRobot, other_ids[o], [&](const Vector2d& direction, double limit) {
            return ray_circle_entry(other, r, p, direction, limit);
          });
        }
        for (std::size_t k = 0; k < rays; ++k) {
          if (!hit[k]) continue;  // a beam that hits nothing reports nothing, noise or not
          double measured = nearest[k];
          if (spec.noise_std > 0.0) {
            const auto counter = static_cast<std::uint64_t>(step) * rays + k;
            measured +=
                spec.noise_std * random_gaussian(seed, i, RandomPurpose::sensor_noise, counter);
            measured = std::clamp(measured, 0.0, range);
          }
          if (beam_ranges) beam_ranges[k] = measured;
          if (beam_robots) beam_robots[k] = hit[k] == kRobot ? 1 : 0;
          if (beam_ids) beam_ids[k] = hit_id[k];
          if (!reading.detected || measured < reading.distance) {
            reading.detected = true;
            reading.distance = measured;
            reading.d_o = measured * world_directions[k];
          }
        }
      }
      out[i] = reading;
    }
  }
};

RaySensor::RaySensor(const Scenario& scenario) : impl_(new Impl) {
  Impl& impl = *impl_;
  impl.spec = scenario.sensor;
  impl.spec.detect_robots = scan_detects_robots(scenario);  // avoidance strategies need robots
  impl.seed = scenario.seed;
  impl.robot_radius = scenario.model.radius;
  if (scenario.mixed()) {  // each robot seen at its own radius
    impl.robot_radii.resize(static_cast<std::size_t>(scenario.robot_count()));
    impl.robot_radius = 0.0;
    for (int i = 0; i < scenario.robot_count(); ++i) {
      impl.robot_radii[static_cast<std::size_t>(i)] = scenario.robot_model(i).radius;
      impl.robot_radius = std::max(impl.robot_radius, scenario.robot_model(i).radius);
    }
  }
  impl.pieces = scenario_pieces(scenario);
  // Cells two ranges wide: a robot's query box touches at most 2 x 2 cells.
  impl.grid = PieceGrid(impl.pieces, std::max(2.0 * scenario.sensor.range, 0.5));
  impl.build_reach();
  const int rays = std::max(0, scenario.sensor.rays);
  for (int k = 0; k < rays; ++k) {
    const double angle = ray_angle(scenario.sensor, k);
    impl.directions.emplace_back(std::cos(angle), std::sin(angle));
  }
}

RaySensor::~RaySensor() {
  delete impl_;
}

void RaySensor::set_thread_count(int threads) {
  impl_->own_pool = std::make_unique<WorkerPool>(std::max(1, threads));
  use_pool(impl_->own_pool.get());
}

void RaySensor::use_pool(WorkerPool* pool) {
  impl_->pool = pool;
  impl_->scratch.resize(pool ? pool->max_blocks() : 1);
}

void RaySensor::scan(std::span<const RobotState> robots, std::int64_t step,
                     std::span<ObstacleReading> out, std::span<double> ranges,
                     std::span<std::uint8_t> robot_hits, std::span<std::int32_t> robot_ids) {
  assert(robots.size() == out.size());
  assert(ranges.empty() || ranges.size() == robots.size() * impl_->directions.size());
  assert(robot_hits.empty() || robot_hits.size() == robots.size() * impl_->directions.size());
  assert(robot_ids.empty() || robot_ids.size() == robots.size() * impl_->directions.size());
  Impl& impl = *impl_;
  if (impl.spec.detect_robots) impl.index_robots(robots);
  const std::size_t n = robots.size();
  if (!impl.pool) {
    impl.scan_range(robots, step, 0, n, out, ranges, robot_hits, robot_ids, impl.scratch[0]);
    return;
  }
  // Contiguous blocks; each robot's reading depends only on the pre-step states and its own
  // random stream, so the split cannot change the results.
  impl.pool->for_blocks(n, kMinRobotsPerThread,
                        [&](std::size_t block, std::size_t first, std::size_t last) {
                          impl.scan_range(robots, step, first, last, out, ranges, robot_hits,
                                          robot_ids, impl.scratch[block]);
                        });
}

}  // namespace swarmbox
