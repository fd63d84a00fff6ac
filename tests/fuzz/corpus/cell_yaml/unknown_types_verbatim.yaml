ukms: 1
objects:
  - type: vendor.conveyor   # a type no plugin provides
    name: belt
    length: 2000            # mm
    # a comment line inside the entry

    rollers: {count: 12, pitch: 150}
    profile:
      - [0, 0]
      - [10, 5]
    note: |
      two lines
      of text
    children:
      - type: cube
        name: on belt
        width: 10
      - {type: vendor.sensor, name: eye, range: 300}   # flow, inside a placeholder
    # the last line of the conveyor
  - {type: vendor.fence, name: fence,
     panels: [1, 2, 3], anchor: &p {h: 2000}, again: *p}
  - type: group
    name: fixtures
    colour: [0.7, 0.7, 0.7, 1]
    material: default
    visible: true
    origin: {xyz: [0, 0, 0], ypr: [0, 0, 0]}
    children:
      - type: vendor.clamp
        name: clamp 1
        # kept
        force: 'high'
        children: [{type: sphere, name: ball}, {type: vendor.pin, name: pin}]
      - &c {type: vendor.clamp, name: clamp 2, force: "low"}
view: {camera: iso, perspective: true, show_grid: true, show_link_frames: false}
