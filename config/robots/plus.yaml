# The "+" robot of the paper's figure: a hinge and a brick on each side of the core.
name: plus
body:
  - {type: core}
  - {type: hinge, parent: 0, slot: front, rotation: 0}
  - {type: hinge, parent: 0, slot: right, rotation: 0}
  - {type: hinge, parent: 0, slot: back, rotation: 0}
  - {type: hinge, parent: 0, slot: left, rotation: 0}
  - {type: brick, parent: 1}
  - {type: brick, parent: 2}
  - {type: brick, parent: 3}
  - {type: brick, parent: 4}
brain: [2.71761, 0.745304, -0.384467, -0.244177, 0.079867, -0.225277, 0.982241, -0.132654, -1.5424, 0.282412]
