// The scenario: everything a run needs to know, loaded once and never changed during the run
// (the "model" of MuJoCo's model/data split). Defaults live here and only here; each field
// carries its unit. The YAML loader (scenario_yaml.hpp) fills it, `scenarios/README.md` documents
// every key, and `write_scenario_yaml` writes it back fully resolved.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "controllers/controller.hpp"

#include "sim/recording/recording_sink.hpp"

namespace swarmbox {

enum class Physics { box2d, kinematic };

/// Whom each robot senses (`controller.sensing`, for laws whose row allows nearest_sensing, e.g.
/// the invariant law (13), docs/reproduction.md #5).
enum class Sensing {
  graph,    ///< the robots of the communication graph (ring = cyclic sensing)
  nearest,  ///< the single nearest robot, as the paper's text says for law (13)
};

enum class GraphKind { complete, ring, edges, k_nearest, disk };

enum class Layout { random_disk, grid, circle };

struct Pose {
  double x = 0.0;      ///< m
  double y = 0.0;      ///< m
  double theta = 0.0;  ///< rad, counter-clockwise from the x axis
};

/// Robot i hears robot j (information flows from j to i), the paper's g_ij = 1.
struct Edge {
  int i = 0;
  int j = 0;
  /// Desired distance of this edge, m; NaN = use the controller's sqrt(c).
  double spacing = std::numeric_limits<double>::quiet_NaN();
};

/// How a command (u, omega) whose wheel speeds u -+ omega b/2 exceed max_wheel_speed is brought
/// within the limit (box2d; kinematic with `kinematic.saturate`).
enum class WheelSaturation {
  /// Scale u and omega by one factor (the curvature omega/u is kept); the default: measured
  /// best of the per-robot mappings on box2d fig3 (docs/reproduction.md #10).
  curvature,
  /// Keep omega (clipped to +-2 max_wheel_speed / b), give u what the wheels have left: the
  /// law's turn-rate loop, which steers the headings, is kept whole (docs/reproduction.md #10).
  turn_first,
  /// Scale every robot's (u, omega) by one factor, the smallest that brings every robot's
  /// wheels within the limit: the closed loop's own paths at a slower pace (a change of time
  /// scale, which an autonomous law cannot tell), so box2d follows the kinematic run. Needs one
  /// number shared by the team each period (docs/reproduction.md #10).
  group,
};

/// How the two wheels share their traction limit max_wheel_force when the drive asks for more
/// than a wheel can give (box2d; the kinematic backend has no forces).
enum class Traction {
  /// A force against the robot's motion (braking) is given first, from both wheels' limits
  /// together, and the turn gets what is left; otherwise as independent. So a robot told to stop
  /// while its turn command swings stops, rather than coasting on with both wheels spent on the
  /// turn (docs/reproduction.md #13). The default.
  brake_first,
  /// Each wheel's force clipped to +-max_wheel_force on its own: a turn that saturates both
  /// wheels leaves nothing to brake or accelerate with. The drive the paper/ scenarios were
  /// measured with, which they pin.
  independent,
};

struct RobotModel {
  double radius = 0.2;            ///< circular footprint radius, m
  double wheel_base = 0.3;        ///< distance between the two drive wheels, m
  double mass = 4.0;              ///< kg
  double max_wheel_speed = 2.0;   ///< wheel rim speed limit, m/s (box2d; kinematic if saturate)
  double max_wheel_force = 20.0;  ///< traction force limit per wheel, N (box2d)
  double lateral_friction = 0.8;  ///< sideways grip coefficient (x weight share), 1 (box2d)
  WheelSaturation saturation = WheelSaturation::curvature;
  Traction traction = Traction::brake_first;
  /// Optional convex footprint polygon in the body frame (x forward), m; empty = circle.
  std::vector<Eigen::Vector2d> footprint;
};

/// robots.generate: seeded placement of many robots.
struct GenerateSpec {
  int count = 0;  ///< number of robots
  Layout layout = Layout::random_disk;
  double radius = 10.0;              ///< disk/circle radius; grid: half-width of the square, m
  double min_spacing = 1.0;          ///< minimum centre distance between robots, m
  Eigen::Vector2d center{0.0, 0.0};  ///< m
  std::optional<double> heading;     ///< rad; absent = random (random_disk) or outward (circle)
};

/// One entry of robots.groups: robots sharing one model, placed by explicit poses or by
/// `generate`. Robot ids run in group order; every group's poses are in Scenario::poses.
struct RobotGroup {
  /// robots.model with the group's own model keys applied (saturation is the team's: the one of
  /// Scenario::model, since `group` saturation scales the whole team by one factor).
  RobotModel model;
  std::optional<GenerateSpec> generate;  ///< absent = the group's poses were given
  int first = 0;                         ///< id of the group's first robot
  int count = 0;                         ///< robots first .. first + count - 1
};

struct GraphSpec {
  GraphKind kind = GraphKind::complete;
  std::vector<Edge> edges;  ///< kind == edges
  bool undirected = false;  ///< kind == edges: also add the reverse of every edge
  int k = 4;                ///< kind == k_nearest: neighbours per robot
  double radius = 2.0;      ///< kind == disk: communication radius, m
};

/// `controller.law` when a file does not say.
inline constexpr std::string_view kDefaultLaw = "formation_travel";

/// The control law (a row of the law table, controllers/controller.hpp) and its values.
struct ControllerSpec {
  /// kDefaultLaw with every parameter at its default.
  ControllerSpec();
  /// Switches to the registered law `name` with its parameters at their defaults (c and sensing
  /// stay). Throws std::invalid_argument for a name that is not registered.
  void set_law(std::string_view name);
  const LawDefinition& law() const { return parameters.law(); }

