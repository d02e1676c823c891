//! Planning on maps with the shunting field (`rc_shunting`): what a robot or a
//! path-finding benchmark asks of it, with nothing of the river-crossing task.
//!
//! - [`GridMap`]: the Moving AI `.map`/`.scen` formats, and generators of random, rooms
//!   and maze maps with scenarios whose optimal lengths come from an exact search.
//! - [`GoalField`], [`plan`]: start-to-goal paths on a general grid, by the field or a
//!   wavefront, kept warm between plans to one goal.
//! - [`shortcut`]: a planned path straightened within line of sight, or pulled taut
//!   within its route first ([`tighten`]).
//! - [`MapFrame`]: planning on a ROS map (`nav_msgs/OccupancyGrid`) between two poses, for
//!   the planner node's topics and nav2's `ComputePathToPose` action.
//! - [`tf`]: the robot's pose from TF's transforms, as nav2 finds the start.
//! - [`inflation`]: a map's obstacles inflated as nav2's costmaps inflate them.
//!
//! ```
//! use rc_lattice::Cell;
//! use rc_maps::{GridMap, plan};
//! use rc_shunting::{Corners, PlannerKind, ShuntingParams};
//!
//! // A 6 x 3 room with a wall down its middle, open at the bottom.
//! let map = GridMap::parse("type octile\nheight 3\nwidth 6\nmap\n..@...\n..@...\n......\n")?;
//! let (start, goal) = (Cell::new(0, 0), Cell::new(5, 0));
//! let params = ShuntingParams::default();
//! let path = plan(PlannerKind::Shunting, &map, (start, goal), &params, Corners::Avoid, 50)?;
//! assert!(path.reached);
//! assert_eq!(path.path.first(), Some(&start));
//! // Round the wall's foot: no cell of the path is in the wall.
//! assert!(path.path.iter().all(|c| !(c.x == 2 && c.y < 2)));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

pub mod inflation;
mod movingai;
mod occupancy;
mod route;
mod shortcut;
pub mod tf;

pub use movingai::*;
pub use occupancy::*;
pub use route::*;
pub use shortcut::*;
