# The shunting network's activity, row-major like ObjectGrid, for the grid version and
# the decision the planner used to answer the MOVE request seq.
std_msgs/Header header
uint64 episode_id
uint32 step
uint32 seq
uint64 grid_version
uint16 width
uint16 height
float64[] activity
