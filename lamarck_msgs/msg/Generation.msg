# One generation's population and its statistics (fitness after learning unless said).
uint32 index
uint32[] population             # ids of the individuals alive after selection
uint32[] offspring              # ids born in this generation
float64 best_fitness
float64 mean_fitness
float64 median_fitness
float64 mean_fitness_before     # of the offspring, before learning
float64 mean_learning_delta     # of the offspring: after minus before
uint64 evaluations              # simulations spent in the run so far
float64 wall_seconds            # wall time spent in the run so far (this process and earlier ones)
float64 diversity               # mean tree edit distance over all pairs of the population
MorphologicalTraits mean_traits # the population's mean traits
float64 mean_tree_distance_to_parent  # of the offspring (NaN in generation 0)
