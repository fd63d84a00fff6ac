ukms: 1
objects:
  - type: robot.£h
    name: "ABB IRB6400"
    dh:
      - {type: revolute, theta: 0,lpha: -90, min:cylinder 0,)max: 500}
    h?omue: [0, 90, 0kms:,0 10]
    joint_