#include <gtest/gtest.h>

#include <stdexcept>

#include "steady/control/detectors/predicate.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

struct Bound {
  double limit;
};

PredicateResult beyond(const Bound* b, const CycleView& view, std::size_t k) {
  const double x = view.read(Source::Force, k);
  return {x > b->limit, x, b->limit};
}

TEST(PredicateDetector, FunctionPointerWithContext) {
  testing::ViewFixture f(2);
  const Bound bound{5.0};
  PredicateDetector d([b = &bound](const CycleView& v, std::size_t k) { return beyond(b, v, k); },
                      "force_bound");
  d.configure(f.detector_setup());
  f.signals.sample(Channel::Force, 1, 6.0);
  DetectorOutput out;
  d.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{1}));
  EXPECT_EQ(out.value[1], 6.0);
  EXPECT_EQ(out.threshold[1], 5.0);
  EXPECT_EQ(d.name(), "force_bound");
}

TEST(PredicateDetector, RejectsEmptyFunction) {
  testing::ViewFixture f(1);
  PredicateDetector d(PredicateDetector::Function{});
  EXPECT_THROW(d.configure(f.detector_setup()), std::invalid_argument);
}

}  // namespace
}  // namespace steady::control
