#include "sim/run/control_stage.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "controllers/laws.hpp"

namespace swarmbox {

namespace {
/// Fewer robots than this per thread have their commands evaluated on the calling thread alone.
constexpr std::size_t kMinRobotsPerThread = 512;

/// The radius of the robot's footprint: its circle, or the circumradius of its polygon.
double body_radius(const RobotModel& model) {
  double r = model.footprint.empty() ? model.radius : 0.0;
  for (const Eigen::Vector2d& v : model.footprint) r = std::max(r, v.norm());
  return r;
}

}  // namespace

ControlStage::ControlStage(const Scenario& scenario, const CommunicationGraph& graph,
                           bool within_period)
    : scenario_(scenario),
      graph_(graph),
      law_(scenario.controller.law()),
      controller_(law_.make(scenario.controller.parameters)),
      nearest_sensing_(scenario.controller.sensing == Sensing::nearest),
      branch_period_(controller_->branch_period()),
      hold_branches_(within_period && branch_period_ > 0.0),
      c_(scenario.controller.c),
      spacing_(std::sqrt(scenario.controller.c)),
      supervisor_params_{scenario.avoidance.r_detection,
                         scenario.avoidance.r_exit.value_or(scenario.avoidance.r_detection),
                         scenario.avoidance.min_dwell},
      cbf_(scenario.avoidance.enabled && scenario.avoidance.strategy == AvoidanceStrategy::cbf),
      filter_params_{body_radius(scenario.model),
                     scenario.avoidance.clearance,
                     scenario.avoidance.look_ahead,
                     scenario.avoidance.decay,
                     scenario.avoidance.influence,
                     scenario.avoidance.follow_after,
                     SafetyFilterParameters{}.follow_stall,
                     scenario.avoidance.follow_speed,
                     SafetyFilterParameters{}.follow_margin,
                     scenario.avoidance.follow_max},
      supervisors_(static_cast<std::size_t>(scenario.robot_count())),
      avoiding_(static_cast<std::size_t>(scenario.robot_count()), 0),
      occlusion_(cbf_ && scenario.avoidance.occlusion),
      escape_params_{cbf_ ? scenario.avoidance.escape_after : 0.0},
      most_neighbours_(std::max<std::size_t>(1, nearest_sensing_ ? 1 : graph.most_neighbours())),
      views_(most_neighbours_),
      info_(scenario, most_neighbours_, law_.frame == ObservationFrame::inertial),
      actuated_(scenario.noise.wheel_std > 0.0 ? static_cast<std::size_t>(scenario.robot_count())
                                               : 0) {
  if (cbf_ && scenario.mixed()) {
    body_radii_.resize(static_cast<std::size_t>(scenario.robot_count()));
    for (int i = 0; i < scenario.robot_count(); ++i)
      body_radii_[static_cast<std::size_t>(i)] = body_radius(scenario.robot_model(i));
  }
  if (scenario.avoidance.enabled)  // the sensor exists (simulation.cpp)
    for (int k = 0; k < std::max(0, scenario.sensor.rays); ++k)
      ray_angles_.push_back(ray_angle(scenario.sensor, k));
  if (scenario.avoidance.enabled && !nearest_sensing_ && !graph.time_varying()) {
    // Observation::heard_by: the graph's rows transposed, once (the graph is fixed).
    const int n = graph.robot_count();
    hearer_offsets_.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i)
      for (int j : graph.neighbours(i)) ++hearer_offsets_[static_cast<std::size_t>(j) + 1];
    for (int j = 0; j < n; ++j)
      hearer_offsets_[static_cast<std::size_t>(j) + 1] +=
          hearer_offsets_[static_cast<std::size_t>(j)];
    hearers_.resize(static_cast<std::size_t>(hearer_offsets_.back()));
    std::vector<int> fill(hearer_offsets_.begin(), hearer_offsets_.end() - 1);
    for (int i = 0; i < n; ++i)
      for (int j : graph.neighbours(i))
        hearers_[static_cast<std::size_t>(fill[static_cast<std::size_t>(j)]++)] = i;
  }
  if (cbf_) {
    filters_.resize(static_cast<std::size_t>(scenario.robot_count()));
    escapes_.resize(filters_.size());
    if (occlusion_ || escape_params_.after > 0.0)
      relaxed_.resize(filters_.size() * most_neighbours_, 0);
  }
}

