"""The Simulator against physics: free fall, a body at rest on the table, contacts, determinism."""
import numpy as np
import pytest

import graspsim
from conftest import scene_xml

G = 9.81  # [m/s^2], the scenes' gravity
ENGINES = graspsim.engines()


def falling_ball():
    return graspsim.load_scene_string(scene_xml(
        '<body name="ball" kind="rigid" density="1000" pos="0 0 1"><geom type="sphere" radius="0.02"/></body>'))


@pytest.mark.parametrize("engine", ENGINES)
def test_free_fall_matches_half_g_t_squared(engine):
    sim = graspsim.Simulator(falling_ball(), engine=engine, dt=0.0005)
    assert sim.run(0.4) == "elapsed"
    t = sim.time
    assert t == pytest.approx(0.4)
    # A first-order integrator is off by at most about g*dt*t/2 (0.1 mm here); allow g*dt*t.
    tolerance = G * sim.dt * t
    assert sim.body_position("ball")[2] == pytest.approx(1.0 - G * t * t / 2, abs=tolerance)
    linear, angular = sim.body_velocity("ball")
    assert linear[2] == pytest.approx(-G * t, abs=G * sim.dt * 2)
    assert np.allclose(linear[:2], 0) and np.allclose(angular, 0)
    assert sim.contacts == []


@pytest.mark.parametrize("engine", ENGINES)
def test_box_comes_to_rest_on_the_table_and_the_contacts_carry_its_weight(engine):
    scene = graspsim.load_scene_string(scene_xml(
        '<body name="box" kind="rigid" density="500" pos="0 0 0.03"><geom type="box" size="0.06 0.06 0.04"/></body>',
        include_cell=True))
    mass = scene.body("box")["mass"]
    assert mass == pytest.approx(500 * 0.06 * 0.06 * 0.04)
    sim = graspsim.Simulator(scene, engine=engine)
    sim.run(1.0)
    assert sim.failure is None
    assert sim.body_position("box")[2] == pytest.approx(0.02, abs=1e-3)  # its half height above the table top
    assert np.linalg.norm(sim.body_velocity("box")[0]) < 1e-3
    on_box = [c for c in sim.contacts if "box" in (c["body_a"], c["body_b"])]
    assert on_box, "the box must touch the table"
    # The table's push on the box along +z equals its weight.
    lift = sum((c["normal_force"] * c["normal"] + c["friction"])[2] * (1 if c["body_b"] == "box" else -1) for c in on_box)
    assert lift == pytest.approx(mass * G, rel=0.05)


def test_same_inputs_same_trajectory_bit_for_bit():
    runs = []
    for _ in range(2):
        sim = graspsim.Simulator(falling_ball(), engine=ENGINES[0])
        sim.step(300)
        runs.append(sim.body_pose("ball"))
    assert np.array_equal(runs[0], runs[1])


def test_joint_targets_move_the_hand():
    scene = graspsim.load_scene(graspsim.asset_path("scenes/robot_cell.xml"))
    finger = scene.device_dofs("sdh")[1]
    limits = scene.joint(finger)
    target = min(limits["upper"], 0.5)
    sim = graspsim.Simulator(scene, engine=ENGINES[0])
    start = sim.joint_position(finger)
    sim.set_joint_target(finger, target)
    sim.run(1.5)
    assert sim.joint_position(finger) == pytest.approx(target, abs=0.05)
    assert abs(sim.joint_position(finger) - start) > 0.3
    assert sim.q.shape == (len(scene.joints),)


def test_bad_arguments_raise_input_error():
    with pytest.raises(graspsim.InputError, match="dt"):
        graspsim.Simulator(falling_ball(), dt=-1)
    with pytest.raises(graspsim.InputError, match="engine"):
        graspsim.Simulator(falling_ball(), engine="no_such_engine")
