# The foreign objects (assets/objects/foreign/README.md): meshes graspsim did not make, taken
# unmodified from Debian's libcgal-demo and assimp-testmodels packages, scaled to everyday sizes.
# The same protocol as the default campaign (docs/campaign-format.md): the two most probable
# resting poses, the seed's two cases, on ODE; every trial writes a report, and the campaign its
# summary and gallery (summary.png, index.html).
# Placements: two per object, as in the default campaign: the table centre at yaw 0, and one drawn
# per seed across the camera's view and the arm's reach (docs/placements.md).
name: foreign
objects: [spool, pinion, drag_knob, rotor, joint, blob, elk, coupling, eight, cactus, handle, anchor,
          cgal_sphere, duck, unit_box,
          pig, mushroom, wuson, spider, holed_sphere, teapot,  # open meshes (repaired on import)
          box_3mf, box_glb]
supports: [0, 1]
cases: [1, 2]
placements: 2
seeds: [1]
engine: ode
# The paper's blind zmax (10 cm): computed over the paper set's distinct modes it would be 11 cm
# (the cereal box on its end), at which the blind planner finds almost no approach.
planner:
  zmax: 0.10
reports: true
