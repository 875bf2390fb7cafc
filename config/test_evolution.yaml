# A tiny evolution for the integration tests: 6 + 3 bodies, 40 evaluations of 2 s each.
base: test.yaml
task:
  duration: 2.0
revde:
  iterations: 2                # 10 + 30 = 40 evaluations
evolution:
  population: 6
  offspring: 3
  generations: 2               # the initial population and one generation of offspring
  max_in_flight: 3