void ControlStage::run(std::span<const RobotState> states,
                       std::span<const ObstacleReading> readings, std::span<const double> ranges,
                       std::span<const int> nearest, double time,
                       std::span<UnicycleCommand> commands,
                       std::span<const UnicycleCommand> external) {
  const double dt = scenario_.dt;
  const int n = static_cast<int>(states.size());
  time_ = time;
  nearest_ = nearest;
  // (Before the supervisor: neither reads what the other writes.)
  if (info_.active() || info_.wheel_noise())
    info_.receive(std::llround(time / dt), states, graph_,
                  nearest_sensing_ ? nearest : std::span<const int>());
  ranges_ = ranges;
  held_ = commands;
  // Section V's supervisor: a robot in avoidance holds law (14)'s command for the period.
  const bool supervise = !readings.empty() && !cbf_;
  if (cbf_) std::fill(avoiding_.begin(), avoiding_.end(), 0);  // the law first, then the filter
  if (hold_branches_ && external.empty())
    branch_.resize(nearest_sensing_ ? states.size() : graph_.edge_count());
  const std::size_t blocks = pool_ ? pool_->blocks(states.size(), kMinRobotsPerThread) : 1;
  if (!external.empty() || !relaxed_.empty()) {
    // A controller outside swarmbox (no law, no branch to hold), or strategy cbf's relaxed
    // edges (made over all robots between the branches and the law): pass by pass.
    if (supervise) {
      const auto block = [&](std::size_t b, std::size_t first, std::size_t last) {
        supervise_block(states, readings, commands, b, first, last);
      };
      for_blocks(pool_, states.size(), kMinRobotsPerThread, block);
    }
    if (!external.empty()) {
      for (int i = 0; i < n; ++i)
        if (!avoiding_[i]) commands[i] = external[i];
    } else {
      rebranch(states);                // the branches at the period's start
      relax_edges(states);             // (cbf) the edges the law sees at rest this period
      law_commands(states, commands);  // (avoiding robots keep theirs: held_ is `commands`)
    }
  } else {
    // Each robot's mode, branches and command depend only on the states and its own inputs,
    // and each is written only for its own robot: the three passes in one split over the
    // pool (one wake-up), block by block, each block with its own neighbour scratch.
    const std::size_t known = hold_branches_ ? remembered_edges(states) : 0;
    const auto block = [&](std::size_t b, std::size_t first, std::size_t last) {
      if (supervise) supervise_block(states, readings, commands, b, first, last);
      if (hold_branches_) rebranch_block(states, first, last, b, known);
      law_block(states, commands, {}, b, first, last);
    };
    for_blocks(pool_, states.size(), kMinRobotsPerThread, block);
  }
  // The blocks' switches and avoiding robots, added in block order (the time in avoidance is
  // dt added once per avoiding robot, the same sum in any order).
  if (supervise)
    for (std::size_t b = 0; b < blocks; ++b) {
      avoidance_switches_ += block_counts_[b].first;
      for (std::int64_t k = 0; k < block_counts_[b].second; ++k) time_in_avoidance_ += dt;
    }
  if (cbf_ && !ranges.empty()) filter(states, commands);
}

