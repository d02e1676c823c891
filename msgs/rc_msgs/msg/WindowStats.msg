# One window of the evolution: evaluations (one per animat of a tournament) that solved
# each map, over the window's tournaments.
std_msgs/Header header
uint64 seed
uint32 window
uint64 tournaments
uint32 evaluations
string[] maps
uint32[] solved
uint32 solved_all
