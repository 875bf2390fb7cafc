# The weight vector of one CPG network, in the order its body defines: internal weights of the
# oscillators (one per distinct 2D hinge cell, hinge order), then the couplings (README, "CPG").
float64[] weights