void ControlStage::supervise_block(std::span<const RobotState> states,
                                   std::span<const ObstacleReading> readings,
                                   std::span<UnicycleCommand> commands, std::size_t b,
                                   std::size_t first, std::size_t last) {
  const double dt = scenario_.dt;
  const bool flip = scenario_.avoidance.alpha == AlphaConvention::obstacle_to_heading;
  std::int64_t switches = 0, avoiding = 0;
  for (std::size_t i = first; i < last; ++i) {
    const ObstacleReading& reading = readings[i];
    // alpha_o (an atan2) only where it is used: the predicate reads it only for an obstacle in
    // range (detection_sec5 tests the distance first), and law (14) only in avoidance.
    const auto alpha_of = [&] {
      const double alpha_o = alpha_o_of(reading.d_o, states[i].theta);
      return flip ? -alpha_o : alpha_o;
    };
    const bool in_range = reading.detected && (reading.distance <= supervisor_params_.r_detection ||
                                               reading.distance <= supervisor_params_.r_exit);
    const double alpha_o = in_range ? alpha_of() : std::numeric_limits<double>::quiet_NaN();
    if (update_supervisor(supervisors_[i], reading.detected, reading.distance, states[i].u, alpha_o,
                          supervisor_params_, dt))
      ++switches;
    avoiding_[i] = supervisors_[i].avoiding;
    if (avoiding_[i]) {
      commands[i] = avoidance_eq14(in_range ? alpha_o : alpha_of(), scenario_.avoidance.k_u);
      ++avoiding;
    }
  }
  block_counts_[b] = {switches, avoiding};
}

void ControlStage::relax_edges(std::span<const RobotState> states) {
  if (relaxed_.empty()) return;
  const double dt = scenario_.dt;
  const std::size_t beams = ray_angles_.size();
  for_each_robot(states, [&](int i, const auto& observe) {
    const std::size_t robot = static_cast<std::size_t>(i);
    // The filter was active last period (supervisors_ holds it) and the robot is slow: stalled.
    const bool escaping = update_escape(escapes_[robot], supervisors_[robot].avoiding,
                                        states[robot].u, escape_params_, dt);
    char* flags = relaxed_.data() + robot * most_neighbours_;
    const Observation o = observe(i);
    const bool scan = occlusion_ && !ranges_.empty();
    const std::span<const double> ranges =
        scan ? ranges_.subspan(robot * beams, beams) : std::span<const double>();
    const double cos_t = std::cos(states[robot].theta), sin_t = std::sin(states[robot].theta);
    for (std::size_t e = 0; e < o.neighbours.size(); ++e) {
      const NeighbourView& view = o.neighbours[e];
      bool relax = escaping;
      if (!relax && scan) {
        // The neighbour in the robot's own frame (as its scan is).
        Eigen::Vector2d d = view.relative;
        if (std::isnan(d.x())) {
          const Eigen::Vector2d w = view.position - o.position;
          d = {cos_t * w.x() + sin_t * w.y(), -sin_t * w.x() + cos_t * w.y()};
        }
        const double body = body_radii_.empty() ? filter_params_.radius
                                                : body_radii_[static_cast<std::size_t>(view.id)];
        relax = occluded(ranges, ray_angles_, std::atan2(d.y(), d.x()), d.norm(), body);
      }
      flags[e] = relax ? 1 : 0;
    }
    return true;
  });
}

void ControlStage::filter(std::span<const RobotState> states, std::span<UnicycleCommand> commands) {
  // Strategy cbf: each robot's command at the period's start through the safety filter on its
  // own scan; a robot whose command it changed holds the filtered one for the period (a mode
  // `avoid` sample), the others follow their law inside the period.
  const std::size_t beams = ray_angles_.size();
  const double dt = scenario_.dt;
  SafetyFilterParameters params = filter_params_;
  for (std::size_t i = 0; i < states.size(); ++i) {
    bool active = false;
    if (!body_radii_.empty()) params.radius = body_radii_[i];  // robots.groups: its own body
    commands[i] = safety_filter(commands[i], ranges_.subspan(i * beams, beams), ray_angles_, params,
                                dt, filters_[i], &active);
    if (active != (supervisors_[i].avoiding)) {
      supervisors_[i].avoiding = active;
      ++avoidance_switches_;
    }
    avoiding_[i] = active ? 1 : 0;
    if (active) time_in_avoidance_ += dt;
  }
}

