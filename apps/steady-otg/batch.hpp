#pragma once
// Solving problems of the batch contract: a generator per DOF count, built once and reused.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

#include "json_io.hpp"
#include "steady/otg/dof_array.hpp"
#include "steady/otg/generator.hpp"
#include "steady/otg/result.hpp"

namespace steady::otg_cli {

/// A generator and a trajectory for each DOF count seen so far.
class GeneratorPool {
 public:
  struct Workspace {
    // The cycle time is each problem's (set before its calculation).
    explicit Workspace(std::size_t dofs) : generator(dofs, 0.001), trajectory(dofs) {}
    otg::Generator<otg::kDynamicDofs> generator;
    DynamicTrajectory trajectory;
  };

  /// The workspace for `dofs` DOFs, built on first use. References stay valid.
  Workspace& get(std::size_t dofs);

 private:
  std::map<std::size_t, Workspace> workspaces_;
};

/// The result line (no newline) for one problem line: one line for every input line, also for
/// malformed ones. Never throws on bad input.
std::string solve_line(GeneratorPool& pool, std::string_view line);

}  // namespace steady::otg_cli
