#pragma once
// Internal: what step 2 of the position interface takes from step 1 (position_step1.cpp).

#include "extremal_profiles.hpp"

namespace steady::otg::detail {

struct Smallest;
struct Changes;

/// The unique velocity changes (position_step1.cpp): a change (v0, a0) -> (vf, af) at a
/// boundary of its feasible durations that ends at dp. T_hint < 0: any duration; else only a
/// duration close to T_hint, made exactly T_hint. changes: what step 1 learns from them.
bool unique_velocity_change(const PositionCase& c, double T_hint, Segments& out,
                            Changes* changes = nullptr) noexcept;

}  // namespace steady::otg::detail
