# The runs behind the doc pages' commands in test/test_doc_commands.py: the bodies of config/quick.yaml
# (10 + 2 x 5 = 20 individuals, ids 0 to 19, as `make run` makes them), with the tiny runs' learning.
base: quick.yaml
task:
  duration: 2.0
revde:
  population: 4
  iterations: 2                # 4 + 12 = 16 evaluations
