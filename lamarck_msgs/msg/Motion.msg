# The whole simulated state of one evaluation at a fixed rate: enough to replay the robot
# (forward kinematics of its compiled model) without simulating it again.
float64 rate                    # samples per simulated second; 0: nothing recorded
float64[] time                  # simulated time of each sample (s)
uint32 qpos_width               # MuJoCo qpos values per sample: the free joint (x, y, z, qw, qx, qy, qz), then hinge angles
float64[] qpos                  # qpos_width values per sample
