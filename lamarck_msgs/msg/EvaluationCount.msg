# What the sim servers have simulated for one learner, and what it is serving: published
# (latched) on its `evaluations_done` topic, beside its `learn` service, when it starts, when it
# starts or ends a request, and every ~count_period (a heartbeat: an evolver takes a learner that
# falls silent for a fault). An evolver's evaluations-per-second comes from these counts, and its
# Learn deadlines run from when the learner starts a request, not from when it was sent.
uint64 evaluations   # vectors the sim servers evaluated for it since it started (pieces returned)
uint32 open_requests # Learn requests it is serving
string[] started      # request_key of every named Learn request it is serving now
