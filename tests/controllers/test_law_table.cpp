// The law table: every registered row is complete and consistent (so a new law cannot fall back
// to a silent default), the paper's rows say what the paper says, and register_law() refuses an
// incomplete row.
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/controller.hpp"
#include "controllers/laws.hpp"

namespace swarmbox {
namespace {

constexpr double pi = std::numbers::pi;

/// Three neighbours around robot 0 at (0.5, -0.2), heading 0.3, as its frame may see them: world
/// fields for inertial laws, own-frame fields for local ones, NaN for the rest.
struct Sample {
  std::vector<NeighbourView> views;
  Observation observation;
};

Sample sample_observation(const LawDefinition& law) {
  const Eigen::Vector2d me(0.5, -0.2);
  const double theta = 0.3;
  Sample s;
  const Eigen::Vector2d others[] = {{2.0, 0.0}, {-1.0, 1.5}, {0.4, -2.5}};
  for (int k = 0; k < 3; ++k) {
    NeighbourView view;
    view.id = k + 1;
    view.c = 4.0;
    view.spacing = 2.0;
    const Eigen::Vector2d d = others[k] - me;
    if (law.frame == ObservationFrame::inertial)
      view.position = others[k];
    else
      view.relative = {std::cos(theta) * d.x() + std::sin(theta) * d.y(),
                       -std::sin(theta) * d.x() + std::cos(theta) * d.y()};
    s.views.push_back(view);
  }
  s.observation.robot = 0;
  s.observation.time = 1.5;
  s.observation.dt = 0.01;
  if (law.frame == ObservationFrame::inertial) {
    s.observation.position = me;
    s.observation.theta = theta;
  }
  s.observation.neighbours = s.views;
  return s;
}

TEST(LawTable, ThePapersLawsComeFirstInTheirOrder) {
  const auto laws = registered_laws();
  ASSERT_GE(laws.size(), 4u);
  const char* names[] = {"rendezvous", "formation", "formation_travel", "invariant"};
  const char* equations[] = {"(6)", "(9)", "(11)", "(13)"};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(laws[k]->name, names[k]);
    EXPECT_EQ(laws[k]->equation, equations[k]);
    EXPECT_EQ(find_law(names[k]), laws[k]);
  }
  EXPECT_EQ(find_law("flocking"), nullptr);
  EXPECT_EQ(law_label(*laws[2]), "formation_travel (11)");
}

TEST(LawTable, ThePapersRowsSayWhatThePaperSays) {
  const auto names_of = [](const LawDefinition& law) {
    std::vector<std::string> names;
    for (const ParameterSpec& p : law.parameters) names.push_back(p.name);
    return names;
  };
  using Names = std::vector<std::string>;
  const LawDefinition& rendezvous = *find_law("rendezvous");
  const LawDefinition& formation = *find_law("formation");
  const LawDefinition& travel = *find_law("formation_travel");
  const LawDefinition& invariant = *find_law("invariant");
  EXPECT_EQ(names_of(rendezvous), (Names{"form", "bearing"}));
  EXPECT_EQ(names_of(formation), (Names{"form", "bearing", "gain_limit"}));
  EXPECT_EQ(names_of(travel), (Names{"u_d", "theta_d", "form", "bearing", "theta_d_sign",
                                     "gain_limit", "correction_bound", "correction_gain",
                                     "separation_gain", "separate_from", "separation_reach"}));
  // Only the travel law is judged on heading and speed (docs/metrics.md).
  EXPECT_EQ(travel.travel_speed_parameter, "u_d");
  EXPECT_EQ(rendezvous.travel_speed_parameter, "");
  EXPECT_EQ(formation.travel_speed_parameter, "");
  EXPECT_EQ(invariant.travel_speed_parameter, "");
  EXPECT_EQ(names_of(invariant), (Names{"gain_limit"}));
  EXPECT_EQ(invariant.frame, ObservationFrame::local);
  for (const LawDefinition* law : {&rendezvous, &formation, &travel})
    EXPECT_EQ(law->frame, ObservationFrame::inertial);
  EXPECT_FALSE(rendezvous.uses_spacing);
  EXPECT_TRUE(formation.uses_spacing && travel.uses_spacing && invariant.uses_spacing);
  EXPECT_TRUE(invariant.nearest_sensing);
  EXPECT_FALSE(rendezvous.nearest_sensing || formation.nearest_sensing || travel.nearest_sensing);
  EXPECT_EQ(rendezvous.error_kind, FormationErrorKind::group_diameter);
  EXPECT_EQ(travel.error_kind, FormationErrorKind::edge_spacing);
  // Heading references: 0, 0, theta_d, none.
  ParameterValues travel_values(travel);
  travel_values.set("theta_d", 0.7);
  EXPECT_EQ(heading_reference(ParameterValues(rendezvous)), 0.0);
  EXPECT_EQ(heading_reference(ParameterValues(formation)), 0.0);
  EXPECT_EQ(heading_reference(travel_values), 0.7);
  EXPECT_FALSE(heading_reference(ParameterValues(invariant)));
  // Default tolerances: 5 % of the spacing; rendezvous 0.01 m, or on bodies 0.1 m + the centre
  // diameter of N discs that have met (docs/reproduction.md #11).
  ToleranceInputs in{4, 2.0, 0.2, false};
  EXPECT_DOUBLE_EQ(formation.default_tolerance(in), 0.1);
  EXPECT_DOUBLE_EQ(invariant.default_tolerance(in), 0.1);
  EXPECT_DOUBLE_EQ(rendezvous.default_tolerance(in), 0.01);
  in.rigid_bodies = true;
  EXPECT_NEAR(rendezvous.default_tolerance(in), 0.1 + 0.4 * (std::sqrt(4 / 0.3) - 1), 1e-12);
  in.robots = 2;  // two touching discs: a chain of two, 2 r apart
  EXPECT_NEAR(rendezvous.default_tolerance(in), 0.1 + 0.4, 1e-12);
  // It grows with the team and the bodies: 6 bodies that met in a box2d rendezvous were 1.09 m
  // across (docs/reproduction.md #11).
  double previous = 0.0;
  for (int n = 2; n <= 1000; n *= 2) {
    in.robots = n;
    EXPECT_GT(rendezvous.default_tolerance(in), previous);
    previous = rendezvous.default_tolerance(in);
  }
  in.robots = 6;
  EXPECT_GT(rendezvous.default_tolerance(in), 1.09);
  in.robot_radius = 0.4;
  EXPECT_GT(rendezvous.default_tolerance(in), 2.0);
}

// The check every row must pass, a user's as much as the paper's.
TEST(LawTable, EveryRegisteredRowIsCompleteAndItsEvaluatorWorksAtItsDefaults) {
  for (const LawDefinition* law : registered_laws()) {
    SCOPED_TRACE(law->name);
    EXPECT_FALSE(law->description.empty());
    ASSERT_TRUE(law->make);
    ASSERT_TRUE(law->default_tolerance);
    for (const ToleranceInputs in :
         {ToleranceInputs{2, 2.0, 0.2, false}, ToleranceInputs{100, 0.5, 0.1, true}}) {
      const double tolerance = law->default_tolerance(in);
      EXPECT_TRUE(std::isfinite(tolerance) && tolerance > 0.0) << tolerance;
    }
    EXPECT_TRUE(law->error_kind != FormationErrorKind::edge_spacing || law->uses_spacing);
    for (const ParameterSpec& p : law->parameters) {
      SCOPED_TRACE(p.name);
      EXPECT_FALSE(p.description.empty());
      for (std::string_view common : kCommonControllerKeys) EXPECT_NE(p.name, common);
      if (p.kind == ParameterSpec::Kind::choice) {
        ASSERT_FALSE(p.choices.empty());
        EXPECT_LT(p.default_value, static_cast<double>(p.choices.size()));
      }
    }
    const ParameterValues defaults(*law);
    ASSERT_EQ(defaults.values().size(), law->parameters.size());
    const std::optional<double> reference = heading_reference(defaults);
    EXPECT_EQ(reference.has_value(), law->heading_reference->kind != HeadingReference::Kind::none);
    EXPECT_TRUE(!reference || std::isfinite(*reference));

    const std::unique_ptr<Controller> controller = law->make(defaults);
    ASSERT_TRUE(controller);
    // The evaluator reads only what its frame observes: everything else is NaN here.
    const Sample s = sample_observation(*law);
    const UnicycleCommand command = controller->command(s.observation);
    EXPECT_TRUE(std::isfinite(command.u) && std::isfinite(command.omega));
    // Pure: the same observation, the same command.
    const UnicycleCommand again = controller->command(s.observation);
    EXPECT_EQ(command.u, again.u);
    EXPECT_EQ(command.omega, again.omega);
    const double period = controller->branch_period();
    EXPECT_TRUE(std::isfinite(period) && period >= 0.0);
    if (period > 0.0) {
      // Holding the branch the angle has now changes nothing.
      std::vector<NeighbourView> held = s.views;
      for (NeighbourView& view : held) view.branch = controller->branch_angle(s.observation, view);
      Observation on_branch = s.observation;
      on_branch.neighbours = held;
      const UnicycleCommand same = controller->command(on_branch);
      EXPECT_EQ(same.u, command.u);
      EXPECT_EQ(same.omega, command.omega);
    }
  }
}

TEST(LawTable, EachSeparateFromChoiceReachesTheLaw) {
  // formation_travel's row turns each separate_from choice into its own behaviour: robot 0 of a
  // ring hears robot 1 ahead (2 m), robot 11 hears it from behind, robot 5 is 2.5 m to its left
  // (a pinch). non_adjacent (the default) pushes away from robot 5; robots and all do not reach
  // it (0.75 spacing) and ignore the leader's body: they command what the blind robot does.
  const LawDefinition* law = nullptr;
  for (const LawDefinition* l : registered_laws())
    if (l->name == "formation_travel") law = l;
  ASSERT_TRUE(law);
  std::vector<NeighbourView> views(1);
  views[0].position = {2.0, 0.0};
  views[0].c = 4.0;
  views[0].spacing = 2.0;
  views[0].id = 1;
  std::vector<double> angles, ranges;
  std::vector<std::uint8_t> hits;
  std::vector<std::int32_t> ids;
  for (int k = 0; k < 36; ++k) {  // beam k at 10k deg; each robot a point seen by one beam
    angles.push_back(std::numbers::pi * k / 18);
    const int id = k == 0 ? 1 : k == 18 ? 11 : k == 9 ? 5 : -1;
    ranges.push_back(id < 0 ? std::numeric_limits<double>::infinity() : id == 5 ? 2.3 : 1.8);
    hits.push_back(id >= 0 ? 1 : 0);
    ids.push_back(id);
  }
  const std::vector<int> heard_by{11};
  Observation o;
  o.robot = 0;
  o.position = {0.0, 0.0};
  o.theta = 0.0;
  o.neighbours = views;
  o.ranges = ranges;
  o.ray_angles = angles;
  o.robot_hits = hits;
  o.robot_ids = ids;
  o.heard_by = heard_by;
  Observation blind = o;
  blind.ranges = {};
  blind.ray_angles = {};
  ParameterValues values(*law);
  values.set("u_d", 0.5);
  const UnicycleCommand none = law->make(values)->command(blind);
  EXPECT_EQ(values.choice_name("separate_from"), "non_adjacent");
  const UnicycleCommand pushed = law->make(values)->command(o);
  EXPECT_LT(pushed.omega, none.omega - 0.05);  // turns right, away from robot 5
  for (const char* choice : {"robots", "all"}) {
    values.set_choice("separate_from", choice);
    const UnicycleCommand c = law->make(values)->command(o);
    EXPECT_EQ(c.u, none.u) << choice;
    EXPECT_EQ(c.omega, none.omega) << choice;
  }
}

TEST(LawTable, TheScenarioReadmeDocumentsEveryLawAndEachOfItsParameters) {
  std::ifstream in(SWARMBOX_SOURCE_DIR "/scenarios/README.md");
  ASSERT_TRUE(in) << "scenarios/README.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  for (const LawDefinition* law : registered_laws()) {
    EXPECT_NE(readme.find("`" + law->name + "` " + law->equation), std::string::npos) << law->name;
    for (const ParameterSpec& p : law->parameters)
      EXPECT_NE(readme.find("`controller." + p.name + "`"), std::string::npos) << p.name;
  }
}

