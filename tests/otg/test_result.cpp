// Result codes: stable names, error classification.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "steady/otg/result.hpp"

namespace steady::otg {
namespace {

TEST(Result, NamesAreStableAndDistinct) {
  const Result all[] = {Result::Working,
                        Result::Finished,
                        Result::ErrorNonFinite,
                        Result::ErrorNegativeLimit,
                        Result::ErrorZeroLimit,
                        Result::ErrorTargetOutsideLimits,
                        Result::ErrorTargetUnreachable,
                        Result::ErrorSizeMismatch,
                        Result::ErrorCapacity,
                        Result::ErrorInvalidCycleTime,
                        Result::ErrorDurationTooLong,
                        Result::ErrorNumerical};
  std::set<std::string> names;
  for (Result r : all) {
    const std::string name = to_string(r);
    EXPECT_FALSE(name.empty());
    EXPECT_EQ(name.find(' '), std::string::npos) << name;
    EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
    EXPECT_EQ(is_error(r), static_cast<int>(r) < 0);
    if (is_error(r)) {
      EXPECT_EQ(name.rfind("error", 0), 0u) << name;
    }
  }
  EXPECT_STREQ(to_string(Result::ErrorNonFinite), "error_non_finite");
  EXPECT_FALSE(is_error(Result::Working));
  EXPECT_FALSE(is_error(Result::Finished));
}

}  // namespace
}  // namespace steady::otg
