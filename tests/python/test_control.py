"""steady.control from Python: Python submodules and detectors inside the supervisor, the
built-in detectors and combinators, events as dicts, the error paths."""

import math

import numpy as np
import pytest

from steady import control, otg
from steady.control import (AmplitudeDetector, Backup, Channel, Detector, Primitive, Signals,
                            Source, Status, Submodule, SubmoduleStatus, Supervisor,
                            SupervisorConfig)

LIMITS = (0.5, 5.0, 200.0)  # v_max, a_max, j_max
DT = 0.001


class Ramp(Submodule):
    """Accelerates every owned DOF towards 0.3 (jerk-limited, one cycle at a time)."""

    def __init__(self):
        super().__init__("ramp")
        self.cycles = []
        self.configured_with = None

    def on_configure(self, setup):
        self.configured_with = (setup.dofs, setup.cycle_time, len(setup.limits))

    def on_update(self, context, owned, command):
        self.cycles.append((context.cycle, list(owned)))
        for k in owned:
            s = control.State(*command[k])
            n = control.step_toward_velocity(s, 0.3, self.limits(k), context.dt)
            command[k] = (n.p, n.v, n.a)
        return SubmoduleStatus.Working


def make_supervisor(dofs=1, **config):
    sup = Supervisor()
    cfg = SupervisorConfig(dofs=dofs, limits=[LIMITS] * dofs, **config)
    return sup, cfg


def run_until(sup, signals, predicate, limit=5000):
    for _ in range(limit):
        signals.time += DT
        status = sup.update(signals, DT)
        if predicate(status):
            return status
    raise AssertionError("condition never held")


def test_python_submodule_drives_and_a_detector_takes_over_in_the_same_cycle():
    sup, cfg = make_supervisor()
    ramp = Ramp()
    rid = sup.add_submodule(ramp)
    assert rid == control.FIRST_USER_SUBMODULE
    sup.add_detector(AmplitudeDetector(source=Source.CommandedVelocity, max=[0.1]))
    sup.configure(cfg)
    assert ramp.configured_with == (1, 0.001, 1)
    signals = Signals(dofs=1)
    assert sup.activate([control.State()], signals)
    assert sup.push_primitive(Primitive("go").assign(0, rid, 0.0))
    commands = []

    def step(status):
        commands.append(sup.command[0].copy())
        return status == Status.TookOver

    run_until(sup, signals, step)
    takeover = sup.cycle - 1  # the cycle index of the update that took over
    # The Python submodule drove the DOF up to the cycle before, not in the takeover cycle.
    assert ramp.cycles[-1][0] == takeover - 1 and ramp.cycles[-1][1] == [0]
    assert sup.sigma == [control.VELOCITY_OTG]
    assert sup.active_submodule_name(0) == "velocity_otg"
    assert sup.last_takeover.tolist() == [0]
    # The detector saw the last command above 0.1; the backup starts from it: continuous.
    c = np.array(commands)
    assert abs(c[-2, 1]) > 0.1
    assert np.all(np.abs(np.diff(c[:, 2])) <= LIMITS[2] * DT * (1 + 1e-9))
    events = sup.drain_events()
    kinds = [e["kind"] for e in events]
    assert "detection" in kinds and "takeover" in kinds
    detection = next(e for e in events if e["kind"] == "detection")
    take = next(e for e in events if e["kind"] == "takeover")
    assert detection["cycle"] == take["cycle"] == takeover
    assert detection["detector"] == "amplitude" and detection["dofs"] == [0]
    assert detection["threshold"] == 0.1 and detection["value"] > 0.1
    assert take["from"] == "ramp" and take["to"] == "velocity_otg"
    # The velocity OTG brings it to rest.
    run_until(sup, signals, lambda s: abs(sup.command[0, 1]) < 1e-12 and sup.command[0, 2] == 0)


class Lifecycle(Ramp):
    """A Ramp that records which DOFs it gains and loses."""

    def __init__(self):
        super().__init__()
        self.calls = []

    def on_activate(self, dofs, commanded, signals):
        self.calls.append(("activate", dofs.tolist()))

    def on_deactivate(self, dofs):
        self.calls.append(("deactivate", dofs.tolist()))