TEST(LawTable, BranchHoldingMovesAnAngleByWholePeriods) {
  EXPECT_EQ(angle_on_branch(0.5, kNotObserved, 2 * pi), 0.5);
  EXPECT_DOUBLE_EQ(angle_on_branch(-pi + 0.1, pi - 0.1, 2 * pi), pi + 0.1);
  EXPECT_DOUBLE_EQ(angle_on_branch(pi / 2 - 0.1, -pi / 2 + 0.05, pi), -pi / 2 - 0.1);
  EXPECT_DOUBLE_EQ(bearing_on_branch(-pi + 0.1, pi - 0.1, Bearing::atan2), pi + 0.1);
}

TEST(LawTable, BranchHoldingRoundsExactlyAsStdRound) {
  // angle_on_branch rounds without the library call: the same numbers as std::round, halves
  // away from zero and the sign of a zero result included.
  const auto reference = [](double angle, double branch, double period) {
    return angle - period * std::round((angle - branch) / period);
  };
  for (const double period : {pi, 2 * pi, 1.0})
    for (const double turns : {0.0, -0.0, 0.25, -0.25, 0.5, -0.5, 0.4999999999999999, 1.5, -1.5,
                               2.5, -2.5, 3.7, -3.7, 1e15 + 0.5, 1e17, -1e300})
      for (const double angle : {0.0, -0.0, 0.3, -2.9}) {
        const double branch = angle - turns * period;
        const double expected = reference(angle, branch, period);
        const double got = angle_on_branch(angle, branch, period);
        EXPECT_EQ(got, expected) << angle << " " << turns << " " << period;
        EXPECT_EQ(std::signbit(got), std::signbit(expected)) << angle << " " << turns;
      }
}

