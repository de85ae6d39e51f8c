#pragma once
// Umbrella header of steady::otg.

#include "steady/otg/calculator.hpp"
#include "steady/otg/feasible_durations.hpp"
#include "steady/otg/generator.hpp"
#include "steady/otg/input.hpp"
#include "steady/otg/limits.hpp"
#include "steady/otg/output.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/queries.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/sampler.hpp"
#include "steady/otg/state.hpp"
#include "steady/otg/synchronization.hpp"
#include "steady/otg/trajectory.hpp"
