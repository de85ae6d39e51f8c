// The OTG in a 1 kHz control loop: a 2-DOF move from a moving state, one update() per cycle.
#include <cstdio>
#include <steady/otg/otg.hpp>

int main() {
  using namespace steady::otg;
  Generator<2> otg{0.001};  // the cycle time [s]; fixed capacity: no allocation in update()
  InputParameters<2> input;
  input.current_position = {0.0, 1.0};
  input.current_velocity = {0.5, -0.2};
  input.target_position = {1.0, -1.0};
  input.target_velocity = {0.0, 0.3};
  input.max_velocity = {1.0, 2.0};
  input.max_acceleration = {2.0, 2.0};
  input.max_jerk = {10.0, 8.0};
  OutputParameters<2> output;
  Result result;
  while ((result = otg.update(input, output)) == Result::Working) {
    // ... send output.new_position, new_velocity, new_acceleration to the drives ...
    output.pass_to_input(input);
  }
  std::printf("%s after %.4f s: p = (%.6f, %.6f)\n", to_string(result), output.time,
              output.new_position[0], output.new_position[1]);
  return result == Result::Finished ? 0 : 1;
}