// ---------------------------------------------------------------------------------------------
// ParameterValues

TEST(ParameterValues, DefaultsSetAndCompare) {
  const LawDefinition& travel = *find_law("formation_travel");
  ParameterValues values(travel);
  EXPECT_EQ(&values.law(), &travel);
  EXPECT_TRUE(values.has("u_d"));
  EXPECT_FALSE(values.has("c"));  // a common key, not a parameter
  EXPECT_EQ(values.number("u_d"), 0.0);
  EXPECT_EQ(values.choice_name("bearing"), "atan2");
  EXPECT_EQ(values.choice("theta_d_sign"), 0u);
  EXPECT_FALSE(values.optional_number("gain_limit"));
  EXPECT_EQ(values.spec("theta_d").kind, ParameterSpec::Kind::angle);
  ParameterValues other = values;
  EXPECT_TRUE(values == other);  // two absent gain limits are equal
  values.set("u_d", 0.5);
  values.set_choice("theta_d_sign", "printed");
  values.set("gain_limit", 3.0);
  EXPECT_EQ(values.number("u_d"), 0.5);
  EXPECT_EQ(values.choice_name("theta_d_sign"), "printed");
  EXPECT_EQ(values.optional_number("gain_limit"), 3.0);
  EXPECT_FALSE(values == other);
  EXPECT_FALSE(ParameterValues(*find_law("formation")) == ParameterValues(travel));
  EXPECT_THROW(values.number("spacing"), std::out_of_range);
  EXPECT_THROW(values.set("k_u", 1.0), std::out_of_range);
  EXPECT_THROW(values.set_choice("bearing", "atan3"), std::out_of_range);
}

