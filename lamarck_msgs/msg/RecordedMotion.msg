# An individual's motion in a run's bag (topic /lamarck/motions): the evaluation of its brain
# whose fitness is the individual's fitness (the learned brain; the inherited one when not learned).
uint32 id                       # the individual's id (lamarck_msgs/Individual)
Motion motion
