# The full RevDE budget (280 evaluations) on a shortened task, for the learn command's test.
base: paper.yaml
task:
  duration: 2.0
