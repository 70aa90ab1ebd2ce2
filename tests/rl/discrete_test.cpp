// The value-based baselines: the discrete action set, the state grid and table, the
// DQN loss gradient, and both learners reaching the closed-form Q* of a chain.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "auvplan/io/policy_file.hpp"
#include "auvplan/rl/discrete_actions.hpp"
#include "auvplan/rl/discrete_params.hpp"
#include "auvplan/rl/discrete_policy.hpp"
#include "auvplan/rl/discrete_trainer.hpp"
#include "auvplan/rl/dqn_agent.hpp"
#include "auvplan/rl/qlearning_agent.hpp"
#include "support/byte_stream.hpp"
#include "support/files.hpp"
#include "support/tolerance.hpp"

namespace auvplan::rl {
namespace {

ActionMap box(int dims, double half) {
  return ActionMap(Eigen::VectorXd::Constant(dims, -half), Eigen::VectorXd::Constant(dims, half));
}

TEST(DiscreteActions, EveryCombinationOfTheLevelsOnceWithZeroAmongThem) {
  const DiscreteActions a(box(4, 80.0), {3, 3, 3, 3});
  ASSERT_EQ(a.size(), 81);
  Eigen::VectorXf env(4);
  a.to_env(a.zero_index(), env);
  EXPECT_EQ(env, Eigen::VectorXf::Zero(4));
  a.to_env(0, env);
  EXPECT_EQ(env, Eigen::VectorXf::Constant(4, -80.0f));
  a.to_env(80, env);
  EXPECT_EQ(env, Eigen::VectorXf::Constant(4, 80.0f));
  // Index 1 + 3 * 2 = 7: dimension 0 at level 1 (0), dimension 1 at level 2 (+1).
  EXPECT_EQ(a.units(7), (Eigen::VectorXf(4) << 0, 1, -1, -1).finished());
  for (int i = 0; i < a.size(); ++i)
    for (int j = i + 1; j < a.size(); ++j) EXPECT_NE(a.units(i), a.units(j)) << i << " " << j;
  const DiscreteActions five(box(1, 2.0), {5});
  EXPECT_EQ(five.size(), 5);
  EXPECT_FLOAT_EQ(five.units(1)(0), -0.5f);
  EXPECT_EQ(five.zero_index(), 2);
  // One level holds an axis at 0: 3 x 1 x 3 = 9 actions, the middle axis always 0.
  const DiscreteActions held(box(3, 1.0), {3, 1, 3});
  ASSERT_EQ(held.size(), 9);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(held.units(i)(1), 0.0f);
  EXPECT_EQ(held.units(held.zero_index()), Eigen::VectorXf::Zero(3));
  EXPECT_EQ(held.units(5), (Eigen::VectorXf(3) << 1, 0, 0).finished())
      << "5 = 2 + 3 * 1: dims 0 -> +1, 2 -> 0";
}

TEST(StateGrid, MixedRadixCellsClampedAtTheEndsAndIgnoringSingleBins) {
  const StateGrid g({4, 1, 3}, {0.0, -5.0, -1.0}, {4.0, 5.0, 2.0});
  auto cell = [&](float a, float b, float c) {
    return g.cell((Eigen::VectorXf(3) << a, b, c).finished());
  };
  EXPECT_EQ(cell(0.5f, 0.0f, -0.5f), 0u);
  EXPECT_EQ(cell(1.5f, 3.0f, -0.5f), 1u);            // entry 1 has one bin: ignored
  EXPECT_EQ(cell(3.9f, 0.0f, 1.9f), 3u + 4u * 2u);   // entry 2 is the next digit, radix 4
  EXPECT_EQ(cell(-7.0f, 0.0f, 9.0f), 0u + 4u * 2u);  // below low -> cell 0, above high -> last
  EXPECT_EQ(cell(4.0f, 0.0f, 0.0f), 3u + 4u * 1u);   // high itself is in the last cell
  EXPECT_EQ(cell(std::nanf(""), 0.0f, 0.0f), 4u);    // NaN -> cell 0
}

TEST(QTable, AddsRowsInFirstVisitOrderStopsWhenFullAndRoundTrips) {
  QTable t(3, -1.5f, 2);
  EXPECT_EQ(t.find(42), -1);
  EXPECT_FLOAT_EQ(t.max_value(42), -1.5f);
  EXPECT_EQ(t.find_or_add(42), 0);
  EXPECT_EQ(t.find_or_add(7), 1);
  EXPECT_EQ(t.find_or_add(42), 0);
  EXPECT_EQ(t.find_or_add(9), -1) << "full";
  t.row(1)(2) = 4.0f;
  EXPECT_FLOAT_EQ(t.max_value(7), 4.0f);
  EXPECT_EQ(argmax(t.row(1)), 2);
  EXPECT_EQ(argmax((Eigen::VectorXf(3) << 1, 5, 5).finished()), 1) << "ties: the lowest index";
  ::auvplan::test::ByteStream s;
  t.save(s);
  QTable u(3, 0.0f, 1);
  u.load(s);
  EXPECT_EQ(u.states(), 2);
  EXPECT_EQ(u.find(7), 1);
  EXPECT_FLOAT_EQ(u.row(1)(2), 4.0f);
  EXPECT_FLOAT_EQ(u.initial_q(), -1.5f);
  ::auvplan::test::ByteStream again;
  t.save(again);
  QTable wrong(4, 0.0f, 1);
  EXPECT_THROW(wrong.load(again), IoError);
}

// A NaN value would make every greedy choice of its cell arbitrary (NaN compares false).
TEST(QTable, NonFiniteValuesOrInitialValueAreRefused) {
  for (const bool in_initial : {false, true}) {
    ByteWriter w;
    w.tag("QTABLE");
    w.pod<std::int32_t>(2);
    w.pod<float>(in_initial ? std::nanf("") : 0.0f);
    w.pod<std::int64_t>(4);  // capacity
    w.pod<std::int64_t>(1);  // one cell
    w.pod<std::uint64_t>(42);
    w.pod<float>(1.0f);
    w.pod<float>(in_initial ? 2.0f : std::numeric_limits<float>::infinity());
    const std::string bytes = std::move(w).take();
    ByteReader r(bytes, "q.bin");
    QTable t(2, 0.0f, 1);
    try {
      t.load(r);
      FAIL() << "a non-finite " << (in_initial ? "initial value" : "value") << " accepted";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("non-finite table values"), std::string::npos)
          << e.what();
    }
  }
}

// The capacity in a file bounds how far training may grow the table: it obeys the config's
// bounds, whatever the file says.
TEST(QTable, ACapacityBeyondTheConfigBoundsIsRefused) {
  for (const std::int64_t capacity : {std::int64_t{0}, kMaxQStates + 1}) {
    ByteWriter w;
    w.tag("QTABLE");
    w.pod<std::int32_t>(3);
    w.pod<float>(0.0f);
    w.pod<std::int64_t>(capacity);
    w.pod<std::int64_t>(0);
    const std::string bytes = std::move(w).take();
    ByteReader r(bytes, "q.bin");
    QTable t(3, 0.0f, 1);
    try {
      t.load(r);
      FAIL() << "capacity " << capacity << " accepted";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("table capacity " + std::to_string(capacity) +
                                           " is not in [1, 20000000]"),
                std::string::npos)
          << e.what();
    }
  }
}

