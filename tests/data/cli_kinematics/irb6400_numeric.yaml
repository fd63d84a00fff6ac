# The IRB6400 of case study one (examples/case_study_1.yaml) without its targets, its
# solver pinned to "numeric": the cell, not the command line, picks the solver.
ukms: 1
objects:
  - type: robot.dh
    name: ABB IRB6400
    dh:
      - {type: revolute, theta: 0, d: 900, a: 188, alpha: -90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 0, a: -950, alpha: 0, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 0, a: -225, alpha: 90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 1300, a: 0, alpha: -90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 0, a: 0, alpha: 90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 200, a: 0, alpha: 0, min: -180, max: 180}
    base: {xyz: [0, 0, 0], ypr: [0, 0, 90]}
    joints: [0, 90, 0, 0, 0, 0]
    home: [0, 90, 0, 0, 0, 0]
    solver: numeric
