#pragma once
// A set of DOF indices as a bit mask: the selection the supervisor, the submodules and the
// detectors pass around. Fixed size, trivially copyable, constexpr.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "steady/control/capacity.hpp"

namespace steady::control {

class DofSet {
 public:
  using Bits = std::uint32_t;
  static_assert(kMaxDofs <= 32, "DofSet holds at most 32 DOFs");

  constexpr DofSet() noexcept = default;
  constexpr DofSet(std::initializer_list<std::size_t> dofs) noexcept {
    for (std::size_t k : dofs) insert(k);
  }
  /// The DOFs 0 .. count-1.
  static constexpr DofSet first(std::size_t count) noexcept {
    DofSet s;
    s.bits_ = count >= 32 ? ~Bits{0} : ((Bits{1} << count) - 1u);
    return s;
  }
  static constexpr DofSet from_bits(Bits bits) noexcept {
    DofSet s;
    s.bits_ = bits;
    return s;
  }

  constexpr bool contains(std::size_t k) const noexcept {
    return k < 32 && ((bits_ >> k) & 1u) != 0;
  }
  constexpr void insert(std::size_t k) noexcept {
    if (k < 32) bits_ |= Bits{1} << k;
  }
  constexpr void erase(std::size_t k) noexcept {
    if (k < 32) bits_ &= ~(Bits{1} << k);
  }
  constexpr void set(std::size_t k, bool value) noexcept {
    if (value) {
      insert(k);
    } else {
      erase(k);
    }
  }
  constexpr void clear() noexcept { bits_ = 0; }
  constexpr bool empty() const noexcept { return bits_ == 0; }
  constexpr std::size_t count() const noexcept {
    return static_cast<std::size_t>(std::popcount(bits_));
  }
  constexpr Bits bits() const noexcept { return bits_; }
  /// Lowest index in the set (32 when empty).
  constexpr std::size_t front() const noexcept {
    return static_cast<std::size_t>(std::countr_zero(bits_));
  }

  constexpr DofSet operator|(DofSet o) const noexcept { return from_bits(bits_ | o.bits_); }
  constexpr DofSet operator&(DofSet o) const noexcept { return from_bits(bits_ & o.bits_); }
  /// Set difference: the DOFs of this set that are not in o.
  constexpr DofSet operator-(DofSet o) const noexcept { return from_bits(bits_ & ~o.bits_); }
  constexpr DofSet& operator|=(DofSet o) noexcept {
    bits_ |= o.bits_;
    return *this;
  }
  constexpr DofSet& operator&=(DofSet o) noexcept {
    bits_ &= o.bits_;
    return *this;
  }
  constexpr DofSet& operator-=(DofSet o) noexcept {
    bits_ &= ~o.bits_;
    return *this;
  }
  constexpr bool operator==(const DofSet&) const noexcept = default;

  /// Iterates the indices in ascending order: `for (std::size_t k : set)`.
  class Iterator {
   public:
    constexpr explicit Iterator(Bits bits) noexcept : bits_(bits) {}
    constexpr std::size_t operator*() const noexcept {
      return static_cast<std::size_t>(std::countr_zero(bits_));
    }
    constexpr Iterator& operator++() noexcept {
      bits_ &= bits_ - 1u;
      return *this;
    }
    constexpr bool operator==(const Iterator&) const noexcept = default;

   private:
    Bits bits_;
  };
  constexpr Iterator begin() const noexcept { return Iterator(bits_); }
  constexpr Iterator end() const noexcept { return Iterator(0); }

 private:
  Bits bits_{0};
};

}  // namespace steady::control
