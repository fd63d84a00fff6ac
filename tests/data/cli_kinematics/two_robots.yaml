# Two robots in one cell: fk and ik need --robot.
ukms: 1
objects:
  - type: robot.dh
    name: left
    dh:
      - {type: revolute, theta: 0, d: 900, a: 188, alpha: -90}
      - {type: revolute, theta: 0, d: 0, a: -950, alpha: 0}
      - {type: revolute, theta: 0, d: 0, a: -225, alpha: 90}
      - {type: revolute, theta: 0, d: 1300, a: 0, alpha: -90}
      - {type: revolute, theta: 0, d: 0, a: 0, alpha: 90}
      - {type: revolute, theta: 0, d: 200, a: 0, alpha: 0}
  - type: robot.dh
    name: right
    origin: {xyz: [3000, 0, 0], ypr: [0, 0, 180]}
    dh:
      - {type: revolute, theta: 0, d: 900, a: 188, alpha: -90}
      - {type: revolute, theta: 0, d: 0, a: -950, alpha: 0}
      - {type: revolute, theta: 0, d: 0, a: -225, alpha: 90}
      - {type: revolute, theta: 0, d: 1300, a: 0, alpha: -90}
      - {type: revolute, theta: 0, d: 0, a: 0, alpha: 90}
      - {type: revolute, theta: 0, d: 200, a: 0, alpha: 0}
