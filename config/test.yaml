# Short runs for the integration tests: the paper's protocol, scaled down.
base: paper.yaml
task:
  duration: 4.0
