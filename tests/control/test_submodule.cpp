// The submodule base: configure validation, set-points, limits, the NVI lifecycle.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "steady/control/inplace_function.hpp"
#include "steady/control/submodule.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

class Recorder final : public Submodule {
 public:
  Recorder() : Submodule("recorder") {}
  DofSet activated{};
  int updates{0};

 private:
  void on_activate(DofSet dofs, std::span<const otg::State>, const Signals&) noexcept override {
    activated |= dofs;
  }
  SubmoduleStatus on_update(const SubmoduleContext&, DofSet owned,
                            std::span<otg::State> command) noexcept override {
    ++updates;
    for (std::size_t k : owned) command[k].p += 1.0;
    set_finished(owned);
    return SubmoduleStatus::Finished;
  }
};

TEST(Submodule, ConfigureRejectsBadLimitsNamingTheDof) {
  testing::ViewFixture f(3);
  f.limits[2].a_max = -1.0;
  Recorder r;
  try {
    r.configure(f.submodule_setup());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a_max of DOF 2 is -1"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(r.configured());
}

TEST(Submodule, ConfigureRejectsDofCount) {
  testing::ViewFixture f(1);
  Recorder r;
  SubmoduleSetup s = f.submodule_setup();
  s.dofs = 0;
  EXPECT_THROW(r.configure(s), std::invalid_argument);
  s.dofs = kMaxDofs + 1;
  EXPECT_THROW(r.configure(s), std::invalid_argument);
}

TEST(Submodule, LifecycleAndOwnedDofsOnly) {
  testing::ViewFixture f(3);
  Recorder r;
  r.configure(f.submodule_setup());
  EXPECT_TRUE(r.configured());
  EXPECT_EQ(r.name(), "recorder");
  r.activate(DofSet{0, 2}, {f.command.data(), 3}, f.signals);
  EXPECT_EQ(r.activated, (DofSet{0, 2}));
  std::array<otg::State, kMaxDofs> cmd{};
  EXPECT_EQ(r.update(f.context(), DofSet{0, 2}, {cmd.data(), 3}), SubmoduleStatus::Finished);
  EXPECT_EQ(cmd[0].p, 1.0);
  EXPECT_EQ(cmd[1].p, 0.0);  // not owned: untouched
  EXPECT_EQ(cmd[2].p, 1.0);
  EXPECT_EQ(r.finished(), (DofSet{0, 2}));
  r.activate(DofSet{2}, {f.command.data(), 3}, f.signals);  // activation clears "finished"
  EXPECT_EQ(r.finished(), (DofSet{0}));
}

TEST(Submodule, LimitsAndRestore) {
  testing::ViewFixture f(2);
  Recorder r;
  r.configure(f.submodule_setup());
  r.set_limits(1, {0.5, 2.0, 20.0});
  EXPECT_EQ(r.limits(1).a_max, 2.0);
  r.restore_limits(DofSet{1});
  EXPECT_EQ(r.limits(1).a_max, 10.0);
  r.set_setpoint(0, {1.5, 0.1, 0.0});
  EXPECT_EQ(r.setpoint(0).value, 1.5);
}

// InplaceFunction is the callable type of predicates and callbacks.
int add_with_context(const int* context, int x) { return *context + x; }

TEST(InplaceFunction, StoresLambdasAndFunctionPointerWithContext) {
  const int offset = 40;
  InplaceFunction<int(int), 32> f = [p = &offset](int x) { return add_with_context(p, x); };
  EXPECT_TRUE(static_cast<bool>(f));
  EXPECT_EQ(f(2), 42);
  InplaceFunction<int(int), 32> g;
  EXPECT_FALSE(static_cast<bool>(g));
  g = f;
  EXPECT_EQ(g(1), 41);
  const InplaceFunction<int(int), 32> h(g);
  EXPECT_EQ(h(0), 40);
  InplaceFunction<int(int), 32> fp = +[](int x) { return 2 * x; };
  EXPECT_EQ(fp(4), 8);
}

TEST(InplaceFunction, CopiesOwnState) {
  struct Counter {
    std::array<int, 4> data{1, 2, 3, 4};
    int operator()() const { return data[0] + data[3]; }
  };
  InplaceFunction<int(), 48> a = Counter{};
  InplaceFunction<int(), 48> b = a;
  a = InplaceFunction<int(), 48>{};
  EXPECT_FALSE(static_cast<bool>(a));
  EXPECT_EQ(b(), 5);
}

}  // namespace
}  // namespace steady::control
