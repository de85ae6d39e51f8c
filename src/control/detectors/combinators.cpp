#include "steady/control/detectors/combinators.hpp"

#include <stdexcept>
#include <string>

namespace steady::control {

// ---- any / all -----------------------------------------------------------------------------

DetectorGroup::DetectorGroup(std::string_view name, std::initializer_list<Detector*> children)
    : Detector(name) {
  if (children.size() == 0 || children.size() > kMaxChildren) {
    throw std::invalid_argument(std::string(name) + ": " + std::to_string(children.size()) +
                                " children (1 .. " + std::to_string(kMaxChildren) + ")");
  }
  for (Detector* child : children) {
    if (child == nullptr) throw std::invalid_argument(std::string(name) + ": null child");
    children_[count_++] = child;
  }
}

void DetectorGroup::on_configure(const DetectorSetup& setup) {
  for (std::size_t i = 0; i < count_; ++i) children_[i]->configure(setup);
}

void DetectorGroup::on_reset() noexcept {
  for (std::size_t i = 0; i < count_; ++i) children_[i]->reset();
}

void DetectorGroup::evaluate_children(const CycleView& view) noexcept {
  for (std::size_t i = 0; i < count_; ++i) children_[i]->evaluate(view, outputs_[i]);
}

const char* DetectorGroup::reason_name(std::uint8_t reason) const noexcept {
  return reason >= 1 && reason <= count_ ? children_[reason - 1]->c_name() : "";
}

void AnyOf::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  evaluate_children(view);
  for (std::size_t k : dofs()) {
    for (std::size_t i = 0; i < count_; ++i) {
      if (outputs_[i].fired.contains(k)) {
        out.fire(k, outputs_[i].value[k], outputs_[i].threshold[k],
                 static_cast<std::uint8_t>(i + 1));
        break;
      }
    }
  }
}

void AllOf::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  evaluate_children(view);
  DofSet all = dofs();
  for (std::size_t i = 0; i < count_; ++i) all &= outputs_[i].fired;
  const DetectorOutput& last = outputs_[count_ - 1];
  for (std::size_t k : all) {
    out.fire(k, last.value[k], last.threshold[k], static_cast<std::uint8_t>(count_));
  }
}

// ---- not -----------------------------------------------------------------------------------

void NotOf::on_configure(const DetectorSetup& setup) { child_->configure(setup); }

void NotOf::on_reset() noexcept { child_->reset(); }

void NotOf::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  child_->evaluate(view, child_out_);
  for (std::size_t k : dofs() - child_out_.fired) out.fire(k, 0.0, 0.0);
}

// ---- persistent ----------------------------------------------------------------------------

void Persistent::on_configure(const DetectorSetup& setup) {
  if (cycles_ == 0) throw_invalid_value(name(), "cycles", 0.0);
  child_->configure(setup);
}

void Persistent::on_reset() noexcept {
  child_->reset();
  run_.fill(0);
}

void Persistent::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  child_->evaluate(view, child_out_);
  for (std::size_t k : dofs()) {
    run_[k] = child_out_.fired.contains(k) ? run_[k] + 1 : 0;
    if (run_[k] >= cycles_) {
      out.fire(k, child_out_.value[k], child_out_.threshold[k], child_out_.reason[k]);
    }
  }
}

const char* Persistent::reason_name(std::uint8_t reason) const noexcept {
  return child_->reason_name(reason);
}

// ---- hysteresis ----------------------------------------------------------------------------

void Hysteresis::on_configure(const DetectorSetup& setup) {
  if (on_cycles_ == 0) throw_invalid_value(name(), "on_cycles", 0.0);
  if (off_cycles_ == 0) throw_invalid_value(name(), "off_cycles", 0.0);
  child_->configure(setup);
}

void Hysteresis::on_reset() noexcept {
  child_->reset();
  on_.clear();
  run_.fill(0);
}

// Off: count consecutive firing cycles up to on_cycles. On: count quiet cycles up to
// off_cycles. The counter measures the run that would change the state.
void Hysteresis::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  child_->evaluate(view, child_out_);
  for (std::size_t k : dofs()) {
    const bool fired = child_out_.fired.contains(k);
    if (fired) {
      value_[k] = child_out_.value[k];
      threshold_[k] = child_out_.threshold[k];
    }
    const bool on = on_.contains(k);
    run_[k] = (fired != on) ? run_[k] + 1 : 0;
    if (!on && run_[k] >= on_cycles_) {
      on_.insert(k);
      run_[k] = 0;
    } else if (on && run_[k] >= off_cycles_) {
      on_.erase(k);
      run_[k] = 0;
    }
    if (on_.contains(k)) out.fire(k, value_[k], threshold_[k]);
  }
}

}  // namespace steady::control
