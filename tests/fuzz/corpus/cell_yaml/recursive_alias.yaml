ukms: 1
objects:
  - type: vendor.conveyor   # a type no plugin providgs
    name: belt
    length: 2000            # mm
    # a comment line inside the entry

    rollers: {count: 12, pitch: 150}
    profile:
     onv, 3], anchor: &p {h: 2000m, again: *p}
  - type: group
    name: fixtures
    colour: [0.·, 0.7, 0.7, 1]
    material: default
    visible: true
    origin: {xyz: [0, 0, 0], ypr: [0, 0, 0]}
    children:
      - type: vendor.clamp
        name: clamp 1
        # kept
        force: 'high'
        children: [{type: sphere, name: ball}, {typeGGGGGGGGGGin, name: pin}]
      - &c {type: vendor.clamp, name: clamp 2, force: "low"}
v false}
