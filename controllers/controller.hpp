// The controller interface and the law table: how a control law plugs into swarmbox.
//
// A law is a row of the law table (LawDefinition): its name in scenario files, its equation, how
// it observes (inertial or local), its parameters (validated by the scenario loader like every
// other key), how its formation error and heading error are measured, its default tolerance, and
// a factory for its evaluator (Controller). The paper's laws are registered through
// register_law() exactly like a law written in a user's own project: there is one mechanism.
// Everything that differs from law to law is in the row: no code outside the rows asks which law
// it runs (the loader, the control stage, the metrics, `check` and the figures read the row).
//
// The evaluator sees one robot at one instant (Observation) and returns its (u, omega). It must
// be a pure function of the observation: the kinematic backend evaluates the closed loop at
// intermediate poses inside a control period, and robots may be evaluated in any order.
//
// Eigen only: no Box2D, no GL, no I/O (the same law could drive a real robot).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace swarmbox {

/// A law's output for one robot for one control period; also what a backend is told to hold.
struct UnicycleCommand {
  double u = 0.0;      ///< forward speed, m/s
  double omega = 0.0;  ///< turn rate, rad/s
};

/// What a law may know of its neighbours.
enum class ObservationFrame {
  inertial,  ///< world-frame positions and its own pose (laws 6, 9, 11)
  local,     ///< neighbours' positions in its own frame only (law 13): frame-invariant by design
};

/// The value of every field a law's frame does not observe.
inline constexpr double kNotObserved = std::numeric_limits<double>::quiet_NaN();

/// One neighbour robot i hears (graph edge i <- j) or senses (`controller.sensing: nearest`).
/// (Laid out in 64 bytes, one cache line: the control stage writes one per edge per evaluation.)
struct NeighbourView {
  /// r_j in the world frame, m. NaN for local-frame laws (they must not see it).
  Eigen::Vector2d position{kNotObserved, kNotObserved};
  /// r_j - r_i in robot i's own frame [t_i, n_i] (x forward, y to the left), m. NaN for
  /// inertial-frame laws (they have position and theta to compute it from, if they want it).
  Eigen::Vector2d relative{kNotObserved, kNotObserved};
  double spacing = 0.0;  ///< desired distance of this edge, m (sqrt(c), or the edge's own)
  double c = 0.0;        ///< spacing^2, m^2: the equilibrium squared distance of eqs. (8), (10)
  /// The branch of this edge's discontinuous angle to stay on (Controller::branch_angle), rad;
  /// NaN = none (evaluate as is).
  double branch = kNotObserved;
  int id = -1;  ///< robot id j
};

/// What robot i knows when its law is evaluated.
struct Observation {
  int robot = 0;      ///< robot id i
  double time = 0.0;  ///< s since the start of the run (the control period's start)
  double dt = 0.0;    ///< control period, s
  /// Own position r_i in the world frame, m, and heading theta_i, rad (UNWRAPPED, as integrated:
  /// the paper's laws use theta_i - phi_ij on the raw angle). NaN for local-frame laws.
  Eigen::Vector2d position{kNotObserved, kNotObserved};
  double theta = kNotObserved;
  /// cos(theta) and sin(theta) when the caller has them at hand (the kinematic backend computes
  /// them for its own derivative); NaN = not given, a law computes them from theta. Exactly
  /// std::cos(theta) and std::sin(theta) when given, so a law may use either.
  double cos_theta = kNotObserved;
  double sin_theta = kNotObserved;
  /// The neighbours it hears (graph row) or senses (`sensing: nearest`), with each edge's
  /// desired spacing: valid only during the call.
  std::span<const NeighbourView> neighbours;
  /// Its latest ray scan (`sensor`; a sensor slower than the control rate keeps its last scan),
  /// one range per beam, m: the distance to the first obstacle (or robot, with
  /// sensor.detect_robots) the beam meets, +infinity where it meets nothing within sensor.range.
  /// Beam k points at ray_angles[k], rad from the heading (counter-clockwise), in the robot's own
  /// frame, so both frames observe it. Both empty when the scenario has no sensor (avoidance
  /// off). Valid only during the call.
  std::span<const double> ranges;
  std::span<const double> ray_angles;
  /// Per beam of `ranges`, 1 when the first body the beam meets is another robot and 0 when it
  /// is an obstacle or nothing: a proximity sense of robots apart from obstacles (a real robot's
  /// range-and-bearing board, e.g. the e-puck's or foot-bot's in ARGoS). Given with the ray scan
  /// of both backends; empty = not given (a law then cannot tell robots from obstacles). Valid
  /// only during the call.
  std::span<const std::uint8_t> robot_hits;
  /// Per beam of `ranges`, the id of the robot the beam first meets, -1 where it meets an
  /// obstacle or nothing: a range-and-bearing board that also reads the sender's id (the
  /// e-puck's or foot-bot's in ARGoS). Given with `robot_hits`; empty = not given. Valid only
  /// during the call.
  std::span<const std::int32_t> robot_ids;
  /// The robots whose graph row holds this robot (they hear it; it may not hear them), for a
  /// graph fixed for the run (ring, complete, edges); empty for a graph that changes with the
  /// positions (k_nearest, disk) and with `sensing: nearest`. Valid only during the call.
  std::span<const int> heard_by;
};

