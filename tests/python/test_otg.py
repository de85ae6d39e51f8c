"""steady.otg from Python: the oracle subset against the CLI, sampling, every error path."""

import gzip
import glob
import json
import math
import os
import random
import subprocess

import numpy as np
import pytest

from steady import otg

# The batch JSON uses the C++ field names; these keys are not fields.
NOT_FIELDS = {"id", "expected_duration", "expected_result", "reference_failed", "category",
              "note", "comment"}


def input_from_problem(problem):
    """A batch-contract problem as InputParameters: every key is a field of the same name
    (strings "inf"/"-inf" in limit arrays read as floats; interface and synchronization as
    names), except "cycle_time", the generator's. max_velocity is optional for the velocity
    interface, as in the CLI."""
    fields = {}
    for key, value in problem.items():
        if key in NOT_FIELDS or key == "cycle_time" or key.startswith("expected"):
            continue
        if isinstance(value, list) and value and isinstance(value[0], (int, float, str)) \
                and key not in ("interface", "synchronization", "enabled"):
            value = [float(x) for x in value]
        fields[key] = value
    if "max_velocity" not in fields:
        fields["max_velocity"] = [math.inf] * len(fields["current_position"])
    if isinstance(fields.get("synchronization"), list):
        fields["per_dof_synchronization"] = fields.pop("synchronization")
    return otg.InputParameters(**fields)


def oracle_files(source_dir):
    return sorted(glob.glob(os.path.join(source_dir, "tests", "data", "oracle-subset",
                                         "*.jsonl.gz")))


def compare_with_cli(steady_otg, lines, path, strict):
    """Each problem through steady.otg and through `steady-otg batch`: the same result and
    the same duration, bit for bit. Returns how many durations were compared."""
    cli = subprocess.run([steady_otg, "batch"], input="".join(lines), capture_output=True,
                         text=True, check=True).stdout.splitlines()
    assert len(cli) == len(lines), path
    gen = None
    compared = 0
    for line, answer in zip(lines, cli):
        problem = json.loads(line)
        expected = json.loads(answer)
        if not strict and expected["result"] == "invalid_input":
            continue  # a field this build's CLI does not read yet
        inp = input_from_problem(problem)
        if gen is None or gen.dofs != inp.dofs:
            gen = otg.Generator(inp.dofs, 0.001)
        gen.cycle_time = problem.get("cycle_time", 0.001)  # the contract's default
        traj = None
        try:
            traj = gen.calculate(inp)
            result = "ok"
        except otg.InputError as e:
            result = e.result.to_string()
        assert result == expected["result"], (path, problem.get("id"), gen.error.message)
        if result == "ok":
            # 17 significant digits read back to the same double: equal bit for bit.
            assert traj.duration == float(expected["duration"]), (path, problem.get("id"))
            compared += 1
    return compared


def test_oracle_subset_durations_equal_the_cli_bit_for_bit(source_dir, steady_otg):
    files = oracle_files(source_dir)
    assert files, "tests/data/oracle-subset is empty"
    compared = 0
    for path in files:
        with gzip.open(path, "rt") as f:
            compared += compare_with_cli(steady_otg, [x for x in f if x.strip()], path, True)
    assert compared > 1000


def test_oracle_files_of_the_newer_kinds_equal_the_cli(source_dir, steady_otg):
    """The first 300 problems of each file of ../shared/oracle without a copy in the subset
    (the generator's newer options: their fields are bound as the CLI reads them)."""
    shared = os.environ.get("STEADY_SHARED_DIR") or os.path.join(source_dir, "..", "shared")
    subset = {os.path.basename(f) for f in oracle_files(source_dir)}
    files = [f for f in sorted(glob.glob(os.path.join(shared, "oracle", "*.jsonl.gz")))
             if os.path.basename(f) not in subset]
    if not files:
        pytest.skip("no ../shared/oracle beside the repository")
    for path in files:
        with gzip.open(path, "rt") as f:
            lines = [x for _, x in zip(range(300), f)]
        fields = set().union(*(json.loads(x).keys() for x in lines)) - NOT_FIELDS
        fields = {k for k in fields if not k.startswith("expected")} - {"synchronization"}
        if not all(hasattr(otg.InputParameters, k) for k in fields):
            continue  # a feature not in this build (its fields are not bound)
        compare_with_cli(steady_otg, lines, path, False)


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


