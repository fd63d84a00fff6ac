ukms: 1
objects:
  - type: robot.gpf
    name: ABB IRB6400
    colour: [0, 1, 0, 1]
    material: default
    visible: true
    origin: {xyz: [0, 0, 0], ypr: [0, 0, 0]}
    joints: [0, 90, 0, 0, 0, 0]
    home: [0, 90, 0, 0, 0, 0]
    max_speed: [180, 180, 180, 180, 180, 180]
    max_acceleration: [720, 720, 720, 720, 720, 720]
    solvers: ""
    selection: "12223442516272"
    d1: 900
    a1: 188
    d2: 0
    a2: -950
    d3: 0
    a3: -225
    d4: 1300
    d6: 200
    a6: 0
    limits:
      - {min: -180, max: 180}
      - {min: -180, max: 180}
      - {min: -180, max: 180}
      - {min: -180, max: 180}
      - {min: -180, max: 180}
      - {min: -180, max: 180}
    base: {xyz: [0, 0, 0], ypr: [0, 0, 90]}
    tool: {xyz: [0, 0, 0], ypr: [0, 0, 0]}
    joint_map: []
    link_radius: 0
    wld_joint0: [90, 0]
    children:
      - type: target
        name: TargetPoint 0
        link: 0
        colour: [0, 1, 0, 1]
        material: default
        visible: true
        origin: {xyz: [1399.5, -650.25, 875.5], ypr: [-135, 0, 90]}
        robot: ABB IRB6400
        joints: [-29.496044, 111.410835, 23.98205, 39.58252, 74.993484, -140.742645]
        config_arm: free
        config_elbow: free
        config_wrist: free
        config_turns: []
        move_type: joint
        speed: 100
        zone: 0
        wld_base: [90, 0]
      - type: target
        name: TargetPoint 1
        link: 0
        colour: [0, 1, 0, 1]
        material: default
        visible: true
        origin: {xyz: [1399.5, -450.25, 875.5], ypr: [-135, 0, 90]}
        robot: ABB IRB6400
        joints: [-22.917351, 106.907448, 29.804518, 43.543766, 70.978897, -138.085571]
        config_arm: free
        config_elbow: free
        config_wrist: free
        config_turns: []
        move_type: joint
        speed: 100
        zone: 0
        wld_base: [90, 0]
      - type: target
        name: TargetPoint 2
        link: 0
        colour: [0, 1, 0, 1]
        material: default
        visible: true
        origin: {xyz: [1399.5, -250.25, 875.5], ypr: [-135, 0, 90]}
        robot: ABB IRB6400
        joints: [-15.635084, 103.481071, 34.043659, 47.771908, 66.86792, -134.997482]
        config_arm: free
        config_elbow: free
        config_wrist: free
        config_turns: []
        move_type: joint
        speed: 100
        zone: 0
        wld_base: [90, 0]
      - type: target
        name: TargetPoint 3
        link: 0
        colour: [0, 1, 0, 1]
        material: default
        visible: true
        origin: {xyz: [1399.5, -50.25, 875.5], ypr: [-135, 0, 90]}
        robot: ABB IRB6400
        joints: [-7.798542, 101.33474, 36.610901, 52.124931, 62.563545, -131.604599]
        config_arm: free
        config_elbow: free
        config_wrist: free
        config_turns: []
        move_type: joint
        speed: 100
        zone: 0
        wld_base: [90, 0]
      - type: target
        name: TargetPoint 5
        link: 0
        colour: [0, 1, 0, 1]
        material: default
        visible: true
        origin: {xyz: [1399.5, 150.25, 875.5], ypr: [-135, 0, 90]}
        robot: ABB IRB6400
        joints: [0.361441, 100.639908, 37.427048, 56.432465, 58.060997, -128.051163]
        config_arm: free
        config_elbow: free
        config_wrist: free
        config_turns: []
        move_type: joint
        speed: 100
        zone: 0
        wld_base: [90, 0]
      - type: target
        name: TargetPoint 6
        link: 0
        colour: [0, 1, 0, 1]
        material: default
        visible: true
        origin: {xyz: [1399.5, 350.25, 875.5], ypr: [-135, 0, 90]}
        robot: ABB IRB6400
        joints: [8.486863, 101.463837, 36.458447, 60.455292, 53.503487, -124.46344]
        config_arm: free
        config_elbow: free
        config_wrist: free
        config_turns: []
        move_type: joint
        speed: 100
        zone: 0
        wld_base: [90, 0]
      - type: target
        name: TargetPoint 7
        link: 0
        colour: [0, 1, 0, 1]
        material: default
        visible: true
        origin: {xyz: [1688, 0, 2075], ypr: [0, 90, 0]}
        robot: ABB IRB6400
        joints: [0, 90, 0, 0, 0, 0]
        config_arm: free
        config_elbow: free
        config_wrist: free
        config_turns: []
        move_type: joint
        speed: 100
        zone: 0
        wld_base: [90, 0]
  - type: cube
    name: Cube 0
    colour: [0, 1, 0, 1]
    material: default
    visible: true
    origin: {xyz: [100, 1550, 700], ypr: [0, 0, 0]}
    width: 1100.5
    depth: 300.5
    height: 350
paths:
  - name: main
    robot: ABB IRB6400
    moves:
      - {target: TargetPoint 0, type: joint, speed: 100, zone: 0, tool: 1, user_frame: 1}
      - {target: TargetPoint 1, type: joint, speed: 100, zone: 0, tool: 1, user_frame: 1}
      - {target: TargetPoint 2, type: joint, speed: 100, zone: 0, tool: 1, user_frame: 1}
      - {target: TargetPoint 3, type: joint, speed: 100, zone: 0, tool: 1, user_frame: 1}
      - {target: TargetPoint 5, type: joint, speed: 100, zone: 0, tool: 1, user_frame: 1}
      - {target: TargetPoint 6, type: joint, speed: 100, zone: 0, tool: 1, user_frame: 1}
      - {target: TargetPoint 7, type: joint, speed: 100, zone: 0, tool: 1, user_frame: 1}
view: {camera: iso, perspective: true, show_grid: true, show_link_frames: false}
wld_version: 100