/// A law's evaluator, made once per run from the law's parameter values.
class Controller {
 public:
  virtual ~Controller() = default;

  /// (u, omega) of one robot. Pure (const, no hidden state): the same observation gives the
  /// same command, whenever and in whatever order it is asked.
  virtual UnicycleCommand command(const Observation& observation) const = 0;

  /// Laws with a per-edge angle that jumps by a whole period when a neighbour crosses a line (the
  /// bearing of eq. (4) jumps by 2 pi for atan2, pi for arctan) return that period here and the
  /// angle from branch_angle(). Backends that integrate the closed loop inside a control period
  /// then hold each edge's branch (NeighbourView::branch) between jumps and locate the jumps in
  /// time, so the law is smooth between them. 0 = the law has no such term (the default).
  virtual double branch_period() const { return 0.0; }
  /// The raw (unheld) value of the jumping angle of this edge at this observation, rad. It must
  /// depend on the two robots' positions only (not on time, headings or the scan): the control
  /// stage reuses the angles of its jump test at the same poses for the next period's branches,
  /// and (inertial-frame laws, no noise or message loss) asks it with only `observation.position`
  /// (with robot, theta, time, dt) and `neighbour.position`, `.branch`, `.id` filled in; every
  /// other field is not observed there (NaN, or an empty span).
  virtual double branch_angle(const Observation& /*observation*/,
                              const NeighbourView& /*neighbour*/) const {
    return 0.0;
  }

  /// The representative, among theta + 2 pi k, of a robot's initial heading that the run
  /// integrates from (laws that read the unwrapped theta tell apart headings a whole turn apart).
  /// The run starts every robot at start_heading(its pose's theta). Default: theta itself.
  virtual double start_heading(double theta) const { return theta; }
};

/// `angle` moved by whole `period`s to lie within half a period of `branch`; `angle` itself
/// when branch is NaN. How a held branch (NeighbourView::branch) is applied. Inline: the laws
/// and the control stage call it for every edge at every evaluation.
inline double angle_on_branch(double angle, double branch, double period) {
  if (std::isnan(branch)) return angle;
  // Almost always the angle is already within half a period of its branch (the branch follows
  // it): then the division below would give |turns| < 0.5, rounded to a zero with the sign of
  // angle - branch (period > 0), so the same bits come without it. The margin keeps the
  // quotient's rounding from reaching 0.5 (NaNs, infinities and period <= 0 go the long way).
  const double offset = angle - branch;
  if (std::abs(offset) < 0.4999 * period) return angle - period * std::copysign(0.0, offset);
  const double turns = offset / period;
  // std::round(turns) without the library call (it is not inlined on baseline x86-64): the
  // truncation and the fraction are exact below 2^52, halves go away from zero, and the sign of
  // a zero result is the sign of turns, as std::round's.
  if (!(std::abs(turns) < 0x1p52)) return angle - period * std::round(turns);
  double whole = static_cast<double>(static_cast<std::int64_t>(turns));
  const double fraction = turns - whole;
  if (fraction >= 0.5) whole += 1.0;
  if (fraction <= -0.5) whole -= 1.0;
  return angle - period * std::copysign(whole, turns);
}

/// One parameter of a law: a key of the scenario's `controller` map.
struct ParameterSpec {
  enum class Kind {
    number,           ///< a finite number within [min, max]
    angle,            ///< radians, or a string with a `deg` suffix ("45deg")
    integer,          ///< a whole number within [min, max]
    boolean,          ///< true | false
    choice,           ///< one of `choices` (stored as its index)
    optional_number,  ///< a number within [min, max], or absent / null (stored as NaN)
  };
  std::string name;  ///< key under `controller`, e.g. "u_d"
  Kind kind = Kind::number;
  double default_value = 0.0;  ///< choice: index into choices; boolean: 0 or 1; optional: NaN
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself is not accepted
  bool max_open = false;
  std::vector<std::string> choices;  ///< Kind::choice
  std::string unit;                  ///< "m/s", "rad", "" (for docs and scenario.yaml comments)
  std::string description;           ///< one line for docs
};

/// The `controller` keys every law may have besides its parameters (when its row allows them):
/// law; c and spacing (uses_spacing); sensing (nearest_sensing). No parameter may be named so.
inline constexpr std::string_view kCommonControllerKeys[] = {"law", "c", "spacing", "sensing"};

struct LawDefinition;

/// A law's parameter values, in the order of its LawDefinition::parameters.
class ParameterValues {
 public:
  /// Every parameter of `law` at its default.
  explicit ParameterValues(const LawDefinition& law);

