# What the sim servers have simulated for one learner: published (latched) on its
# `evaluations_done` topic, beside its `learn` service, when it starts and then at most once per
# ~count_period while it learns. An evolver's evaluations-per-second comes from these counts.
uint64 evaluations   # vectors the sim servers evaluated for it since it started (pieces returned)
uint32 open_requests # Learn requests it is serving
