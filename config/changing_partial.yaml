# changing.yaml's experiment with partial inheritance: run with mode lamarckian, a newborn's
# learned change is written back by half (w + 0.5 (w' - w)) into its brain genotype.
base: changing.yaml
evolution:
  inheritance: fraction
  inheritance_amount: 0.5
