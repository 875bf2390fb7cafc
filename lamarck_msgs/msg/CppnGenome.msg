# The body genotype of one robot: a NEAT-style CPPN, as flat arrays (lamarck_core's
# CppnGenomeRecord, field for field; CppnGenome::fromRecord validates it).
#
# Nodes: ids 0..4 are the inputs (0 the bias, then x, y, z, chain length), ids 5..9 the outputs
# (empty, brick, hinge, rotation 0, rotation 90), ids from 10 on hidden nodes. Inputs carry
# activation LINEAR, outputs TANH.
# Links: the network is acyclic (disabled links included); innovation numbers are those of the
# run's innovation database. Genes may come in any order (producers send nodes by id and links
# by innovation number).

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

uint32[] link_innovations
uint32[] link_from          # node id
uint32[] link_to            # node id
float64[] link_weights
bool[] link_enabled