def test_on_deactivate_hears_of_the_dofs_a_takeover_takes():
    sup, cfg = make_supervisor(dofs=2)
    sub = Lifecycle()
    rid = sup.add_submodule(sub)
    sup.add_detector(FireAt(30))  # fires for DOF 1
    sup.configure(cfg)
    signals = Signals(dofs=2)
    sup.activate(np.zeros((2, 3)), signals)
    sup.push_primitive(Primitive().assign(0, rid).assign(1, rid))
    run_until(sup, signals, lambda s: s == Status.TookOver)
    assert sub.calls == [("activate", [0, 1]), ("deactivate", [1])]
    sup.activate(np.zeros((2, 3)), signals)  # DOF 0 returns to the velocity OTG
    assert sub.calls[-1] == ("deactivate", [0])


class FireAt(Detector):
    """A Python detector that fires for DOF 1 from a given cycle on."""

    def __init__(self, cycle):
        super().__init__("fire_at")
        self.cycle = cycle
        self.resets = 0

    def on_reset(self):
        self.resets += 1

    def on_evaluate(self, view, out):
        if view.cycle >= self.cycle:
            out.fire(1, float(view.cycle), float(self.cycle), 2)

    def reason_name(self, reason):  # not consulted by C++ (bound C++ names only)
        return "late"


def test_python_detector_takes_over_from_a_python_submodule():
    sup, cfg = make_supervisor(dofs=2, backup=Backup.Position, safe_position=[0.0, -0.1])
    ramp = Ramp()
    rid = sup.add_submodule(ramp)
    det = FireAt(40)
    did = sup.add_detector(det)
    sup.configure(cfg)
    signals = Signals(dofs=2)
    before = det.resets
    sup.activate(np.zeros((2, 3)), signals)
    assert det.resets == before + 1  # activation resets the detectors
    sup.push_primitive(Primitive().assign(0, rid).assign(1, rid))
    status = run_until(sup, signals, lambda s: s == Status.TookOver)
    assert status == Status.TookOver and sup.cycle - 1 == 40
    assert sup.sigma == [rid, control.POSITION_OTG]  # scope: the affected DOF only
    out = sup.detector_output(did)
    assert out.fired.tolist() == [1] and out.value[1] == 40.0 and out.reason[1] == 2
    assert ramp.cycles[-1] == (40, [0])  # in the takeover cycle it drove DOF 0 only
    # The position backup brings DOF 1 to its safe pose.
    run_until(sup, signals,
              lambda s: abs(sup.command[1, 0] + 0.1) < 1e-12 and abs(sup.command[1, 1]) < 1e-12)


class Broken(Submodule):
    def __init__(self):
        super().__init__("broken")

    def on_update(self, context, owned, command):
        raise RuntimeError("broken on purpose")


def test_a_python_exception_is_raised_from_update_and_the_dof_goes_to_the_backup():
    sup, cfg = make_supervisor()
    rid = sup.add_submodule(Broken())
    sup.configure(cfg)
    signals = Signals(dofs=1)
    sup.activate([control.State(0.1, 0.0, 0.0)], signals)
    sup.push_primitive(Primitive().assign(0, rid))
    with pytest.raises(RuntimeError, match="broken on purpose"):
        sup.update(signals, DT)
    assert sup.sigma == [control.VELOCITY_OTG]
    kinds = [e["kind"] for e in sup.drain_events()]
    assert "submodule_error" in kinds


def test_supervisor_error_statuses_and_configuration_errors():
    sup, cfg = make_supervisor()
    signals = Signals(dofs=1)
    assert sup.update(signals, DT) == Status.ErrorNotActive
    sup.configure(cfg)
    assert not sup.activate([control.State()] * 2, signals)  # wrong size
    assert sup.activate([control.State()], signals)
    assert sup.update(signals, 0.0) == Status.ErrorCycleTime
    assert sup.update(Signals(dofs=2), DT) == Status.ErrorSignals
    assert sup.update(signals, DT) == Status.Ok
    bad = Supervisor()
    with pytest.raises(ValueError, match="DOF 0"):
        bad.configure(SupervisorConfig(dofs=1, limits=[(0.5, -1.0, 200.0)]))
    det = AmplitudeDetector(max=[0.0])
    with pytest.raises(ValueError, match="DOF 0") as info:
        det.configure(control.Setup(1, 0.001, [control.MotionLimits(*LIMITS)]))
    assert "0" in str(info.value)
    with pytest.raises(TypeError, match="unknown field"):
        AmplitudeDetector(maximum=[1.0])
    with pytest.raises(ValueError, match="at most 8 children"):
        control.AnyOf(*[AmplitudeDetector(max=1.0) for _ in range(9)])


