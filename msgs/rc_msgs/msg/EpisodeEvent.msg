# Something that changed the world or the animat. For WALL_MOVED, x is the wall's
# column and y its new top row.
uint8 PICKED_UP=0
uint8 PUT_DOWN=1
uint8 BRIDGED=2
uint8 WALL_MOVED=3

uint8 kind
uint32 step
uint16 x
uint16 y