def test_vectorized_sampling_equals_scalar_sampling():
    traj = otg.calculate(six_dof_input(), 0.001)
    rng = np.random.default_rng(5)
    # Sorted times (the cursor path), shuffled times (restarts), beyond the end, and t = 0.
    times = np.concatenate([np.linspace(0.0, traj.duration * 1.2, 997),
                            rng.uniform(0.0, traj.duration, 200), [0.0, traj.duration]])
    for ts in (times, rng.permutation(times)):
        p, v, a = traj.at_time(ts)
        assert p.shape == (ts.size, 6)
        for i, t in enumerate(ts):
            ps, vs, as_ = traj.at_time(float(t))
            assert np.array_equal(p[i], ps) and np.array_equal(v[i], vs)
            assert np.array_equal(a[i], as_)
            for k in (0, 5):
                s = traj.profile(k).at(float(t))
                assert (s.p, s.v, s.a) == (p[i, k], v[i, k], a[i, k])
    # Any shape; one DOF.
    grid = times[:990].reshape(9, 110)
    p2, _, _ = traj.at_time(grid)
    assert p2.shape == (9, 110, 6)
    assert np.array_equal(p2.reshape(-1, 6), traj.at_time(times[:990])[0])
    p3, v3, a3 = traj.at_time(times, dof=2)
    assert p3.shape == times.shape
    assert np.array_equal(p3, traj.at_time(times)[0][:, 2])
    assert traj.at_time(0.25, dof=2) == tuple(float(x[2]) for x in traj.at_time(0.25))


def test_trajectory_reaches_the_target_and_reports_extrema_and_durations():
    inp = six_dof_input()
    traj = otg.calculate(inp, 0.001)
    p, v, a = traj.at_time(traj.duration)
    assert np.allclose(p, inp.target_position, atol=1e-9)
    assert np.allclose(v, inp.target_velocity, atol=1e-9)
    ts = np.linspace(0.0, traj.duration, 20001)
    ps = traj.at_time(ts)[0]
    for k, e in enumerate(traj.position_extrema()):
        assert e.p_min <= ps[:, k].min() + 1e-12 and e.p_max >= ps[:, k].max() - 1e-12
        assert traj.at_time(e.t_max, dof=k)[0] == pytest.approx(e.p_max, abs=1e-12)
    for k in range(6):
        intervals = traj.feasible_durations(k)
        assert intervals[0][0] == pytest.approx(traj.minimum_duration(k), rel=1e-12)
        assert intervals[-1][1] == math.inf
        assert traj.minimum_duration(k) <= traj.duration * (1 + 1e-12)
        prof = traj.profile(k)
        assert sum(d for d, _ in prof.segments) == pytest.approx(prof.duration, rel=1e-15)
    # The synchronized duration is the largest minimum duration.
    assert max(traj.minimum_duration(k) for k in range(6)) == pytest.approx(traj.duration,
                                                                              rel=1e-12)


def test_control_loop_finishes_at_the_target():
    # The README's loop.
    inp = otg.InputParameters(current_position=[0.0, 1.0], current_velocity=[0.5, -0.2],
                              target_position=[1.0, -1.0], target_velocity=[0.0, 0.3],
                              max_velocity=[1.0, 2.0], max_acceleration=[2.0, 2.0],
                              max_jerk=[10.0, 8.0])
    gen, out = otg.Generator(2, cycle_time=0.001), otg.OutputParameters(2)
    cycles = 0
    while (result := gen.update(inp, out)) == otg.Result.Working:
        assert cycles > 0 or out.new_calculation
        out.pass_to_input(inp)
        cycles += 1
    assert result == otg.Result.Finished
    assert out.time >= out.duration > 0
    assert cycles == math.ceil(out.duration / 0.001 - 1e-9) - 1
    # The last cycle samples the end: the target exactly up to the integration's rounding.
    assert np.allclose(out.new_position, [1.0, -1.0 + 0.3 * (out.time - out.duration)],
                       atol=1e-9)


def test_input_fields_are_keywords_and_properties():
    inp = otg.InputParameters(3)
    assert inp.dofs == 3 and list(inp.current_position) == [0.0, 0.0, 0.0]
    inp.target_position = np.array([1.0, 2.0, 3.0])
    assert inp.target_position.tolist() == [1.0, 2.0, 3.0]
    with pytest.raises(ValueError):
        inp.target_position[0] = 5.0  # read-only copies: assign the field
    inp.interface = "velocity"
    assert inp.interface == [otg.Interface.Velocity] * 3
    inp.interface = [otg.Interface.Position, "velocity", otg.Interface.Position]
    assert inp.interface[1] == otg.Interface.Velocity
    inp.enabled = [True, False, True]
    assert inp.enabled == [True, False, True]
    inp.min_velocity = [-1.0, -1.0, -1.0]
    assert inp.min_velocity.tolist() == [-1.0] * 3
    inp.min_velocity = None
    assert inp.min_velocity is None
    inp.synchronization = "none"
    assert inp.synchronization == otg.Synchronization.None_
    copy = inp.copy()
    assert copy == inp
    copy.minimum_duration = 2.0
    assert copy != inp
    with pytest.raises(TypeError, match="unknown field 'max_jerks'"):
        otg.InputParameters(2, max_jerks=[1.0, 1.0])
    with pytest.raises(ValueError, match="unknown name"):
        inp.synchronization = "sometimes"
    with pytest.raises(ValueError, match="1-D"):
        inp.max_jerk = [[1.0, 2.0]]
    with pytest.raises(TypeError):
        otg.InputParameters()


