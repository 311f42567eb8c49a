"""Scenes: the bundled ones load with what the docs say they hold; bad files raise
graspsim.InputError (a ValueError) with the CLI's own file:line message."""
import pytest

import graspsim


def test_default_scene_holds_the_robot_cell_and_the_can():
    scene = graspsim.load_scene(graspsim.asset_path("scenes/default.xml"))
    assert scene.name == "default"
    assert {"sdh", "lwa3"} <= set(scene.devices)
    assert len(scene.device_dofs("sdh")) == 7  # the SDH's 7 DOF (README)
    assert len(scene.device_dofs("lwa3")) == 7
    assert "overhead" in scene.sensors
    assert scene.gravity[2] == pytest.approx(-9.81)
    can = scene.body("soda_can")
    assert can["kind"] == "rigid" and 0.005 < can["mass"] < 1.0  # a 10 cm can [kg]


def test_unknown_names_raise_input_error():
    scene = graspsim.load_scene(graspsim.asset_path("scenes/default.xml"))
    with pytest.raises(graspsim.InputError, match="no_such_body"):
        scene.body("no_such_body")


BAD_SCENE = """<?xml version="1.0"?>
<graspsim name="bad">
  <body name="box" kind="wobbly">
    <geom type="box" size="0.1 0.1"/>
  </body>
</graspsim>
"""


def test_bad_scene_raises_with_the_cli_message(tmp_path, run_cli):
    path = tmp_path / "bad.xml"
    path.write_text(BAD_SCENE)
    with pytest.raises(graspsim.InputError) as caught:
        graspsim.load_scene(str(path))
    assert isinstance(caught.value, ValueError)
    message = str(caught.value)
    assert f"{path}:3:" in message and f"{path}:4:" in message  # the kind and the size lines
    code, _, stderr = run_cli("validate", str(path))
    assert code == 2
    assert stderr.strip() == message.strip()  # word for word what `graspsim validate` prints
    lines = [d[1] for d in caught.value.diagnostics]
    assert lines == [3, 4]


def test_scene_from_a_string_is_named_in_messages():
    with pytest.raises(graspsim.InputError, match=r"^mine\.xml:1:"):
        graspsim.load_scene_string("<graspsim><nonsense/></graspsim>", name="mine.xml")
