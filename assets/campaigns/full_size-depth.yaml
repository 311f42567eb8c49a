# The full-size objects (everyday heights, 18-25 cm; the "full_size" set of assets/objects) in their
# three most probable resting poses, both control cases. Run it twice to compare the planner's
# height sources (docs/approach-objective.md, "Heights"):
#   graspsim run assets/campaigns/full_size.yaml --out out/full-blind
#   graspsim run assets/campaigns/full_size-depth.yaml --out out/full-depth
name: full-size-depth
objects: [bottle_tall, cereal_box_tall, spray_bottle_tall, tube_tall, snack_can]
supports: [0, 1, 2]
cases: [1, 2]
seeds: [1]
engine: ode
planner:
  height_source: depth
reports: true
