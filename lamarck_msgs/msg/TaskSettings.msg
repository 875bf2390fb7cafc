# The task of one evaluation.
string kind                     # point_navigation, undirected_locomotion or directed_locomotion
float64 duration                # simulated seconds
float64 control_rate            # Hz
float64 sample_rate             # Hz
geometry_msgs/Point[] targets   # visited in order; z is ignored
float64 target_tolerance        # half side of the box around a target (m)
float64 path_penalty            # omega of the fitness
float64 steering_exponent       # g = ((pi - |theta|) / pi) ^ exponent
bool steering                   # steer toward the targets
string control_timing          # "delayed" (first control after one period, steering by the previous sample) or "immediate"
float64 heading                 # directed_locomotion: the direction (rad from +x toward +y)
float64 lateral_penalty         # directed_locomotion: per metre of drift across the heading
