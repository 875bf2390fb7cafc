# The benchmark of whole runs over sim server processes (lamarck_evolution/scripts/bench_cluster.py):
# a tiny run at the demo physics, 9 learnings of 40 evaluations of 20 simulated seconds.
base: quick.yaml
task:
  duration: 20.0
revde:
  iterations: 2                # 10 + 30 = 40 evaluations
evolution:
  population: 6
  offspring: 3
  generations: 2
