"""steady.sim from Python: the arrays equal log.csv (the CLI's and its own), a dict
scenario runs as its file, the GIL is free during the run, the figures when asked."""

import csv
import importlib.util
import json
import os
import subprocess
import threading

import numpy as np
import pytest

steady = pytest.importorskip("steady")
if not steady.HAS_SIM:
    pytest.skip("built without the MuJoCo layer", allow_module_level=True)
from steady import sim  # noqa: E402

yaml = pytest.importorskip("yaml")

# ft-freeze-stop.yaml: the force sensor freezes at 0.7 s, the malfunction detector fires 50 ms
# later and the velocity OTG stops all six DOFs; 1.2 s simulated, short enough for CI.
DURATION = 1.2


@pytest.fixture(scope="module")
def scenario(source_dir, tmp_path_factory):
    """ft-freeze-stop.yaml as a file (its model path made absolute) and as a dict."""
    path = os.path.join(source_dir, "scenarios", "ft-freeze-stop.yaml")
    with open(path) as f:
        data = yaml.safe_load(f)
    assert data["duration"] == DURATION
    data["robot"]["model"] = os.path.join(source_dir, "models", "rx60.xml")
    d = tmp_path_factory.mktemp("scenario")
    file = d / "short.yaml"
    file.write_text(yaml.safe_dump(data))
    return str(file), data


@pytest.fixture(scope="module")
def run(scenario, tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    return sim.run(scenario[0], out=str(out))


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_arrays_equal_csv(run, path):
    header, rows = read_csv(path)
    assert header == run.columns
    assert len(rows) == len(run.log["time"])
    for c, name in enumerate(header):
        column = [r[c] for r in rows]
        array = run.log[name]
        if name.startswith("sigma_"):
            assert array.tolist() == column, name
        else:
            assert array.dtype == np.float64
            assert np.array_equal(array, np.array([float(x) for x in column]), equal_nan=True), \
                name


def test_arrays_equal_the_cli_log_csv(run, scenario, steady_sim, tmp_path):
    subprocess.run([steady_sim, "run", scenario[0], "--out", str(tmp_path), "--no-figures"],
                   check=True, capture_output=True)
    assert_arrays_equal_csv(run, tmp_path / "log.csv")
    assert_arrays_equal_csv(run, os.path.join(run.out, "log.csv"))
    assert (tmp_path / "log.csv").read_bytes() == open(os.path.join(run.out, "log.csv"),
                                                       "rb").read()
    with open(tmp_path / "events.jsonl") as f:
        cli_events = [json.loads(line) for line in f if line.strip()]
    assert [e["kind"] for e in cli_events] == [e["kind"] for e in run.events]
    assert [e["time"] for e in cli_events] == [e["time"] for e in run.events]
    with open(tmp_path / "run.json") as f:
        cli_run = json.load(f)
    for key in ("scenario", "detection_time", "takeover_time", "backup", "rest_time"):
        assert cli_run[key] == run.summary[key], key


def test_the_run_detects_and_takes_over(run):
    kinds = [e["kind"] for e in run.events]
    assert "detection" in kinds and "takeover" in kinds
    take = next(e for e in run.events if e["kind"] == "takeover")
    # One takeover event per submodule the DOFs came from, all in the same cycle: all six.
    same = [e for e in run.events if e["kind"] == "takeover" and e["cycle"] == take["cycle"]]
    assert {e["to"] for e in same} == {"velocity_otg"}
    assert sorted(d for e in same for d in e["dofs"]) == sorted(["x", "y", "z", "rx", "ry", "rz"])
    assert run.summary["takeover_time"] == pytest.approx(take["time"])
    t = run.log["time"]
    assert t[0] == 0.0 and t[-1] == pytest.approx(DURATION - 0.001)
    after = t > take["time"]
    assert set(run.log["sigma_z"][after]) == {"velocity_otg"}
    assert "takeover" in run.summary_text


def test_a_dict_scenario_runs_as_its_file(run, scenario):
    again = sim.run(scenario[1])
    assert again.columns == run.columns
    for name in run.columns:
        a, b = again.log[name], run.log[name]
        assert (a.tolist() == b.tolist()) if a.dtype.kind == "U" else \
            np.array_equal(a, b, equal_nan=True), name
    assert again.events == run.events


def test_the_gil_is_released_while_it_runs(scenario):
    done = threading.Event()
    result = {}

    def work():
        result["run"] = sim.run(scenario[0], supervisor=False)
        done.set()

    thread = threading.Thread(target=work)
    thread.start()
    ticks = 0
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    thread.join()
    # With the GIL held by the run, this thread would not get a single tick in until the end.
    assert ticks > 50
    assert "takeover" not in [e["kind"] for e in result["run"].events]


def test_bad_scenarios_raise(tmp_path):
    with pytest.raises(sim.ScenarioError) as info:
        sim.run({"name": "x", "duration": -1.0})
    assert isinstance(info.value, ValueError)
    with pytest.raises(ValueError, match="figures=True needs out"):
        sim.run({"name": "x"}, figures=True)


@pytest.mark.skipif(importlib.util.find_spec("matplotlib") is None,
                    reason="matplotlib (python3-matplotlib) is not installed")
def test_figures_when_asked(scenario, tmp_path):
    r = sim.run(scenario[0], out=str(tmp_path), figures=True)
    assert r.figures and all(os.path.getsize(f) > 0 for f in r.figures)
