# A robot outside the GPF family, for the numeric solver: a Universal Robots UR5
# from its published DH table (classic DH, the same convention as UKMS:
# A = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)). Its wrist is not spherical (d5, d6 != 0
# with offset axes), so the analytic GPF solver refuses it and `ukms ik` uses the
# numeric one. Lengths mm, angles deg. UR controllers count joints like the DH
# model (no joint map); every joint turns +-360 deg at up to 180 deg/s.
ukms: 1
objects:
  - type: cube
    name: table
    colour: [0.55, 0.5, 0.45, 1]
    origin: {xyz: [200, 0, -25], ypr: [0, 0, 0]}
    width: 1000
    depth: 800
    height: 50
  - type: robot.dh
    name: UR5
    colour: [0.7, 0.75, 0.8, 1]
    dh:
      - {type: revolute, theta: 0, d: 89.159, a: 0, alpha: 90, min: -360, max: 360}
      - {type: revolute, theta: 0, d: 0, a: -425, alpha: 0, min: -360, max: 360}
      - {type: revolute, theta: 0, d: 0, a: -392.25, alpha: 0, min: -360, max: 360}
      - {type: revolute, theta: 0, d: 109.15, a: 0, alpha: 90, min: -360, max: 360}
      - {type: revolute, theta: 0, d: 94.65, a: 0, alpha: -90, min: -360, max: 360}
      - {type: revolute, theta: 0, d: 82.3, a: 0, alpha: 0, min: -360, max: 360}
    joints: [0, -90, 0, -90, 0, 0]
    home: [0, -90, 0, -90, 0, 0]
    max_speed: [180, 180, 180, 180, 180, 180]
    max_acceleration: [720, 720, 720, 720, 720, 720]
    solver: numeric
    children:
      - type: target
        name: approach
        link: 0
        origin: {xyz: [500, 200, 400], ypr: [180, 0, 90]}
        robot: UR5
        move_type: joint
      - type: target
        name: pick
        link: 0
        origin: {xyz: [500, 200, 250], ypr: [180, 0, 90]}
        robot: UR5
      - type: target
        name: carry
        link: 0
        origin: {xyz: [450, -250, 400], ypr: [180, 0, 90]}
        robot: UR5
      - type: target
        name: place
        link: 0
        origin: {xyz: [450, -250, 250], ypr: [180, 0, 90]}
        robot: UR5
  - type: cube
    name: part
    colour: [0.2, 0.4, 0.8, 1]
    origin: {xyz: [500, 200, 100], ypr: [0, 0, 0]}
    width: 120
    depth: 80
    height: 100
  - type: cylinder
    name: bin
    colour: [0.3, 0.6, 0.3, 1]
    origin: {xyz: [450, -250, 75], ypr: [0, 0, 0]}
    radius: 100
    height: 150
  - type: frame
    name: user frame
    origin: {xyz: [450, 0, 0], ypr: [0, 0, 0]}
    axis_length: 100
paths:
  - name: pick and place
    robot: UR5
    moves:
      - {target: approach, type: joint, speed: 50, zone: 0}
      - {target: pick, type: linear, speed: 100, zone: 0}
      - {target: approach, type: linear, speed: 250, zone: 20}
      - {target: carry, type: linear, speed: 500, zone: 20}
      - {target: place, type: linear, speed: 100, zone: 0}
      - {target: carry, type: linear, speed: 250, zone: 0}
view: {camera: iso, perspective: true, show_grid: true, show_link_frames: false}
