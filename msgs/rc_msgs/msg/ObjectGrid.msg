# The world's object grid: the class of every cell. Row-major from the top-left cell
# (x grows to the right, y grows downwards, as in the paper's figures).
uint8 GRASS=0
uint8 RESOURCE=1
uint8 STONE=2
uint8 WATER=3
uint8 TRAP=4

std_msgs/Header header
uint64 episode_id
uint32 step
# Bumped on every change of the grid within an episode (0 at the start).
uint64 version
uint16 width
uint16 height
uint8[] cells
