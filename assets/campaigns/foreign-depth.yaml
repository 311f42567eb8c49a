# The foreign-objects campaign (foreign.yaml) with the planner's height from the overhead camera's
# depth image instead of the paper's blind [zmin, zmax] (docs/approach-objective.md, "Heights").
# Compare:
#   graspsim run assets/campaigns/foreign.yaml --out out/foreign-blind
#   graspsim run assets/campaigns/foreign-depth.yaml --out out/foreign-depth
name: foreign-depth
objects: [spool, pinion, drag_knob, rotor, joint, blob, elk, coupling, eight, cactus, handle, anchor,
          cgal_sphere, duck, unit_box,
          pig, mushroom, wuson, spider, holed_sphere, teapot,  # open meshes (repaired on import)
          box_3mf, box_glb]
supports: [0, 1]
cases: [1, 2]
placements: 2
seeds: [1]
engine: ode
planner:
  height_source: depth
reports: true
