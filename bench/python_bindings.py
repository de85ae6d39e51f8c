"""Speed of the Python bindings (timeit; Debian has no pytest-benchmark).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bindings.py

Times are this thread's CPU time (time.thread_time, CLOCK_THREAD_CPUTIME_ID in C++), the
fastest of interleaved repeats, so that other work on a shared machine counts less.

1. The overhead of one 6-DOF calculate from Python over the same call in C++:
   Generator.calculate(input, out=trajectory) (no allocation) and otg.calculate(input) (a new
   generator and trajectory) minus the C++ loop's time per call on the same input
   (steady.otg._cpp_calculate_ns); and the binding's own cost, a call with calculate's
   arguments that does nothing (steady.otg._noop_calculate). Goal: under 1 us.
2. Sampling a million times in one vectorized call, Trajectory.at_time(times): ns per time
   (all 6 DOFs) and per DOF sample, for sorted and shuffled times, and for one DOF.
   Goal: under 20 ns a sample.
"""
import random
import time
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


def cpu_ns(stmt, number):
    return timeit.timeit(stmt, number=number, timer=time.thread_time) / number * 1e9


def main(repeats=21, n=5000):
    inp = six_dof_input()
    gen = otg.Generator(6, 0.001)
    traj = gen.calculate(inp)
    best = {"cpp": [], "reuse": [], "new": [], "noop": []}
    for _ in range(repeats):  # interleaved: each repeat sees the same conditions
        best["cpp"].append(otg._cpp_calculate_ns(inp, n))
        best["reuse"].append(cpu_ns(lambda: gen.calculate(inp, out=traj), n))
        best["new"].append(cpu_ns(lambda: otg.calculate(inp, 0.001), n))
        best["noop"].append(cpu_ns(lambda: otg._noop_calculate(gen, inp, traj), n * 10))
    cpp, reuse, new, noop = (min(best[k]) for k in ("cpp", "reuse", "new", "noop"))
    print("6-DOF calculate, CPU time, fastest of %d interleaved repeats of %d calls:" %
          (repeats, n))
    print("  C++ loop                         %8.1f ns" % cpp)
    print("  Generator.calculate(inp, out=t)  %8.1f ns   overhead %6.1f ns" % (reuse, reuse - cpp))
    print("  otg.calculate(inp)               %8.1f ns   overhead %6.1f ns" % (new, new - cpp))
    print("  the binding alone (no-op call with calculate's arguments) %6.1f ns" % noop)

    times = np.linspace(0.0, traj.duration, 1_000_000)
    shuffled = np.random.default_rng(1).permutation(times)
    for label, ts in (("sorted", times), ("shuffled", shuffled)):
        per_call = min(cpu_ns(lambda: traj.at_time(ts), 1) for _ in range(9))
        print("at_time, 10^6 %-8s times, 6 DOFs: %6.1f ns a time, %5.2f ns a DOF sample" %
              (label, per_call / ts.size, per_call / ts.size / 6))
    per_call = min(cpu_ns(lambda: traj.at_time(times, dof=0), 1) for _ in range(9))
    print("at_time, 10^6 sorted   times, 1 DOF:  %6.1f ns a sample" % (per_call / times.size))


if __name__ == "__main__":
    main()
