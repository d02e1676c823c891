uint8 SUCCESS=0
uint8 DROWNED=1
uint8 TRAPPED=2
uint8 TIMED_OUT=3
uint8 STALLED=4

std_msgs/Header header
uint64 episode_id
uint8 outcome
uint32 steps
uint32 bridges
# The start cell, then the cell after every move.
uint16[] path_x
uint16[] path_y
rc_msgs/EpisodeEvent[] events
# Messages the world dropped during the episode (stale, duplicated or foreign).
uint32 dropped
