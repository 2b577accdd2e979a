/// The tick-wise ReachController on the analytic arm: the same θ path as itga() and point(), bad targets and
/// joint states held safely, joint limits, the step cap and visual feedback.

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>

#include "arm.hpp"
#include "nico/control/reach_controller.hpp"

namespace nico::control {
namespace {

using test::Arm;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::vector<Eigen::Vector3d> targets(const Arm& arm, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Eigen::Vector3d> t;
  for (int i = 0; i < n; ++i)
    t.push_back(
        arm.forward(test::random_posture(rng, Eigen::Vector4d(-20, 0, -40, 30), Eigen::Vector4d(90, 70, 40, 110))));
  return t;
}

/// Ticks with each command fed back as the next joint state, until the controller stops moving.
std::vector<ReachTick> run(ReachController& c, Eigen::VectorXd theta, int cap = 10000, const FeedbackFn& eye = {}) {
  std::vector<ReachTick> ticks;
  for (int i = 0; i < cap; ++i) {
    const ReachTick t = c.tick(theta, eye ? eye(theta) : std::nullopt);
    if (!t.moved) break;
    ticks.push_back(t);
    theta = t.command;
  }
  return ticks;
}

void expect_same_path(const std::vector<ReachTick>& ticks, const ReachResult& r) {
  ASSERT_EQ(static_cast<int>(ticks.size()), r.steps);
  for (int i = 0; i < r.steps; ++i) {
    EXPECT_EQ(ticks[i].command, r.path.row(i).transpose()) << "step " << i;
    EXPECT_EQ(ticks[i].steps, i + 1);
    EXPECT_EQ(ticks[i].condition_number, r.condition_numbers[i]);
  }
}

ReachControllerOptions with_limits() {
  ReachControllerOptions o;
  o.itga.limits = Arm::limits();
  return o;
}

TEST(ReachController, TicksFollowTheItgaPathToConvergence) {
  const Arm arm;
  const ReachControllerOptions o = with_limits();
  for (const auto& t : targets(arm, 15, 21)) {
    const ReachResult r = itga(arm.f(), arm.J(), Arm::mid(), t, o.itga);
    ASSERT_TRUE(r.converged);
    ReachController c(arm.f(), arm.J(), 4, o);
    EXPECT_EQ(c.state(), ReachState::kIdle);
    c.set_target(t);
    const auto ticks = run(c, Arm::mid());
    expect_same_path(ticks, r);
    EXPECT_EQ(ticks.back().state, ReachState::kConverged);
    EXPECT_DOUBLE_EQ(ticks.back().distance, r.distance);
    for (std::size_t i = 0; i + 1 < ticks.size(); ++i) EXPECT_EQ(ticks[i].state, ReachState::kReaching);
    // converged: later ticks hold the final command and move no more
    const ReachTick after = c.tick(ticks.back().command);
    EXPECT_FALSE(after.moved);
    EXPECT_EQ(after.state, ReachState::kConverged);
    EXPECT_EQ(after.command, r.theta);
  }
}

TEST(ReachController, FeedbackReplacesThePredictionAsInItga) {
  const Arm arm;
  Arm biased = arm;
  biased.shoulder += Eigen::Vector3d(15, -10, 5);
  const FeedbackFn eye = [&](const Eigen::VectorXd& q) { return std::optional<Eigen::Vector3d>(arm.forward(q)); };
  ReachControllerOptions o = with_limits();
  o.itga.step_size = 5.0;
  const Eigen::Vector3d t = targets(arm, 1, 22)[0];
  const ReachResult r = itga(biased.f(), arm.J(), Arm::mid(), t, o.itga, eye);
  ReachController c(biased.f(), arm.J(), 4, o);
  c.set_target(t);
  const auto ticks = run(c, Arm::mid(), 10000, eye);
  expect_same_path(ticks, r);
  EXPECT_TRUE(ticks.back().visual_feedback);
  EXPECT_LT((arm.forward(ticks.back().command) - t).norm(), 0.5);
}

TEST(ReachController, ArrivalDecidedOnTheNextObservationAsInItga) {
  const Arm arm;
  Arm biased = arm;
  biased.shoulder += Eigen::Vector3d(15, -10, 5);
  const FeedbackFn eye = [&](const Eigen::VectorXd& q) { return std::optional<Eigen::Vector3d>(arm.forward(q)); };
  for (const bool confirm : {true, false}) {
    ReachControllerOptions o = with_limits();
    o.itga.step_size = 5.0;
    o.itga.confirm_arrival = confirm;
    o.itga.tolerance = confirm ? 0.0 : 0.05;
    for (const auto& t : targets(arm, 5, 25)) {
      const ReachResult r = itga(biased.f(), arm.J(), Arm::mid(), t, o.itga, eye);
      ASSERT_TRUE(r.converged);
      ReachController c(biased.f(), arm.J(), 4, o);
      c.set_target(t);
      const auto ticks = run(c, Arm::mid(), 10000, eye);
      expect_same_path(ticks, r);
      // the tick after the last step saw the hand arrive: converged, holding the last command
      EXPECT_EQ(ticks.back().state, ReachState::kReaching);
      EXPECT_EQ(c.state(), ReachState::kConverged);
      const ReachTick after = c.tick(ticks.back().command, eye(ticks.back().command));
      EXPECT_FALSE(after.moved);
      EXPECT_EQ(after.command, r.theta);
    }
  }
  // a start within the tolerance converges without a step, as in itga()
  ReachControllerOptions o = with_limits();
  o.itga.tolerance = 1.0;
  ReachController c(arm.f(), arm.J(), 4, o);
  c.set_target(arm.forward(Arm::mid()));
  EXPECT_FALSE(c.tick(Arm::mid()).moved);
  EXPECT_EQ(c.state(), ReachState::kConverged);
}

TEST(ReachController, TheFinePhaseFollowsTheBlindCoarsePhaseAsTwoItgaRunsDo) {
  // §4.3: 10 mm steps blind (a perceived hand is ignored) until f~ predicts the hand within 50 mm, one tick
  // holding at the switch, then 5 mm steps with the hand seen towards the fine target: the paths of itga() run
  // blind with tolerance 50, then with the feedback phase's settings and the eye from where it ended.
  const Arm arm;
  Arm biased = arm;
  biased.shoulder += Eigen::Vector3d(15, -10, 5);
  const FeedbackFn eye = [&](const Eigen::VectorXd& q) { return std::optional<Eigen::Vector3d>(arm.forward(q)); };
  ReachControllerOptions o = with_limits();
  o.fine = FinePhaseOptions{};
  const auto t = targets(arm, 2, 31);
  const Eigen::Vector3d coarse_target = t[0], fine_target = t[0] + Eigen::Vector3d(2, -1, 1);
  ItgaOptions coarse = o.itga;
  coarse.tolerance = o.fine->switch_mm;
  const ReachResult blind = itga(biased.f(), arm.J(), Arm::mid(), coarse_target, coarse);
  ItgaOptions fine = o.fine->itga;
  fine.limits = o.itga.limits;
  const ReachResult seen = itga(biased.f(), arm.J(), blind.theta, fine_target, fine, eye);
  ReachController c(biased.f(), arm.J(), 4, o);
  c.set_target(coarse_target, fine_target);
  Eigen::VectorXd theta = Arm::mid();
  std::vector<ReachTick> first, second;
  for (int i = 0; i < 1000 && c.state() == ReachState::kReaching; ++i) {
    const ReachTick tick = c.tick(theta, eye(theta));  // the hand "seen" throughout: used only when fine
    if (!tick.moved) continue;
    (tick.fine_phase ? second : first).push_back(tick);
    theta = tick.command;
  }
  ASSERT_EQ(static_cast<int>(first.size()), blind.steps);
  for (const auto& tick : first) EXPECT_FALSE(tick.visual_feedback);
  EXPECT_LT((first.back().command - blind.theta).norm(), 1e-9);
  ASSERT_EQ(static_cast<int>(second.size()), seen.steps);
  EXPECT_LT((second.back().command - seen.theta).norm(), 1e-9);
  EXPECT_TRUE(second.back().visual_feedback);
  EXPECT_EQ(c.state(), ReachState::kConverged);
  EXPECT_LT((arm.forward(theta) - fine_target).norm(), o.fine->itga.step_size);
  // a non-finite fine target is rejected like a target; pointing has no fine phase
  EXPECT_THROW(c.set_target(coarse_target, Eigen::Vector3d(kNan, 0, 0)), std::invalid_argument);
  EXPECT_EQ(c.state(), ReachState::kRejected);
  ReachControllerOptions both = with_limits();
  both.fine = FinePhaseOptions{};
  both.pointing = TruncationOptions{};
  EXPECT_THROW(ReachController(arm.f(), arm.J(), 4, both), std::invalid_argument);
}

TEST(ReachController, RejectsANonFiniteTargetAndStaysIdle) {
  const Arm arm;
  ReachController c(arm.f(), arm.J(), 4, with_limits());
  EXPECT_THROW(c.set_target(Eigen::Vector3d(kNan, 0, 0)), std::invalid_argument);
  EXPECT_EQ(c.state(), ReachState::kRejected);
  const ReachTick t = c.tick(Arm::mid());
  EXPECT_FALSE(t.moved);
  EXPECT_EQ(t.state, ReachState::kRejected);
  EXPECT_EQ(t.command.size(), 0);
  // a rejected target also ends a reach in progress
  c.set_target(targets(arm, 1, 23)[0]);
  const ReachTick first = c.tick(Arm::mid());
  ASSERT_TRUE(first.moved);
  EXPECT_THROW(c.set_target(Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0)), std::invalid_argument);
  const ReachTick held = c.tick(first.command);
  EXPECT_FALSE(held.moved);
  EXPECT_EQ(held.state, ReachState::kRejected);
  EXPECT_EQ(held.command, first.command);
}

TEST(ReachController, ABadJointStateHoldsTheLastCommandAndNeverEmitsNan) {
  const Arm arm;
  ReachController c(arm.f(), arm.J(), 4, with_limits());
  const Eigen::Vector3d t = targets(arm, 1, 24)[0];
  c.set_target(t);
  const ReachTick first = c.tick(Arm::mid());
  ASSERT_TRUE(first.moved);
  for (const Eigen::VectorXd& bad :
       std::vector<Eigen::VectorXd>{Eigen::Vector4d(kNan, 0, 0, 0), Eigen::Vector3d::Zero()}) {
    const ReachTick held = c.tick(bad);
    EXPECT_FALSE(held.moved);
    EXPECT_FALSE(held.error.empty());
    EXPECT_EQ(held.command, first.command);
    EXPECT_TRUE(held.command.allFinite());
    EXPECT_EQ(held.steps, 1);
    EXPECT_EQ(held.state, ReachState::kReaching);
  }
  // a NaN perceived hand is ignored: x̃ falls back to f̃(θ)
  const ReachTick resumed = c.tick(first.command, Eigen::Vector3d(kNan, 0, 0));
  EXPECT_TRUE(resumed.moved);
  EXPECT_FALSE(resumed.visual_feedback);
  EXPECT_TRUE(resumed.command.allFinite());
  const auto rest = run(c, resumed.command);
  ASSERT_FALSE(rest.empty());
  EXPECT_EQ(rest.back().state, ReachState::kConverged);
  EXPECT_LT((arm.forward(rest.back().command) - t).norm(), 1.0);
}

TEST(ReachController, AModelGivingNanEndsTheReachHolding) {
  const Arm arm;
  int calls = 0;
  const ForwardFn flaky = [&](const Eigen::VectorXd& q) {
    return ++calls > 3 ? Eigen::Vector3d::Constant(kNan) : arm.forward(q);
  };
  ReachController c(flaky, arm.J(), 4, with_limits());
  c.set_target(targets(arm, 1, 25)[0]);
  const ReachTick first = c.tick(Arm::mid());
  ASSERT_TRUE(first.moved);
  const ReachTick failed = c.tick(first.command);
  EXPECT_FALSE(failed.moved);
  EXPECT_EQ(failed.state, ReachState::kNotConverged);
  EXPECT_EQ(failed.command, first.command);
  EXPECT_NE(failed.error.find("non-finite"), std::string::npos);
}

TEST(ReachController, CommandsStayWithinTheJointLimits) {
  const Arm arm;
  ReachControllerOptions o = with_limits();
  o.itga.limits.upper(3) = 40.0;  // a tight elbow: many targets need more
  o.itga.max_steps = 200;
  std::mt19937 rng(26);
  int at_limit = 0;
  for (int k = 0; k < 20; ++k) {
    ReachController c(arm.f(), arm.J(), 4, o);
    c.set_target(arm.forward(test::random_posture(rng, o.itga.limits.lower, Arm::limits().upper)));
    for (const auto& t : run(c, Eigen::Vector4d(30, 35, 0, 20))) {
      EXPECT_TRUE((t.command.array() >= o.itga.limits.lower.array()).all());
      EXPECT_TRUE((t.command.array() <= o.itga.limits.upper.array()).all());
      at_limit += t.command(3) == 40.0;
    }
    EXPECT_NE(c.state(), ReachState::kReaching);
  }
  EXPECT_GT(at_limit, 0);  // the clamp was exercised
}

TEST(ReachController, AnUnreachableTargetEndsNotConvergedAfterMaxSteps) {
  const Arm arm;
  ReachControllerOptions o = with_limits();
  o.itga.max_steps = 50;
  ReachController c(arm.f(), arm.J(), 4, o);
  c.set_target(arm.shoulder + Eigen::Vector3d(0, 600, -300));
  const auto ticks = run(c, Arm::mid());
  EXPECT_EQ(ticks.size(), 50u);
  EXPECT_EQ(ticks.back().state, ReachState::kNotConverged);
  EXPECT_GT(ticks.back().distance, 300.0);
  // deciding arrival on the next observation: the tick after the 50th step ends it, without a step
  o.itga.confirm_arrival = true;
  ReachController confirming(arm.f(), arm.J(), 4, o);
  confirming.set_target(arm.shoulder + Eigen::Vector3d(0, 600, -300));
  EXPECT_EQ(run(confirming, Arm::mid()).size(), 50u);
  EXPECT_EQ(confirming.state(), ReachState::kNotConverged);
}

/// Out-of-reach targets 500 mm out along random near-straight arms: the controller ticks point()'s path and
/// ends aligned (pointing, holding).
void expect_pointing_paths(const Arm& arm, const PointOptions& p, const ReachControllerOptions& o, unsigned seed,
                           int count) {
  std::mt19937 rng(seed);
  for (int k = 0; k < count; ++k) {
    const Eigen::VectorXd q =
        test::random_posture(rng, Eigen::Vector4d(-10, 10, -30, 0), Eigen::Vector4d(90, 70, 30, 0));
    const Eigen::Vector3d t = arm.shoulder + 500.0 * (arm.forward(q) - arm.shoulder).normalized();
    const ReachResult r = point(arm.f(), arm.J(), Arm::mid(), t, p);
    ASSERT_EQ(r.stop_reason, StopReason::kAligned);
    ReachController c(arm.f(), arm.J(), 4, o);
    c.set_target(t);
    const auto ticks = run(c, Arm::mid());
    expect_same_path(ticks, r);
    EXPECT_EQ(ticks.back().state, ReachState::kPointing);
    EXPECT_EQ(c.state(), ReachState::kPointing);
    EXPECT_FALSE(c.tick(r.theta).moved);
  }
}

TEST(ReachController, PointingFollowsThePointPath) {
  const Arm arm;
  PointOptions p;
  p.limits = Arm::limits();
  ReachControllerOptions o = with_limits();
  o.pointing = TruncationOptions{};
  expect_pointing_paths(arm, p, o, 27, 8);
  // a reachable target is reached as by point()
  const Eigen::Vector3d reachable = arm.forward(Eigen::Vector4d(40, 30, 10, 60));
  const ReachResult r = point(arm.f(), arm.J(), Arm::mid(), reachable, p);
  ReachController c(arm.f(), arm.J(), 4, o);
  c.set_target(reachable);
  const auto ticks = run(c, Arm::mid());
  expect_same_path(ticks, r);
  EXPECT_EQ(ticks.back().state, ReachState::kConverged);
}

TEST(ReachController, AimedPointingFollowsThePointPath) {
  const Arm arm;
  PointOptions p;
  p.limits = Arm::limits();
  p.damping = 0.5;
  p.shoulder_estimate = arm.shoulder + Eigen::Vector3d(2, -1, 3);
  ReachControllerOptions o = with_limits();
  o.itga.damping = 0.5;
  o.pointing = TruncationOptions{};
  o.pointing->shoulder_estimate = p.shoulder_estimate;
  expect_pointing_paths(arm, p, o, 31, 5);
}

TEST(ReachController, RejectsBadSettings) {
  const Arm arm;
  ReachControllerOptions o;
  o.itga.step_size = 0.0;
  EXPECT_THROW(ReachController(arm.f(), arm.J(), 4, o), std::invalid_argument);
  o = with_limits();
  EXPECT_THROW(ReachController(arm.f(), arm.J(), 3, o), std::invalid_argument);  // limits for 4 joints
  EXPECT_THROW(ReachController(ForwardFn{}, arm.J(), 4), std::invalid_argument);
  o.pointing = TruncationOptions{};
  o.pointing->elbow_columns = {0, 1, 2, 3};
  EXPECT_THROW(ReachController(arm.f(), arm.J(), 4, o), std::invalid_argument);
  const learning::Rbfn two_out(learning::RowMatrixXd::Zero(1, 4), learning::RowMatrixXd::Zero(1, 2),
                               Eigen::VectorXd::Zero(2), 100.0);
  EXPECT_THROW(ReachController(two_out, {}), std::invalid_argument);
  EXPECT_STREQ(to_string(ReachState::kNotConverged), "NOT_CONVERGED");
}

}  // namespace
}  // namespace nico::control
