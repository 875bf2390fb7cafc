# The paper's experiment: every parameter of the suite, in one place. Where the paper describes
# a behaviour, this file follows the paper; where it is silent, the original code's choice.
# config/paper_code.yaml reproduces the original code's effective behaviour, bugs included.
# docs/reference.md gives every parameter and formula, docs/paper_vs_code.md the evidence for
# each choice. Other configurations name this file as their `base` and change a few keys.
# How a run is deployed (simulation threads, Learn requests in flight) is not part of the
# experiment: those are parameters of the nodes and arguments of the launch files.

robot:                         # RoboGen "v1" modules
  max_modules: 10
  core_size: [0.089, 0.089, 0.0603]
  core_mass: 0.250
  core_slot_offset: 0.0445
  brick_size: [0.06288625, 0.06288625, 0.0603]
  brick_mass: 0.030
  brick_slot_offset: 0.031443125
  hinge_frame_size: [0.018, 0.053, 0.0165891]
  hinge_frame_mass: 0.011
  hinge_frame_offset: 0.04525
  hinge_servo1_size: [0.0583, 0.0512, 0.020]
  hinge_servo1_mass: 0.058
  hinge_servo2_size: [0.002, 0.053, 0.053]
  hinge_servo2_mass: 0.020
  hinge_servo_offset: 0.0299
  hinge_joint_offset: 0.0119
  hinge_range: 1.047197551     # rad each side
  hinge_effort: 0.948013269    # N m
  hinge_velocity: 6.338968228  # rad/s
  # The core's rigid body (core, bricks and hinge frames joined to it without a hinge) weighs
  # what its geoms' volume gives at 1000 kg/m^3, as in the original code (the paper gives no
  # masses); "modules" uses the module masses above.
  root_body_mass: density
  root_body_density: 1000.0
  # The bodies behind a hinge: "exact" inertia from their boxes; the original code's URDF kept
  # only part of the parallel-axis terms and turned boxes about the wrong axes ("original",
  # paper_code.yaml). A bug is not the experiment, so the paper's profile keeps exact inertia.
  inertia: exact

physics:
  # Chosen by measurement (docs/timestep_study.md): Euler at 0.0005 s ranks robots and moves
  # fitness as little as the reference's own noise, 4 times faster than the 0.0005 s RK4 of the
  # paper's code (paper_code.yaml keeps RK4).
  timestep: 0.0005
  integrator: Euler
  armature: 0.0
  kp: 1.0
  kv: 0.05
  friction: [0.7, 0.1, 0.1]            # robot geoms (sliding, torsional, rolling)
  actuator_force_limited: false        # true: both actuators of a hinge within +-robot.hinge_effort
  gravity: -9.81
  ground_size: 20.0                    # side of the ground plane (flat and slope)

environment:                           # the ground (docs/environments.md)
  kind: flat                           # flat | rough | slope
  friction: [1.0, 0.005, 0.0001]       # MuJoCo's default; a contact takes the larger: slides at 1.0

cpg:
  initial_state: 0.70710678118654752   # sqrt(2)/2 (the paper's text; its code used 0.785)
  neighbour_distance: 2
  output: tanh                         # joint target = tanh(x) (eq. 2 of the paper); the code clipped
  output_limit: 1.0                    # rad
  stacked_hinges: separate             # hinges stacked in one 2D cell each learn their own weights (the code)

task:
  kind: point_navigation       # the paper's task; or undirected_locomotion, directed_locomotion (beyond the paper)
  duration: 40.0
  control_rate: 5.0
  sample_rate: 5.0
  targets: [[1.0, -1.0], [0.0, -2.0]]
  target_tolerance: 0.1        # the code's 0.1 m box (the text says 0.01 m)
  path_penalty: 0.1
  steering_exponent: 7.0
  steering: true
  control_timing: delayed      # first control at 0.2 s, steering by the previous sample (the code)
  heading: -1.5707963267948966 # directed_locomotion: toward -y (rad from +x toward +y)
  lateral_penalty: 1.0         # directed_locomotion: per metre of drift across the heading

brain:
  grid_size: 21                # 21 x 21 cells x 14 weights (the text; the code used 22); the core's cell
                               # is used only by a hinge straight above or below the core
  init_sigma: 1.0
  mutation_probability: 0.8
  mutation_sigma: 0.5

cppn:                          # MultiNEAT settings of the paper's code
  add_link_prob: 0.08
  remove_link_prob: 0.02
  add_neuron_prob: 0.01
  mutate_weights_prob: 0.90
  max_weight: 8.0
  weight_mutation_max_power: 0.2
  weight_replacement_max_power: 1.0
  mutate_activation_prob: 0.03
  weight_replacement_rate: 0.2   # MultiNEAT's default: the share of links a weight mutation redraws
  severe_mutation_prob: 0.25     # MultiNEAT's default; its "severe" weight mutation changes nothing
  min_activation_slope: 0.05     # hidden nodes' slope A ~ U(0.05, 6) (the code); outputs 3.025
  max_activation_slope: 6.0
  mutate_slope_prob: 0.0         # the code's MutateActivationAProb: slopes never mutate
  slope_mutation_max_power: 0.5
  mutation_operator: multineat   # MultiNEAT 0.10's operators as they ran, quirks included (the code)
  bias_input: chain_length       # MultiNEAT's bias is the last input, the chain length (the code)
  initial_mutations: 10
  crossover: neat              # NEAT crossover (the paper); the code's was a copy of the first parent
  output_choice: highest       # the paper; the code took the lowest output
  core_slot_order: [front, left, back, right]   # the code's development order

revde:
  population: 10
  initial_sigma: 0.5
  scaling_factor: 0.5
  crossover_rate: 0.9
  iterations: 10               # 10 + 9 x 30 = 280 evaluations
  triples: permutations        # member i with two independent permutations (the code)
  force_one_dimension: false   # eq. de2 and the code have no forced crossover dimension

evolution:
  population: 50
  offspring: 25
  generations: 30               # including the initial one: 50 + 29 x 25 = 775 bodies
  tournament_size: 2
  distinct_parents: true        # the two parents are two individuals (the code)
  crossover_probability: 0.8    # of the body genomes (the paper's table)
  mutation_probability: 0.8     # of the body genome (the paper's table)
  brain_parent: before_learning # the parent with the better fitness before learning gives the brain (the code)
  darwinian_initial_write_back: false   # the paper: no Darwinian individual inherits learned weights
  inheritance_twin: true        # a measurement beyond the paper: each learned newborn of generation 1
                                # onwards is evaluated once more with its brain parent's learned change
                                # handled the other way (docs/inheritance_twin.md); changes no result
  environment_schedule: static  # every generation in the section environment (docs/environments.md)
  survivors_in_new_environment: keep    # when the schedule changes the world: keep | reevaluate

recording:                      # what the bag keeps besides the results (changes no result)
  motion_rate: 25               # Hz of each individual's whole recorded state, for replay in rviz; 0: none
