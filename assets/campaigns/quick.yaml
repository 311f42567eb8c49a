# A small campaign in YAML (docs/campaign-format.md): four objects in their most probable resting
# pose, the seed's two cases plus one custom weighting (case 0 takes b1 b2 b3 from `control`).
name: quick
objects: [block, ball, soda_can, banana]
supports: [0]
cases: [1, 2, 0]
seeds: [1]
engine: ode
control:
  b1: 0.5
  b2: 1.0
  b3: 0.1
reports: true