namespace {

/// Builds robot i's Observation at one set of states into the stage's scratch. Made once per pass
/// over the robots and specialised on what the law observes (frame), whom robots sense (graph
/// row or nearest robot) and whether branches are held, so the per-robot code has no branches on
/// them and reads its inputs from locals.
template <bool kInertial, bool kNearest, bool kHold>
class Observer {
 public:
  struct Inputs {
    std::span<const RobotState> states;
    const CommunicationGraph* graph;
    const int* nearest;      // kNearest: each robot's nearest robot (-1 = none)
    const double* c;         // kNearest: controller.c
    const double* spacing;   // kNearest: sqrt(controller.c)
    const double* branches;  // kHold: per sensed edge (graph edge, or robot for nearest)
    NeighbourView* views;    // scratch, the fields the frame does not observe NaN
    double time, dt;
    const NeighbourInformation* info;          // `noise` / `comm`; nullptr = exact current states
    std::span<const double> ranges;            // robots x beams, or empty (no sensor)
    std::span<const double> ray_angles;        // beams
    std::span<const std::uint8_t> robot_hits;  // robots x beams, or empty
    std::span<const std::int32_t> robot_ids;   // robots x beams, or empty
    std::span<const int> hearer_offsets;       // robots + 1, or empty (Observation::heard_by)
    std::span<const int> hearers;
    const double* cos_theta;  // kInertial: of each state's heading; nullptr = none
    const double* sin_theta;
  };
  explicit Observer(const Inputs& in) : in_(in) {}

  // Inlined into each pass (GCC called it out of line: its call and frame were a fifth of it).
  [[gnu::always_inline]] Observation operator()(int i) const {
    if (in_.info) return realistic(i);
    const int* ids;
    const double* c;
    const double* spacing;
    std::size_t count, slot;
    if constexpr (kNearest) {
      ids = in_.nearest + i;
      c = in_.c;
      spacing = in_.spacing;
      count = *ids >= 0 ? 1 : 0;
      slot = static_cast<std::size_t>(i);
    } else {
      const auto row = in_.graph->neighbours(i);
      ids = row.data();
      c = in_.graph->edge_c(i).data();
      spacing = in_.graph->edge_spacing(i).data();
      count = row.size();
      slot = in_.graph->row_start(i);
    }
    const RobotState& me = in_.states[i];
    Observation o;
    o.robot = i;
    o.time = in_.time;
    o.dt = in_.dt;
    [[maybe_unused]] double cos_t = 0.0, sin_t = 0.0;
    if constexpr (kInertial) {
      o.position = {me.x, me.y};
      o.theta = me.theta;
      if (in_.cos_theta) {
        o.cos_theta = in_.cos_theta[i];
        o.sin_theta = in_.sin_theta[i];
      }
    } else {
      cos_t = std::cos(me.theta);
      sin_t = std::sin(me.theta);
    }
    for (std::size_t e = 0; e < count; ++e) {
      NeighbourView& view = in_.views[e];
      const RobotState& other = in_.states[ids[e]];
      if constexpr (kInertial) {
        view.position = {other.x, other.y};
      } else {  // only the neighbour's position in the robot's own frame [t_i, n_i]
        const double dx = other.x - me.x, dy = other.y - me.y;
        view.relative = {cos_t * dx + sin_t * dy, -sin_t * dx + cos_t * dy};
      }
      view.spacing = spacing[e];
      view.c = c[e];
      if constexpr (kHold) view.branch = in_.branches[slot + e];
      view.id = ids[e];
    }
    o.neighbours = {in_.views, count};
    add_scan(i, o);
    return o;
  }

