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
brain: [-0.73107338017694579, 0.766688287526329, 0.12619802660956578, 2.526573374138541, 4.9258839442127202, -2.3555249162997853, -5.1698863125550503]
