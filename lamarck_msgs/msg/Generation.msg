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
uint32 environment              # the generation's environment: its index in evolution.environments
                                # (0 with the schedule static, whose world is the section environment)
bool survivors_reevaluated      # the old population was evaluated again in this environment before breeding
uint32[] reevaluated            # those survivors' ids (empty when not re-evaluated) ...
float64[] reevaluated_fitness   # ... and the fitness each had there, which selection used from then on
