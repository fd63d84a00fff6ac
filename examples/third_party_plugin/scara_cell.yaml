# A pick-and-place cell with the ACME SCARA (examples/third_party_plugin): the robot
# family, its link geometry and its analytic solver all come from the out-of-tree
# plugin com.acme.ukms; the table is a core primitive (plugin ukms.primitives).
# Lengths mm, angles deg. Load it with the plugin:
#   ukms ik scara_cell.yaml --plugin-path build/plugins --pose 450 150 265 180 0 0
# - The robot stands on the floor at the world origin; its DH frame 0 is its own frame.
# - Target poses are in the robot base frame (targets on link 0). A SCARA keeps its
#   tool vertical: every target has yaw 180 (tool z down), pitch 0, and a free roll;
#   with R = Rx(yaw) Ry(pitch) Rz(roll).
# - The reach: 50 to 600 mm from the column axis; the flange from z = 450 (quill up)
#   down to z = 250 (the 200 mm stroke).
ukms: 1
objects:
  - type: cube
    name: table
    origin: {xyz: [400, 0, 100], ypr: [0, 0, 0]}
    width: 300
    depth: 600
    height: 200
  - type: acme.hex_prism
    name: blank
    colour: [0.8, 0.5, 0.2, 1]
    origin: {xyz: [450, 150, 200], ypr: [0, 0, 30]}
    across_flats: 40
    height: 60
  - type: acme.scara4
    name: ACME SCARA
    colour: [0.9, 0.9, 0.95, 1]
    column_height: 500
    link1: 325
    link2: 275
    stroke: 200
    flange_length: 50
    joints: [0, 90, 0, 0]
    home: [0, 90, 0, 0]
    children:
      - type: target
        name: above_pick
        link: 0
        origin: {xyz: [450, 150, 350], ypr: [180, 0, -30]}
        robot: ACME SCARA
      - type: target
        name: pick
        link: 0
        origin: {xyz: [450, 150, 265], ypr: [180, 0, -30]}
        robot: ACME SCARA
      - type: target
        name: above_place
        link: 0
        origin: {xyz: [400, -200, 350], ypr: [180, 0, 90]}
        robot: ACME SCARA
      - type: target
        name: place
        link: 0
        origin: {xyz: [400, -200, 265], ypr: [180, 0, 90]}
        robot: ACME SCARA
paths:
  - name: pick and place
    robot: ACME SCARA
    moves:
      - {target: above_pick, type: joint, speed: 100, zone: 0}
      - {target: pick, type: linear, speed: 200, zone: 0}
      - {target: above_pick, type: linear, speed: 500, zone: 0}
      - {target: above_place, type: joint, speed: 100, zone: 0}
      - {target: place, type: linear, speed: 200, zone: 0}
      - {target: above_place, type: linear, speed: 500, zone: 0}
view: {camera: iso, perspective: true, show_grid: true, show_link_frames: false}
