"""Switched control: a Supervisor switches each DOF between submodules and hands DOFs to an
OTG backup in the same cycle when a detector fires, with a continuous command.

Built in: the detectors AmplitudeDetector, FrequencyDetector, MalfunctionDetector,
SaturationDetector, SensorRangeDetector, SwitchingRateDetector, WorkspaceDetector,
PredicateDetector; the combinators AnyOf, AllOf, NotOf, Persistent, Hysteresis; the
submodules ForceControl, DistanceControl, VisualServo, VelocityOtg, PositionOtg,
TrajectoryFollower. Subclass Submodule or Detector in Python to prototype your own (they run
inside Supervisor.update with the GIL held: not real-time). Events come as dicts from
Supervisor.drain_events().
"""

from ._steady.control import *  # noqa: F401,F403

__all__ = [
    "Supervisor", "SupervisorConfig", "Status", "Backup", "TakeoverScope", "Signals", "Reading",
    "Channel", "Source", "CycleView", "DofSet", "MotionLimits", "Setpoint", "Setup",
    "SubmoduleContext", "SubmoduleStatus", "Submodule", "OtgSubmodule", "VelocityOtg",
    "PositionOtg", "TrajectoryFollower", "ForceControl", "DistanceControl", "VisualServo",
    "Detector", "DetectorOutput", "AmplitudeDetector", "FrequencyDetector",
    "MalfunctionDetector", "SaturationDetector", "SensorRangeDetector",
    "SwitchingRateDetector", "WorkspaceDetector", "PredicateDetector", "AnyOf", "AllOf",
    "NotOf", "Persistent", "Hysteresis", "Primitive", "EventKind", "State", "Synchronization",
    "step_toward_acceleration", "step_toward_velocity", "stopping_distance", "MAX_DOFS",
    "MAX_SUBMODULES", "MAX_DETECTORS", "MAX_CHILDREN", "VELOCITY_OTG", "POSITION_OTG",
    "FIRST_USER_SUBMODULE", "NO_SUBMODULE",
]
