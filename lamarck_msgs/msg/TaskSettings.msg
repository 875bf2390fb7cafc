# The point-navigation task of one evaluation.
float64 duration                # simulated seconds
float64 control_rate            # Hz
float64 sample_rate             # Hz
geometry_msgs/Point[] targets   # visited in order; z is ignored
float64 target_tolerance        # half side of the box around a target (m)
float64 path_penalty            # omega of the fitness
float64 steering_exponent       # g = ((pi - |theta|) / pi) ^ exponent
bool steering                   # steer toward the targets
string control_timing          # "delayed" (first control after one period, steering by the previous sample) or "immediate"
