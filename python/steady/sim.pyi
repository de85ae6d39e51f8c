"""Type stubs of steady.sim (the simulated arm)."""

import os
from dataclasses import dataclass
from typing import Any, Dict, List, Mapping, Optional, Union

class ScenarioError(ValueError): ...

@dataclass
class Run:
    log: Dict[str, Any]
    columns: List[str]
    events: List[Dict[str, Any]]
    summary: Dict[str, Any]
    summary_text: str
    out: Optional[str] = ...
    figures: List[str] = ...

def plot_script() -> str: ...
def run(scenario: Union[str, os.PathLike[str], Mapping[str, Any]], *, supervisor: bool = ...,
        seed: Optional[int] = ..., out: Optional[Union[str, os.PathLike[str]]] = ...,
        figures: bool = ..., folder: Optional[Union[str, os.PathLike[str]]] = ...) -> Run: ...