def test_every_builtin_detector_and_combinator_configures_and_evaluates():
    a = AmplitudeDetector(max=[0.05], source="commanded_velocity")
    f = control.FrequencyDetector(source=Source.CommandedAcceleration, window=64, cutoff=50.0,
                                  threshold=1e3)
    mal = control.MalfunctionDetector(channel=Channel.Force, stale_after=0.05)
    sat = control.SaturationDetector(effort_max=[100.0], fraction=0.9, cycles=3)
    rng = control.SensorRangeDetector(channel=Channel.Force, lo=[-50.0], hi=[50.0])
    rate = control.SwitchingRateDetector(window=0.1, max_rate=[1000.0])
    ws = control.WorkspaceDetector(lo=[-1.0], hi=[1.0], margin=0.01)
    pred = control.PredicateDetector(lambda view, k: (view.read(Source.Force, k) > 40.0,
                                                      view.read(Source.Force, k), 40.0))
    persistent = control.Persistent(control.AllOf(rng, pred), 3)
    combo = control.AnyOf(control.Hysteresis(a, 2, 2), control.NotOf(f, name="quiet"), name="c")
    sup, cfg = make_supervisor()
    for d in (mal, sat, rate, ws, persistent):
        sup.add_detector(d, takes_over=False)
    cid = sup.add_detector(combo)
    sup.configure(cfg)
    signals = Signals(dofs=1)
    sup.activate([control.State()], signals)
    # NotOf(f) fires while the frequency detector is quiet, so AnyOf does, in the first cycle:
    # the DOF (held by the velocity OTG after activation) is latched there, a takeover.
    signals.sample(Channel.Force, 0, 1.0)
    assert sup.update(signals, DT) == Status.TookOver
    assert sup.detector_output(cid).fired.tolist() == [0]
    first = sup.drain_events()
    assert [e["detector"] for e in first if e["kind"] == "detection"] == ["c"]
    # The force leaves the range and passes the predicate for 3 cycles: persistent reports.
    for _ in range(4):
        signals.time += DT
        signals.sample(Channel.Force, 0, 60.0)
        sup.update(signals, DT)
    events = sup.drain_events()
    assert any(e["kind"] == "detection" and e["detector"] == "persistent" for e in events)
    assert f.amplitude(0) >= 0.0
    assert control.FrequencyDetector.min_cutoff(64, 0.001) == pytest.approx(3 * 1000 / 64)
    assert mal.reason_name(2) == "stale"


def test_builtin_submodules_and_primitives():
    force = control.ForceControl(gain=[2e-3], damping=[12.0])
    assert force.config.gain[0] == 2e-3
    dist = control.DistanceControl(gain=[1.0], direction=[1.0])
    servo = control.VisualServo(features=1, gain=1.0)
    follow = control.TrajectoryFollower()
    sup, cfg = make_supervisor()
    ids = [sup.add_submodule(s) for s in (force, dist, servo, follow)]
    sup.configure(cfg)
    assert sup.submodule_count == 6 and sup.submodule(ids[3]) is follow
    assert sup.velocity_otg.name == "velocity_otg" and sup.position_otg.name == "position_otg"
    signals = Signals(dofs=1)
    sup.activate([control.State()], signals)
    p = Primitive("move").assign(0, ids[3], control.Setpoint(0.2))
    p.when_finished = True
    assert p.task(0)[0] == ids[3] and p.task(0)[1].value == 0.2
    sup.push_primitive(p)
    run_until(sup, signals, lambda s: not sup.primitive_running)
    assert sup.command[0, 0] == pytest.approx(0.2, abs=1e-12)
    assert follow.last_result in (otg.Result.Working, otg.Result.Finished)
    kinds = [e["kind"] for e in sup.drain_events()]
    assert kinds.count("primitive_started") == 1 and "primitive_done" in kinds
    # A predicate stop condition.
    q = Primitive("back").assign(0, ids[3], -0.2)
    q.predicate = lambda view: view.command[0, 0] < 0.0
    sup.push_primitive(q)
    run_until(sup, signals, lambda s: not sup.primitive_running)
    assert -0.2 < sup.command[0, 0] < 0.0


