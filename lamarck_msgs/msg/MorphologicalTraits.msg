# The eight morphological traits of a body (Miras et al. 2018; docs/reference.md). Each is in
# [0, 1] but size, the number of modules.
float64 branching
float64 limbs
float64 length_of_limbs
float64 coverage
float64 joints
float64 proportion
float64 size
float64 symmetry