/// A corridor of n cells: the action's sign moves the agent one cell (0 stays), every
/// step costs 1, and the right end is terminal. With discount g, the optimal values
/// are Q*(s, right) = -(1 - g^d) / (1 - g), d = n - 1 - s the steps to the end, and
/// Q*(s, a) = -1 + g V*(s') for the others.
class Chain final : public Env {
 public:
  explicit Chain(int n) : n_(n) {}
  int observation_size() const noexcept override { return 1; }
  int action_size() const noexcept override { return 1; }
  Eigen::VectorXd action_low() const override { return Eigen::VectorXd::Constant(1, -1.0); }
  Eigen::VectorXd action_high() const override { return Eigen::VectorXd::Constant(1, 1.0); }
  std::vector<std::string> observation_names() const override { return {"cell"}; }
  void reset(std::uint64_t seed, Eigen::Ref<Eigen::VectorXf> obs) override {
    pos_ = static_cast<int>(seed % static_cast<std::uint64_t>(n_ - 1));  // any non-terminal start
    obs(0) = static_cast<float>(pos_);
  }
  StepOutcome step(const Eigen::Ref<const Eigen::VectorXf>& a,
                   Eigen::Ref<Eigen::VectorXf> next) noexcept override {
    pos_ = std::clamp(pos_ + (a(0) > 0.5f) - (a(0) < -0.5f), 0, n_ - 1);
    next(0) = static_cast<float>(pos_);
    StepOutcome o;
    o.reward = -1.0;
    o.terminated = pos_ == n_ - 1;
    return o;
  }
  static double optimal_value(int n, int s, double g) {
    return -(1 - std::pow(g, n - 1 - s)) / (1 - g);
  }

