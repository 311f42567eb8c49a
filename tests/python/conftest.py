"""Shared fixtures of the Python API tests (docs/python.md). ctest runs them with PYTHONPATH set to
the build's python/ directory and GRASPSIM_BIN to the graspsim executable (tests/python/CMakeLists.txt)."""
import json
import os
import subprocess

import pytest

import graspsim


@pytest.fixture(scope="session")
def graspsim_bin():
    """The CLI of the same build, to compare the module's answers with."""
    path = os.environ.get("GRASPSIM_BIN")
    assert path and os.path.exists(path), "GRASPSIM_BIN must name the built graspsim executable"
    return path


@pytest.fixture
def run_cli(graspsim_bin):
    """Runs `graspsim ARGS...`, returning (exit code, stdout, stderr)."""
    def run(*args):
        p = subprocess.run([graspsim_bin, *args], capture_output=True, text=True, timeout=300)
        return p.returncode, p.stdout, p.stderr
    return run


def scene_xml(body_xml, include_cell=False):
    """A scene with the given bodies, optionally in the robot cell (table, overhead camera, arm, hand)."""
    cell = f'<include file="{graspsim.asset_path("scenes/robot_cell.xml")}"/>' if include_cell else ""
    return f"<graspsim name='test'>{cell}{body_xml}</graspsim>"


# Wall-clock times: the only result fields that differ between identical runs (docs/results-format.md).
TIMING = {"wall_seconds", "phase_seconds"}
TRIAL = dict(object="block", support=0, seed=3, engine="ode")


@pytest.fixture(scope="session")
def trials(tmp_path_factory, graspsim_bin):
    """One trial run by the CLI and the same by run_trial: (CLI result.json, returned result, its directory)."""
    cli_dir = tmp_path_factory.mktemp("cli")
    py_dir = tmp_path_factory.mktemp("py")
    cli = subprocess.run([graspsim_bin, "trial", "--object", TRIAL["object"], "--support", str(TRIAL["support"]),
                          "--seed", str(TRIAL["seed"]), "--engine", TRIAL["engine"], "--no-report", "--out", str(cli_dir)],
                         capture_output=True, text=True, timeout=300)
    assert cli.returncode in (0, 1), cli.stderr
    result = graspsim.run_trial(str(py_dir), **TRIAL)
    return json.loads((cli_dir / "result.json").read_text()), result, py_dir
