# A robot-only file in the minimal form of DESIGN.md section 6: the FANUC ARC Mate
# 120iL of case study two (thesis Table 5.11), plus a controller joint map that makes
# the home pose read 0 0 0 0 0 0 on the controller (J2 = q2 + 90, J3 = q3 - 180).
ukms: 1
objects:
  - type: robot.dh
    name: "ARC Mate 120iL"
    dh:
      - {type: revolute, theta: 0, d: 700, a: 200, alpha: -90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 0, a: 800, alpha: 180, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 0, a: -75, alpha: 90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: -813, a: 0, alpha: -90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: 0, a: 0, alpha: 90, min: -180, max: 180}
      - {type: revolute, theta: 0, d: -100, a: 0, alpha: 0, min: -180, max: 180}
    home: [0, -90, 180, 0, 0, 0]
    joint_map:
      - {sign: 1, offset: 0}
      - {sign: 1, offset: 90}
      - {sign: 1, offset: -180}
      - {sign: 1, offset: 0}
      - {sign: 1, offset: 0}
      - {sign: 1, offset: 0}
    solver: gpf
