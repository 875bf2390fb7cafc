# A tiny evolution for the integration tests: 4 + 2 bodies, 16 evaluations of 2 s each.
base: test.yaml
task:
  duration: 2.0
revde:
  population: 4
  iterations: 2                # 4 + 12 = 16 evaluations
evolution:
  population: 4
  offspring: 2
  generations: 2               # the initial population and one generation of offspring
