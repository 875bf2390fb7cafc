# A robot's path at the sample rate.
float64[] time                  # simulated time of each sample (s)
geometry_msgs/Point[] core      # core position of each sample (m)
uint32 qpos_width               # MuJoCo qpos values per sample
float64[] qpos                  # the full state of each sample (free joint, then hinge angles), for replay
