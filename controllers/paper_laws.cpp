// The paper's laws as rows of the law table. Each row says everything that differs per law;
// each evaluator calls the law's equation function of laws.hpp. A law written in a user's own
// project looks exactly like one of these: a row, an evaluator, register_law().
#include "controllers/paper_laws.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "controllers/controller.hpp"
#include "controllers/laws.hpp"

namespace swarmbox {

namespace {

using Kind = ParameterSpec::Kind;

// The parameters the paper's laws share (scenarios/README.md lists them per law). The limits
// are sanity limits: far beyond any sensible value, tight enough to catch a slipped exponent.
constexpr double kMaxSpeed = 1000.0;  ///< |u_d|, m/s
constexpr double kMaxAngle = 1000.0;  ///< |theta_d|, rad (about 159 turns)

ParameterSpec bearing_parameter() {
  ParameterSpec p;
  p.name = "bearing";
  p.kind = Kind::choice;
  p.choices = {"atan2", "arctan"};  // the order of enum Bearing
  p.description = "bearing of eq. (4): two-argument, or as printed (docs/reproduction.md #1)";
  return p;
}

ParameterSpec form_parameter() {
  ParameterSpec p;
  p.name = "form";
  p.kind = Kind::choice;
  p.choices = {"invariant", "printed"};  // the default first
  p.description =
      "invariant: every angle relative to theta_d (0 without it), so a turned scene runs turned; "
      "printed: theta_i and the bearing as printed, whose outcome depends on the world frame "
      "(docs/reproduction.md #9)";
  return p;
}

/// Law (11)'s form: the bounded form besides the two angle forms, and its default.
ParameterSpec travel_form_parameter() {
  ParameterSpec p = form_parameter();
  p.choices = {"bounded", "invariant", "printed"};  // the default first
  p.description =
      "bounded: track u_d along theta_d plus a bounded formation correction, so no robot stops "
      "outside the formation (docs/reproduction.md #14); invariant: every angle relative to "
      "theta_d, so a turned scene runs turned; printed: theta_i and the bearing as printed, whose "
      "outcome depends on the world frame (docs/reproduction.md #9)";
  return p;
}

ParameterSpec correction_bound_parameter() {
  ParameterSpec p;
  p.name = "correction_bound";
  p.default_value = 0.8;
  p.min = 0.0;
  p.min_open = true;
  p.max = 1.0;
  p.max_open = true;
  p.description =
      "form bounded: the formation correction's largest part against the direction of travel, "
      "as a fraction of |u_d|: no robot slows below (1 - it) u_d along theta_d "
      "(docs/reproduction.md #14)";
  return p;
}

ParameterSpec correction_gain_parameter() {
  ParameterSpec p;
  p.name = "correction_gain";
  p.default_value = 0.15;
  p.min = 0.0;
  p.min_open = true;
  p.max = 1000.0;
  p.unit = "1/s";
  p.description =
      "form bounded: the factor on law (9)'s formation term -sum_j k_d d_i before the bound "
      "(docs/reproduction.md #14)";
  return p;
}

ParameterSpec separation_gain_parameter() {
  ParameterSpec p;
  p.name = "separation_gain";
  p.default_value = LawParameters{}.separation_gain;
  p.min = 0.0;
  p.max = 4.0;
  p.description =
      "form bounded: the largest push away from anything the ray scan sees closer than the "
      "spacing that is not a heard neighbour (a non-neighbour robot, an obstacle), as a "
      "fraction of |u_d|; 0 = off. Unfolds a ring folded flat (docs/reproduction.md #14)";
  return p;
}

ParameterSpec separate_from_parameter() {
  ParameterSpec p;
  p.name = "separate_from";
  p.kind = Kind::choice;
  p.choices = {"robots", "all", "non_adjacent"};  // the order of enum SeparateFrom
  p.default_value = static_cast<double>(LawParameters{}.separate_from);
  p.description =
      "form bounded: what the separation pushes away from: robots = only the beams the sensor "
      "marks as meeting a robot (its proximity sense of robots), all = every scan hit, robot or "
      "obstacle, non_adjacent = only robots the sensor names by id that are neither heard "
      "neighbours nor robots that hear this one, out to separation_reach spacings "
      "(docs/reproduction.md #14)";
  return p;
}

ParameterSpec separation_reach_parameter() {
  ParameterSpec p;
  p.name = "separation_reach";
  p.default_value = LawParameters{}.separation_reach;
  p.min = 0.0;
  p.min_open = true;
  p.max = 4.0;
  p.description =
      "form bounded, separate_from non_adjacent: how far the separation reaches, to the "
      "surface the scan measures, in units of the smallest edge spacing "
      "(docs/reproduction.md #14)";
  return p;
}

ParameterSpec gain_limit_parameter() {
  ParameterSpec p;
  p.name = "gain_limit";
  p.kind = Kind::optional_number;
  p.default_value = kNotObserved;  // absent
  p.min = 0.0;
  p.min_open = true;
  p.max = 1e6;
  p.description =
      "clamp |k_d| of eq. (10) to this; absent = no clamp, the law as printed "
      "(docs/reproduction.md #7)";
  return p;
}

ParameterSpec u_d_parameter() {
  ParameterSpec p;
  p.name = "u_d";
  p.min = -kMaxSpeed;
  p.max = kMaxSpeed;
  p.unit = "m/s";
  p.description = "eq. (11) desired speed";
  return p;
}

ParameterSpec theta_d_parameter() {
  ParameterSpec p;
  p.name = "theta_d";
  p.kind = Kind::angle;
  p.min = -kMaxAngle;
  p.max = kMaxAngle;
  p.unit = "rad";
  p.description = "eq. (11) desired heading";
  return p;
}

ParameterSpec theta_d_sign_parameter() {
  ParameterSpec p;
  p.name = "theta_d_sign";
  p.kind = Kind::choice;
  p.choices = {"corrected", "printed"};  // the order of enum ThetaDSign
  p.description = "sign of the theta_d term of eq. (11) (docs/reproduction.md #3)";
  return p;
}

/// The values of a paper law's parameters; those its row does not list keep their defaults.
LawParameters paper_parameters(const ParameterValues& values) {
  LawParameters p;
  if (values.has("form")) {
    const std::string& form = values.choice_name("form");
    if (form == "printed") p.form = AngleForm::printed;
    if (form == "bounded") p.form = AngleForm::bounded;
  }
  if (values.has("correction_bound")) p.correction_bound = values.number("correction_bound");
  if (values.has("correction_gain")) p.correction_gain = values.number("correction_gain");
  if (values.has("separation_gain")) p.separation_gain = values.number("separation_gain");
  if (values.has("separate_from")) {
    const std::string& from = values.choice_name("separate_from");
    if (from == "robots") p.separate_from = SeparateFrom::robots;
    if (from == "all") p.separate_from = SeparateFrom::all;
    if (from == "non_adjacent") p.separate_from = SeparateFrom::non_adjacent;
  }
  if (values.has("separation_reach")) p.separation_reach = values.number("separation_reach");
  if (values.has("bearing") && values.choice_name("bearing") == "arctan")
    p.bearing = Bearing::arctan;
  if (values.has("theta_d_sign") && values.choice_name("theta_d_sign") == "printed")
    p.theta_d_sign = ThetaDSign::printed;
  if (values.has("u_d")) p.u_d = values.number("u_d");
  if (values.has("theta_d")) p.theta_d = values.number("theta_d");
  if (values.has("gain_limit")) p.gain_limit = values.optional_number("gain_limit");
  return p;
}

/// Laws (6), (9), (11): inertial, with eq. (4)'s bearing on every edge, whose jump the
/// kinematic backend locates in time (branch_period / branch_angle), and, in the invariant form,
/// initial headings within pi of theta_d (start_heading).
template <UnicycleCommand (*Equation)(const Observation&, const LawParameters&)>
class BearingLaw final : public Controller {
 public:
  explicit BearingLaw(const ParameterValues& values) : params_(paper_parameters(values)) {}
  UnicycleCommand command(const Observation& observation) const override {
    return Equation(observation, params_);
  }
  double branch_period() const override {
    return bounded_travel(params_) ? 0.0 : bearing_period(params_.bearing);  // bounded: no bearing
  }
  double branch_angle(const Observation& observation,
                      const NeighbourView& neighbour) const override {
    return law_bearing(observation.position, neighbour.position, params_);
  }
  double start_heading(double theta) const override {
    return swarmbox::start_heading(theta, params_);
  }

