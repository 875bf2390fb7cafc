# What a run is: recorded once, first in its bag.
string mode                     # lamarckian, darwinian or fixed_body
uint64 seed
string config_yaml              # every parameter of the run
string started                  # wall-clock start, ISO 8601 (UTC)
