# A snake: four hinges in a chain behind the core, bending in the vertical plane.
name: snake
body:
  - {type: core}
  - {type: hinge, parent: 0, slot: front}
  - {type: brick, parent: 1}
  - {type: hinge, parent: 2, slot: front}
  - {type: brick, parent: 3}
  - {type: hinge, parent: 4, slot: front}
  - {type: brick, parent: 5}
  - {type: hinge, parent: 6, slot: front}
  - {type: brick, parent: 7}
brain: [-0.0563932, 0.21624, -0.472411, 1.96841, 5.74307, -2.25032, -4.19093]
