#pragma once
// A short name in fixed storage (submodules, detectors, events): copying it never allocates.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "steady/control/capacity.hpp"

namespace steady::control {

class FixedName {
 public:
  constexpr FixedName() noexcept = default;
  /// Copies at most kMaxNameLength characters (longer names are truncated).
  constexpr explicit FixedName(std::string_view name) noexcept { assign(name); }

  constexpr void assign(std::string_view name) noexcept {
    size_ = static_cast<std::uint8_t>(name.size() < kMaxNameLength ? name.size() : kMaxNameLength);
    for (std::size_t i = 0; i < size_; ++i) chars_[i] = name[i];
    chars_[size_] = '\0';
  }
  constexpr std::string_view view() const noexcept { return {chars_.data(), size_}; }
  constexpr const char* c_str() const noexcept { return chars_.data(); }
  constexpr bool empty() const noexcept { return size_ == 0; }

 private:
  std::array<char, kMaxNameLength + 1> chars_{};
  std::uint8_t size_{0};
};

}  // namespace steady::control
