#pragma once
// Compile-time capacities of the control layer. Every buffer on the real-time path is sized
// by one of these; the DOF count, the number of submodules and detectors are chosen at
// configuration time up to these bounds.

#include <cstddef>

namespace steady::control {

/// Most DOFs a supervisor drives (a 6-DOF Cartesian arm plus a redundant joint and
/// grippers fits with room to spare).
inline constexpr std::size_t kMaxDofs = 16;
/// Most submodules a supervisor switches between, the two built-in backups included.
inline constexpr std::size_t kMaxSubmodules = 8;
/// Most detectors registered at the top level of a supervisor.
inline constexpr std::size_t kMaxDetectors = 32;
/// Most children of one any/all combinator.
inline constexpr std::size_t kMaxChildren = 8;
/// Most manipulation primitives queued ahead of the running one.
inline constexpr std::size_t kMaxQueuedPrimitives = 16;
/// Events buffered between the real-time producer and the draining thread (power of two).
inline constexpr std::size_t kEventCapacity = 1024;
/// Longest sliding window of the switching-rate detector, in cycles (4 s at 1 kHz).
inline constexpr std::size_t kMaxRateWindow = 4096;
/// Longest window of the frequency detector, in samples (1.95 Hz bins at 1 kHz; its
/// lowest cutoff, 3 bins, is then 5.9 Hz).
inline constexpr std::size_t kMaxFrequencyWindow = 512;
/// Longest name of a submodule or detector, in characters.
inline constexpr std::size_t kMaxNameLength = 31;

}  // namespace steady::control
