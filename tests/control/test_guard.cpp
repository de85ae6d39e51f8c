// The supervisor's guard (issue 18.1): every task submodule's command is checked as a whole
// state (p, v, a) against the states one cycle of jerk in [-J, J] reaches from the last
// command. Random 1-6-DOF systems, a jump in p, v or a of one DOF in one cycle, from just
// under to far over the bound: under passes untouched, over is taken over in that cycle
// with an event naming the DOF, the variable and the size of the jump.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "harness.hpp"
#include "steady/control/reachable.hpp"
#include "steady/control/supervisor.hpp"
#include "steady/control/tracking.hpp"

namespace steady::control {
namespace {

using testing::Loop;
using testing::Plant;
using testing::PlantConfig;

// The reachable box written out independently of reachable.cpp (closed forms of the two
// extreme motions: jerk +J until t_u then -J, jerk -J until t_l then +J).
struct Box {
  double a_lo, a_hi, v_lo, v_hi, p_lo, p_hi;
  double v_mid, p_mid;  // the constant-jerk path to a1
};

Box box(const otg::State& s, double a1, double J, double T) {
  Box b{};
  b.a_lo = s.a - J * T;
  b.a_hi = s.a + J * T;
  a1 = std::clamp(a1, b.a_lo, b.a_hi);
  const double tu = (a1 - s.a + J * T) / (2.0 * J);
  const double su = T - tu;
  b.v_hi = s.v + s.a * tu + J * tu * tu / 2.0 + a1 * su + J * su * su / 2.0;
  b.p_hi = s.p + s.v * T + s.a * (T * tu - tu * tu / 2.0) +
           J * (T * tu * tu / 2.0 - tu * tu * tu / 3.0) + a1 * su * su / 2.0 +
           J * su * su * su / 3.0;
  const double tl = (s.a - a1 + J * T) / (2.0 * J);
  const double sl = T - tl;
  b.v_lo = s.v + s.a * tl - J * tl * tl / 2.0 + a1 * sl - J * sl * sl / 2.0;
  b.p_lo = s.p + s.v * T + s.a * (T * tl - tl * tl / 2.0) -
           J * (T * tl * tl / 2.0 - tl * tl * tl / 3.0) + a1 * sl * sl / 2.0 -
           J * sl * sl * sl / 3.0;
  b.v_mid = s.v + T * (s.a + a1) / 2.0;
  b.p_mid = s.p + s.v * T + T * T * (2.0 * s.a + a1) / 6.0;
  return b;
}

TEST(Reachable, MatchesTheClosedFormsAndIsAttained) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    const otg::State s{u(rng), u(rng), 5.0 * u(rng)};
    const double J = std::exp(7.0 * std::abs(u(rng)));
    const double T = 1e-3 * (1.5 + u(rng));
    const double a1 = s.a + J * T * u(rng);
    const OneCycleReach r = reachable_in_one_cycle(s, a1, J, T);
    const Box b = box(s, a1, J, T);
    const double tol = 1e-13;
    ASSERT_NEAR(r.v.lo, b.v_lo, tol) << i;
    ASSERT_NEAR(r.v.hi, b.v_hi, tol) << i;
    ASSERT_NEAR(r.p.lo, b.p_lo, tol) << i;
    ASSERT_NEAR(r.p.hi, b.p_hi, tol) << i;
    ASSERT_LE(r.v.lo, b.v_mid + tol);
    ASSERT_GE(r.v.hi, b.v_mid - tol);
    // A random piecewise-constant jerk in [-J, J] over ten sub-steps that ends at some a1:
    // its state lies inside the box of that a1.
    otg::State x = s;
    for (int k = 0; k < 10; ++k) x = otg::integrate(x, J * u(rng), T / 10.0);
    const OneCycleReach q = reachable_in_one_cycle(s, x.a, J, T);
    ASSERT_TRUE(q.a.contains(x.a));
    ASSERT_GE(x.v, q.v.lo - tol) << i;
    ASSERT_LE(x.v, q.v.hi + tol) << i;
    ASSERT_GE(x.p, q.p.lo - tol) << i;
    ASSERT_LE(x.p, q.p.hi + tol) << i;
  }
}

// A user submodule that cruises towards random velocities and, in one cycle, adds a jump to
// one variable of one DOF (after computing its legitimate command).
class Jumper final : public Submodule {
 public:
  Jumper() : Submodule("jumper") {}
  std::uint64_t jump_cycle{~0ULL};
  std::size_t dof{0};
  int variable{0};     // 0 a, 1 v, 2 p
  double lambda{0.0};  // under: the fraction of the room to the bound
  double over{0.0};    // over: the margin beyond the bound (absolute)
  bool up{true};
  bool jumped{false};
  double jump{0.0};       // the value the guard should report (from the middle path)
  double threshold{0.0};  // and its bound
  std::array<double, kMaxDofs> target{};
  double j_guard{0.0};

 private:
  SubmoduleStatus on_update(const SubmoduleContext& c, DofSet owned,
                            std::span<otg::State> command) noexcept override {
    for (std::size_t k : owned) {
      const otg::State prev = command[k];
      command[k] = step_toward_velocity(prev, target[k], limits(k), c.dt);
      if (c.cycle != jump_cycle || k != dof) continue;
      jumped = true;
      otg::State& x = command[k];
      const double J = j_guard;
      if (variable == 0) {
        const double lo = prev.a - J * c.dt;
        const double hi = prev.a + J * c.dt;
        const double room = up ? hi - x.a : x.a - lo;
        const double d = over > 0.0 ? room + over : lambda * room;
        const double a1 = x.a + (up ? d : -d);
        // p and v on the constant-jerk path to the new a1 (inside the box when a1 is).
        x = otg::integrate(prev, (a1 - prev.a) / c.dt, c.dt);
        x.a = a1;
        jump = a1 - prev.a;
        threshold = J * c.dt;
      } else {
        const Box b = box(prev, x.a, J, c.dt);
        double& value = variable == 1 ? x.v : x.p;
        const double lo = variable == 1 ? b.v_lo : b.p_lo;
        const double hi = variable == 1 ? b.v_hi : b.p_hi;
        const double mid = variable == 1 ? b.v_mid : b.p_mid;
        const double room = up ? hi - value : value - lo;
        const double d = over > 0.0 ? room + over : lambda * room;
        value += up ? d : -d;
        jump = value - mid;
        threshold = value > mid ? hi - mid : mid - lo;
      }
    }
    return SubmoduleStatus::Working;
  }
};