def valid_one_dof(**change):
    fields = dict(current_position=[0.0], target_position=[1.0], max_velocity=[1.0],
                  max_acceleration=[1.0], max_jerk=[1.0])
    fields.update(change)
    return otg.InputParameters(**fields)


# (input change, expected Result, the DOF the error names, the value it names). Every error
# code but ErrorNumerical (a solver defect, not reachable on purpose); ErrorCapacity and
# ErrorInvalidCycleTime below.
ERROR_CASES = [
    (dict(current_position=[math.nan]), otg.Result.ErrorNonFinite, 0, None),
    (dict(target_velocity=[math.inf]), otg.Result.ErrorNonFinite, 0, math.inf),
    (dict(max_acceleration=[-2.0]), otg.Result.ErrorNegativeLimit, 0, -2.0),
    # j_max = 0 leaves one motion, the position staying at 0: the error names the target's 1.
    (dict(max_jerk=[0.0]), otg.Result.ErrorZeroLimit, 0, 1.0),
    (dict(target_velocity=[3.0]), otg.Result.ErrorTargetOutsideLimits, 0, 3.0),
    # Arriving at v = v_max = 1 with a = -0.5 needs v = 1 + 0.5^2 / (2 * 1) = 1.125 before.
    (dict(target_velocity=[1.0], target_acceleration=[-0.5]), otg.Result.ErrorTargetUnreachable,
     0, -0.5),
    (dict(max_jerk=[1.0, 1.0]), otg.Result.ErrorSizeMismatch, -1, None),
    (dict(max_jerk=[1e13]), otg.Result.ErrorOutOfRange, 0, 1e13),
    (dict(target_position=[1e9], max_velocity=[1e-6], max_acceleration=[1e-6],
          max_jerk=[1e-6]), otg.Result.ErrorDurationTooLong, -1, None),
]


@pytest.mark.parametrize("change, code, dof, value", ERROR_CASES)
def test_every_error_raises_in_calculate_and_is_returned_by_update(change, code, dof, value):
    inp = valid_one_dof(**change)
    with pytest.raises(otg.InputError) as info:
        otg.calculate(inp, 0.001)
    e = info.value
    assert isinstance(e, ValueError)
    assert e.result == code and e.result.is_error
    if dof >= 0:
        assert e.dof == dof and ("DOF %d" % dof) in str(e)
    if value is not None:
        assert e.value == value
    gen = otg.Generator(1, 0.001)
    with pytest.raises(otg.InputError):
        gen.calculate(inp)
    # The per-cycle call returns the code as C++ does, and keeps its output.
    out = otg.OutputParameters(1)
    assert gen.update(inp, out) == code
    assert gen.error.code == code and gen.error.message == str(e)
    assert out.new_position.tolist() == [0.0]
    traj = otg.calculate(valid_one_dof(), 0.001)
    assert gen.calculate_result(inp, traj) == code


def test_capacity_and_cycle_time_errors_are_returned():
    gen, out = otg.Generator(1, 0.001), otg.OutputParameters(1)
    two = otg.InputParameters(current_position=[0.0, 0.0], target_position=[1.0, 1.0],
                              max_velocity=[1.0] * 2, max_acceleration=[1.0] * 2,
                              max_jerk=[1.0] * 2)
    assert gen.update(two, out) == otg.Result.ErrorCapacity
    with pytest.raises(otg.InputError) as info:
        gen.calculate(two)
    assert info.value.result == otg.Result.ErrorCapacity
    gen.cycle_time = 0.0
    assert gen.update(valid_one_dof(), out) == otg.Result.ErrorInvalidCycleTime
    assert gen.error.value == 0.0
    gen.cycle_time = 0.001
    with pytest.raises(ValueError, match="DOFs"):
        otg.Generator(2, 0.001).calculate(two, out=otg.calculate(valid_one_dof(), 0.001))