  /// The law's own parameters (its row's ParameterSpecs), validated by the loader.
  ParameterValues parameters;
  /// Equilibrium SQUARED distance of eqs. (8)/(10), m^2; the spacing is sqrt(c). Only laws that
  /// use_spacing read it (`controller.c` / `controller.spacing`).
  double c = 8.0;
  /// Only laws with nearest_sensing may sense the nearest robot; the others sense the graph.
  Sensing sensing = Sensing::graph;
};

enum class AlphaConvention {
  heading_to_obstacle,  ///< alpha_o = angle(d_o) - theta_i: from t_i to d_o (docs/reproduction.md
                        ///< #6)
  /// alpha_o = theta_i - angle(d_o) (default): law (14) then settles with the obstacle on the
  /// right and u = +k_u, i.e. the robot drives forwards around it; with heading_to_obstacle it
  /// settles with u = -k_u and reverses around it (scenarios/README.md, avoidance.alpha).
  obstacle_to_heading,
};

/// How a robot keeps clear of obstacles and of other robots (`avoidance.strategy`).
enum class AvoidanceStrategy {
  /// Section V as printed: the switch (14) hands the robot to law (14) while an obstacle is in
  /// detection. Robots see only obstacles (unless sensor.detect_robots), neighbours keep apart
  /// only through the law's repulsion along graph edges.
  paper,
  /// A control-barrier-function safety filter on the law's command (default): the law runs
  /// always; a robot's (u, omega) is changed, minimally, only when its look-ahead point would
  /// close on a scanned obstacle or robot faster than the barrier allows, and the blocked part of
  /// the command is turned along the surface so the robot slides past instead of stalling
  /// (controllers/avoidance.hpp, docs/avoidance.md). The scan then sees robots too.
  cbf,
};

/// Obstacle and robot avoidance (`avoidance`). Absent in the file = disabled.
struct AvoidanceSpec {
  bool enabled = false;
  AvoidanceStrategy strategy = AvoidanceStrategy::cbf;
  // strategy cbf (controllers/avoidance.hpp):
  double clearance = 0.1;   ///< m kept between a robot's body and any scanned surface
  double look_ahead = 0.2;  ///< m ahead of the centre: the point the filter steers, > 0
  double decay = 2.0;       ///< 1/s, barrier rate gamma: the clearance may close at gamma * h
  double influence = 1.0;   ///< m of margin within which a blocked command is turned to slide
  /// A neighbour the robot's scan sees something in front of (line of sight blocked) is treated
  /// as at its spacing: that edge neither pulls nor pushes, so the group may split round an
  /// obstacle and re-form after it. Off by default: robots in the scan occlude too.
  bool occlusion = false;
  /// s a robot in avoidance may stay slower than 0.1 m/s before it escapes: it
  /// then drives its law with every edge at rest (the travel term alone) through the filter,
  /// until nothing has been within `influence` for 1 s. 0 = never.
  double escape_after = 0.0;
  /// Boundary following (controllers/avoidance.hpp SafetyFilterParameters): s a robot may be
  /// held at a surface before it follows it (0 = never), the least speed asked while following,
  /// m/s, and the longest one following may last, s.
  double follow_after = 1.0;
  double follow_speed = 0.25;
  double follow_max = 20.0;
  // strategy paper (Section V):
  double r_detection = 2.0;  ///< enter avoidance when ||d_o|| <= r_detection (and u cos a_o > 0), m
  double k_u = 0.5;          ///< eq. (14) speed, m/s
  /// Leave avoidance only once ||d_o|| > r_exit or the predicate's heading part fails for
  /// min_dwell; r_exit defaults to r_detection (no distance hysteresis). m
  std::optional<double> r_exit;
  double min_dwell = 0.5;  ///< minimum time in avoidance before switching back, s
  /// Sign convention of alpha_o fed to law (14) and the predicate (docs/reproduction.md #6 defines
  /// alpha_o as heading_to_obstacle; the default flips it so the robot drives forwards around).
  AlphaConvention alpha = AlphaConvention::obstacle_to_heading;
};

struct SensorSpec {
  int rays = 36;                   ///< beams, evenly spread over fov
  double range = 3.0;              ///< m
  double fov = 6.283185307179586;  ///< field of view centred on the heading, rad (2 pi = 360 deg)
  double noise_std = 0.0;          ///< Gaussian range noise, m
  bool detect_robots = false;      ///< rays also hit other robots
  double period = 0.0;             ///< update period, s; 0 = every control step
};

/// Measurement and actuation noise (`noise`). All zero (the default) = exact measurements and
/// wheels: the run is byte-identical to one without the key. Draws come from the per-(seed,
/// robot, purpose, counter) streams of sim/base/random.hpp (docs/noise.md says which).
struct NoiseSpec {
  double range_std = 0.0;    ///< Gaussian noise on each measured neighbour distance, m
  double bearing_std = 0.0;  ///< Gaussian noise on each measured neighbour bearing, rad
  double heading_std = 0.0;  ///< Gaussian noise on a robot's measurement of its own heading, rad
  double wheel_std = 0.0;    ///< multiplicative Gaussian noise on each commanded wheel speed, 1
  bool neighbours() const { return range_std > 0.0 || bearing_std > 0.0; }
  bool any() const { return neighbours() || heading_std > 0.0 || wheel_std > 0.0; }
};

/// Communication (`comm`): what reaches a robot of its neighbours, and how late. All zero (the
/// default) = every neighbour's current state, every control period.
struct CommSpec {
  /// Probability that a neighbour's message is lost in a control period, [0, 1). A robot then
  /// uses the last message it received from that neighbour (docs/noise.md).
  double dropout = 0.0;
  /// Age of the neighbour information a law uses, s: a whole number of control periods.
  double delay = 0.0;
  bool any() const { return dropout > 0.0 || delay > 0.0; }
};

enum class ObstacleShape { circle, box, polygon };

struct Obstacle {
  ObstacleShape shape = ObstacleShape::circle;
  Eigen::Vector2d center{0.0, 0.0};       ///< circle, box: m
  double radius = 0.0;                    ///< circle: m
  Eigen::Vector2d size{0.0, 0.0};         ///< box: full width and height, m
  double angle = 0.0;                     ///< box: rad
  std::vector<Eigen::Vector2d> vertices;  ///< polygon: world coordinates, m
};

/// An `obstacles` entry `generate: {...}`: a field of random obstacles, expanded by the loader
/// (sim/scenario/obstacle_field.hpp) from (seed, entry, draw counter) into Scenario::obstacles.
struct ObstacleFieldSpec {
  int count = 0;  ///< obstacles to place, >= 1
  /// Shapes to draw from, each equally likely; default all three.
  std::vector<ObstacleShape> kinds{ObstacleShape::circle, ObstacleShape::box,
                                   ObstacleShape::polygon};
  /// Range of a circle's diameter, a box's sides, a polygon's circumscribed diameter, m.
  double size_min = 0.4;
  double size_max = 2.5;
  Eigen::Vector2d region_min{0.0, 0.0};  ///< obstacle centres lie in [region_min, region_max], m
  Eigen::Vector2d region_max{0.0, 0.0};
  double clearance = 1.0;  ///< min gap from every robot's start footprint, m
  double spacing = 0.5;    ///< min gap from every other obstacle placed before it, m
  int entry = 0;           ///< index of the entry in the file's `obstacles` list
  /// Filled by the loader: the generated obstacles are Scenario::obstacles[first, first + count).
  int first = 0;
};

/// Optional rectangular arena: four static walls around [min, max].
struct ArenaSpec {
  bool enabled = false;
  Eigen::Vector2d min{-50.0, -50.0};  ///< m
  Eigen::Vector2d max{50.0, 50.0};    ///< m
  double wall_thickness = 0.5;        ///< m
};

struct RecordSpec {
  double every = 0.05;  ///< trajectory sample period, s (rounded to a whole number of steps)
  RecordFormat format = RecordFormat::csv;  ///< trajectory.csv or trajectory.h5
  std::vector<int> robots;  ///< the robots recorded, ascending; empty = all (hdf5 only)
};

struct MetricsSpec {
  /// formation_error tolerance for `converged`, m; absent = the documented default.
  std::optional<double> tolerance;
  /// heading_error tolerance for `converged` of a law that travels (formation_travel), rad.
  double heading_tolerance = 0.05;
  /// Centroid speed tolerance for `converged` of a law that travels, m/s; absent = 5 % of
  /// |u_d| (at least 0.001 m/s).
  std::optional<double> speed_tolerance;
};

/// How the kinematic backend integrates a control period (`kinematic.integrator`).
enum class KinematicIntegrator {
  /// adaptive for teams of at most `adaptive_up_to` robots, hold above (the default).
  automatic,
  /// The law evaluated continuously (closed loop), adaptive Dormand-Prince 5(4) to `tolerance`.
  adaptive,
  /// The law evaluated continuously, one classic Runge-Kutta 4 step per period (4 evaluations).
  rk4,
  /// Sampled data: the period's command held (zero-order hold, as box2d and a digital controller
  /// do) and the unicycle moved exactly along its arc; one law evaluation per period.
  hold,
};

struct KinematicSpec {
  /// Local error tolerance per internal step of the adaptive integrator (m and rad, scaled by
  /// 1 + |value|).
  double tolerance = 1e-6;
  /// Smallest internal step, s: a step this short is accepted even if its error estimate is
  /// too large (a law sliding along its own discontinuity chatters at this time scale instead
  /// of stalling the run), and bearing jumps are located in time to within it.
  double min_step = 1e-5;
  /// Teams of at most this many robots have each jump of eq. (4)'s bearing located in time to
  /// within min_step (accurate, and cheap when jumps are rare); larger swarms take the jumps
  /// at internal step ends (cheap when some bearing jumps nearly every step).
  int locate_jumps_up_to = 32;
  /// The integrator; `automatic` picks adaptive for teams of at most adaptive_up_to robots and
  /// hold for larger swarms (its error and speed are in docs/performance.md, "The kinematic
  /// backend at scale").
  KinematicIntegrator integrator = KinematicIntegrator::automatic;
  /// With integrator `automatic`: teams of at most this many robots are integrated adaptively
  /// (the tolerance above); larger swarms hold each period's command (integrator `hold`).
  int adaptive_up_to = 1000;
  /// Wheel-speed saturation as in box2d (off = the paper's unbounded model).
  bool saturate = false;
};

struct Scenario {
  std::string name = "unnamed";
  std::string source;  ///< file the scenario came from ("" when built in code)
  /// What the loader found odd but valid, one located line each ("f.yaml:7:12:
  /// robots.poses.0.2: warning: an angle of 90 rad ... looks like degrees"); commands print them.
  std::vector<std::string> warnings;
  double duration = 10.0;  ///< simulated time, s
  double dt = 0.01;        ///< control period, s
  std::uint64_t seed = 1;
  /// Threads one run splits the stages of its step over (the ray scan, the k-nearest graph, the
  /// law evaluation; a few hundred robots a thread at least, so small teams use one). Not a file
  /// key: results never depend on it (tests/sim/run/test_paper_box2d.cpp checks 1, 2 and 3).
  int threads = 2;
  Physics physics = Physics::box2d;
  /// The robots' model; with `groups`, the default each group's model starts from.
  RobotModel model;
  std::vector<Pose> poses;  ///< explicit poses; filled from `generate` when given
  std::optional<GenerateSpec> generate;
  /// robots.groups (mixed robots); empty = every robot has `model` (robots.poses / generate).
  std::vector<RobotGroup> groups;
  GraphSpec graph;
  ControllerSpec controller;
  AvoidanceSpec avoidance;
  SensorSpec sensor;
  NoiseSpec noise;
  CommSpec comm;
  std::vector<Obstacle> obstacles;  ///< explicit and generated, in file order
  /// The `generate` entries that obstacles came from (already expanded into `obstacles`).
  std::vector<ObstacleFieldSpec> obstacle_fields;
  ArenaSpec arena;
  RecordSpec record;
  MetricsSpec metrics;
  KinematicSpec kinematic;

