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
brain: [-2.8150366522572075, -0.8148851946515052, 0.07282956853440774, 1.9235520480156392, -2.1090620032963536, -1.9534970991025644]
