# Parameter search example (docs/parameter-search.md): the torque weight b2 and the grip effort,
# over four objects in their most probable resting pose, on ODE.
name: grip-and-torque
campaign:
  objects: [block, ball, soda_can, banana]
  supports: [0]
  engine: ode
parameters:
  - {name: b2, lo: 0, hi: 2, log: true}
  - {name: grip_effort, lo: 0.4, hi: 1.0}
start:
  - {b2: 0, grip_effort: 0.8}
  - {b2: 1, grip_effort: 0.8}
random_starts: 2
iterations: 3
