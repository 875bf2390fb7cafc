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
brain: [-2.6578072587601054, -1.2633939812117312, 0.012823333395583399, 2.1595317723038425, -2.377799232531129, -1.8781270512624033]
