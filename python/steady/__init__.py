"""steady: safe switching of robot motion control, from Python.

steady.otg      the on-line trajectory generator (Generator, InputParameters, Trajectory)
steady.control  switched control (Supervisor, detectors, submodules, primitives, events)
steady.sim      the simulated six-joint arm (run a scenario, get its log as numpy arrays)

The C++ library does the work; see help(steady.otg) and the README's Python section.
"""

from . import control, otg
from ._steady import HAS_SIM

__version__ = "0.1.0"
__all__ = ["otg", "control", "sim", "HAS_SIM"]


def __getattr__(name):
    # steady.sim is imported on first use: it needs the MuJoCo layer in the build.
    if name == "sim":
        import importlib

        return importlib.import_module(".sim", __name__)
    raise AttributeError(f"module 'steady' has no attribute {name!r}")