 private:
  /// operator() with `noise` and `comm`: held (possibly late) messages and noisy measurements.
  Observation realistic(int i) const {
    const NeighbourInformation& info = *in_.info;
    const RobotState& me = in_.states[i];
    Observation o;
    o.robot = i;
    o.time = in_.time;
    o.dt = in_.dt;
    const Eigen::Vector2d r_i(me.x, me.y);
    const double cos_t = std::cos(me.theta), sin_t = std::sin(me.theta);
    if constexpr (kInertial) {
      o.position = r_i;
      o.theta = me.theta + info.heading_noise(i);
    }
    std::size_t slot = 0;
    // One neighbour: `held` is its message's value (nullptr = its current state), `step` the
    // step of the state it carries (which keys the measurement's noise).
    const auto add = [&](std::size_t e, int id, double spacing, double c,
                         const Eigen::Vector2d* held, std::int64_t step) {
      NeighbourView& view = in_.views[e];
      const RobotState& other = in_.states[id];
      const Eigen::Vector2d noise = info.measurement_noise(i, id, step);
      const bool noisy = noise.x() != 0.0 || noise.y() != 0.0;
      if constexpr (kInertial) {
        const Eigen::Vector2d p = held ? *held : Eigen::Vector2d(other.x, other.y);
        view.position =
            noisy ? Eigen::Vector2d(r_i + noisy_relative(p - r_i, noise.x(), noise.y())) : p;
      } else {
        const double dx = other.x - me.x, dy = other.y - me.y;
        const Eigen::Vector2d d =
            held ? *held : Eigen::Vector2d(cos_t * dx + sin_t * dy, -sin_t * dx + cos_t * dy);
        view.relative = noisy ? noisy_relative(d, noise.x(), noise.y()) : d;
      }
      view.spacing = spacing;
      view.c = c;
      if constexpr (kHold) view.branch = in_.branches[slot + e];
      view.id = id;
    };
    std::size_t count = 0;
    if (info.holds_messages()) {
      const auto messages = info.messages(i);
      slot = kNearest ? static_cast<std::size_t>(i) : in_.graph->row_start(i);
      count = messages.size();
      for (std::size_t e = 0; e < count; ++e) {
        const HeldMessage& m = messages[e];
        add(e, m.id, m.spacing, m.c, m.fresh ? nullptr : &m.value, m.step);
      }
    } else if constexpr (kNearest) {
      slot = static_cast<std::size_t>(i);
      if (in_.nearest[i] >= 0) {
        add(0, in_.nearest[i], *in_.spacing, *in_.c, nullptr, info.step());
        count = 1;
      }
    } else {
      const auto row = in_.graph->neighbours(i);
      const auto c = in_.graph->edge_c(i);
      const auto spacing = in_.graph->edge_spacing(i);
      slot = in_.graph->row_start(i);
      count = row.size();
      for (std::size_t e = 0; e < count; ++e)
        add(e, row[e], spacing[e], c[e], nullptr, info.step());
    }
    o.neighbours = {in_.views, count};
    add_scan(i, o);
    return o;
  }

  /// The robot's latest ray scan (Observation::ranges), when it has a sensor.
  void add_scan(int i, Observation& o) const {
    if (in_.ranges.empty()) return;
    o.ranges = in_.ranges.subspan(static_cast<std::size_t>(i) * in_.ray_angles.size(),
                                  in_.ray_angles.size());
    o.ray_angles = in_.ray_angles;
    if (in_.robot_hits.size() == in_.ranges.size())
      o.robot_hits = in_.robot_hits.subspan(static_cast<std::size_t>(i) * in_.ray_angles.size(),
                                            in_.ray_angles.size());
    if (!in_.hearer_offsets.empty()) {
      const auto from = static_cast<std::size_t>(in_.hearer_offsets[static_cast<std::size_t>(i)]);
      const auto to = static_cast<std::size_t>(in_.hearer_offsets[static_cast<std::size_t>(i) + 1]);
      o.heard_by = in_.hearers.subspan(from, to - from);
    }
    if (in_.robot_ids.size() == in_.ranges.size())
      o.robot_ids = in_.robot_ids.subspan(static_cast<std::size_t>(i) * in_.ray_angles.size(),
                                          in_.ray_angles.size());
  }

  Inputs in_;
};

}  // namespace