// ---------------------------------------------------------------------------------------------
// register_law refuses what would default silently

LawDefinition complete_row(const std::string& name) {
  LawDefinition law;
  law.name = name;
  law.description = "a test law that stands still";
  law.frame = ObservationFrame::local;
  law.error_kind = FormationErrorKind::group_diameter;
  law.heading_reference = HeadingReference{HeadingReference::Kind::none, 0.0, {}};
  law.default_tolerance = [](const ToleranceInputs&) { return 0.1; };
  ParameterSpec gain;
  gain.name = "gain";
  gain.default_value = 1.0;
  gain.min = 0.0;
  gain.description = "a gain";
  law.parameters = {gain};
  struct Still final : Controller {
    UnicycleCommand command(const Observation&) const override { return {}; }
  };
  law.make = [](const ParameterValues&) { return std::make_unique<Still>(); };
  return law;
}

TEST(RegisterLaw, RefusesIncompleteOrInconsistentRows) {
  const auto refused = [](LawDefinition law, const std::string& why) {
    try {
      register_law(std::move(law));
      ADD_FAILURE() << "accepted a row with " << why;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("register_law("), std::string::npos);
    }
  };
  LawDefinition law = complete_row("refused_law");
  law.make = nullptr;
  refused(law, "no factory");
  law = complete_row("refused_law");
  law.frame.reset();
  refused(law, "no frame");
  law = complete_row("refused_law");
  law.error_kind.reset();
  refused(law, "no error kind");
  law = complete_row("refused_law");
  law.heading_reference.reset();
  refused(law, "no heading reference");
  law = complete_row("refused_law");
  law.default_tolerance = nullptr;
  refused(law, "no tolerance rule");
  law = complete_row("refused_law");
  law.description.clear();
  refused(law, "no description");
  refused(complete_row("formation"), "a taken name");
  refused(complete_row("Bad-Name"), "a name that is not an identifier");
  law = complete_row("refused_law");
  law.error_kind = FormationErrorKind::edge_spacing;  // without uses_spacing
  refused(law, "an edge error without spacing");
  law = complete_row("refused_law");
  law.parameters[0].name = "c";
  refused(law, "a parameter named like a common key");
  law = complete_row("refused_law");
  law.parameters.push_back(law.parameters[0]);
  refused(law, "a parameter twice");
  law = complete_row("refused_law");
  law.parameters[0].default_value = -1.0;
  refused(law, "a default below its minimum");
  law = complete_row("refused_law");
  law.travel_speed_parameter = "speed";  // not one of its parameters
  refused(law, "a travel speed that is not a parameter");
  law = complete_row("refused_law");
  law.travel_speed_parameter = "gain";  // a number parameter, but no heading reference
  refused(law, "a travel speed without a heading reference");
  law = complete_row("refused_law");
  law.parameters[0].description.clear();
  refused(law, "a parameter without a description");
  law = complete_row("refused_law");
  law.parameters[0].kind = ParameterSpec::Kind::choice;
  refused(law, "a choice without choices");
  law = complete_row("refused_law");
  law.heading_reference =
      HeadingReference{HeadingReference::Kind::parameter, 0.0, "gain"};  // not an angle
  refused(law, "a heading reference that is no angle parameter");
  law = complete_row("refused_law");
  law.heading_reference =
      HeadingReference{HeadingReference::Kind::fixed, std::numeric_limits<double>::infinity(), {}};
  refused(law, "an infinite heading reference");
  EXPECT_EQ(find_law("refused_law"), nullptr);
}

TEST(RegisterLaw, AUsersRowJoinsTheTableAfterThePapersLaws) {
  register_law(complete_row("table_test_still"));
  const auto laws = registered_laws();
  EXPECT_EQ(laws.back()->name, "table_test_still");
  EXPECT_EQ(find_law("table_test_still"), laws.back());
  EXPECT_EQ(laws.front()->name, "rendezvous");
  EXPECT_EQ(law_label(*laws.back()), "table_test_still");  // no equation number
}

}  // namespace
}  // namespace swarmbox
