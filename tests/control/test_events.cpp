// The SPSC event ring and the JSON Lines export.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <thread>

#include "steady/control/events.hpp"
#include "steady/control/spsc_ring.hpp"

namespace steady::control {
namespace {

TEST(SpscRing, FifoAndDropsWhenFull) {
  SpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(99));
  EXPECT_EQ(ring.dropped(), 1u);
  EXPECT_EQ(ring.size(), 4u);
  int x = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.pop(x));
    EXPECT_EQ(x, i);
  }
  EXPECT_FALSE(ring.pop(x));
  EXPECT_TRUE(ring.empty());
}

TEST(SpscRing, TwoThreadsSeeEveryItemInOrder) {
  static SpscRing<std::uint64_t, 64> ring;
  constexpr std::uint64_t kCount = 200000;
  std::thread producer([] {
    for (std::uint64_t i = 0; i < kCount;) {
      if (ring.push(i)) ++i;
    }
  });
  std::uint64_t expected = 0;
  std::uint64_t x = 0;
  while (expected < kCount) {
    if (ring.pop(x)) {
      ASSERT_EQ(x, expected);
      ++expected;
    }
  }
  producer.join();
}

TEST(Events, JsonLine) {
  Event e;
  e.kind = EventKind::Takeover;
  e.cycle = 812;
  e.time = 0.8125;
  e.dofs = DofSet{0, 2};
  e.detector.assign("freq \"hi\"");
  e.reason = "stale";
  e.value = 0.25;
  e.threshold = std::nan("");
  e.from.assign("force_control");
  e.to.assign("velocity_otg");
  EXPECT_EQ(to_json_line(e),
            "{\"cycle\": 812, \"time\": 0.8125, \"kind\": \"takeover\", \"dofs\": [0, 2], "
            "\"detector\": \"freq \\\"hi\\\"\", \"reason\": \"stale\", \"value\": 0.25, "
            "\"threshold\": null, \"from\": \"force_control\", \"to\": \"velocity_otg\"}");
}

TEST(Events, DrainWritesOneLinePerEvent) {
  EventQueue queue;
  Event e;
  for (int i = 0; i < 3; ++i) {
    e.cycle = static_cast<std::uint64_t>(i);
    queue.push(e);
  }
  std::ostringstream out;
  EXPECT_EQ(drain_json_lines(queue, out), 3u);
  std::istringstream lines(out.str());
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.find("{\"cycle\": " + std::to_string(n)), 0u) << line;
    ++n;
  }
  EXPECT_EQ(n, 3);
  EXPECT_TRUE(queue.empty());
}

TEST(Events, KindNames) {
  EXPECT_STREQ(to_string(EventKind::Detection), "detection");
  EXPECT_STREQ(to_string(EventKind::Escalation), "escalation");
  EXPECT_STREQ(to_string(EventKind::LimitsRejected), "limits_rejected");
}

}  // namespace
}  // namespace steady::control
