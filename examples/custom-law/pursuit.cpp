// `controller.law: pursuit`: every robot drives towards the mean position m of the neighbours it
// hears, turning towards it, stops within gather_radius of it, and slows down when its ray scan
// sees something (an obstacle, or a robot with sensor.detect_robots) close ahead:
//   u     = speed * clamp(|m - r| / gather_radius - 1, 0, 1) * min(1, front / stop_distance)
//   omega = turn_gain * (bearing of m - theta), wrapped to (-pi, pi]
// where `front` is the shortest range of the beams within 30 degrees of the heading (infinite
// without a sensor).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include <controllers/controller.hpp>

namespace {

using swarmbox::Controller;
using swarmbox::Observation;
using swarmbox::ParameterValues;
using swarmbox::UnicycleCommand;

class Pursuit final : public Controller {
 public:
  explicit Pursuit(const ParameterValues& p)
      : speed_(p.number("speed")),
        turn_gain_(p.number("turn_gain")),
        gather_radius_(p.number("gather_radius")),
        stop_distance_(p.number("stop_distance")) {}

  UnicycleCommand command(const Observation& o) const override {
    if (o.neighbours.empty()) return {};
    Eigen::Vector2d mean(0.0, 0.0);
    for (const auto& n : o.neighbours) mean += n.position;
    mean /= static_cast<double>(o.neighbours.size());
    const Eigen::Vector2d to = mean - o.position;
    double front = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < o.ranges.size(); ++k)
      if (std::abs(o.ray_angles[k]) <= std::numbers::pi / 6) front = std::min(front, o.ranges[k]);
    const double error = std::remainder(std::atan2(to.y(), to.x()) - o.theta, 2 * std::numbers::pi);
    const double approach = std::clamp(to.norm() / gather_radius_ - 1.0, 0.0, 1.0);
    const double u = speed_ * approach * std::min(1.0, front / stop_distance_);
    return {u, turn_gain_ * error};
  }

 private:
  double speed_, turn_gain_, gather_radius_, stop_distance_;
};

swarmbox::ParameterSpec number(const char* name, double value, const char* unit,
                               const char* description) {
  swarmbox::ParameterSpec p;
  p.name = name;
  p.default_value = value;
  p.min = 0.0;
  p.min_open = true;  // all four must be > 0
  p.max = 1e3;
  p.unit = unit;
  p.description = description;
  return p;
}

}  // namespace

void register_pursuit() {
  swarmbox::LawDefinition law;
  law.name = "pursuit";
  law.description = "pursuit of the neighbours' mean position, slowing before obstacles ahead";
  law.frame = swarmbox::ObservationFrame::inertial;
  law.error_kind = swarmbox::FormationErrorKind::group_diameter;  // they gather: a rendezvous
  law.heading_reference = swarmbox::HeadingReference{};           // headings are free
  law.default_tolerance = [](const swarmbox::ToleranceInputs& in) {
    return 2.0 + 4.0 * in.robot_radius;  // gathered within gather_radius (1 m) of the mean
  };
  law.parameters = {
      number("speed", 1.0, "m/s", "top forward speed"),
      number("turn_gain", 2.0, "1/s", "turn rate per radian of heading error"),
      number("gather_radius", 1.0, "m", "distance to the mean at which the robot stops"),
      number("stop_distance", 1.0, "m", "front range below which the robot slows to a stop"),
  };
  law.make = [](const ParameterValues& values) -> std::unique_ptr<Controller> {
    return std::make_unique<Pursuit>(values);
  };
  swarmbox::register_law(std::move(law));
}
