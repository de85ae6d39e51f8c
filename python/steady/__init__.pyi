from . import control as control, otg as otg, sim as sim

HAS_SIM: bool
__version__: str
