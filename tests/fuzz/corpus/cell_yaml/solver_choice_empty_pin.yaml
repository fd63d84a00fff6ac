ukms: 1
objects:
  - {type: robot.gpf, name: arc}
solver_choice: {arc: ""}
