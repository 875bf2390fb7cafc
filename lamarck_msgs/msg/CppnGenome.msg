# The body genotype of one robot: a NEAT-style CPPN, as flat arrays (lamarck_core's
# CppnGenomeRecord, field for field; CppnGenome::fromRecord validates it).
#
# Nodes: ids 0..4 are the inputs (0 the constant 1, then x, y, z, chain length), ids 5..9 the
# outputs (empty, brick, hinge, rotation 0, rotation 90), ids from 10 on hidden nodes. One of
# inputs 0 and 4 has KIND_BIAS: the input MultiNEAT's structural rules treat as the bias (the
# chain length in the original code). Inputs carry activation LINEAR, outputs TANH. Each node
# has a slope A (tanh(A x), 2 exp(-A x^2) - 1, sin(A x)); an empty node_slopes (bags made before
# slopes) means every slope is 1.
# Links: the network is acyclic (disabled links included); innovation numbers are those of the
# run's innovation database. Nodes may come in any order (producers send them by id); links come
# in the genome's own order, the order they were made in, which mutation depends on.

uint8 KIND_INPUT=0
uint8 KIND_BIAS=1
uint8 KIND_OUTPUT=2
uint8 KIND_HIDDEN=3

uint8 ACTIVATION_TANH=0
uint8 ACTIVATION_SIGNED_STEP=1
uint8 ACTIVATION_SIGNED_GAUSS=2
uint8 ACTIVATION_SIGNED_SINE=3
uint8 ACTIVATION_LINEAR=4

uint32[] node_ids
uint8[] node_kinds          # KIND_*
uint8[] node_activations    # ACTIVATION_*
float64[] node_slopes       # A of each node's activation

uint32[] link_innovations
uint32[] link_from          # node id
uint32[] link_to            # node id
float64[] link_weights
bool[] link_enabled
