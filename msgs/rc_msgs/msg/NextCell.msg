# The planner's answer to a MOVE request: the cell to move to (an 8-neighbour of the
# animat, or its own cell to stay).
std_msgs/Header header
uint64 episode_id
uint32 step
uint32 seq
uint16 x
uint16 y
