//! The Rust mirrors' CDR bytes decode, field for field, with the `.msg` definitions in
//! an independent decoder (rosbags, from PyPI, with an empty type store), and rosbags
//! re-serialises them to the same bytes.

use std::path::Path;
use std::process::Command;

use rc_msgs::Message;
use rc_msgs::cdr::to_cdr;
use rc_msgs::rc::*;
use rc_msgs::standard::builtin_interfaces::{Duration, Time};
use rc_msgs::standard::geometry_msgs::{Point, Pose, PoseStamped, Quaternion, Vector3};
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid, Path as NavPath};
use rc_msgs::standard::rosgraph_msgs::Clock;
use rc_msgs::standard::std_msgs::{ColorRGBA, Header};
use rc_msgs::standard::visualization_msgs::{Marker, MarkerArray, MeshFile, UVCoordinate};
use serde_json::Value;

fn header(sec: i32) -> Header {
    Header {
        stamp: Time {
            sec,
            nanosec: 250_000_000,
        },
        frame_id: "map".into(),
    }
}

fn pose(x: f64) -> Pose {
    Pose {
        position: Point { x, y: -2.5, z: 0.0 },
        orientation: Quaternion::default(),
    }
}

struct Samples(Vec<(String, Vec<u8>, Value)>);

impl Samples {
    fn add<M: Message>(&mut self, m: M) {
        let bytes = to_cdr(&m).unwrap();
        let json = serde_json::to_value(&m).unwrap();
        self.0.push((M::TYPE.to_string(), bytes, json));
    }
}

