#include "controllers/laws.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace swarmbox {

namespace {

Eigen::Vector2d heading_vector(double theta) {
  return {std::cos(theta), std::sin(theta)};
}

/// t_i of the observing robot: the cosine and sine its caller gave (Observation::cos_theta), or
/// computed from theta_i; the same numbers either way.
Eigen::Vector2d heading_of(const Observation& robot) {
  if (!std::isnan(robot.cos_theta)) return {robot.cos_theta, robot.sin_theta};
  return heading_vector(robot.theta);
}

/// bearing_eq4, here so that the laws' edge loops inline it: the layers are compiled
/// position-independent (-fPIC), where GCC does not inline a call to a function with external
/// linkage (it could be interposed), so each public helper cost a call per edge.
inline double bearing_of(const Eigen::Vector2d& r_i, const Eigen::Vector2d& r_j, Bearing bearing) {
  const double dx = r_j.x() - r_i.x();
  const double dy = r_j.y() - r_i.y();
  if (bearing == Bearing::atan2) return std::atan2(dy, dx);  // atan2(0, 0) = 0
  // As printed: arctan of the slope, a line direction in [-pi/2, pi/2].
  if (dx == 0.0) {
    if (dy == 0.0) return 0.0;  // arctan(0/0) := 0, the paper's convention from [3]
    return dy > 0.0 ? std::numbers::pi / 2 : -std::numbers::pi / 2;
  }
  return std::atan(dy / dx);
}

/// law_bearing, inlined likewise (angle_on_branch skips its division for a bearing already
/// within half a period of theta_d, the usual case).
inline double law_bearing_of(const Eigen::Vector2d& r_i, const Eigen::Vector2d& r_j,
                             const LawParameters& params) {
  const double phi = bearing_of(r_i, r_j, params.bearing);
  if (params.form == AngleForm::printed) return phi;
  return bearing_on_branch(phi, params.theta_d, params.bearing);
}

/// phi_ij of eq. (4) on the branch the caller holds (see NeighbourView::branch).
double phi_of(const Observation& robot, const NeighbourView& neighbour,
              const LawParameters& params) {
  return bearing_on_branch(law_bearing_of(robot.position, neighbour.position, params),
                           neighbour.branch, params.bearing);
}

/// The angles of the omega sums: theta_i and phi_ij as they are (printed), or both relative to
/// theta_d (invariant), so that a turned scene presents the same numbers.
struct Angles {
  double theta;  ///< theta_i, or theta_i - theta_d
  double phi;    ///< phi_ij, or phi_ij - theta_d
};

Angles angles_of(const Observation& robot, const NeighbourView& neighbour,
                 const LawParameters& params) {
  const double phi = phi_of(robot, neighbour, params);
  if (params.form == AngleForm::printed) return {robot.theta, phi};  // bounded: as invariant
  return {robot.theta - params.theta_d, phi - params.theta_d};
}

}  // namespace

double bearing_eq4(const Eigen::Vector2d& r_i, const Eigen::Vector2d& r_j, Bearing bearing) {
  return bearing_of(r_i, r_j, bearing);
}

double law_bearing(const Eigen::Vector2d& r_i, const Eigen::Vector2d& r_j,
                   const LawParameters& params) {
  return law_bearing_of(r_i, r_j, params);
}

double start_heading(double theta, const LawParameters& params) {
  if (params.form == AngleForm::printed) return theta;
  return params.theta_d + wrap_angle(theta - params.theta_d);
}

double attractive_potential_eq5(const Eigen::Vector2d& d) {
  return 0.5 * d.squaredNorm();
}

double repulsive_potential_eq8(const Eigen::Vector2d& d, double c) {
  return 0.5 * std::exp(c - d.squaredNorm());
}

UnicycleCommand rendezvous_eq6(const Observation& robot, const LawParameters& params) {
  const Eigen::Vector2d t_i = heading_of(robot);
  UnicycleCommand command;
  for (const NeighbourView& neighbour : robot.neighbours) {
    const Eigen::Vector2d d_i = robot.position - neighbour.position;
    command.u -= d_i.dot(t_i);  // -grad(g_a)^T t_i
    const Angles a = angles_of(robot, neighbour, params);
    // Invariant: the turn toward each neighbour the short way, theta_i - phi_ij wrapped to
    // (-pi, pi]: no reference direction, no branch cut, so a turned scene gathers at the turned
    // point (docs/reproduction.md #9).
    command.omega -=
        params.form == AngleForm::printed ? a.theta - a.phi : wrap_angle(a.theta - a.phi);
  }
  return command;
}