 private:
  int n_;
  int pos_ = 0;
};

constexpr int kCells = 6;
constexpr double kGamma = 0.9;

QLearningParams chain_qlearning() {
  QLearningParams p;
  p.action_levels = {3};
  p.alpha = 0.5;
  p.gamma = kGamma;
  p.bins = {kCells};
  p.low = {-0.5};
  p.high = {kCells - 0.5};
  p.epsilon = {1.0, 0.3, 2000};
  p.seed = 3;
  return p;
}

TEST(QLearning, ReachesTheChainsClosedFormQStar) {
  Chain env(kCells);
  const QLearningParams p = chain_qlearning();
  TrainerParams train;
  train.max_episodes = 3000;
  train.max_episode_steps = 50;
  DiscreteTrainer trainer(make_qlearning_agent(p, 1, box(1, 1.0)), p.epsilon, 5, train, env);
  ASSERT_EQ(trainer.run().status, TrainStatus::budget_reached);
  const auto& agent = dynamic_cast<const QLearningAgent&>(trainer.agent());
  for (int s = 0; s + 1 < kCells; ++s) {
    const std::int64_t r = agent.table().find(static_cast<std::uint64_t>(s));
    ASSERT_GE(r, 0);
    const auto q = agent.table().row(r);
    const double v_right = Chain::optimal_value(kCells, s, kGamma);
    EXPECT_NEAR(q(2), v_right, 1e-3) << "right from cell " << s;
    EXPECT_NEAR(q(1), -1 + kGamma * Chain::optimal_value(kCells, s, kGamma), 1e-3)
        << "stay in cell " << s;
    EXPECT_EQ(argmax(q), 2);
  }
}

DqnParams chain_dqn() {
  DqnParams p;
  p.action_levels = {3};
  p.hidden = {32, 32};
  p.batch_size = 32;
  p.gamma = kGamma;
  p.lr = 2e-3;
  p.tau = 0.02;
  p.warmup_steps = 200;
  p.replay_capacity = 5000;
  p.epsilon = {1.0, 0.2, 3000};
  p.seed = 4;
  return p;
}

TEST(Dqn, ReachesTheChainsClosedFormQStar) {
  Chain env(kCells);
  const DqnParams p = chain_dqn();
  TrainerParams train;
  train.max_episodes = 100000;
  train.max_env_steps = 12000;
  train.max_episode_steps = 50;
  DiscreteTrainer trainer(make_dqn_agent(p, 1, box(1, 1.0)), p.epsilon, 5, train, env);
  ASSERT_EQ(trainer.run().status, TrainStatus::budget_reached);
  const auto& agent = dynamic_cast<const DqnAgent&>(trainer.agent());
  for (int s = 0; s + 1 < kCells; ++s) {
    const Eigen::VectorXf q =
        agent.network().infer(Eigen::VectorXf::Constant(1, static_cast<float>(s)));
    const double v = Chain::optimal_value(kCells, s, kGamma);
    EXPECT_NEAR(q(2), v, 0.05 * std::abs(v) + 0.05) << "right from cell " << s;
    EXPECT_EQ(argmax(q), 2) << "cell " << s;
  }
}

TEST(Dqn, HuberLossGradientMatchesFiniteDifferences) {
  DqnParams p = chain_dqn();
  p.hidden = {8};
  p.huber_delta = 0.3;  // some samples in the linear part, some in the quadratic
  DqnAgent agent(p, 2, box(1, 1.0));
  Batch b;
  b.resize(2, 1, 6);
  Rng rng(9);
  for (int j = 0; j < 6; ++j) {
    b.obs.col(j) << static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1));
    b.next_obs.col(j) << static_cast<float>(rng.uniform(-1, 1)),
        static_cast<float>(rng.uniform(-1, 1));
    b.action(0, j) = static_cast<float>(j % 3);
    b.reward(0, j) = static_cast<float>(rng.uniform(-2, 2));
    b.done(0, j) = j == 4 ? 1.0f : 0.0f;
  }
  nn::Mlp::Grad grad = agent.network().zero_gradient();
  agent.td_loss(b, &grad);
  nn::Mlp net = agent.network();
  const float h = 1e-2f;
  for (Eigen::Index i = 0; i < net.num_parameters(); i += 3) {
    const float keep = net.parameters()(i);
    net.mutable_parameters()(i) = keep + h;
    const double up = agent.td_loss(b, net, nullptr);
    net.mutable_parameters()(i) = keep - h;
    const double down = agent.td_loss(b, net, nullptr);
    net.mutable_parameters()(i) = keep;
    EXPECT_NEAR(grad(i), (up - down) / (2 * h), 2e-3) << "parameter " << i;
  }
}