fn samples() -> Samples {
    let mut s = Samples(Vec::new());
    s.add(ObjectGrid {
        header: header(1),
        episode_id: 1 << 40,
        step: 7,
        version: 3,
        width: 3,
        height: 2,
        cells: vec![0, 1, 2, 3, 4, 0],
    });
    s.add(AnimatState {
        header: header(2),
        episode_id: 9,
        step: 4,
        seq: 11,
        phase: AnimatState::PHASE_WATER,
        x: 12,
        y: 19,
        underfoot: ObjectGrid::WATER,
        carrying: true,
        grid_version: 2,
    });
    s.add(Decision {
        header: header(3),
        episode_id: 9,
        step: 4,
        seq: 11,
        action: Decision::PUT_DOWN,
        iota_resource: 1,
        iota_stone: 0,
        iota_water: -1,
        iota_trap: -1,
    });
    s.add(ActivityLandscape {
        header: header(4),
        episode_id: 9,
        step: 4,
        seq: 12,
        grid_version: 2,
        width: 2,
        height: 2,
        activity: vec![0.0, 1.5, -15.0, 1e-300],
    });
    s.add(NextCell {
        header: header(5),
        episode_id: 9,
        step: 4,
        seq: 12,
        x: 13,
        y: 18,
    });
    s.add(EpisodeSpec {
        header: header(6),
        episode_id: 10,
        map_kind: EpisodeSpec::MAP_DYNAMIC,
        map_seed: u64::MAX,
        width: 2,
        height: 1,
        cells: vec![3, 1],
        start_x: 0,
        start_y: 0,
        wall_trigger: EpisodeSpec::WALL_AT_STEP,
        wall_trigger_value: 30,
        wall_column: 14,
        wall_top: 0,
        wall_length: 7,
        step_limit: 100,
        genome: vec![0.25, -1.0, 1.0],
        hidden: 4,
        biases: false,
        tie_seed: 0x0123_4567_89ab_cdef,
    });
    s.add(EpisodeResult {
        header: header(7),
        episode_id: 10,
        outcome: EpisodeResult::STALLED,
        steps: 2,
        bridges: 1,
        path_x: vec![1, 2, 3],
        path_y: vec![4, 4, 5],
        events: vec![
            EpisodeEvent {
                kind: EpisodeEvent::PICKED_UP,
                step: 0,
                x: 1,
                y: 4,
            },
            EpisodeEvent {
                kind: EpisodeEvent::WALL_MOVED,
                step: 2,
                x: 14,
                y: 7,
            },
        ],
        dropped: 5,
    });
    s.add(WindowStats {
        header: header(8),
        seed: 3,
        window: 2,
        tournaments: 750,
        evaluations: 750,
        maps: vec!["map1".into(), "map2".into(), "map3".into()],
        solved: vec![600, 12, 0],
        solved_all: 0,
    });
    s.add(OccupancyGrid {
        header: header(9),
        info: MapMetaData {
            map_load_time: Time { sec: 0, nanosec: 1 },
            resolution: 1.0,
            width: 2,
            height: 2,
            origin: pose(0.5),
        },
        data: vec![0, 100, 50, -1],
    });
    s.add(rc_msgs::standard::map_msgs::OccupancyGridUpdate {
        header: header(11),
        x: -3,
        y: 7,
        width: 3,
        height: 1,
        data: vec![100, -1, 0],
    });
    s.add(Clock {
        clock: Time {
            sec: 42,
            nanosec: 100_000_000,
        },
    });
    s.add(PoseStamped {
        header: header(10),
        pose: pose(3.5),
    });
    s.add(NavPath {
        header: header(11),
        poses: vec![
            PoseStamped {
                header: header(11),
                pose: pose(1.0),
            },
            PoseStamped {
                header: header(12),
                pose: pose(2.0),
            },
        ],
    });
    s.add(MarkerArray {
        markers: vec![
            Marker {
                header: header(13),
                ns: "animat".into(),
                id: 1,
                type_: Marker::SPHERE,
                action: Marker::ADD,
                pose: pose(4.5),
                scale: Vector3 {
                    x: 0.75,
                    y: 0.75,
                    z: 0.75,
                },
                color: ColorRGBA {
                    r: 1.0,
                    g: 0.5,
                    b: 0.0,
                    a: 1.0,
                },
                lifetime: Duration { sec: 0, nanosec: 0 },
                frame_locked: false,
                points: vec![Point {
                    x: 1.0,
                    y: 2.0,
                    z: 0.0,
                }],
                colors: vec![ColorRGBA {
                    r: 0.25,
                    g: 0.0,
                    b: 1.0,
                    a: 0.5,
                }],
                texture_resource: String::new(),
                texture: Default::default(),
                uv_coordinates: vec![UVCoordinate { u: 0.5, v: 0.25 }],
                text: "carrying".into(),
                mesh_resource: String::new(),
                mesh_file: MeshFile {
                    filename: "m".into(),
                    data: vec![1, 2],
                },
                mesh_use_embedded_materials: true,
            },
            Marker::default(),
        ],
    });
    // A robot's place: map -> odom, as a localiser publishes it on /tf.
    use rc_msgs::standard::geometry_msgs::{Transform, TransformStamped};
    s.add(rc_msgs::standard::tf2_msgs::TFMessage {
        transforms: vec![TransformStamped {
            header: header(8),
            child_frame_id: "odom".into(),
            transform: Transform {
                translation: Vector3 {
                    x: 1.5,
                    y: -2.25,
                    z: 0.0,
                },
                rotation: Quaternion {
                    x: 0.0,
                    y: 0.0,
                    z: 0.6,
                    w: 0.8,
                },
            },
        }],
    });
    // A server's heartbeat to nav2's lifecycle manager.
    s.add(rc_msgs::standard::bond::Status {
        header: header(9),
        id: "planner_server".into(),
        instance_id: "4f1c-77".into(),
        active: true,
        heartbeat_timeout: 4.0,
        heartbeat_period: 0.1,
    });
    // A managed node's transition, as `<node>/transition_event` carries it.
    use rc_msgs::standard::lifecycle_msgs::{
        State, Transition, TransitionDescription, TransitionEvent,
    };
    let (inactive, activating) = (
        State {
            id: 2,
            label: "inactive".into(),
        },
        State {
            id: 13,
            label: "activating".into(),
        },
    );
    let activate = Transition {
        id: 3,
        label: "activate".into(),
    };
    s.add(TransitionEvent {
        timestamp: u64::MAX - 1,
        transition: activate.clone(),
        start_state: inactive.clone(),
        goal_state: activating.clone(),
    });
    s.add(TransitionDescription {
        transition: activate,
        start_state: inactive,
        goal_state: activating,
    });
    // A type's description, as get_type_description answers (bounded strings, nested
    // sequences, u64 capacities).
    let next_cell = rc_msgs::definitions::MessageType::parse("rc_msgs/msg/NextCell").unwrap();
    s.add(rc_msgs::type_hash::type_description(next_cell).unwrap());
    s.add(rc_msgs::standard::type_description_interfaces::TypeSource {
        type_name: "rc_msgs/msg/NextCell".into(),
        encoding: "msg".into(),
        raw_file_contents: next_cell.definition().unwrap().into(),
    });
    s.add(rc_msgs::standard::type_description_interfaces::KeyValue {
        key: "k".into(),
        value: "v".into(),
    });
    s
}

#[test]
fn rosbags_decodes_every_mirror_from_the_msg_files_alone() {
    let samples = samples();
    let dir = std::env::temp_dir().join(format!("rc-msgs-cdr-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (n, (ty, bytes, _)) in samples.0.iter().enumerate() {
        std::fs::write(dir.join(format!("{n}.type")), ty).unwrap();
        std::fs::write(dir.join(format!("{n}.cdr")), bytes).unwrap();
    }
    let msgs_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let out = Command::new(&python)
        .arg(msgs_dir.join("tests/decode_with_rosbags.py"))
        .arg(msgs_dir)
        .arg(&dir)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {python}: {e} (tests/run.sh installs it)"));
    std::fs::remove_dir_all(&dir).ok();
    assert!(
        out.status.success(),
        "rosbags failed (is it installed? tests/run.sh installs tests/requirements.txt):\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), samples.0.len());
    for (line, (ty, _, expected)) in lines.iter().zip(&samples.0) {
        assert_eq!(line["type"], Value::from(ty.as_str()));
        assert_eq!(&line["value"], expected, "{ty} decoded differently");
    }
}