def test_result_names_match_the_cli():
    assert otg.Result.ErrorZeroLimit.to_string() == "error_zero_limit"
    assert otg.to_string(otg.Result.Finished) == "finished"
    assert not otg.is_error(otg.Result.Working) and otg.is_error(otg.Result.ErrorNumerical)
    assert int(otg.Result.ErrorNonFinite) == -100


def test_calculate_into_a_given_trajectory():
    inp = six_dof_input()
    gen = otg.Generator(6, 0.001)
    traj = gen.calculate(inp)
    again = otg.calculate(six_dof_input(seed=4), 0.001)
    assert gen.calculate(inp, out=again) is None
    assert again.duration == traj.duration


def test_help_is_readable():
    for obj in (otg, otg.Generator, otg.InputParameters, otg.Trajectory, otg.Result,
                otg.calculate, otg.Trajectory.at_time):
        assert obj.__doc__ and len(obj.__doc__.strip()) > 20, obj
    assert otg.Generator.__module__ == "steady.otg"


# The generator features of issue 14 (bound when the C++ input has them).
def needs(field):
    return pytest.mark.skipif(not hasattr(otg.InputParameters, field),
                              reason=f"the C++ input has no {field} (yet)")


@needs("minimum_duration")
def test_minimum_duration_lengthens_the_trajectory():
    inp = valid_one_dof()
    assert inp.minimum_duration is None
    free = otg.calculate(inp, 0.001).duration
    inp.minimum_duration = free + 1.5
    assert otg.calculate(inp, 0.001).duration == pytest.approx(free + 1.5, rel=1e-12)
    inp.minimum_duration = None
    assert otg.calculate(inp, 0.001).duration == free


@needs("duration_discretization")
def test_discrete_durations_are_whole_cycles():
    inp = valid_one_dof(duration_discretization="discrete")
    assert inp.duration_discretization == otg.DurationDiscretization.Discrete
    cycles = otg.calculate(inp, 0.01).duration / 0.01
    assert cycles == pytest.approx(round(cycles), abs=1e-9)


@needs("per_dof_synchronization")
def test_per_dof_synchronization_takes_a_list_of_names():
    inp = six_dof_input()
    inp.per_dof_synchronization = ["time"] * 3 + ["none"] * 3
    assert inp.per_dof_synchronization[3] == otg.Synchronization.None_
    traj = otg.calculate(inp, 0.001)
    assert traj.duration > 0
    inp.per_dof_synchronization = None
    assert inp.per_dof_synchronization is None


@needs("max_position")
def test_position_limits_are_per_dof_and_optional():
    inp = valid_one_dof(min_position=[-0.5], max_position=[2.0])
    traj = otg.calculate(inp, 0.001)
    e = traj.position_extrema(0)
    assert e.p_min >= -0.5 and e.p_max <= 2.0
    inp.max_position = [0.5]  # the target is outside: an error naming DOF 0
    with pytest.raises(otg.InputError) as info:
        otg.calculate(inp, 0.001)
    assert info.value.dof == 0


def test_trajectory_queries():
    inp = six_dof_input()
    traj = otg.calculate(inp, 0.001)
    for k in range(6):
        prof = traj.profile(k)
        # Halfway into the first segment: its index and its jerk.
        d0, j0 = prof.segments[0]
        assert traj.segment_index(k, d0 / 2) == 0 and traj.jerk_at(k, d0 / 2) == j0
        assert traj.segment_index(k, traj.duration * 2) == len(prof)
        target = inp.target_position[k]
        t = traj.first_time_at_position(k, target)
        assert t is not None and t <= traj.duration * (1 + 1e-12)
        assert traj.at_time(t, dof=k)[0] == pytest.approx(target, abs=1e-9)
        e = traj.position_extrema(k)
        assert traj.first_time_at_position(k, e.p_max + 1.0) is None


def test_unbounded_jerk_is_a_second_order_profile_with_steps():
    inp = valid_one_dof(max_jerk=[math.inf])
    traj = otg.calculate(inp, 0.001)
    # Rest to rest over 1 with v_max = a_max = 1, jerk unbounded: accelerate 1 s to v = 1
    # (0.5 travelled), decelerate 1 s (0.5): 2 s.
    assert traj.duration == pytest.approx(2.0, rel=1e-12)
    steps = traj.profile(0).steps
    assert steps and steps[0][0] == 0 and steps[0][1] == pytest.approx(1.0)
    p, v, a = traj.at_time(np.array([0.5, 1.5]), dof=0)
    assert a.tolist() == pytest.approx([1.0, -1.0])
