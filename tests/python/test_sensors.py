"""Sensors as numpy arrays: a tactile pad weighs what rests on it (through a view, no copy), and the
overhead camera's depth image measures the scene's geometry."""
import numpy as np
import pytest

import graspsim
from conftest import scene_xml

G = 9.81  # [m/s^2]

PAD = """
<body name="slab" kind="kinematic">
  <geom type="box" size="0.1 0.1 0.01" pos="0 0 -0.005"/>
  <sensor name="pad" kind="tactile" rows="14" cols="6" pitch="0.0034"/>
</body>
<body name="weight" kind="rigid" density="5000" pos="0 0 0.0155"><geom type="box" size="0.012 0.012 0.03"/></body>
"""


@pytest.mark.parametrize("engine", graspsim.engines())
def test_tactile_pad_weighs_the_block_on_it(engine):
    scene = graspsim.load_scene_string(scene_xml(PAD))
    sim = graspsim.Simulator(scene, engine=engine)
    assert sim.tactile_sensors == ["pad"]
    pressure = sim.tactile("pad")
    assert pressure.shape == (14, 6) and pressure.dtype == np.float32
    assert not pressure.flags.writeable
    assert pressure.sum() == 0
    sim.run(0.5)
    # The same array now shows the new frame: it is a view of the simulator's buffer, not a copy.
    assert np.shares_memory(pressure, sim.tactile("pad"))
    summary = sim.tactile_summary("pad")
    weight = scene.body("weight")["mass"] * G
    assert summary["total_force"] == pytest.approx(weight, rel=0.05)
    assert float(pressure.sum()) * summary["cell_area"] == pytest.approx(summary["total_force"], rel=1e-4)
    assert summary["active_cells"] > 4


def test_overhead_depth_image_measures_the_sphere():
    radius = 0.04
    scene = graspsim.load_scene_string(scene_xml(
        f'<body name="ball" kind="rigid" density="500" pos="0.0 0.0 {radius}"><geom type="sphere" radius="{radius}"/></body>',
        include_cell=True))
    sim = graspsim.Simulator(scene, engine=graspsim.engines()[0])
    rgb, depth = sim.camera_image("overhead")
    assert rgb.shape == (480, 640, 3) and rgb.dtype == np.uint8
    assert depth.shape == (480, 640) and depth.dtype == np.float32
    # The camera is 1.0 m above the table top, looking straight down at its centre.
    assert depth[240, 320] == pytest.approx(1.0 - 2 * radius, abs=0.003)  # the ball's top
    assert depth[240, 420] == pytest.approx(1.0, abs=0.003)                # the bare table beside it
    assert not np.array_equal(rgb[240, 320], rgb[240, 420])
    with pytest.raises(graspsim.InputError, match="no_camera"):
        sim.camera_image("no_camera")
