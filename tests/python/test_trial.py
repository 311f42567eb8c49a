"""A trial and a plan from Python are the CLI's, field for field (the same library call), and the
plan agrees with the trial that used it."""
import json

import pytest

import graspsim

from conftest import TIMING, TRIAL


def test_trial_result_matches_the_cli_result_json(trials):
    cli, py, _ = trials
    assert set(cli) == set(py)
    for key in set(cli) - TIMING:
        assert py[key] == cli[key], key
    assert py["object"] == "block" and py["engine"] == "ode" and py["seed"] == 3


def test_trial_result_file_reads_back_as_returned(trials):
    _, py, out = trials
    back = graspsim.read_result(str(out / "result.json"))
    assert {k: v for k, v in back.items() if k not in TIMING} == {k: v for k, v in py.items() if k not in TIMING}


def test_trial_outcome_is_physically_consistent(trials):
    _, py, _ = trials
    if py["outcome"] == "success":
        # A success holds the object after the lift: grasp quality was measured with hand contacts.
        assert py["quality"]["contacts"] >= 2
        assert py["instants"]["first_touch"] <= py["instants"]["grasp"] <= py["instants"]["after_lift"]


def test_plan_is_the_trials_plan(trials, tmp_path):
    _, py, out = trials
    plan = graspsim.plan(str(tmp_path), object="block", support=0, seed=3)
    assert plan["found"]
    with open(out / "plan.json") as f:
        trial_plan = json.load(f)
    assert plan["chosen"] == trial_plan["chosen"]
    assert plan["chosen"]["f2d"] == py["metrics"]["f2d"]  # the f2D the trial reports is its plan's


def test_trial_without_recording_writes_none_and_gives_the_same_result(trials, tmp_path):
    _, py, out = trials
    assert (out / "recording.gsrec").exists()
    without = graspsim.run_trial(str(tmp_path), write_recording=False, **TRIAL)
    assert not (tmp_path / "recording.gsrec").exists()
    assert (tmp_path / "result.json").exists()
    assert {k: v for k, v in without.items() if k not in TIMING} == {k: v for k, v in py.items() if k not in TIMING}


def test_unknown_object_raises_input_error(tmp_path):
    with pytest.raises(graspsim.InputError, match="no_such_object"):
        graspsim.run_trial(str(tmp_path), object="no_such_object")
    with pytest.raises(graspsim.InputError, match="object=NAME or mesh=FILE"):
        graspsim.plan(str(tmp_path))
