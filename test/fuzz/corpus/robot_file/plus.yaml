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
brain: [4.196645161772733, 1.6203914681868279, -0.9593586996586345, 0.15180079032582586, 0.86814537363781, 0.2685569730181068, 0.91701921325728, -0.2841337933792542, -2.1499676989246397, 0.11268454800428561]