template <class Visit>
void ControlStage::for_each_robot(std::span<const RobotState> states, Visit&& visit,
                                  std::size_t first, std::size_t last, std::size_t scratch,
                                  Headings headings) const {
  last = std::min(last, states.size());
  const bool given =
      headings.cos_theta.size() == states.size() && headings.sin_theta.size() == states.size();
  NeighbourView* views = views_.data() + scratch * most_neighbours();
  const auto pass = [&]<bool kInertial, bool kNearest, bool kHold>() {
    using Builder = Observer<kInertial, kNearest, kHold>;
    const Builder observe(typename Builder::Inputs{
        states, &graph_, nearest_.data(), &c_, &spacing_, branch_.data(), views, time_,
        scenario_.dt, info_.active() ? &info_ : nullptr, ranges_, ray_angles_, robot_hits_,
        robot_ids_, hearer_offsets_, hearers_, given ? headings.cos_theta.data() : nullptr,
        given ? headings.sin_theta.data() : nullptr});
    for (int i = static_cast<int>(first); i < static_cast<int>(last); ++i)
      if (!visit(i, observe)) return;
  };
  const bool inertial = law_.frame == ObservationFrame::inertial;
  if (inertial && !nearest_sensing_ && hold_branches_)
    return pass.template operator()<true, false, true>();
  if (inertial && !nearest_sensing_) return pass.template operator()<true, false, false>();
  if (inertial && hold_branches_) return pass.template operator()<true, true, true>();
  if (inertial) return pass.template operator()<true, true, false>();
  if (!nearest_sensing_ && hold_branches_) return pass.template operator()<false, false, true>();
  if (!nearest_sensing_) return pass.template operator()<false, false, false>();
  if (hold_branches_) return pass.template operator()<false, true, true>();
  return pass.template operator()<false, true, false>();
}

void ControlStage::law_block(std::span<const RobotState> states, std::span<UnicycleCommand> out,
                             Headings headings, std::size_t scratch, std::size_t first,
                             std::size_t last) const {
  NeighbourView* views = views_.data() + scratch * most_neighbours();
  for_each_robot(
      states,
      [&](int i, const auto& observe) {
        if (avoiding_[i]) {
          out[i] = held_[i];
          return true;
        }
        const Observation o = observe(i);
        if (!relaxed_.empty()) {
          // An edge at rest: the neighbour where it is seen, at the edge's spacing (k_d = 0).
          const char* flags = relaxed_.data() + static_cast<std::size_t>(i) * most_neighbours_;
          for (std::size_t e = 0; e < o.neighbours.size(); ++e) {
            if (!flags[e]) continue;
            NeighbourView& view = views[e];
            if (!std::isnan(view.relative.x())) {
              const double d = view.relative.norm();
              if (d > 0.0) view.relative *= view.spacing / d;
            } else {
              const Eigen::Vector2d w = view.position - o.position;
              const double d = w.norm();
              if (d > 0.0) view.position = o.position + w * (view.spacing / d);
            }
          }
        }
        out[i] = controller_->command(o);
        return true;
      },
      first, last, scratch, headings);
}

void ControlStage::law_commands(std::span<const RobotState> states, std::span<UnicycleCommand> out,
                                Headings headings) const {
  // Each robot's command depends only on the states and its own inputs: split over the pool,
  // each block with its own neighbour scratch.
  const auto block = [&](std::size_t scratch, std::size_t first, std::size_t last) {
    law_block(states, out, headings, scratch, first, last);
  };
  for_blocks(pool_, states.size(), kMinRobotsPerThread, block);
}

void ControlStage::use_pool(WorkerPool* pool) {
  pool_ = pool;
  views_.resize(most_neighbours() * (pool ? pool->max_blocks() : 1));
  block_counts_.assign(pool ? pool->max_blocks() : 1, {0, 0});
}

void ControlStage::commands(std::span<const RobotState> states,
                            std::span<UnicycleCommand> out) const {
  commands_at_headings(states, {}, {}, out);
}