  int robot_count() const { return static_cast<int>(poses.size()); }
  /// Whether the robots come in groups (robots.groups), each with its own model.
  bool mixed() const { return !groups.empty(); }
  /// The group robot `robot` belongs to (0 without groups).
  int group_of(int robot) const;
  /// Robot `robot`'s model: its group's, or `model` without groups.
  const RobotModel& robot_model(int robot) const;
  /// Number of control steps, rounded to the nearest whole step.
  std::int64_t step_count() const;
  /// comm.delay in control steps (the loader makes it a whole number of them).
  std::int64_t delay_steps() const;
  /// Control steps between two trajectory samples (>= 1).
  std::int64_t record_stride() const;
};

/// Whether anything in the run draws on `seed`: a random_disk layout, a generated obstacle field,
/// ray noise (with avoidance on, the only time rays are cast), `noise`, or `comm.dropout`. If not,
/// every seed gives the same run (`sweep` says so when --seeds asks for several).
bool depends_on_seed(const Scenario& scenario);

const char* to_string(Physics);
const char* to_string(Sensing);
const char* to_string(GraphKind);
const char* to_string(Layout);
const char* to_string(ObstacleShape);
const char* to_string(AlphaConvention);
const char* to_string(AvoidanceStrategy);

/// Whether the ray scan also hits robots: sensor.detect_robots, or an avoidance strategy other
/// than paper (those keep robots clear of every robot they scan).
bool scan_detects_robots(const Scenario& scenario);
const char* to_string(WheelSaturation);
const char* to_string(Traction);
const char* to_string(KinematicIntegrator);

}  // namespace swarmbox
