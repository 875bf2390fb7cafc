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
brain: [-0.5429279221387595, 1.2540808272874782, -0.07429032941865418, 2.032196443625292, 4.364706570712818, -2.4918621496499425, -6.059751624734684]
