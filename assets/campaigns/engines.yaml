# The paper's database on all three engines, side by side (docs/engine-comparison.md): each trial
# planned alike and run on Bullet, ODE and MuJoCo from the same stored support pose; summary.md
# then says how often the engines agree and where they do not. One placement (the table centre)
# keeps it at 168 trials; add `placements: 2` for the default campaign's 112 per engine.
name: engines
objects: [mug, bottle, soda_can, cereal_box, ball, banana, cup, spray_bottle, block, tube]
supports: [0, 1, 2]
cases: [1, 2]
seeds: [1]
engines: [bullet, ode, mujoco]
planner:
  zmax: 0.10
reports: true
