# One module of a robot body.
uint8 CORE=0
uint8 BRICK=1
uint8 HINGE=2

uint8 type        # CORE, BRICK or HINGE
uint8 rotation    # quarter turns about the attachment axis: 0 or 1 (90 degrees)
int32 parent      # index of the parent in RobotBody.modules; -1 for the core
uint8 slot        # slot of the parent: core 0 front 1 right 2 back 3 left;
                  # brick 0 front 1 left 2 right; hinge 0 attachment
int32[3] grid     # grid cell (core at the origin); filled by the producer, ignored on input