def test_motion_limits_asymmetric_and_workspace():
    lim = control.MotionLimits(1.0, 2.0, 10.0)
    assert lim.v_min is None and lim.a_min is None
    assert lim.v_lower() == -1.0 and lim.a_lower() == -2.0
    assert lim.p_min == -math.inf and lim.p_max == math.inf and lim.valid()
    lim = control.MotionLimits(1.0, 2.0, 10.0, v_min=-0.5, a_min=-1.0, p_min=-0.2, p_max=0.3)
    assert (lim.v_lower(), lim.a_lower(), lim.p_min, lim.p_max) == (-0.5, -1.0, -0.2, 0.3)
    assert "v_min=-0.5" in repr(lim) and "p_max=0.3" in repr(lim)
    lim.p_max = -0.3
    assert not lim.valid()
    # Forward the stop decelerates with a_min: v 1, |a_min| 1, j 10: 1/2 + 1/20; back with a_max.
    lim = control.MotionLimits(1.0, 2.0, 10.0, a_min=-1.0)
    assert control.stopping_distance(1.0, 0.0, lim) == pytest.approx(0.55, rel=1e-12)
    assert control.stopping_distance(-1.0, 0.0, lim) == pytest.approx(-0.35, rel=1e-12)


def test_the_velocity_backup_stops_inside_the_workspace():
    # DOF 0 (v 0.5, a 5, j 200) stops after v^2/2a + v a/2j = 0.03125; time-synchronized with
    # DOF 1 (v 1, a 0.5: 2 s) it is stretched and, without a bound, drifts 0.5 far.
    highest = {}
    for p_max in (math.inf, 0.05):
        limits = [control.MotionLimits(0.5, 5.0, 200.0, p_max=p_max),
                  control.MotionLimits(1.0, 0.5, 200.0)]
        sup, cfg = Supervisor(), SupervisorConfig(dofs=2, limits=limits,
                                                  velocity_synchronization="time")
        sup.configure(cfg)
        signals = Signals(dofs=2)
        sup.activate(np.array([[0.0, 0.5, 0.0], [0.0, 1.0, 0.0]]), signals)
        top = -math.inf
        for _ in range(2500):
            sup.update(signals, DT)
            top = max(top, sup.command[0, 0])
        assert abs(sup.command[0, 1]) < 1e-12 and abs(sup.command[1, 1]) < 1e-12
        assert not [e for e in sup.drain_events() if e["kind"] == "submodule_error"]
        highest[p_max] = top
    assert highest[math.inf] > 0.4
    assert highest[0.05] == pytest.approx(0.03125, abs=1e-6) and highest[0.05] <= 0.05


def test_tracking_primitives_and_dofset():
    lim = control.MotionLimits(1.0, 2.0, 10.0)
    s = control.step_toward_acceleration(control.State(), 2.0, lim, 0.01)
    assert s.a == pytest.approx(0.1) and s.v == pytest.approx(0.0005)
    assert control.stopping_distance(0.0, 0.0, 2.0, 10.0) == 0.0
    d = control.stopping_distance(1.0, 0.0, 2.0, 10.0)
    # v = 1, a_max = 2, j_max = 10: ramp a to -2 (0.2 s), hold, ramp back: d = v^2/(2 a) +
    # v a/(2 j) = 0.25 + 0.1.
    assert d == pytest.approx(0.35, rel=1e-12)
    ds = control.DofSet([0, 3])
    assert 3 in ds and len(ds) == 2 and list(ds | control.DofSet([1])) == [0, 1, 3]
    assert ds == [0, 3] and ds.bits == 0b1001