UnicycleCommand formation_eq9(const Observation& robot, const LawParameters& params) {
  const Eigen::Vector2d t_i = heading_of(robot);
  UnicycleCommand command;
  for (const NeighbourView& neighbour : robot.neighbours) {
    const Eigen::Vector2d d_i = robot.position - neighbour.position;
    const double k_d = k_d_eq10(d_i.squaredNorm(), neighbour.c, params.gain_limit);
    const Angles a = angles_of(robot, neighbour, params);
    command.u -= d_i.dot(t_i) * k_d;
    command.omega -= a.theta - k_d * a.phi;
  }
  return command;
}

UnicycleCommand formation_travel_eq11(const Observation& robot, const LawParameters& params) {
  if (bounded_travel(params)) return formation_travel_bounded(robot, params);
  const Eigen::Vector2d t_i = heading_of(robot);
  const double sign = params.theta_d_sign == ThetaDSign::corrected ? 1.0 : -1.0;
  UnicycleCommand command;
  command.u = params.u_d;
  const bool printed = params.form == AngleForm::printed;
  for (const NeighbourView& neighbour : robot.neighbours) {
    const Eigen::Vector2d d_i = robot.position - neighbour.position;
    const double k_d = k_d_eq10(d_i.squaredNorm(), neighbour.c, params.gain_limit);
    command.u -= d_i.dot(t_i) * k_d;
    if (printed) {
      const double phi_ij = phi_of(robot, neighbour, params);
      command.omega += -(robot.theta - k_d * phi_ij) + sign * (1.0 - k_d) * params.theta_d;
    } else {
      // -(theta_i - k_d phi_ij) + (1 - k_d) theta_d = -((theta_i - theta_d) - k_d (phi_ij -
      // theta_d)); the printed sign adds -2 (1 - k_d) theta_d.
      const Angles a = angles_of(robot, neighbour, params);
      command.omega += -(a.theta - k_d * a.phi) + (sign - 1.0) * (1.0 - k_d) * params.theta_d;
    }
  }
  return command;
}

UnicycleCommand formation_travel_bounded(const Observation& robot, const LawParameters& params) {
  // The formation correction: law (9)'s u-term as a vector, -sum_j k_d d_i (the negative
  // gradient of the potentials (5) + (8) along every heard edge), bounded in length.
  Eigen::Vector2d correction = Eigen::Vector2d::Zero();
  for (const NeighbourView& neighbour : robot.neighbours) {
    const Eigen::Vector2d d_i = robot.position - neighbour.position;
    correction -= k_d_eq10(d_i.squaredNorm(), neighbour.c, params.gain_limit) * d_i;
  }
  correction *= params.correction_gain;
  correction += separation_of(robot, params);
  // Bounded: at most kCorrectionCap |u_d| long, and its part against t_d at most
  // correction_bound |u_d|, so v . t_d >= (1 - correction_bound) |u_d| > 0 (for u_d > 0; the
  // mirror image for u_d < 0): every robot always has somewhere to go along theta_d. Sideways
  // and forwards it may be larger, so a group far from its shape still gathers quickly.
  const double speed = std::abs(params.u_d);
  const double length = correction.norm();
  const double cap = kCorrectionCap * speed;
  if (length > cap) correction *= cap / length;    // length > cap > 0
  const double s = params.u_d < 0.0 ? -1.0 : 1.0;  // u_d < 0: travel backwards, facing theta_d
  const Eigen::Vector2d t_d = heading_vector(params.theta_d);
  const double along = s * correction.dot(t_d);  // + along the direction of travel
  const double floor = -params.correction_bound * speed;
  if (along < floor) correction += s * (floor - along) * t_d;
  const Eigen::Vector2d v = params.u_d * t_d + correction;
  const Eigen::Vector2d t_i = heading_of(robot);
  const Eigen::Vector2d n_i(-t_i.y(), t_i.x());
  // The heading loop: 2/s per heard neighbour, as the stiffness of the correction grows with
  // the number of edges summed (docs/reproduction.md #14).
  const double gain = 2.0 * static_cast<double>(std::max<std::size_t>(1, robot.neighbours.size()));
  // The angle from t_i to s v in (-pi, pi]: zero only when facing along s v.
  return {v.dot(t_i), gain * std::atan2(s * v.dot(n_i), s * v.dot(t_i))};
}

