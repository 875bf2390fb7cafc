# A "T": a tail whose hinge is rotated 90 degrees (it swings sideways) and two legs.
name: tee
body:
  - {type: core}
  - {type: hinge, parent: 0, slot: back, rotation: 90}
  - {type: hinge, parent: 0, slot: left}
  - {type: hinge, parent: 0, slot: right}
  - {type: brick, parent: 1}
  - {type: brick, parent: 2}
  - {type: brick, parent: 3}
brain: [-2.19393, -0.938485, -0.239051, 1.655, -3.33592, -1.27397]
