# Short runs for the integration tests: the paper's protocol, scaled down.
base: paper.yaml
task:
  duration: 4.0
revde:
  iterations: 3                # 10 + 2 x 30 = 70 evaluations
