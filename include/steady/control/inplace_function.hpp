#pragma once
// A type-erased callable in fixed storage: user predicates and callbacks on the real-time
// path without std::function's possible heap allocation. The callable is copied into an
// inline buffer of Capacity bytes; one that does not fit is a compile error. A plain
// function pointer plus a context pointer fits: `[ctx](auto&&... a) { return f(ctx, a...); }`.

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace steady::control {

template <class Signature, std::size_t Capacity = 48>
class InplaceFunction;

template <class R, class... Args, std::size_t Capacity>
class InplaceFunction<R(Args...), Capacity> {
 public:
  InplaceFunction() noexcept = default;

  template <class F>
  requires(!std::is_same_v<std::remove_cvref_t<F>, InplaceFunction> &&
           std::is_invocable_r_v<R, const std::remove_cvref_t<F>&, Args...>) InplaceFunction(F&& f)
  noexcept(std::is_nothrow_constructible_v<std::remove_cvref_t<F>, F&&>) {  // NOLINT: implicit
    using T = std::remove_cvref_t<F>;
    static_assert(sizeof(T) <= Capacity, "callable too large for this InplaceFunction");
    static_assert(alignof(T) <= alignof(std::max_align_t), "callable over-aligned");
    static_assert(std::is_nothrow_copy_constructible_v<T>,
                  "callable must be nothrow copy constructible");
    ::new (static_cast<void*>(storage_)) T(std::forward<F>(f));
    invoke_ = [](const void* self, Args... args) -> R {
      return (*static_cast<const T*>(self))(std::forward<Args>(args)...);
    };
    manage_ = [](void* dst, const void* src) noexcept {
      if (src != nullptr) {
        ::new (dst) T(*static_cast<const T*>(src));
      } else {
        static_cast<T*>(dst)->~T();
      }
    };
  }

  InplaceFunction(const InplaceFunction& other) noexcept { copy_from(other); }
  InplaceFunction& operator=(const InplaceFunction& other) noexcept {
    if (this != &other) {
      destroy();
      copy_from(other);
    }
    return *this;
  }
  ~InplaceFunction() { destroy(); }

  explicit operator bool() const noexcept { return invoke_ != nullptr; }

  /// Calls the stored callable; calling an empty one is a precondition violation.
  R operator()(Args... args) const { return invoke_(storage_, std::forward<Args>(args)...); }

 private:
  void copy_from(const InplaceFunction& other) noexcept {
    if (other.invoke_ != nullptr) other.manage_(storage_, other.storage_);
    invoke_ = other.invoke_;
    manage_ = other.manage_;
  }
  void destroy() noexcept {
    if (manage_ != nullptr) manage_(storage_, nullptr);
    invoke_ = nullptr;
    manage_ = nullptr;
  }

  alignas(std::max_align_t) unsigned char storage_[Capacity]{};
  R (*invoke_)(const void*, Args...){nullptr};
  void (*manage_)(void*, const void*) noexcept {nullptr};
};

}  // namespace steady::control
