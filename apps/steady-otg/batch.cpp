#include "batch.hpp"

namespace steady::otg_cli {

GeneratorPool::Workspace& GeneratorPool::get(std::size_t dofs) {
  return workspaces_.try_emplace(dofs, dofs).first->second;
}

std::string solve_line(GeneratorPool& pool, std::string_view line) {
  const ParsedProblem problem = parse_problem(line);
  if (!problem.input) return format_invalid(problem.id, problem.error);
  GeneratorPool::Workspace& w = pool.get(problem.input->dofs());
  w.generator.set_cycle_time(problem.cycle_time);
  const otg::Result result = w.generator.calculate(*problem.input, w.trajectory);
  return format_result(problem.id, result, w.generator.error(), w.trajectory);
}

}  // namespace steady::otg_cli
