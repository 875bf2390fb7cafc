# A world that changes, for the question the paper leaves open: does Lamarckism still help when
# the environment changes from one generation to the next? (docs/changing_environments.md)
#
# pilot.yaml's reduced protocol (demo physics, 40 RevDE evaluations per newborn) at a smaller
# size (8 bodies, 4 newborns per generation, 6 generations: 28 bodies per run), in a world that
# alternates every 2 generations between the flat floor and rough ground (a height field with
# bumps of up to 3 cm about 0.4 m apart). When the world changes, the survivors are evaluated
# again in the new one (their brains as they are, without learning), so selection compares them
# with the newborns on the same ground.
#
# The systems: lamarckian and darwinian with this file, and a partial-inheritance system with
# changing_partial.yaml (half of the learned change written back).
base: pilot.yaml
evolution:
  population: 8
  offspring: 4
  generations: 6               # 8 + 5 x 4 = 28 bodies per run
  environment_schedule: alternate
  environment_period: 2        # generations 0-1 flat, 2-3 rough, 4-5 flat
  survivors_in_new_environment: reevaluate
  environments:
    - {kind: flat}
    - {kind: rough, seed: 4, amplitude: 0.03, feature_size: 0.4, size: 6.0, resolution: 0.05}
