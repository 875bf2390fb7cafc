# Progress of a running evolution, for a person watching (published on the evolver's `progress`
# topic; not recorded in the bag).
string mode
uint32 generation               # 0-based index of the generation being learned, or just selected
uint32 generations              # generations in the run, the initial population included
uint32 individuals_done         # learned so far in this generation
uint32 individuals_total        # to learn in this generation
float64 best_fitness            # best fitness after learning so far (population and newborns)
float64 mean_fitness            # mean fitness of the last selected population (0 before the first)
float64 evaluations_per_second  # vectors the sim servers evaluated for the run's learners (their
                                # evaluations_done topics) over this process's wall time so far
float64 eta_seconds             # estimated wall time left in the run; -1 while unknown
float64 eta_generation_seconds  # estimated wall time left in this generation; -1 while unknown
bool finished                   # the run is complete: the last message of the run
