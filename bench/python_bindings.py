"""Speed of the Python bindings (timeit; Debian has no pytest-benchmark).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bindings.py

1. The overhead of one 6-DOF calculate called from Python over the same call in C++: the
   fastest of 15 repeats of Generator.calculate(input, out=trajectory) (no allocation) and of
   steady.otg.calculate(input) (a new generator and trajectory), minus the C++ loop's time per
   call on the same input (steady.otg._cpp_calculate_ns). Goal: under 1 us.
2. Sampling a million times in one vectorized call, Trajectory.at_time(times): ns per time
   (all 6 DOFs) and per DOF sample, for sorted and for shuffled times. Goal: under 20 ns a
   sample.
"""
import random
import timeit

import numpy as np

from steady import otg


def six_dof_input(seed=3):
    rng = random.Random(seed)
    n = 6
    return otg.InputParameters(
        current_position=[rng.uniform(-1, 1) for _ in range(n)],
        current_velocity=[rng.uniform(-0.5, 0.5) for _ in range(n)],
        current_acceleration=[rng.uniform(-0.5, 0.5) for _ in range(n)],
        target_position=[rng.uniform(-1, 1) for _ in range(n)],
        target_velocity=[rng.uniform(-0.2, 0.2) for _ in range(n)],
        max_velocity=[rng.uniform(1, 2) for _ in range(n)],
        max_acceleration=[rng.uniform(1, 3) for _ in range(n)],
        max_jerk=[rng.uniform(5, 20) for _ in range(n)])


def best_ns(stmt, number, repeat=15):
    # The fastest repeat: the least disturbed by other work on a shared machine.
    return min(timeit.repeat(stmt, number=number, repeat=repeat)) / number * 1e9


def main():
    inp = six_dof_input()
    gen = otg.Generator(6)
    traj = gen.calculate(inp)
    n = 20000
    cpp = min(otg._cpp_calculate_ns(inp, n) for _ in range(15))
    py_reuse = best_ns(lambda: gen.calculate(inp, out=traj), n)
    py_new = best_ns(lambda: otg.calculate(inp), n)
    print("6-DOF calculate (fastest of 15 repeats of %d calls):" % n)
    print("  C++ loop                         %8.1f ns" % cpp)
    print("  Generator.calculate(inp, out=t)  %8.1f ns   overhead %6.1f ns" %
          (py_reuse, py_reuse - cpp))
    print("  otg.calculate(inp)               %8.1f ns   overhead %6.1f ns" %
          (py_new, py_new - cpp))

    times = np.linspace(0.0, traj.duration, 1_000_000)
    shuffled = np.random.default_rng(1).permutation(times)
    for label, ts in (("sorted", times), ("shuffled", shuffled)):
        per_call = best_ns(lambda: traj.at_time(ts), 1, repeat=9)
        print("at_time, 10^6 %-8s times, 6 DOFs: %6.1f ns a time, %5.2f ns a DOF sample" %
              (label, per_call / ts.size, per_call / ts.size / 6))
    per_call = best_ns(lambda: traj.at_time(times, dof=0), 1, repeat=9)
    print("at_time, 10^6 sorted   times, 1 DOF:  %6.1f ns a sample" % (per_call / times.size))


if __name__ == "__main__":
    main()
