#include "steady/sim/faults.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace steady::sim {
namespace {

constexpr std::array<std::string_view, 6> kFaultNames = {"freeze", "nan",     "bias",
                                                         "spikes", "dropout", "saturation"};

}  // namespace

std::string_view to_string(FaultKind kind) noexcept {
  return kFaultNames[static_cast<std::size_t>(kind)];
}

std::optional<FaultKind> fault_kind_from_string(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kFaultNames.size(); ++i) {
    if (kFaultNames[i] == name) return static_cast<FaultKind>(i);
  }
  return std::nullopt;
}

FaultInjector::FaultInjector(std::vector<Fault> faults)
    : faults_(std::move(faults)), active_(faults_.size(), false), started_(faults_.size(), false) {}

ChannelMask FaultInjector::apply(double time, double dt, SensorReadings& r, std::mt19937_64& rng) {
  ChannelMask changed = 0;
  // One uniform draw per fault and cycle whatever happens, so that the random stream does
  // not depend on which faults are active.
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t f = 0; f < faults_.size(); ++f) {
    const Fault& fault = faults_[f];
    const double u = uniform(rng);
    const double sign = uniform(rng) < 0.5 ? -1.0 : 1.0;
    const bool on = time >= fault.start && time < fault.end;
    active_[f] = on;
    if (!on) continue;
    const bool first = !started_[f];
    started_[f] = true;
    const bool spike_now = u < fault.rate * dt;
    for (std::size_t i = 0; i < kSensorChannels; ++i) {
      if ((fault.channels & (ChannelMask{1} << i)) == 0) continue;
      double& v = r.value[i];
      switch (fault.kind) {
        case FaultKind::Freeze:
          if (first) frozen_.value[i] = last_output_.value[i];
          v = frozen_.value[i];
          break;
        case FaultKind::NaN:
          v = std::numeric_limits<double>::quiet_NaN();
          break;
        case FaultKind::Bias:
          v += fault.value;
          break;
        case FaultKind::Spikes:
          if (spike_now && r.fresh[i]) v += sign * fault.amplitude;
          break;
        case FaultKind::Dropout:
          v = last_output_.value[i];
          r.fresh[i] = false;
          break;
        case FaultKind::Saturation:
          v = std::clamp(v, -fault.value, fault.value);
          break;
      }
      changed |= ChannelMask{1} << i;
    }
  }
  last_output_ = r;
  return changed;
}

}  // namespace steady::sim
