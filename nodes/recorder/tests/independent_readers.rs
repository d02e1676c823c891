//! Bags written by [`BagWriter`] open in rosbags (strict: only the bag's own embedded
//! definitions) and in mcap + mcap-ros2-support, with every message decoded and the
//! counts of `metadata.yaml`.

use std::fs::File;
use std::path::Path;
use std::process::Command;

use rc_msgs::Message;
use rc_msgs::cdr::to_cdr;
use rc_msgs::contract::Topic;
use rc_msgs::rc::{AnimatState, EpisodeResult, ObjectGrid};
use rc_msgs::standard::nav_msgs::OccupancyGrid;
use rc_msgs::standard::visualization_msgs::{Marker, MarkerArray};
use rc_recorder::BagWriter;
use serde_json::Value;

fn write_bag(dir: &Path) -> rc_recorder::BagMetadata {
    std::fs::create_dir_all(dir).unwrap();
    let name = dir.file_name().unwrap().to_str().unwrap().to_string();
    let file = format!("{name}_0.mcap");
    let mut bag = BagWriter::new(File::create(dir.join(&file)).unwrap(), &file).unwrap();
    let mut add = |t: Topic| {
        let spec = t.spec();
        bag.add_topic(&format!("/{}", spec.name), &spec.type_name, spec.qos)
            .unwrap()
    };
    let (grid, state, occupancy, animat, result) = (
        add(Topic::Objects),
        add(Topic::State),
        add(Topic::Occupancy),
        add(Topic::Animat),
        add(Topic::Result),
    );
    fn cdr<M: Message>(m: &M) -> Vec<u8> {
        to_cdr(m).unwrap()
    }
    let mut t = 1_700_000_000_000_000_000u64;
    for step in 0..50u32 {
        t += 1_000_000;
        let s = AnimatState {
            episode_id: 7,
            step,
            seq: 2 * step,
            x: step as u16 % 20,
            ..Default::default()
        };
        bag.write(state, t, t - 10, &cdr(&s)).unwrap();
        if step % 10 == 0 {
            let g = ObjectGrid {
                episode_id: 7,
                step,
                version: step as u64 / 10,
                width: 2,
                height: 1,
                cells: vec![3, 1],
                ..Default::default()
            };
            bag.write(grid, t, t - 10, &cdr(&g)).unwrap();
            let o = OccupancyGrid {
                data: vec![100, 0],
                ..Default::default()
            };
            bag.write(occupancy, t, t - 10, &cdr(&o)).unwrap();
        }
        let m = MarkerArray {
            markers: vec![Marker {
                ns: "animat".into(),
                id: step as i32,
                ..Default::default()
            }],
        };
        bag.write(animat, t, t - 10, &cdr(&m)).unwrap();
        if step == 20 {
            bag.flush().unwrap();
        }
    }
    let r = EpisodeResult {
        episode_id: 7,
        steps: 50,
        path_x: vec![1, 2],
        path_y: vec![3, 4],
        ..Default::default()
    };
    bag.write(result, t, t, &cdr(&r)).unwrap();
    let (meta, _) = bag.finish().unwrap();
    std::fs::write(dir.join("metadata.yaml"), meta.to_yaml()).unwrap();
    meta
}

pub fn read_bag(dir: &Path) -> Value {
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/read_bag.py");
    let out = Command::new(&python)
        .arg(script)
        .arg(dir)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {python}: {e}"));
    assert!(
        out.status.success(),
        "the readers failed (tests/run.sh installs them):\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn rosbags_and_mcap_decode_every_message_with_the_metadata_counts() {
    let dir = std::env::temp_dir()
        .join(format!("rc-bag-{}", std::process::id()))
        .join("sample");
    let meta = write_bag(&dir);
    let r = read_bag(&dir);
    std::fs::remove_dir_all(dir.parent().unwrap()).ok();
    assert_eq!(r["profile"], "ros2");
    let want: Vec<(&str, u64)> = vec![
        ("/world/objects", 5),
        ("/world/state", 50),
        ("/world/occupancy", 5),
        ("/world/animat", 50),
        ("/episode/result", 1),
    ];
    assert_eq!(meta.message_count(), 111);
    for (topic, n) in want {
        for reader in ["metadata", "rosbags", "mcap"] {
            assert_eq!(r[reader][topic], Value::from(n), "{reader} on {topic}: {r}");
        }
    }
    assert_eq!(r["types"]["/world/occupancy"], "nav_msgs/msg/OccupancyGrid");
    assert_eq!(
        r["first"]["/world/objects"]["cells"],
        serde_json::json!([3, 1])
    );
    assert_eq!(
        r["first"]["/episode/result"]["path_y"],
        serde_json::json!([3, 4])
    );
    assert_eq!(r["first"]["/world/animat"]["markers"][0]["ns"], "animat");
}