 private:
  LawParameters params_;
};

/// Law (13): local frame only, smooth (no branch to hold).
class InvariantLaw final : public Controller {
 public:
  explicit InvariantLaw(const ParameterValues& values) : params_(paper_parameters(values)) {}
  UnicycleCommand command(const Observation& observation) const override {
    return invariant_eq13(observation, params_);
  }

 private:
  LawParameters params_;
};

template <class Evaluator>
std::unique_ptr<Controller> make(const ParameterValues& values) {
  return std::make_unique<Evaluator>(values);
}

/// The spacing laws' default tolerance: 5 % of the smallest desired distance.
double spacing_tolerance(const ToleranceInputs& in) {
  return 0.05 * in.smallest_spacing;
}

}  // namespace

void register_paper_laws() {
  LawDefinition rendezvous;
  rendezvous.name = "rendezvous";
  rendezvous.equation = "(6)";
  rendezvous.description = "rendezvous: the robots meet at one point";
  rendezvous.frame = ObservationFrame::inertial;
  rendezvous.uses_spacing = false;
  rendezvous.error_kind = FormationErrorKind::group_diameter;
  rendezvous.heading_reference = HeadingReference{HeadingReference::Kind::fixed, 0.0, {}};
  // Rigid bodies cannot meet at a point. N discs of radius r that have met fill at least 30 % of
  // their enclosing circle (measured: docs/reproduction.md #11), whose radius is then at most
  // r sqrt(N / 0.3): the centre diameter is at most 2 r (sqrt(N / 0.3) - 1), and never more than
  // a chain's, 2 r (N - 1). Plus 0.1 m of slack.
  rendezvous.default_tolerance = [](const ToleranceInputs& in) {
    if (!in.rigid_bodies) return 0.01;
    const double n = std::max(1, in.robots);
    return 0.1 + 2.0 * in.robot_radius * std::min(n - 1.0, std::sqrt(n / 0.3) - 1.0);
  };
  rendezvous.parameters = {form_parameter(), bearing_parameter()};
  rendezvous.make = make<BearingLaw<rendezvous_eq6>>;
  register_law(std::move(rendezvous));

  LawDefinition formation;
  formation.name = "formation";
  formation.equation = "(9)";
  formation.description = "formation: every heard neighbour at distance sqrt(c)";
  formation.frame = ObservationFrame::inertial;
  formation.uses_spacing = true;
  formation.error_kind = FormationErrorKind::edge_spacing;
  formation.heading_reference = HeadingReference{HeadingReference::Kind::fixed, 0.0, {}};
  formation.default_tolerance = spacing_tolerance;
  formation.parameters = {form_parameter(), bearing_parameter(), gain_limit_parameter()};
  formation.make = make<BearingLaw<formation_eq9>>;
  register_law(std::move(formation));

  LawDefinition travel;
  travel.name = "formation_travel";
  travel.equation = "(11)";
  travel.description = "formation travel: law (9) moving at u_d towards heading theta_d";
  travel.frame = ObservationFrame::inertial;
  travel.uses_spacing = true;
  travel.error_kind = FormationErrorKind::edge_spacing;
  travel.heading_reference = HeadingReference{HeadingReference::Kind::parameter, 0.0, "theta_d"};
  travel.default_tolerance = spacing_tolerance;
  travel.travel_speed_parameter = "u_d";  // converged: shape, heading and speed
  travel.parameters = {u_d_parameter(),
                       theta_d_parameter(),
                       travel_form_parameter(),
                       bearing_parameter(),
                       theta_d_sign_parameter(),
                       gain_limit_parameter(),
                       correction_bound_parameter(),
                       correction_gain_parameter(),
                       separation_gain_parameter(),
                       separate_from_parameter(),
                       separation_reach_parameter()};
  travel.make = make<BearingLaw<formation_travel_eq11>>;
  register_law(std::move(travel));

  LawDefinition invariant;
  invariant.name = "invariant";
  invariant.equation = "(13)";
  invariant.description =
      "invariant local law: spacing sqrt(c) from neighbours sensed in the robot's own frame";
  invariant.frame = ObservationFrame::local;
  invariant.uses_spacing = true;
  invariant.nearest_sensing = true;  // the paper's text: each robot senses its nearest robot
  invariant.error_kind = FormationErrorKind::edge_spacing;
  invariant.heading_reference = HeadingReference{HeadingReference::Kind::none, 0.0, {}};
  invariant.default_tolerance = spacing_tolerance;
  invariant.parameters = {gain_limit_parameter()};
  invariant.make = make<InvariantLaw>;
  register_law(std::move(invariant));
}

}  // namespace swarmbox
