"""The OTG in a 1 kHz control loop: a 2-DOF move from a moving state, one update() per cycle.
(The README's Python loop, run in CI.)"""
from steady import otg

inp = otg.InputParameters(
    current_position=[0.0, 1.0], current_velocity=[0.5, -0.2],
    target_position=[1.0, -1.0], target_velocity=[0.0, 0.3],
    max_velocity=[1.0, 2.0], max_acceleration=[2.0, 2.0], max_jerk=[10.0, 8.0])
gen, out = otg.Generator(2, cycle_time=0.001), otg.OutputParameters(2)  # [s]
while (result := gen.update(inp, out)) == otg.Result.Working:
    # ... send out.new_position, new_velocity, new_acceleration to the drives ...
    out.pass_to_input(inp)
print(f"{result.to_string()} after {out.time:.4f} s: p = {out.new_position}")
assert result == otg.Result.Finished
