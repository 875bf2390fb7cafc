# Progress of a running evolution, for a person watching.
string mode
uint32 generation
uint32 generations
uint32 individuals_done         # learned so far in this generation
uint32 individuals_total        # to learn in this generation
float64 best_fitness
float64 mean_fitness
float64 evaluations_per_second
float64 eta_seconds             # estimated wall time left
