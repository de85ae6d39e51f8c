"""The on-line trajectory generator: time-optimal jerk-limited motion of several DOFs.

Per cycle, Generator.update(input, output) returns a Result and never raises for bad input
(Generator.error has the details), as in C++. Offline, calculate(input, cycle_time) or
Generator.calculate(input) returns a Trajectory or raises InputError, a ValueError naming
the DOF and the value. Trajectory.at_time samples one time or a numpy array of times in one
call.

    from steady import otg
    inp = otg.InputParameters(current_position=[0.0, 1.0], target_position=[1.0, -1.0],
                              max_velocity=[1.0, 2.0], max_acceleration=[2.0, 2.0],
                              max_jerk=[10.0, 8.0])
    traj = otg.calculate(inp, 0.001)  # the cycle time [s]: Discrete durations are its multiples
    p, v, a = traj.at_time(numpy.linspace(0.0, traj.duration, 1000))   # shape (1000, 2)
"""

from ._steady.otg import *  # noqa: F401,F403
from ._steady.otg import _cpp_calculate_ns, _noop_calculate  # noqa: F401  (bench/)

__all__ = [
    "Generator", "InputParameters", "OutputParameters", "Trajectory", "Profile", "State",
    "PositionExtrema", "ErrorInfo", "Result", "Interface", "Synchronization",
    "DurationDiscretization", "InputError",
    "calculate", "integrate", "is_error", "to_string", "MAX_DURATION",
]