struct Trial {
  std::unique_ptr<Supervisor> supervisor = std::make_unique<Supervisor>();
  Jumper jumper;
  SubmoduleId id{};
  std::unique_ptr<Plant> plant;
  std::unique_ptr<Loop> loop;
};

TEST(Guard, RandomJumpsInPositionVelocityAcceleration) {
  const std::uint64_t seed = 1818;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int over_cases = 0;
  int under_cases = 0;
  int caught[3] = {0, 0, 0};
  for (int trial = 0; trial < 1500; ++trial) {
    Trial t;
    SupervisorConfig c;
    c.dofs = 1 + static_cast<std::size_t>(u(rng) * 6.0);
    c.cycle_time = std::exp(std::log(2e-4) + u(rng) * std::log(20.0));  // 0.2 .. 4 ms
    for (std::size_t k = 0; k < c.dofs; ++k) {
      c.limits[k] = {0.1 + 2.0 * u(rng), 1.0 + 20.0 * u(rng),
                     std::exp(std::log(10.0) + u(rng) * std::log(100.0))};
    }
    t.id = t.supervisor->add_submodule(t.jumper);
    t.supervisor->configure(c);
    PlantConfig pc;
    pc.dofs = c.dofs;
    pc.cycle_time = c.cycle_time;
    t.plant = std::make_unique<Plant>(pc);
    t.loop = std::make_unique<Loop>(*t.supervisor, *t.plant);
    std::array<otg::State, kMaxDofs> start{};
    ASSERT_TRUE(t.loop->start({start.data(), c.dofs}));
    Primitive p;
    for (std::size_t k = 0; k < c.dofs; ++k) {
      p.assign(k, t.id);
      t.jumper.target[k] = c.limits[k].v_max * (2.0 * u(rng) - 1.0);
    }
    ASSERT_TRUE(t.supervisor->push_primitive(p));
    Jumper& j = t.jumper;
    j.dof = static_cast<std::size_t>(u(rng) * static_cast<double>(c.dofs));
    j.variable = static_cast<int>(u(rng) * 3.0);
    j.up = u(rng) < 0.5;
    j.j_guard = c.guard_factor * c.limits[j.dof].j_max;
    const bool over = u(rng) < 0.5;
    const double T = c.cycle_time;
    const double J = c.limits[j.dof].j_max;
    const double scale = j.variable == 0 ? J * T : j.variable == 1 ? J * T * T : J * T * T * T;
    if (over) {
      // 1e-3 .. 1e6 times the one-cycle scale, and beyond the rounding tolerance.
      j.over = std::max(scale * std::pow(10.0, -3.0 + 9.0 * u(rng)), 1e-10);
      ++over_cases;
    } else {
      j.lambda = 1.0 - std::pow(10.0, -3.0 * u(rng));  // 0 .. 0.999 of the room
      ++under_cases;
    }
    j.jump_cycle = 3 + static_cast<std::uint64_t>(u(rng) * 300.0);
    const std::string what = "trial " + std::to_string(trial) + " seed " + std::to_string(seed) +
                             " dofs " + std::to_string(c.dofs) + " dof " + std::to_string(j.dof) +
                             " variable " + std::to_string(j.variable) +
                             (over ? " over " : " under ");
    while (!j.jumped) ASSERT_NE(t.loop->cycle(), Status::ErrorNotActive);
    const Event* g = t.loop->find(EventKind::Guard);
    if (over) {
      ASSERT_NE(g, nullptr) << what << j.over;
      EXPECT_EQ(t.supervisor->last_takeover(), DofSet{j.dof}) << what;
      EXPECT_EQ(t.supervisor->active_submodule_name(j.dof), "velocity_otg") << what;
      EXPECT_EQ(g->dofs, DofSet{j.dof}) << what;
      EXPECT_STREQ(g->reason, j.variable == 0 ? "a" : j.variable == 1 ? "v" : "p") << what;
      EXPECT_NEAR(g->value, j.jump, 1e-9 * std::abs(j.jump) + 1e-12) << what;
      EXPECT_NEAR(g->threshold, j.threshold, 1e-9 * std::abs(j.threshold) + 1e-12) << what;
      EXPECT_EQ(g->from.view(), "jumper");
      ++caught[j.variable];
    } else {
      EXPECT_EQ(g, nullptr) << what << j.lambda << " " << (g ? g->reason : "");
      EXPECT_EQ(t.supervisor->active_submodule_name(j.dof), "jumper") << what;
    }
    t.loop->run(50);
    EXPECT_TRUE(t.loop->failures().empty()) << what << testing::joined(t.loop->failures());
    EXPECT_EQ(t.loop->count(EventKind::Guard), over ? 1u : 0u) << what;
  }
  EXPECT_GT(over_cases, 600);
  EXPECT_GT(under_cases, 600);
  for (int v = 0; v < 3; ++v) EXPECT_GT(caught[v], 150) << v;
}

}  // namespace
}  // namespace steady::control
