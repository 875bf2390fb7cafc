# A spider: four two-joint legs; the hip swings horizontally (rotated 90 degrees), the knee lifts.
name: spider
body:
  - {type: core}
  - {type: hinge, parent: 0, slot: front, rotation: 90}
  - {type: hinge, parent: 0, slot: right, rotation: 90}
  - {type: hinge, parent: 0, slot: back, rotation: 90}
  - {type: hinge, parent: 0, slot: left, rotation: 90}
  - {type: hinge, parent: 1, rotation: 90}
  - {type: hinge, parent: 2, rotation: 90}
  - {type: hinge, parent: 3, rotation: 90}
  - {type: hinge, parent: 4, rotation: 90}
brain: [4.53386, -4.20576, 0.118434, 1.47343, -2.87631, -0.324308, -1.67026, 5.11263, -2.48697, -2.11015, -2.00151, 0.10011, -2.61456, 1.15782, -0.301444, 1.16966, 2.52239, 0.391639]
