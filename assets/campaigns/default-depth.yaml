# The default campaign (default.json: the paper's ten objects, three support modes, two placements,
# both control cases, on ODE) with the planner's height from the overhead camera's depth image
# instead of the paper's blind [zmin, zmax] (docs/approach-objective.md, "Heights"). Compare:
#   graspsim run --out out/paper-blind                    (default.json)
#   graspsim run assets/campaigns/default-depth.yaml --out out/paper-depth
name: seed-experiment-depth
objects: [mug, bottle, soda_can, cereal_box, ball, banana, cup, spray_bottle, block, tube]
supports: [0, 1, 2]
cases: [1, 2]
seeds: [1]
placements: 2
engine: ode
trial:
  lift_height: 0.10
  lift_speed: 0.05
  hold_time: 1.0
planner:
  height_source: depth
reports: true
