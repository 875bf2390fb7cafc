# A tiny evolution whose world changes (environment.test): generation 0 on flat ground, then rough
# ground, where the survivors are evaluated again.
base: test_evolution.yaml
evolution:
  generations: 3
  environment_schedule: switch
  environment_period: 1        # generation 0 in the first environment, 1 and 2 in the second
  survivors_in_new_environment: reevaluate
  environments:
    - {kind: flat}
    - {kind: rough, seed: 4, amplitude: 0.03, feature_size: 0.4, size: 6.0, resolution: 0.05}
