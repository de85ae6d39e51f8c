// Signals, sources and the small value types they travel with (DofSet, FixedName).
#include <gtest/gtest.h>

#include <string>

#include "steady/control/cycle_view.hpp"
#include "steady/control/dof_set.hpp"
#include "steady/control/fixed_name.hpp"
#include "steady/control/signals.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(Signals, SampleStampsAndCounts) {
  Signals s;
  s.time = 0.25;
  s.sample(Channel::Force, 2, 3.5);
  s.sample(Channel::Force, 2, 4.5);
  EXPECT_EQ(s.value(Channel::Force, 2), 4.5);
  EXPECT_EQ(s(Channel::Force, 2).stamp, 0.25);
  EXPECT_EQ(s(Channel::Force, 2).sequence, 2u);
  EXPECT_EQ(s(Channel::Distance, 2).sequence, 0u);
}

TEST(Signals, ChannelAndSourceNames) {
  EXPECT_STREQ(to_string(Channel::Force), "force");
  EXPECT_STREQ(to_string(Channel::Effort), "effort");
  EXPECT_STREQ(to_string(Source::MeasuredVelocity), "measured_velocity");
  EXPECT_STREQ(to_string(Source::CommandedAcceleration), "commanded_acceleration");
}

TEST(CycleView, ReadsSensorsAndCommand) {
  testing::ViewFixture f(2);
  f.signals.sample(Channel::Distance, 1, 0.3);
  f.signals.sample(Channel::Effort, 0, -7.0);
  f.command[1] = {1.0, 2.0, 3.0};
  const CycleView v = f.view();
  EXPECT_EQ(v.read(Source::Distance, 1), 0.3);
  EXPECT_EQ(v.read(Source::Effort, 0), -7.0);
  EXPECT_EQ(v.read(Source::CommandedPosition, 1), 1.0);
  EXPECT_EQ(v.read(Source::CommandedVelocity, 1), 2.0);
  EXPECT_EQ(v.read(Source::CommandedAcceleration, 1), 3.0);
}

TEST(DofSet, SetOperations) {
  constexpr DofSet a{0, 2, 5};
  constexpr DofSet b{2, 3};
  static_assert(a.count() == 3);
  EXPECT_EQ((a | b), (DofSet{0, 2, 3, 5}));
  EXPECT_EQ((a & b), (DofSet{2}));
  EXPECT_EQ((a - b), (DofSet{0, 5}));
  EXPECT_EQ(DofSet::first(3), (DofSet{0, 1, 2}));
  EXPECT_EQ(DofSet::first(32).count(), 32u);
  EXPECT_EQ(a.front(), 0u);
  EXPECT_TRUE(DofSet{}.empty());
  std::string order;
  for (std::size_t k : a) order += std::to_string(k);
  EXPECT_EQ(order, "025");
  DofSet c;
  c.set(4, true);
  c.insert(1);
  c.erase(4);
  EXPECT_EQ(c, (DofSet{1}));
  EXPECT_FALSE(c.contains(40));
}

TEST(FixedName, TruncatesAndCopies) {
  const FixedName n("velocity_otg");
  EXPECT_EQ(n.view(), "velocity_otg");
  const FixedName copy = n;
  EXPECT_STREQ(copy.c_str(), "velocity_otg");
  const std::string long_name(100, 'x');
  EXPECT_EQ(FixedName(long_name).view().size(), kMaxNameLength);
  EXPECT_TRUE(FixedName().empty());
}

}  // namespace
}  // namespace steady::control
