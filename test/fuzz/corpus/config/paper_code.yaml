# The original code's effective behaviour, bugs included: for reproducing the numbers the paper
# published. Only what differs from paper.yaml is here; docs/paper_vs_code.md gives the evidence
# (file and line of the original) for every key.
base: paper.yaml
robot:
  inertia: original            # the URDF's inertia of the bodies behind a hinge, bugs included
physics:
  integrator: RK4              # the code's 0.0005 s RK4 (paper.yaml: Euler, chosen by measurement)
cpg:
  initial_state: 0.78539816339744831   # 0.5 * pi / 2
  output: clip                         # clip(x, -1, 1) instead of tanh
cppn:
  crossover: first_parent      # MultiNEAT mates two genomes of equal ID into the mother: no recombination
  output_choice: lowest        # argmin over the type and rotation outputs
evolution:
  mutation_probability: 1.0    # every offspring body is mutated (at least one NEAT mutation)
  darwinian_initial_write_back: true   # the Darwinian initial population kept its learned brains
