// Uses the installed steady::otg: a 3-DOF motion followed cycle by cycle until it finishes.
#include <cstdio>
#include <steady/otg/generator.hpp>

int main() {
  steady::otg::Generator<3> otg{0.001};  // cycle time [s]
  steady::otg::InputParameters<3> input;
  input.current_position = {0.0, 0.5, -1.0};
  input.target_position = {1.0, -0.5, 0.0};
  input.max_velocity = {1.0, 1.0, 1.0};
  input.max_acceleration = {2.0, 2.0, 2.0};
  input.max_jerk = {10.0, 10.0, 10.0};
  steady::otg::OutputParameters<3> output;

  steady::otg::Result result = steady::otg::Result::Working;
  int cycles = 0;
  while ((result = otg.update(input, output)) == steady::otg::Result::Working) {
    output.pass_to_input(input);
    ++cycles;
  }
  if (result != steady::otg::Result::Finished) {
    std::printf("consumer: %s: %s\n", steady::otg::to_string(result), otg.error().message);
    return 1;
  }
  std::printf("consumer: finished after %d cycles at p = (%.6f, %.6f, %.6f)\n", cycles + 1,
              output.new_position[0], output.new_position[1], output.new_position[2]);
  return 0;
}