Eigen::Vector2d separation_of(const Observation& robot, const LawParameters& params) {
  const std::size_t beams = std::min(robot.ranges.size(), robot.ray_angles.size());
  if (params.separation_gain == 0.0 || beams == 0 || robot.neighbours.empty())
    return Eigen::Vector2d::Zero();
  double reach = std::numeric_limits<double>::infinity();
  for (const NeighbourView& neighbour : robot.neighbours)
    reach = std::min(reach, neighbour.spacing);
  if (!(reach > 0.0) || !std::isfinite(reach)) return Eigen::Vector2d::Zero();
  const double margin2 = kNeighbourMargin * reach * kNeighbourMargin * reach;
  // The scan measures to a body's surface: a robot whose centre is at the spacing (a robot
  // that hears this one, at the formation) is seen up to a body radius closer, so only what is
  // nearer than (1 - kNeighbourMargin) spacing counts.
  reach *= 1.0 - kNeighbourMargin;
  const Eigen::Vector2d t_i = heading_of(robot);
  const double cos_t = t_i.x(), sin_t = t_i.y();
  // Robots only: the beams marked as meeting a robot (a scan without marks: every beam).
  // Non-adjacent robots by id only when the robot knows who hears it (a fixed graph): in a changing
  // graph (k_nearest, disk) the robots that hear it are not known, and pushing from them out to the
  // long reach would push from its own followers.
  const bool by_id = params.separate_from == SeparateFrom::non_adjacent &&
                     robot.robot_ids.size() >= beams && !robot.heard_by.empty();
  const bool robots_only = (params.separate_from == SeparateFrom::robots ||
                            params.separate_from == SeparateFrom::non_adjacent) &&
                           robot.robot_hits.size() >= beams;
  if (by_id) {
    // The long reach, unless an obstacle is within kSeparationObstacleGate spacings: inside a
    // field the group squeezes between obstacles, and a push sideways there would press it
    // into them; the pinch it leaves is opened once the field is behind it.
    const double s_min = reach / (1.0 - kNeighbourMargin);
    bool near_obstacle = false;
    for (std::size_t k = 0; k < beams && !near_obstacle; ++k)
      near_obstacle = robot.robot_ids[k] < 0 && robot.ranges[k] < kSeparationObstacleGate * s_min;
    if (!near_obstacle) reach = params.separation_reach * s_min;
  }
  const auto beam_direction = [](double angle) {
    return Eigen::Vector2d(std::cos(angle), std::sin(angle));
  };
  const auto adjacent = [&](std::int32_t id) {
    for (const NeighbourView& neighbour : robot.neighbours)
      if (neighbour.id == id) return true;
    return std::find(robot.heard_by.begin(), robot.heard_by.end(), id) != robot.heard_by.end();
  };
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();  // in the robot's own frame
  int hits = 0;
  for (std::size_t k = 0; k < beams; ++k) {
    const double r = robot.ranges[k];
    if (!(r < reach)) continue;  // +inf: nothing; NaN: no reading
    // (the beam's direction only for a beam that is not skipped: a cos and a sin a beam)
    if (by_id) {  // a robot not adjacent in the graph, told by its id
      if (robot.robot_ids[k] < 0 || adjacent(robot.robot_ids[k])) continue;
      sum += (1.0 - r / reach) * beam_direction(robot.ray_angles[k]);
      ++hits;
      continue;
    }
    if (robots_only && robot.robot_hits[k] == 0) continue;  // an obstacle
    const Eigen::Vector2d e = beam_direction(robot.ray_angles[k]);
    const Eigen::Vector2d hit = r * e;
    bool neighbour_body = false;
    for (const NeighbourView& neighbour : robot.neighbours) {
      Eigen::Vector2d q = neighbour.relative;  // local frame laws observe it
      if (std::isnan(q.x())) {                 // inertial: from the world positions
        const Eigen::Vector2d w = neighbour.position - robot.position;
        q = {cos_t * w.x() + sin_t * w.y(), -sin_t * w.x() + cos_t * w.y()};
      }
      if ((hit - q).squaredNorm() < margin2) {
        neighbour_body = true;
        break;
      }
    }
    if (neighbour_body) continue;
    sum += (1.0 - r / reach) * e;
    ++hits;
  }
  if (hits == 0) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d push = -params.separation_gain * std::abs(params.u_d) / hits * sum;
  return {cos_t * push.x() - sin_t * push.y(), sin_t * push.x() + cos_t * push.y()};
}

UnicycleCommand invariant_eq13(const Observation& robot, const LawParameters& params) {
  UnicycleCommand command;
  for (const NeighbourView& neighbour : robot.neighbours) {
    const double distance = neighbour.relative.norm();
    if (distance == 0.0) continue;  // no direction to a coincident neighbour
    // In the robot's frame t_i = (1, 0) and n_i = (0, 1): e . t_i and e . n_i are e's components.
    const Eigen::Vector2d e = neighbour.relative / distance;
    const double k_d = k_d_eq10(distance * distance, neighbour.c, params.gain_limit);
    command.u += k_d * e.x();
    command.omega += e.y();
  }
  return command;
}

UnicycleCommand avoidance_eq14(double alpha_o, double k_u) {
  return {k_u * std::sin(alpha_o), std::cos(alpha_o)};
}

double alpha_o_of(const Eigen::Vector2d& d_o, double theta) {
  return wrap_angle(std::atan2(d_o.y(), d_o.x()) - theta);
}

double wrap_angle(double angle) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, two_pi);  // in [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += two_pi;
  return wrapped;
}

}  // namespace swarmbox