  const LawDefinition& law() const { return *law_; }
  bool has(std::string_view name) const;
  /// The spec of a parameter. Throws std::out_of_range for a name the law does not have (so
  /// do all accessors below).
  const ParameterSpec& spec(std::string_view name) const;
  /// number, angle or integer.
  double number(std::string_view name) const;
  bool flag(std::string_view name) const;
  std::size_t choice(std::string_view name) const;
  const std::string& choice_name(std::string_view name) const;
  std::optional<double> optional_number(std::string_view name) const;
  /// Sets a value (a choice by index, a boolean as 0/1, an absent optional as NaN). Not
  /// validated: the loader validates what comes from files.
  void set(std::string_view name, double value);
  /// Sets a choice by its name. Throws std::out_of_range for a name not among its choices.
  void set_choice(std::string_view name, std::string_view choice);
  std::span<const double> values() const { return values_; }

  /// Same law and the same values (two absent optionals are equal).
  friend bool operator==(const ParameterValues& a, const ParameterValues& b);

 private:
  std::size_t index_of(std::string_view name) const;
  const LawDefinition* law_;
  std::vector<double> values_;
};

/// How formation_error is measured for a law (summary.json, docs/metrics.md).
enum class FormationErrorKind {
  group_diameter,  ///< the largest distance between any two robots (rendezvous)
  /// max over the sensed edges (graph edges, or each robot's nearest robot with
  /// `sensing: nearest`) of | ||r_i - r_j|| - spacing_ij |. Only for laws that use_spacing.
  edge_spacing,
};

/// What heading_error measures headings against.
struct HeadingReference {
  enum class Kind {
    none,       ///< headings are free (heading_error is null)
    fixed,      ///< a fixed angle, `value`
    parameter,  ///< the law's angle parameter named `parameter` (e.g. theta_d)
  };
  Kind kind = Kind::none;
  double value = 0.0;     ///< rad, Kind::fixed
  std::string parameter;  ///< Kind::parameter
};

/// What the default formation_error tolerance may depend on.
struct ToleranceInputs {
  int robots = 0;
  /// m: sqrt(c), or the smallest explicit edge spacing when graph.edges carry smaller ones.
  double smallest_spacing = 0.0;
  double robot_radius = 0.0;  ///< m: robots.model.radius
  bool rigid_bodies = false;  ///< box2d: bodies cannot overlap, so they cannot meet at a point
};

/// One row of the law table: everything that differs from law to law. The fields without a
/// natural default (frame, error_kind, heading_reference, default_tolerance, make) start unset,
/// and register_law() refuses a row that leaves any of them so: no law runs on a guess.
struct LawDefinition {
  std::string name;         ///< `controller.law` in scenario files, e.g. "formation_travel"
  std::string equation;     ///< "(11)" for the paper's laws; "" for others
  std::string description;  ///< one line for docs
  std::optional<ObservationFrame> frame;
  /// The law holds a distance sqrt(c) (or an edge's own spacing) on every edge: `controller.c` /
  /// `controller.spacing` apply, and `check` warns about graphs no placement can satisfy.
  bool uses_spacing = false;
  /// `controller.sensing: graph | nearest` applies (whom each robot senses: its graph
  /// neighbours, or its single nearest robot). Otherwise robots sense their graph neighbours.
  bool nearest_sensing = false;
  std::optional<FormationErrorKind> error_kind;
  std::optional<HeadingReference> heading_reference;
  /// formation_error tolerance when metrics.tolerance is not given, m.
  std::function<double(const ToleranceInputs&)> default_tolerance;
  /// A law that moves the group names here its number parameter giving the speed it asks for
  /// (m/s; "u_d" for formation_travel). `converged` then also asks, at every sample from
  /// convergence_time on, heading_error <= metrics.heading_tolerance and a centroid speed within
  /// metrics.speed_tolerance of |speed| (docs/metrics.md). "" = the law does not travel:
  /// `converged` asks formation_error only. Needs a heading reference.
  std::string travel_speed_parameter;
  std::vector<ParameterSpec> parameters;
  /// Makes the evaluator for these parameter values (already validated).
  std::function<std::unique_ptr<Controller>(const ParameterValues&)> make;
};

/// "formation_travel (11)", or the bare name for a law without an equation number.
std::string law_label(const LawDefinition& law);

/// The angle heading_error measures against, rad; absent for HeadingReference::Kind::none.
std::optional<double> heading_reference(const ParameterValues& values);

/// The speed a travelling law asks for (|travel_speed_parameter|), m/s; absent if it does not
/// travel.
std::optional<double> travel_speed(const ParameterValues& values);

/// Adds a law to the table. Throws std::invalid_argument when the name is taken or not a plain
/// identifier ([a-z][a-z0-9_]*), or when the row is incomplete or inconsistent: an unset frame,
/// error kind or heading reference, no factory, no tolerance rule, no description, a parameter
/// without a description or named like a common key (kCommonControllerKeys) or like another of its
/// parameters, a default outside its limits, a choice without choices, a heading parameter that is
/// not an angle parameter, an edge_spacing error without uses_spacing, a travel speed parameter
/// that is not a number parameter or without a heading reference. Call it before loading
/// scenarios (e.g. first thing in main); the table is not locked for concurrent registration.
void register_law(LawDefinition law);

/// The law of that name, or nullptr. The paper's laws are always present.
const LawDefinition* find_law(std::string_view name);

/// Every registered law in registration order (the paper's first).
std::vector<const LawDefinition*> registered_laws();

}  // namespace swarmbox
