# A pilot of the original code's experiment that fits one 2-core machine: the study command
# (scripts/run_study.sh) runs its four systems over a few seeds in about an hour. docs/study.md
# gives what each reduction does to the experiment, measured here.
#
# Kept from paper_code.yaml: the body variation (a copy of the first parent's genome, every
# newborn mutated, MultiNEAT's operators with their severe no-op), the CPG, the task (40 s, both
# targets), the fitness and every rule of selection and inheritance.
# Reduced:
#   physics  Euler at 0.002 s with hinge armature 0.002 (quick.yaml's demo physics), 16 times
#            cheaper than the code's 0.0005 s RK4; the timestep study ranks robots under it as
#            the reference does (Spearman 0.97) but moves a fitness by 0.013 (median).
#   RevDE    2 iterations: 10 + 30 = 40 evaluations per newborn instead of 280.
#   size     10 bodies, 5 newborns per generation, 8 generations: 10 + 7 x 5 = 45 bodies a run
#            instead of 775.
base: paper_code.yaml
physics:
  timestep: 0.002
  integrator: Euler
  armature: 0.002
revde:
  iterations: 2                # 10 + 30 = 40 evaluations
evolution:
  population: 10
  offspring: 5
  generations: 8               # 10 + 7 x 5 = 45 bodies per run