void ControlStage::commands_at_headings(std::span<const RobotState> states,
                                        std::span<const double> cos_theta,
                                        std::span<const double> sin_theta,
                                        std::span<UnicycleCommand> out) const {
  law_commands(states, out, {cos_theta, sin_theta});
  if (info_.wheel_noise())
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = info_.actuated(static_cast<int>(i), out[i]);
}

std::span<const UnicycleCommand> ControlStage::actuated(std::span<const UnicycleCommand> commands) {
  if (!info_.wheel_noise()) return commands;
  for (std::size_t i = 0; i < commands.size(); ++i)
    actuated_[i] = info_.actuated(static_cast<int>(i), commands[i]);
  return actuated_;
}

bool ControlStage::jump_due(std::span<const RobotState> states) const {
  if (!hold_branches_) return false;
  // Every angle computed here is kept for the next rebranch(), which is most often at these
  // very poses (the period's last step ends here, the next period starts here): see
  // remembered_edges().
  const std::size_t slots = nearest_sensing_ ? states.size() : graph_.edge_count();
  if (remembered_.size() < slots) remembered_.resize(slots);
  if (remembered_poses_.size() != states.size()) remembered_poses_.resize(states.size());
  Pose* poses = remembered_poses_.data();
  RememberedAngle* remembered = remembered_.data();
  if (!info_.active() && law_.frame == ObservationFrame::inertial) {
    // Exact current states: Controller::branch_angle reads the two robots' positions only, so
    // it is given those alone, without building the law's whole observation (observe()): the
    // robot's own pose (its time and dt too) and one view with the neighbour's position, held
    // branch and id; every other field is not observed (NaN, empty).
    Observation o;
    o.time = time_;
    o.dt = scenario_.dt;
    NeighbourView view;
    const double* branches = branch_.data();
    const double period = branch_period_;
    // |raw - branch| below a quarter of a finite period: angle_on_branch's turns are below 0.5,
    // so it returns raw (minus a zero): no jump. Otherwise (or NaN) angle_on_branch decides.
    const double quarter = std::isfinite(period) ? 0.25 * period : 0.0;
    const std::size_t n = states.size();
    for (std::size_t r = 0; r < n; ++r) {
      const int i = static_cast<int>(r);
      const int* ids;
      std::size_t count, slot;
      if (nearest_sensing_) {
        ids = nearest_.data() + r;
        count = *ids >= 0 ? 1 : 0;
        slot = r;
      } else {
        const auto row = graph_.neighbours(i);
        ids = row.data();
        count = row.size();
        slot = graph_.row_start(i);
      }
      const RobotState& me = states[r];
      poses[r] = {me.x, me.y, me.theta};
      o.robot = i;
      o.position = {me.x, me.y};
      o.theta = me.theta;
      for (std::size_t e = 0; e < count; ++e) {
        const int id = ids[e];
        const RobotState& other = states[static_cast<std::size_t>(id)];
        view.position = {other.x, other.y};
        view.branch = branches[slot + e];
        view.id = id;
        const double raw = controller_->branch_angle(o, view);
        remembered[slot + e] = {raw, i, id};
        if (!(std::abs(raw - view.branch) < quarter) &&
            angle_on_branch(raw, view.branch, period) != raw) {
          remembered_edges_ = slot + e + 1;
          for (++r; r < n; ++r) poses[r] = {states[r].x, states[r].y, states[r].theta};
          return true;  // one jump is enough
        }
      }
    }
    remembered_edges_ = slots;
    return false;
  }
  for (std::size_t i = 0; i < states.size(); ++i)
    poses[i] = {states[i].x, states[i].y, states[i].theta};
  std::size_t edges = slots;  // all of them, unless a jump stops the search
  bool due = false;
  for_each_robot(states, [&](int i, const auto& observe) {
    const Observation o = observe(i);
    const std::size_t slot = nearest_sensing_ ? static_cast<std::size_t>(i) : graph_.row_start(i);
    for (std::size_t e = 0; e < o.neighbours.size(); ++e) {
      const NeighbourView& view = o.neighbours[e];
      const double raw = controller_->branch_angle(o, view);
      remembered[slot + e] = {raw, i, view.id};
      if (angle_on_branch(raw, view.branch, branch_period_) != raw) {
        edges = slot + e + 1;
        due = true;
        return false;  // stop: one jump is enough
      }
    }
    return true;
  });
  remembered_edges_ = edges;
  return due;
}

