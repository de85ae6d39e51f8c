#pragma once
// Combinations of detectors. Each owns references to its children (which must outlive it),
// configures, resets and evaluates them, and is itself a Detector:
//   AnyOf      fires for a DOF when any child fires for it (value from the first such child);
//   AllOf      fires for a DOF when every child fires for it (value from the last child);
//   NotOf      fires for a watched DOF when the child does not fire for it;
//   Persistent fires for a DOF once the child has fired for it N consecutive cycles;
//   Hysteresis turns on for a DOF after the child fired `on_cycles` consecutive cycles and
//              off after the child was quiet `off_cycles` consecutive cycles.
// A child evaluated by a combinator must not also be registered with the supervisor nor be
// the child of a second combinator: Supervisor::configure refuses both (children()).

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"

namespace steady::control {

/// Shared part of AnyOf and AllOf: up to kMaxChildren children and their outputs.
class DetectorGroup : public Detector {
 public:
  /// Throws std::invalid_argument when more than kMaxChildren children are given.
  DetectorGroup(std::string_view name, std::initializer_list<Detector*> children);

  /// Reason code i + 1 names child i.
  const char* reason_name(std::uint8_t reason) const noexcept override;
  std::span<Detector* const> children() const noexcept override {
    return {children_.data(), count_};
  }

 protected:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override;
  void evaluate_children(const CycleView& view) noexcept;

  std::array<Detector*, kMaxChildren> children_{};
  std::array<DetectorOutput, kMaxChildren> outputs_{};
  std::size_t count_{0};
};

class AnyOf final : public DetectorGroup {
 public:
  AnyOf(std::initializer_list<Detector*> children, std::string_view name = "any_of")
      : DetectorGroup(name, children) {}

 private:
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;
};

class AllOf final : public DetectorGroup {
 public:
  AllOf(std::initializer_list<Detector*> children, std::string_view name = "all_of")
      : DetectorGroup(name, children) {}

 private:
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;
};

class NotOf final : public Detector {
 public:
  explicit NotOf(Detector& child, std::string_view name = "not") noexcept
      : Detector(name), child_(&child) {}

  std::span<Detector* const> children() const noexcept override { return {&child_, 1}; }

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  Detector* child_;
  DetectorOutput child_out_{};
};

class Persistent final : public Detector {
 public:
  /// cycles >= 1 (checked at configure).
  Persistent(Detector& child, std::size_t cycles, std::string_view name = "persistent") noexcept
      : Detector(name), child_(&child), cycles_(cycles) {}

  /// The child's reasons.
  const char* reason_name(std::uint8_t reason) const noexcept override;

  std::span<Detector* const> children() const noexcept override { return {&child_, 1}; }

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  Detector* child_;
  std::size_t cycles_;
  DetectorOutput child_out_{};
  std::array<std::uint32_t, kMaxDofs> run_{};
};

class Hysteresis final : public Detector {
 public:
  /// on_cycles >= 1 and off_cycles >= 1 (checked at configure).
  Hysteresis(Detector& child, std::size_t on_cycles, std::size_t off_cycles,
             std::string_view name = "hysteresis") noexcept
      : Detector(name), child_(&child), on_cycles_(on_cycles), off_cycles_(off_cycles) {}

  std::span<Detector* const> children() const noexcept override { return {&child_, 1}; }

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  Detector* child_;
  std::size_t on_cycles_;
  std::size_t off_cycles_;
  DetectorOutput child_out_{};
  DofSet on_{};
  std::array<std::uint32_t, kMaxDofs> run_{};
  std::array<double, kMaxDofs> value_{};
  std::array<double, kMaxDofs> threshold_{};
};

}  // namespace steady::control
