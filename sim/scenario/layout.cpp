#include "sim/scenario/layout.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "sim/base/errors.hpp"
#include "sim/base/number_text.hpp"
#include "sim/base/random.hpp"
#include "sim/geometry/spatial_grid.hpp"
#include "sim/scenario/scenario_geometry.hpp"

namespace swarmbox {

namespace {

/// Random sequential addition of equal discs jams at about 54.7 % coverage in 2-D; past that,
/// rejection sampling cannot succeed, so say so at once instead of trying.
constexpr double kRandomJammingCoverage = 0.547;

/// Where robots may stand: clear of obstacles by the robot's radius, inside the arena, clear of
/// the robots of other groups by the pair's radii (and min_spacing).
class FreeSpace {
 public:
  FreeSpace(const std::vector<Obstacle>& obstacles, const ArenaSpec& arena, double robot_radius,
            std::span<const PlacedRobot> others = {}, double min_spacing = 0.0)
      : obstacles_(obstacles),
        arena_(arena),
        robot_radius_(robot_radius),
        others_(others),
        min_spacing_(min_spacing) {
    if (others_.empty()) return;
    std::vector<Eigen::Vector2d> centres;
    centres.reserve(others_.size());
    for (const PlacedRobot& other : others_) {
      centres.push_back(other.position);
      reach_ = std::max(reach_, std::max(min_spacing_, robot_radius_ + other.radius));
    }
    others_grid_.build(centres);
  }

  /// What blocks a robot centred at p ("obstacles.2", "the arena walls"), or nullopt.
  std::optional<std::string> blocker(const Eigen::Vector2d& p) const {
    if (arena_.enabled &&
        (p.x() - robot_radius_ < arena_.min.x() || p.x() + robot_radius_ > arena_.max.x() ||
         p.y() - robot_radius_ < arena_.min.y() || p.y() + robot_radius_ > arena_.max.y()))
      return std::string("the arena walls");
    for (std::size_t k = 0; k < obstacles_.size(); ++k)
      if (signed_distance(obstacles_[k], p) < robot_radius_)
        return "obstacles." + std::to_string(k);
    if (others_.empty()) return std::nullopt;
    int blocking = -1;
    others_grid_.for_each_near(p, reach_, [&](int j) {
      const PlacedRobot& other = others_[static_cast<std::size_t>(j)];
      const double keep = std::max(min_spacing_, robot_radius_ + other.radius);
      if (blocking < 0 && (other.position - p).squaredNorm() < keep * keep) blocking = other.id;
    });
    if (blocking >= 0) return "robot " + std::to_string(blocking) + " of another group";
    return std::nullopt;
  }

 private:
  const std::vector<Obstacle>& obstacles_;
  const ArenaSpec& arena_;
  double robot_radius_;
  std::span<const PlacedRobot> others_;
  double min_spacing_;
  double reach_ = 0.0;
  SpatialGrid others_grid_;
};

/// The robots placed so far, in a SpatialGrid over the disk with cells of about `spacing`: is a
/// candidate at least `spacing` from every one of them?
class SpacingGrid {
 public:
  SpacingGrid(const GenerateSpec& spec, double spacing) : spacing_(spacing) {
    if (spacing_ <= 0.0) return;
    const Eigen::Vector2d half(spec.radius, spec.radius);
    grid_.start(spec.center - half, spec.center + half, spacing_,
                4 * static_cast<std::size_t>(spec.count) + 16);
  }

  bool clear(const Eigen::Vector2d& p) const {
    if (spacing_ <= 0.0) return true;
    bool clear = true;
    grid_.for_each_near(p, spacing_, [&](int j) {
      if ((grid_.point(j) - p).squaredNorm() < spacing_ * spacing_) clear = false;
    });
    return clear;
  }

  void add(const Eigen::Vector2d& p) {
    if (spacing_ > 0.0) grid_.insert(p);
  }

