#pragma once
// Paths of the model and scenarios in the source tree, for the tests.

#include <string>

namespace steady::sim::test {

inline std::string source_path(const std::string& relative) {
  return std::string(STEADY_SIM_SOURCE_DIR) + "/" + relative;
}
inline std::string model_path() { return source_path("models/rx60.xml"); }

}  // namespace steady::sim::test
