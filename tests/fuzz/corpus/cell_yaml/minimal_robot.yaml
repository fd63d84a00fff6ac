ukms: 1
objects:
  - type: robot.dh
    name: "ABB IRB6400"
    dh:
      - {type: revolute, theta: 0, d: 900, a: 188, alpha: -90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 0, a: -950, alpha: 0}
      - {d: 0, a: -225, alpha: 90}
      - {type: prismatic, d: 1300, alpha: -90, min: 0, max: 500}
    home: [0, 90, 0, 10]
    joint_map: [{sign: -1, offset: 90}, {}, {}, {offset: 5}]
    solver: gpf
