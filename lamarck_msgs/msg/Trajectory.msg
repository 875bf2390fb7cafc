# A robot's path at the sample rate (task.sample_rate): what its fitness was computed from. The
# whole state, for replay, is the individual's Motion (lamarck_msgs/RecordedMotion).
float64[] time                  # simulated time of each sample (s)
geometry_msgs/Point[] core      # core position of each sample (m)
