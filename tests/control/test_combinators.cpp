#include <gtest/gtest.h>

#include <stdexcept>

#include "steady/control/detectors/combinators.hpp"
#include "steady/control/detectors/predicate.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

// A detector the test switches by hand per DOF.
class Manual final : public Detector {
 public:
  explicit Manual(std::string_view name) : Detector(name) {}
  DofSet on{};
  double value{1.0};

 private:
  void on_evaluate(const CycleView&, DetectorOutput& out) noexcept override {
    for (std::size_t k : on& dofs()) out.fire(k, value, 0.5);
  }
};

TEST(Combinators, AnyAllNot) {
  testing::ViewFixture f(3);
  Manual a("a"), b("b"), c("c"), d("d"), e("e");
  AnyOf any({&a, &b});
  AllOf all({&c, &d});
  NotOf inverted(e);
  for (Detector* x : {static_cast<Detector*>(&any), static_cast<Detector*>(&all),
                      static_cast<Detector*>(&inverted)}) {
    x->configure(f.detector_setup());
  }
  a.on = {0};
  b.on = {1};
  b.value = 7.0;
  c.on = {0, 1};
  d.on = {1, 2};
  e.on = {2};
  DetectorOutput out;
  any.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{0, 1}));
  EXPECT_EQ(out.value[1], 7.0);
  EXPECT_STREQ(any.reason_name(out.reason[1]), "b");  // which child fired
  all.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{1}));
  inverted.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{0, 1}));
}

TEST(Combinators, PersistentNeedsNConsecutiveCycles) {
  testing::ViewFixture f(1);
  Manual a("a");
  Persistent p(a, 3);
  p.configure(f.detector_setup());
  DetectorOutput out;
  const bool in[] = {true, true, false, true, true, true, true};
  const bool expected[] = {false, false, false, false, false, true, true};
  for (int i = 0; i < 7; ++i) {
    a.on = in[i] ? DofSet{0} : DofSet{};
    p.evaluate(f.view(), out);
    EXPECT_EQ(out.fired.contains(0), expected[i]) << i;
  }
}

TEST(Combinators, HysteresisOnAndOffDelays) {
  testing::ViewFixture f(1);
  Manual a("a");
  Hysteresis h(a, 2, 3);
  h.configure(f.detector_setup());
  DetectorOutput out;
  // on after 2 firing cycles, off after 3 quiet ones; a single quiet cycle does not reset.
  const bool in[] = {true, false, true, true, false, true, false, false, false, true};
  const bool expected[] = {false, false, false, true, true, true, true, true, false, false};
  for (int i = 0; i < 10; ++i) {
    a.on = in[i] ? DofSet{0} : DofSet{};
    h.evaluate(f.view(), out);
    EXPECT_EQ(out.fired.contains(0), expected[i]) << i;
  }
}

TEST(Combinators, NestedWithPredicate) {
  testing::ViewFixture f(2);
  PredicateDetector big([](const CycleView& v, std::size_t k) {
    return PredicateResult{v.command[k].v > 1.0, v.command[k].v, 1.0};
  });
  Persistent twice(big, 2);
  Manual other("other");
  AnyOf any({&twice, &other});
  any.configure(f.detector_setup());
  f.command[1].v = 2.0;
  DetectorOutput out;
  any.evaluate(f.view(), out);
  EXPECT_TRUE(out.fired.empty());
  any.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{1}));
  EXPECT_EQ(out.value[1], 2.0);
}

TEST(Combinators, RejectsTooManyOrNoChildren) {
  Manual a("a");
  EXPECT_THROW(AnyOf({}), std::invalid_argument);
  EXPECT_THROW(AnyOf({&a, &a, &a, &a, &a, &a, &a, &a, &a}), std::invalid_argument);
  testing::ViewFixture f(1);
  Persistent p(a, 0);
  EXPECT_THROW(p.configure(f.detector_setup()), std::invalid_argument);
}

}  // namespace
}  // namespace steady::control
