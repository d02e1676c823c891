//! Maps for the planner's map-planning tests: random maps with unknown cells on a turned
//! origin, the plans the library makes on them in process, and both as the rclpy nav2
//! client (`tests/interop/rclpy_nav2_client.py`) takes and reports them.

use rand::SeedableRng;
use rc_maps::GridMap;
use rc_maps::{MapFrame, MapPlan, OccupancyRules, SettledGoal};
use rc_msgs::standard::builtin_interfaces::Time;
use rc_msgs::standard::geometry_msgs::{Point, Pose, Quaternion};
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid, Path};
use rc_msgs::standard::std_msgs::Header;
use rc_shunting::{PlannerKind, ShuntingParams};

/// A random map of `width` x `height` (seed 11, 10% obstacles, every 97th cell from the 13th
/// unknown, 0.25 m cells, the origin at (-3, 2) turned by 0.3 rad), with `free` cells free.
pub fn random_map(width: u16, height: u16, free: &[(usize, usize)]) -> OccupancyGrid {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let grid = GridMap::random(width, height, 0.10, &mut rng);
    let mut data: Vec<i8> = grid
        .blocked
        .iter()
        .enumerate()
        .map(|(i, &b)| {
            if b {
                100
            } else if i % 97 == 13 {
                -1
            } else {
                0
            }
        })
        .collect();
    for &(x, y) in free {
        data[y * width as usize + x] = 0;
    }
    let half = 0.15f64;
    OccupancyGrid {
        header: Header {
            frame_id: "map".into(),
            ..Default::default()
        },
        info: MapMetaData {
            resolution: 0.25,
            width: width as u32,
            height: height as u32,
            origin: Pose {
                position: Point {
                    x: -3.0,
                    y: 2.0,
                    z: 0.0,
                },
                orientation: Quaternion {
                    x: 0.0,
                    y: 0.0,
                    z: half.sin(),
                    w: half.cos(),
                },
            },
            ..Default::default()
        },
        data,
    }
}

/// The whole plan (path, and the field with its landscape grid) the library makes in
/// process.
pub fn map_plan(
    map: &OccupancyGrid,
    kind: PlannerKind,
    start: &Pose,
    goal: &Pose,
) -> Result<(SettledGoal, MapPlan), u16> {
    let frame = MapFrame::from_msg(map, &OccupancyRules::default()).unwrap();
    frame
        .plan(
            kind,
            &ShuntingParams::default(),
            start,
            goal,
            Time::default(),
        )
        .map_err(|e| e.code())
}

/// A map as `tests/interop/rclpy_nav2_client.py` takes it.
pub fn map_json(
    m: &OccupancyGrid,
    goals: serde_json::Value,
    topic_goal: serde_json::Value,
) -> serde_json::Value {
    let o = m.info.origin;
    serde_json::json!({
        "width": m.info.width,
        "height": m.info.height,
        "resolution": m.info.resolution,
        "origin": [o.position.x, o.position.y, o.orientation.z, o.orientation.w],
        "data": m.data,
        "goals": goals,
        "topic_goal": topic_goal,
    })
}

/// A path as the rclpy client reports it: `[x, y, z, qx, qy, qz, qw]` per pose.
pub fn path_json(p: &Path) -> serde_json::Value {
    p.poses
        .iter()
        .map(|s| {
            let (q, r) = (s.pose.position, s.pose.orientation);
            serde_json::json!([q.x, q.y, q.z, r.x, r.y, r.z, r.w])
        })
        .collect()
}

/// The pose of cell (`x`, `y`)'s centre on `map`, unturned: what the rclpy client sends.
pub fn cell_pose(map: &OccupancyGrid, x: u16, y: u16) -> Pose {
    let frame = MapFrame::from_msg(map, &OccupancyRules::default()).unwrap();
    let mut pose = frame.pose_of(rc_lattice::Cell::new(x, y));
    pose.orientation = Quaternion::default();
    pose
}

/// A pose's position as the rclpy client takes it: `[x, y]`.
pub fn xy(pose: &Pose) -> serde_json::Value {
    serde_json::json!([pose.position.x, pose.position.y])
}
