# The quick demo of `make run`: one run of each system (the README gives its time on 2 cores).
#
# A small protocol (population 10, 5 offspring, 3 generations, RevDE with 100 evaluations),
# and demo physics: Euler at 0.002 s with hinge armature 0.002, about 16 times faster than the
# 0.0005 s RK4 of the paper's code and 4 times faster than paper.yaml's Euler at 0.0005 s. The
# timestep study (docs/timestep_study.md) shows what that costs: it ranks robots like the
# reference (Spearman 0.97) but moves fitness by 0.013 (median), ten times the reference's own
# noise, so it is for demonstrations, not for results.
base: paper.yaml
physics:
  timestep: 0.002
  integrator: Euler
  armature: 0.002
revde:
  iterations: 4                # 10 + 3 x 30 = 100 evaluations
evolution:
  population: 10
  offspring: 5
  generations: 3               # 10 + 2 x 5 = 20 bodies per run
