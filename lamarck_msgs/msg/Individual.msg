# One robot ever made in a run: its genotypes, body, brain and what learning did.
uint32 id                       # unique in the run, in order of birth
uint32 generation               # 0: the initial population
uint32[] parent_ids             # [first tournament winner, second]; empty in generation 0
CppnGenome body_genome
uint32 brain_grid_size          # G of the brain genotype
float64[] brain_genotype        # (G*G-1) x 14, row-major: the genotype passed on to offspring
                                # (after write-back in the Lamarckian system)
RobotBody body                  # the developed body
CpgWeights inherited            # weights read from the genotype at birth
CpgWeights learned              # the best weights found by learning
bool was_learned                # false for a body without hinges (fitness 0, not learned)
float64 fitness_before          # fitness of the inherited weights
float64 fitness_after           # fitness of the learned weights: the individual's fitness
uint32 evaluations              # simulations spent on learning
float64[] learning_curve        # best fitness after each RevDE iteration
Trajectory trajectory           # the path of the learned brain
MorphologicalTraits traits      # of the body
int32 tree_distance_to_parent   # tree edit distance to the fitter parent's body; -1 in generation 0
float64 written_back            # fraction of the learned change written into brain_genotype
                                # (evolution.inheritance): 0 none (Darwinian), 1 the learned weights
bool has_twin                   # an inheritance twin was evaluated: generation 1 onwards, a body with
                                # hinges, evolution.inheritance_twin on
CpgWeights twin                 # the twin brain's weights as this body reads them: the brain it would
                                # have been born with had its brain parent's learned change been
                                # handled the other way (removed if it was written back, added if
                                # not), with the same mutation noise
float64 fitness_twin            # fitness of the twin weights on this body (0 without a twin)
float64 inheritance_gain        # fitness with the brain parent's learned change minus fitness
                                # without it (0 without a twin)
