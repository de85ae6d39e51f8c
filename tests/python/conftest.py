"""Shared fixtures of the Python tests: where the sources and the CLI programs are.

ctest sets PYTHONPATH to <build>/python and STEADY_OTG / STEADY_SIM to the programs; run by
hand: PYTHONPATH=build/python STEADY_OTG=build/apps/steady-otg/steady-otg python3 -m pytest
tests/python.
"""

import os
import shutil

import pytest

SOURCE_DIR = os.environ.get("STEADY_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _program(env, relative):
    path = os.environ.get(env) or os.path.join(SOURCE_DIR, "build", relative)
    return path if os.path.exists(path) else shutil.which(os.path.basename(relative))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def steady_otg():
    path = _program("STEADY_OTG", "apps/steady-otg/steady-otg")
    if not path:
        pytest.skip("steady-otg not built")
    return path


@pytest.fixture(scope="session")
def steady_sim():
    path = _program("STEADY_SIM", "apps/steady-sim/steady-sim")
    if not path:
        pytest.skip("steady-sim not built")
    return path
