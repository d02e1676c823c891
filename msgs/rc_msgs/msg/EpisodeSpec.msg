# Starts an episode. Episode ids only grow: a node never goes back to a lower id.
uint8 MAP_CUSTOM=0
uint8 MAP_BRIDGED=1
uint8 MAP_NARROW=2
uint8 MAP_WIDE=3
uint8 MAP_DYNAMIC=4

uint8 WALL_NONE=0
uint8 WALL_AFTER_BRIDGE_CELLS=1
uint8 WALL_AT_STEP=2

std_msgs/Header header
uint64 episode_id
uint8 map_kind
# With cells empty, the world generates an instance of map_kind (not MAP_CUSTOM) from
# map_seed with its own map parameters. Otherwise cells (row-major classes, width x
# height) and the start and wall fields give the instance.
uint64 map_seed
uint16 width
uint16 height
uint8[] cells
uint16 start_x
uint16 start_y
uint8 wall_trigger
uint32 wall_trigger_value
uint16 wall_column
uint16 wall_top
uint16 wall_length
uint32 step_limit
# The animat's genome (flat weights, see the README); empty: the decision node's own.
float64[] genome
uint8 hidden
bool biases
# The episode's tie stream: the planner breaks ties between equally active neighbours
# with word `step` of SplitMix64 from this seed when its shunting.move_ties is random
# (rc_shunting::tie_draw); unused when ties go to the first neighbour.
uint64 tie_seed