 private:
  double spacing_;
  SpatialGrid grid_;
};

std::string cannot_place(const GenerateSpec& spec, double spacing, const std::string& region,
                         const std::string& detail) {
  std::string text = "cannot place " + std::to_string(spec.count) + " robots with min_spacing " +
                     number_text(spec.min_spacing) + " " + region + " " + number_text(spec.radius);
  if (spacing > spec.min_spacing)
    text += " (robots also keep 2 x their radius = " + number_text(spacing) + " m apart)";
  return text + ": " + detail;
}

std::vector<Pose> random_disk(const GenerateSpec& spec, double spacing, const FreeSpace& free,
                              std::uint64_t seed, int first_robot) {
  const double radius_with_margin = spec.radius + 0.5 * spacing;
  const double coverage =
      spec.count * (0.25 * spacing * spacing) / (radius_with_margin * radius_with_margin);
  if (coverage > kRandomJammingCoverage)
    throw InputError(cannot_place(
        spec, spacing, "in radius",
        "the robots would cover " + std::to_string(static_cast<int>(std::round(100 * coverage))) +
            "% of the disk and random placement fills at most ~55%; increase radius, reduce "
            "count or min_spacing, or use layout: grid"));
  std::vector<Pose> poses;
  poses.reserve(static_cast<std::size_t>(spec.count));
  SpacingGrid placed(spec, spacing);
  for (int robot = 0; robot < spec.count; ++robot) {
    bool done = false;
    for (int attempt = 0; attempt < kLayoutAttemptsPerRobot && !done; ++attempt) {
      const auto draw = [&](std::uint64_t which) {
        return random_uniform(seed, static_cast<std::uint64_t>(first_robot + robot),
                              RandomPurpose::layout,
                              3 * static_cast<std::uint64_t>(attempt) + which);
      };
      const double r = spec.radius * std::sqrt(draw(0));
      const double phi = 2.0 * std::numbers::pi * draw(1);
      const Eigen::Vector2d p = spec.center + r * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      if (!placed.clear(p) || free.blocker(p)) continue;
      placed.add(p);
      const double heading =
          spec.heading ? *spec.heading : -std::numbers::pi + 2.0 * std::numbers::pi * draw(2);
      poses.push_back({p.x(), p.y(), heading});
      done = true;
    }
    if (!done)
      throw InputError(cannot_place(
          spec, spacing, "in radius",
          "placed " + std::to_string(robot) + " of them, then " +
              std::to_string(kLayoutAttemptsPerRobot) +
              " random tries found no free spot; increase radius, reduce count or min_spacing, "
              "or move obstacles"));
  }
  return poses;
}

/// The grid at one pitch, grown ring by ring up to about twice its side when obstacles or the
/// arena block points; nullopt if it still holds fewer than spec.count free points.
std::optional<std::vector<Pose>> grid_with_pitch(const GenerateSpec& spec, double pitch,
                                                 std::int64_t side0, const FreeSpace& free,
                                                 std::size_t& free_found) {
  // A grid point as doubled offsets from the centre: (a, b) -> center + pitch/2 (a, b). Growing
  // the side by 2 keeps every existing point, so free points are found once, ring by ring.
  struct GridPoint {
    std::int64_t a;
    std::int64_t b;
  };
  std::vector<GridPoint> free_points;
  const auto position = [&](const GridPoint& g) {
    return Eigen::Vector2d(spec.center + 0.5 * pitch * Eigen::Vector2d(g.a, g.b));
  };
  const std::int64_t max_side = 2 * side0 + 10;
  std::int64_t covered = 0;  // the inner side already scanned
  for (std::int64_t side = side0; side <= max_side; side += 2) {
    const std::int64_t half = side - 1;  // doubled offsets run over -half, -half+2, ..., half
    for (std::int64_t b = -half; b <= half; b += 2)
      for (std::int64_t a = -half; a <= half; a += 2) {
        if (covered > 0 && std::abs(a) < covered && std::abs(b) < covered) continue;
        const GridPoint g{a, b};
        if (!free.blocker(position(g))) free_points.push_back(g);
      }
    covered = side;
    if (static_cast<std::int64_t>(free_points.size()) >= spec.count) break;
  }
  free_found = free_points.size();
  if (static_cast<std::int64_t>(free_points.size()) < spec.count) return std::nullopt;
  // The count points nearest the centre, then in row-major order (bottom row first).
  const auto nearer = [](const GridPoint& p, const GridPoint& q) {
    const std::int64_t dp = p.a * p.a + p.b * p.b;
    const std::int64_t dq = q.a * q.a + q.b * q.b;
    if (dp != dq) return dp < dq;
    return p.b != q.b ? p.b < q.b : p.a < q.a;
  };
  std::stable_sort(free_points.begin(), free_points.end(), nearer);
  free_points.resize(static_cast<std::size_t>(spec.count));
  std::sort(free_points.begin(), free_points.end(), [](const GridPoint& p, const GridPoint& q) {
    return p.b != q.b ? p.b < q.b : p.a < q.a;
  });
  std::vector<Pose> poses;
  poses.reserve(free_points.size());
  for (const GridPoint& g : free_points) {
    const Eigen::Vector2d p = position(g);
    poses.push_back({p.x(), p.y(), spec.heading.value_or(0.0)});
  }
  return poses;
}

std::vector<Pose> grid(const GenerateSpec& spec, double spacing, const FreeSpace& free) {
  const auto side0 =
      static_cast<std::int64_t>(std::ceil(std::sqrt(static_cast<double>(spec.count))));
  // Fill the square of half-width `radius` if the spacing allows ...
  const double fill_pitch =
      side0 > 1 ? std::max(spacing, 2.0 * spec.radius / static_cast<double>(side0 - 1))
                : std::max(spacing, spec.radius);
  std::size_t free_found = 0;
  if (auto poses = grid_with_pitch(spec, fill_pitch, side0, free, free_found)) return *poses;
  // ... else pack at the spacing itself around the blocked points.
  if (spacing > 0.0 && spacing < fill_pitch)
    if (auto poses = grid_with_pitch(spec, spacing, side0, free, free_found)) return *poses;
  throw InputError(cannot_place(
      spec, spacing, "in a grid of half-width",
      "obstacles or the arena leave only " + std::to_string(free_found) + " free grid points"));
}

std::vector<Pose> circle(const GenerateSpec& spec, double spacing, const FreeSpace& free) {
  const int n = spec.count;
  if (n >= 2) {
    const double chord = 2.0 * spec.radius * std::sin(std::numbers::pi / n);
    if (chord < spacing * (1.0 - 1e-12))
      throw InputError(
          cannot_place(spec, spacing, "on a circle of radius",
                       "neighbours would be only " + number_text(chord) +
                           " m apart; the radius must be at least " +
                           number_text(spacing / (2.0 * std::sin(std::numbers::pi / n)))));
  }
  std::vector<Pose> poses;
  poses.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / n;
    const Eigen::Vector2d p =
        spec.center + spec.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    if (const auto blocker = free.blocker(p))
      throw InputError(cannot_place(spec, spacing, "on a circle of radius",
                                    "robot " + std::to_string(k) + " at (" + number_text(p.x()) +
                                        ", " + number_text(p.y()) + ") would overlap " + *blocker));
    poses.push_back({p.x(), p.y(), spec.heading.value_or(angle)});
  }
  return poses;
}

}  // namespace

double robot_bounding_radius(const RobotModel& model) {
  double radius = model.radius;
  for (const Eigen::Vector2d& vertex : model.footprint) radius = std::max(radius, vertex.norm());
  return radius;
}

double effective_spacing(const GenerateSpec& spec, const RobotModel& model) {
  return std::max(spec.min_spacing, 2.0 * robot_bounding_radius(model));
}

std::vector<Pose> generate_poses(const GenerateSpec& spec, const RobotModel& model,
                                 const std::vector<Obstacle>& obstacles, const ArenaSpec& arena,
                                 std::uint64_t seed, std::span<const PlacedRobot> others,
                                 int first_robot) {
  if (spec.count <= 0) return {};
  const double spacing = effective_spacing(spec, model);
  const FreeSpace free(obstacles, arena, robot_bounding_radius(model), others, spec.min_spacing);
  switch (spec.layout) {
    case Layout::random_disk:
      return random_disk(spec, spacing, free, seed, first_robot);
    case Layout::grid:
      return grid(spec, spacing, free);
    case Layout::circle:
      return circle(spec, spacing, free);
  }
  return {};
}

}  // namespace swarmbox
