"""The simulated six-joint arm (MuJoCo): run a scenario, get its log and events.

    from steady import sim
    run = sim.run("scenarios/paper-velocity-stop.yaml")
    run.log["time"], run.log["cmd_v_x"]          # numpy arrays, one per log.csv column
    run.events[0]["kind"]                         # events as dicts
    sim.run(scenario_dict, out="out/run", figures=True).figures   # the PNG/SVG files

The simulation runs without the GIL (other Python threads go on meanwhile).
"""

from __future__ import annotations

import glob
import json
import os
import subprocess
import sys
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Union

from . import _steady

if not _steady.HAS_SIM:
    raise ImportError("steady was built without the MuJoCo layer (STEADY_BUILD_SIM=OFF)")

_sim = _steady.sim
ScenarioError = _sim.ScenarioError

__all__ = ["run", "Run", "ScenarioError", "plot_script"]


@dataclass
class Run:
    """The outcome of one run.

    log: {column: numpy array}, the columns of log.csv (sigma_* as str arrays, the rest
    float64); columns: their order; events: list of dicts (time, cycle, kind, detector,
    dofs, value, threshold, reason, from, to); summary: dict (run.json's fields and the
    other measurements); summary_text: steady-sim's one-screen summary; out: the folder
    written (or None); figures: the figure files drawn (empty unless asked).
    """

    log: Dict[str, Any]
    columns: List[str]
    events: List[Dict[str, Any]]
    summary: Dict[str, Any]
    summary_text: str
    out: Optional[str] = None
    figures: List[str] = field(default_factory=list)


def plot_script() -> str:
    """The path of plot_sim.py (STEADY_SIM_PLOT_SCRIPT, the package's copy, the source tree's)."""
    env = os.environ.get("STEADY_SIM_PLOT_SCRIPT")
    if env:
        return env
    here = os.path.join(os.path.dirname(__file__), "plot_sim.py")
    if os.path.exists(here):
        return here
    return getattr(_sim, "_PLOT_SCRIPT_SOURCE", here)


def run(scenario: Union[str, os.PathLike, Mapping[str, Any]], *, supervisor: bool = True,
        seed: Optional[int] = None, out: Optional[Union[str, os.PathLike]] = None,
        figures: bool = False, folder: Optional[Union[str, os.PathLike]] = None) -> Run:
    """Runs a scenario to its end.

    scenario: a scenario file (YAML, docs/sim.md), or the same content as a dict (its model
    path is resolved against `folder`, default the current directory). supervisor=False:
    the detectors only report. seed overrides the scenario's. out: a folder that receives
    log.csv, events.jsonl, run.json and summary.txt as `steady-sim run` writes them;
    figures=True also draws the figures there (matplotlib, Agg; needs out).
    Raises ScenarioError (a ValueError) naming the file, line and field of a bad scenario.
    """
    if figures and out is None:
        raise ValueError("figures=True needs out (the folder the figures are written to)")
    if isinstance(scenario, Mapping):
        text = json.dumps(scenario)  # JSON is YAML
        path = "<dict>"
        base = os.fspath(folder) if folder is not None else os.getcwd()
    else:
        text = None
        path = os.fspath(scenario)
        base = os.path.dirname(os.path.abspath(path))
    r = _sim._run(path, text, base, supervisor, seed)
    result = Run(log=r["log"], columns=list(r["columns"]), events=list(r["events"]),
                 summary=dict(r["summary"]), summary_text=r["summary_text"])
    if out is not None:
        d = os.fspath(out)
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "log.csv"), "wb") as f:
            f.write(r["log_csv"])
        with open(os.path.join(d, "events.jsonl"), "wb") as f:
            f.write(r["events_jsonl"])
        with open(os.path.join(d, "run.json"), "w") as f:
            json.dump(result.summary, f, indent=2)
        with open(os.path.join(d, "summary.txt"), "w") as f:
            f.write(result.summary_text)
        result.out = d
        if figures:
            before = set(glob.glob(os.path.join(d, "*.png")) + glob.glob(os.path.join(d, "*.svg")))
            env = dict(os.environ, MPLBACKEND="Agg")
            subprocess.run([sys.executable, plot_script(), d], check=True, env=env)
            after = set(glob.glob(os.path.join(d, "*.png")) + glob.glob(os.path.join(d, "*.svg")))
            result.figures = sorted(after - before) or sorted(after)
    return result
