# The decision network's output for one AnimatState: the action and the iota value
# (-1, 0, +1) of each class. Grass always has iota 0.
int8 PUT_DOWN=-1
int8 NONE=0
int8 PICK_UP=1

std_msgs/Header header
uint64 episode_id
uint32 step
# The AnimatState.seq this answers.
uint32 seq
int8 action
int8 iota_resource
int8 iota_stone
int8 iota_water
int8 iota_trap