std::size_t ControlStage::remembered_edges(std::span<const RobotState> states) const {
  const std::size_t edges = remembered_edges_;
  remembered_edges_ = 0;  // (used once)
  if (info_.active() || edges == 0 || remembered_poses_.size() != states.size()) return 0;
  // The same bits (a signed zero differs, as its angle may).
  const auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  const Pose* poses = remembered_poses_.data();
  for (std::size_t i = 0; i < states.size(); ++i)
    if (!same(poses[i].x, states[i].x) || !same(poses[i].y, states[i].y) ||
        !same(poses[i].theta, states[i].theta))
      return 0;
  return edges;
}

void ControlStage::rebranch(std::span<const RobotState> states) {
  if (!hold_branches_) return;  // evaluated as is: once per period, or no angle that jumps
  branch_.resize(nearest_sensing_ ? states.size() : graph_.edge_count());
  rebranch_block(states, 0, states.size(), 0, remembered_edges(states));
}

void ControlStage::rebranch_block(std::span<const RobotState> states, std::size_t first,
                                  std::size_t last, std::size_t scratch, std::size_t known) {
  for_each_robot(
      states,
      [&](int i, const auto& observe) {
        const std::size_t slot =
            nearest_sensing_ ? static_cast<std::size_t>(i) : graph_.row_start(i);
        double* branch = branch_.data() + slot;
        if (slot < known) {
          // The last jump_due() computed this robot's angles at these poses: kept if it did
          // all of them (it stops at the first jump) for the neighbours heard now (a
          // time-varying graph may have changed the rows since).
          std::span<const int> ids;
          if (!nearest_sensing_)
            ids = graph_.neighbours(i);
          else if (nearest_[slot] >= 0)
            ids = nearest_.subspan(slot, 1);
          bool kept = slot + ids.size() <= known;
          for (std::size_t e = 0; kept && e < ids.size(); ++e)
            kept = remembered_[slot + e].robot == i && remembered_[slot + e].id == ids[e];
          if (kept) {
            for (std::size_t e = 0; e < ids.size(); ++e) branch[e] = remembered_[slot + e].angle;
            return true;
          }
        }
        const Observation o = observe(i);
        for (std::size_t e = 0; e < o.neighbours.size(); ++e)
          branch[e] = controller_->branch_angle(o, o.neighbours[e]);
        return true;
      },
      first, last, scratch);
}

Observation ControlStage::observe(std::span<const RobotState> states,
                                  std::span<const double> ranges, std::span<const int> nearest,
                                  double time, int i, std::span<NeighbourView> neighbours) const {
  std::fill(neighbours.begin(), neighbours.end(), NeighbourView{});  // unobserved fields NaN
  const auto one = [&]<bool kInertial, bool kNearest>() {
    using Builder = Observer<kInertial, kNearest, false>;
    const Builder observe(typename Builder::Inputs{
        states, &graph_, nearest.data(), &c_, &spacing_, nullptr, neighbours.data(), time,
        scenario_.dt, nullptr, ranges, ray_angles_, robot_hits_, robot_ids_, hearer_offsets_,
        hearers_, nullptr, nullptr});
    return observe(i);
  };
  const bool inertial = law_.frame == ObservationFrame::inertial;
  if (inertial)
    return nearest_sensing_ ? one.template operator()<true, true>()
                            : one.template operator()<true, false>();
  return nearest_sensing_ ? one.template operator()<false, true>()
                          : one.template operator()<false, false>();
}

}  // namespace swarmbox