TEST(DiscretePolicyFiles, RoundTripBothKindsAndRefuseTheWrongLoader) {
  const std::string dir = test::fresh_test_dir("discrete_policy_files");
  DqnAgent dqn(chain_dqn(), 1, box(1, 1.0));
  io::save_policy_file(dir + "/dqn.auvpol", *dqn.make_policy(), "chain", 7, "method: dqn\n");
  const auto loaded = io::load_policy_file(dir + "/dqn.auvpol", "chain", 1, 1);
  const auto* as_dqn = dynamic_cast<const DqnPolicy*>(loaded.get());
  ASSERT_NE(as_dqn, nullptr);
  EXPECT_EQ(as_dqn->network().parameters(), dqn.network().parameters());
  EXPECT_THROW(io::load_policy_file(dir + "/dqn.auvpol", "chain", 1, 1, Method::ddpg), IoError)
      << "not a DDPG policy";
  EXPECT_EQ(io::read_rl_file(dir + "/dqn.auvpol", io::RlFileKind::policy).header.method,
            Method::dqn);

  QLearningAgent ql(chain_qlearning(), 1, box(1, 1.0));
  LearnStats stats;
  const Eigen::VectorXf s0 = Eigen::VectorXf::Constant(1, 2.0f),
                        s1 = Eigen::VectorXf::Constant(1, 3.0f);
  ql.learn(s0, 2, 1.0, s1, false, 1, stats);  // Q(s0, right) = 0.5, the rest 0
  io::save_policy_file(dir + "/q.auvpol", *ql.make_policy(), "chain", 7, "");
  const auto table = io::load_policy_file(dir + "/q.auvpol", "chain", 1, 1);
  Eigen::VectorXf action(1);
  table->act(s0, action);
  EXPECT_FLOAT_EQ(action(0), 1.0f) << "the only learned value is for moving right";
  table->act(Eigen::VectorXf::Constant(1, 0.0f), action);
  EXPECT_FLOAT_EQ(action(0), 0.0f) << "an unvisited cell applies no thrust";
  EXPECT_THROW(io::load_policy_file(dir + "/q.auvpol", "chain", 2, 1), IoError)
      << "other observation size";
}

TEST(DiscreteParams, ValidationNamesEveryBadField) {
  QLearningParams q = chain_qlearning();
  q.action_levels = {3, 4};
  q.high = {-1.0};
  q.epsilon.end = 2.0;
  const Issues qi = validate(q);
  ASSERT_EQ(qi.size(), 3u) << format_issues(qi);
  EXPECT_EQ(qi[0].path, "qlearning.action_levels[1]");
  EXPECT_EQ(qi[1].path, "qlearning.high[0]");
  EXPECT_EQ(qi[2].path, "qlearning.epsilon.end");
  EXPECT_EQ(validate_for_observation(chain_qlearning(), 13).size(), 1u);
  EXPECT_EQ(validate_for_actions({3, 3}, 4, "dqn").size(), 1u);
  DqnParams d;
  d.hidden = {};
  d.tau = 0.0;
  EXPECT_EQ(validate(d).size(), 2u);
  Method m = Method::ddpg;
  EXPECT_TRUE(parse_method("qlearning", m));
  EXPECT_EQ(m, Method::qlearning);
  EXPECT_FALSE(parse_method("sarsa", m));
  EXPECT_NEAR(epsilon_at({1.0, 0.1, 100}, 50), 0.55, test::tol::kDouble);
  EXPECT_DOUBLE_EQ(epsilon_at({1.0, 0.1, 100}, 500), 0.1);
}

}  // namespace
}  // namespace auvplan::rl
