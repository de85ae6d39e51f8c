// The detector base: watched DOFs, configure, the error message format.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "steady/control/detectors/detector.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

class Always final : public Detector {
 public:
  Always() : Detector("always") {}
  int resets{0};

 private:
  void on_reset() noexcept override { ++resets; }
  void on_evaluate(const CycleView&, DetectorOutput& out) noexcept override {
    for (std::size_t k : dofs()) out.fire(k, 1.0, 0.5, 3);
  }
};

TEST(Detector, WatchesAllDofsByDefault) {
  testing::ViewFixture f(3);
  Always d;
  d.configure(f.detector_setup());
  EXPECT_TRUE(d.configured());
  EXPECT_EQ(d.dofs(), DofSet::first(3));
  EXPECT_EQ(d.resets, 1);  // configure resets
  DetectorOutput out;
  out.fire(9, 0, 0);  // stale content is cleared by evaluate
  d.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, DofSet::first(3));
  EXPECT_EQ(out.value[1], 1.0);
  EXPECT_EQ(out.threshold[1], 0.5);
  EXPECT_EQ(out.reason[1], 3);
}

TEST(Detector, WatchSubset) {
  testing::ViewFixture f(4);
  Always d;
  d.watch(DofSet{1, 3});
  d.configure(f.detector_setup());
  DetectorOutput out;
  d.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{1, 3}));
}

TEST(Detector, RejectsDofsOutsideTheSystem) {
  testing::ViewFixture f(2);
  Always d;
  d.watch(DofSet{5});
  EXPECT_THROW(d.configure(f.detector_setup()), std::invalid_argument);
}

TEST(Detector, ThrowInvalidNamesOwnerDofAndValue) {
  try {
    throw_invalid("workspace", "margin", 4, -0.25);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "workspace: margin of DOF 4 is -0.25");
  }
}

}  // namespace
}  // namespace steady::control
