"""Shared fixtures of the Python module's tests (run by ctest from the repository top, with the
build tree's python/ on PYTHONPATH and CARTPOLE_EXE naming the `cartpole` command)."""

import os
import pathlib

import pytest

HERE = pathlib.Path(__file__).resolve().parent


@pytest.fixture
def pd_scenario_path():
    return str(HERE / "data" / "pd_noisy.yaml")


@pytest.fixture
def cartpole_exe():
    exe = os.environ.get("CARTPOLE_EXE")
    assert exe, "CARTPOLE_EXE must name the cartpole command (ctest sets it)"
    return exe
