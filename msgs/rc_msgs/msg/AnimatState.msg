# The world asks for a decision (phases ACT, STEER, WATER) or a move (phase MOVE).
# seq numbers the world's requests within an episode from 0; every answer echoes it.
# A MOVE request always follows a decision request: its planner uses the iota values
# of the Decision with seq - 1 and the ObjectGrid with version grid_version.
uint8 PHASE_ACT=0
uint8 PHASE_STEER=1
uint8 PHASE_MOVE=2
uint8 PHASE_WATER=3

std_msgs/Header header
uint64 episode_id
uint32 step
uint32 seq
uint8 phase
uint16 x
uint16 y
# ObjectGrid class of the cell underfoot.
uint8 underfoot
bool carrying
uint64 grid_version
