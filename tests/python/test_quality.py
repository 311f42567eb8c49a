"""Grasp quality from Python: the textbook cases, frame independence, and the CLI's answer."""
import json
import math

import pytest

import graspsim


def sphere_grasp(angles_deg, mu=0.5, shift=(0.0, 0.0, 0.0), r=0.03):
    """Contacts on the equator of a sphere of radius r at the given angles, pushing towards its centre."""
    contacts = []
    for a in angles_deg:
        c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
        contacts.append({"p": [r * c + shift[0], r * s + shift[1], shift[2]], "n": [-c, -s, 0.0], "mu": mu})
    return {"contacts": contacts, "com": list(shift), "rho": r}


def test_three_fingers_at_120_degrees_with_friction_are_force_closure():
    q = graspsim.grasp_quality(sphere_grasp([0, 120, 240]))
    assert q["force_closure"] and q["epsilon"] > 0 and q["rank"] == 6
    assert q["note"] == ""


def test_two_antipodal_contacts_cannot_resist_a_torque_about_their_axis():
    q = graspsim.grasp_quality(sphere_grasp([0, 180]))
    assert not q["force_closure"] and q["epsilon"] <= 0
    assert q["note"]


def test_without_friction_nothing_is_force_closure():
    assert not graspsim.grasp_quality(sphere_grasp([0, 120, 240], mu=0.0))["force_closure"]


def test_quality_does_not_depend_on_where_the_object_is():
    here = graspsim.grasp_quality(sphere_grasp([0, 120, 240]))
    there = graspsim.grasp_quality(sphere_grasp([0, 120, 240], shift=(0.4, -0.2, 0.7)))
    for key in ("epsilon", "f", "t", "volume"):
        assert there[key] == pytest.approx(here[key], rel=1e-6, abs=1e-12)


def test_same_answer_as_the_cli(tmp_path, run_cli):
    grasp = sphere_grasp([10, 130, 250], mu=0.4)
    path = tmp_path / "contacts.json"
    path.write_text(json.dumps(grasp))
    code, out, _ = run_cli("quality", str(path))
    assert code == 0
    assert graspsim.grasp_quality_file(str(path)) == json.loads(out) == graspsim.grasp_quality(grasp)


def test_bad_contact_set_names_the_field():
    bad = sphere_grasp([0, 120, 240])
    bad["rho"] = -1
    with pytest.raises(graspsim.InputError, match="rho"):
        graspsim.grasp_quality(bad)
