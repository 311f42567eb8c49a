#!/usr/bin/env python3
"""A walk through the graspsim Python API (docs/python.md), from a scene file to a trial result.

    PYTHONPATH=build/python python3 python/examples/walkthrough.py --out /tmp/walkthrough [--object block]

1. load and validate a bundled scene, and see what a bad one says;
2. simulate it: drop the object onto the table and watch it settle (state, contacts);
3. look through the overhead camera (numpy images) and read the hand's tactile pads;
4. plan an approach for the object from the camera image;
5. run one full trial (approach, tactile-controlled closing, lift, hold) and read its result;
6. score a contact set's grasp quality, and aggregate results as a campaign summary does.
"""
import argparse
import os

import numpy as np

import graspsim


def load_scenes(object_name):
    scene = graspsim.load_scene(graspsim.asset_path(f"scenes/object_{object_name}.xml"))
    print(f"1. {scene}: devices {scene.devices}, {scene.total_mass:.2f} kg")
    try:
        graspsim.load_scene_string("<graspsim>\n<body name='x' kind='wobbly'/>\n</graspsim>", name="bad.xml")
    except graspsim.InputError as e:  # a ValueError, with the CLI's file:line message
        print(f"   a bad scene says: {e}")
    return scene


def drop_object(scene, object_name, engine):
    sim = graspsim.Simulator(scene, engine=engine)
    rest = sim.body_position(object_name)
    sim.set_body_position(object_name, rest + [0, 0, 0.05])  # 5 cm up: in the air for 0.10 s
    sim.run(0.08)
    fallen = 0.05 - (sim.body_position(object_name)[2] - rest[2])
    sim.run(1.0)
    speed = np.linalg.norm(sim.body_velocity(object_name)[0])
    print(f"2. {object_name} on {sim.engine}: fell {fallen * 1000:.1f} mm in 0.08 s (g t^2/2 = "
          f"{9.81 * 0.08 ** 2 / 2 * 1000:.1f} mm), after {sim.time:.2f} s {speed:.4f} m/s, {len(sim.contacts)} contacts")
    return sim


def look_and_feel(sim):
    rgb, depth = sim.camera_image("overhead")
    seen = np.isfinite(depth)
    print(f"3. camera: {rgb.shape} image, nearest surface {depth[seen].min():.3f} m away; "
          f"tactile pads {sim.tactile_sensors[:2]}... pressure {sim.tactile(sim.tactile_sensors[0]).shape}")


def plan_and_trial(object_name, engine, out):
    plan = graspsim.plan(os.path.join(out, "plan"), object=object_name, seed=1)
    chosen = plan["chosen"] if plan["found"] else None
    print(f"4. plan: {len(plan['ranked'])} accepted approaches; chosen f2D "
          f"{chosen['f2d'] if chosen else float('nan'):.4f}")
    result = graspsim.run_trial(os.path.join(out, "trial"), object=object_name, seed=1, engine=engine)
    q = result.get("quality") or {}
    print(f"5. trial {result['trial']}: {result['outcome']}, force closure {q.get('force_closure')}, "
          f"epsilon {q.get('epsilon')}")
    return result


def score(result):
    fingers = [np.radians(a) for a in (0, 120, 240)]  # on the equator of a 3 cm sphere, pushing inwards
    grasp = {"contacts": [{"p": [0.03 * np.cos(a), 0.03 * np.sin(a), 0.0], "n": [-np.cos(a), -np.sin(a), 0.0], "mu": 0.5}
                          for a in fingers],
             "com": [0, 0, 0], "rho": 0.03}
    q = graspsim.grasp_quality(grasp)
    stats = graspsim.result_statistics([result])
    print(f"6. three fingers at 120 degrees: force closure {q['force_closure']}, epsilon {q['epsilon']:.4f}; "
          f"K of N = {stats['successes']} of {stats['trials']}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="directory for the plan and trial files")
    parser.add_argument("--object", default="block", help="database object (assets/objects/objects.json)")
    parser.add_argument("--engine", default="ode", choices=graspsim.engines())
    args = parser.parse_args()
    scene = load_scenes(args.object)
    look_and_feel(drop_object(scene, args.object, args.engine))
    score(plan_and_trial(args.object, args.engine, args.out))


if __name__ == "__main__":
    main()
