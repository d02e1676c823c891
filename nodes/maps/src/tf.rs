//! A small transform buffer, as nav2 asks TF for the robot's pose: the latest transform
//! of each frame to its parent, from `/tf` (moving) and `/tf_static` (fixed), chained
//! up to the frame asked for (`map` <- `odom` <- `base_link`). Only the latest of each
//! moving transform is kept: nav2's planner asks for the robot's pose now, and a
//! transform older than `tolerance` is refused, as nav2's `transform_tolerance` does
//! (TF2 would interpolate between two; for "the pose now" the latest is what it gives
//! too, or an extrapolation error).
//!
//! ```
//! use rc_maps::tf::TfBuffer;
//! use rc_msgs::standard::geometry_msgs::{Transform, Vector3};
//!
//! let mut tf = TfBuffer::default();
//! let moved = |x, y| Transform { translation: Vector3 { x, y, z: 0.0 }, ..Default::default() };
//! tf.insert("map", "odom", moved(1.0, 0.0), 0, true);
//! tf.insert("odom", "base_link", moved(2.0, 0.5), 1_000, false);
//! let pose = tf.pose("map", "base_link", 1_500, 100_000).unwrap();
//! assert_eq!((pose.position.x, pose.position.y), (3.0, 0.5));
//! // 0.2 s later, with a tolerance of 0.1 s, the robot's transform is too old.
//! assert!(tf.pose("map", "base_link", 200_001_000, 100_000_000).is_err());
//! ```

use std::collections::HashMap;

use rc_msgs::standard::geometry_msgs::{Point, Pose, Quaternion, Transform, Vector3};
use thiserror::Error;

/// Why there is no pose.
#[derive(Clone, Debug, PartialEq, Error)]
#[allow(missing_docs)] // the fields: what the message names
pub enum TfError {
    /// No chain of transforms joins the two frames.
    #[error("no transform from {from} to {to} (frames known: {known})")]
    Unconnected {
        from: String,
        to: String,
        known: String,
    },
    /// A moving transform on the chain is older than the tolerance.
    #[error(
        "the transform {parent} -> {child} is {age_s:.3} s old, more than transform_tolerance ({tolerance_s:.3} s)"
    )]
    Stale {
        parent: String,
        child: String,
        age_s: f64,
        tolerance_s: f64,
    },
}

#[derive(Clone, Debug)]
struct Link {
    parent: String,
    transform: Transform,
    /// Nanoseconds; `None` for a static transform, which never ages.
    stamp: Option<i64>,
}

/// The latest transform of each frame to its parent.
#[derive(Clone, Debug, Default)]
pub struct TfBuffer {
    links: HashMap<String, Link>,
}

fn mul(a: Quaternion, b: Quaternion) -> Quaternion {
    Quaternion {
        w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
        x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
        y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
        z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
    }
}

fn rotate(q: Quaternion, v: Vector3) -> Vector3 {
    let p = Quaternion {
        x: v.x,
        y: v.y,
        z: v.z,
        w: 0.0,
    };
    let conj = Quaternion {
        x: -q.x,
        y: -q.y,
        z: -q.z,
        w: q.w,
    };
    let r = mul(mul(q, p), conj);
    Vector3 {
        x: r.x,
        y: r.y,
        z: r.z,
    }
}

/// `a` then `b`: a point in `b`'s child frame, expressed in `a`'s parent frame.
fn compose(a: &Transform, b: &Transform) -> Transform {
    let moved = rotate(a.rotation, b.translation);
    Transform {
        translation: Vector3 {
            x: a.translation.x + moved.x,
            y: a.translation.y + moved.y,
            z: a.translation.z + moved.z,
        },
        rotation: mul(a.rotation, b.rotation),
    }
}

fn inverse(t: &Transform) -> Transform {
    let q = t.rotation;
    let conj = Quaternion {
        x: -q.x,
        y: -q.y,
        z: -q.z,
        w: q.w,
    };
    let back = rotate(conj, t.translation);
    Transform {
        translation: Vector3 {
            x: -back.x,
            y: -back.y,
            z: -back.z,
        },
        rotation: conj,
    }
}

impl TfBuffer {
    /// Takes the transform of `child` in `parent` stamped `stamp_ns`; a fixed one
    /// (`/tf_static`) never ages. A moving transform older than the one kept is
    /// ignored (messages from several publishers arrive in any order).
    pub fn insert(
        &mut self,
        parent: &str,
        child: &str,
        transform: Transform,
        stamp_ns: i64,
        fixed: bool,
    ) {
        let stamp = (!fixed).then_some(stamp_ns);
        if let (
            Some(new),
            Some(Link {
                stamp: Some(old), ..
            }),
        ) = (stamp, self.links.get(child))
            && new < *old
        {
            return;
        }
        self.links.insert(
            child.to_string(),
            Link {
                parent: parent.to_string(),
                transform,
                stamp,
            },
        );
    }

    /// Whether any transform names `frame` as its child.
    pub fn knows(&self, frame: &str) -> bool {
        self.links.contains_key(frame)
    }

    /// The chain from `frame` up to its root: each link's transform, oldest ancestor
    /// last, and the frames passed.
    fn up<'a>(&'a self, frame: &'a str) -> Vec<(&'a str, &'a Link)> {
        let mut chain = Vec::new();
        let mut at = frame;
        while let Some(link) = self.links.get(at) {
            // A loop in what was published ends the walk.
            if chain.len() > self.links.len() {
                break;
            }
            chain.push((at, link));
            at = &link.parent;
        }
        chain
    }

    /// The transform of `source` in `target` at `now_ns`, each moving link on the way
    /// no older than `tolerance_ns`.
    pub fn lookup(
        &self,
        target: &str,
        source: &str,
        now_ns: i64,
        tolerance_ns: i64,
    ) -> Result<Transform, TfError> {
        let (from_source, from_target) = (self.up(source), self.up(target));
        // The frames on each side, the frame itself first.
        let frames = |start: &str, chain: &[(&str, &Link)]| -> Vec<String> {
            let mut v = vec![start.to_string()];
            v.extend(chain.iter().map(|(_, l)| l.parent.clone()));
            v
        };
        let (source_frames, target_frames) =
            (frames(source, &from_source), frames(target, &from_target));
        let common = source_frames.iter().position(|f| target_frames.contains(f));
        let Some(i) = common else {
            let mut known: Vec<String> = self
                .links
                .iter()
                .map(|(c, l)| format!("{} -> {c}", l.parent))
                .collect();
            known.sort();
            return Err(TfError::Unconnected {
                from: target.to_string(),
                to: source.to_string(),
                known: if known.is_empty() {
                    "none".into()
                } else {
                    known.join(", ")
                },
            });
        };
        let j = target_frames
            .iter()
            .position(|f| f == &source_frames[i])
            .unwrap_or(0);
        let used = from_source[..i].iter().chain(&from_target[..j]);
        for (child, link) in used.clone() {
            if let Some(stamp) = link.stamp
                && now_ns - stamp > tolerance_ns
            {
                return Err(TfError::Stale {
                    parent: link.parent.clone(),
                    child: child.to_string(),
                    age_s: (now_ns - stamp) as f64 * 1e-9,
                    tolerance_s: tolerance_ns as f64 * 1e-9,
                });
            }
        }
        // source in the common frame, then the common frame in target.
        let in_common = from_source[..i]
            .iter()
            .rev()
            .fold(Transform::default(), |acc, (_, l)| {
                compose(&acc, &l.transform)
            });
        let target_in_common = from_target[..j]
            .iter()
            .rev()
            .fold(Transform::default(), |acc, (_, l)| {
                compose(&acc, &l.transform)
            });
        Ok(compose(&inverse(&target_in_common), &in_common))
    }

    /// `pose`, given in frame `source`, in `target` at `now_ns` (a goal in another frame
    /// than the map's); itself where the two frames are one.
    pub fn pose_in(
        &self,
        target: &str,
        source: &str,
        pose: &Pose,
        now_ns: i64,
        tolerance_ns: i64,
    ) -> Result<Pose, TfError> {
        if target == source {
            return Ok(*pose);
        }
        let t = self.lookup(target, source, now_ns, tolerance_ns)?;
        let p = pose.position;
        let moved = compose(
            &t,
            &Transform {
                translation: Vector3 {
                    x: p.x,
                    y: p.y,
                    z: p.z,
                },
                rotation: pose.orientation,
            },
        );
        Ok(Pose {
            position: Point {
                x: moved.translation.x,
                y: moved.translation.y,
                z: moved.translation.z,
            },
            orientation: moved.rotation,
        })
    }

    /// The pose of `frame`'s origin in `target` at `now_ns` (the robot's pose: `map`,
    /// `base_link`).
    pub fn pose(
        &self,
        target: &str,
        frame: &str,
        now_ns: i64,
        tolerance_ns: i64,
    ) -> Result<Pose, TfError> {
        let t = self.lookup(target, frame, now_ns, tolerance_ns)?;
        Ok(Pose {
            position: Point {
                x: t.translation.x,
                y: t.translation.y,
                z: t.translation.z,
            },
            orientation: t.rotation,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn yawed(x: f64, y: f64, yaw: f64) -> Transform {
        Transform {
            translation: Vector3 { x, y, z: 0.0 },
            rotation: Quaternion {
                x: 0.0,
                y: 0.0,
                z: (yaw / 2.0).sin(),
                w: (yaw / 2.0).cos(),
            },
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn a_chain_composes_rotations_and_translations() {
        let mut tf = TfBuffer::default();
        // odom is 1 m along map's x, turned a quarter; base_link 2 m ahead in odom.
        tf.insert(
            "map",
            "odom",
            yawed(1.0, 0.0, std::f64::consts::FRAC_PI_2),
            0,
            true,
        );
        tf.insert("odom", "base_link", yawed(2.0, 0.0, 0.0), 10, false);
        let p = tf.pose("map", "base_link", 10, 0).unwrap();
        assert!(
            close(p.position.x, 1.0) && close(p.position.y, 2.0),
            "{p:?}"
        );
        assert!(close(p.orientation.z, std::f64::consts::FRAC_1_SQRT_2));
        // And back: map's origin in base_link.
        let back = tf.lookup("base_link", "map", 10, 0).unwrap();
        let there = compose(&tf.lookup("map", "base_link", 10, 0).unwrap(), &back);
        assert!(close(there.translation.x, 0.0) && close(there.translation.y, 0.0));
        assert!(close(there.rotation.w.abs(), 1.0));
    }

    #[test]
    fn a_pose_in_another_frame_is_brought_into_the_map() {
        let mut tf = TfBuffer::default();
        tf.insert(
            "map",
            "odom",
            yawed(1.0, 0.0, std::f64::consts::FRAC_PI_2),
            0,
            true,
        );
        // 2 m along odom's x is 2 m along map's y, from odom's origin at (1, 0).
        let goal = Pose {
            position: Point {
                x: 2.0,
                y: 0.0,
                z: 0.0,
            },
            ..Default::default()
        };
        let p = tf.pose_in("map", "odom", &goal, 0, 0).unwrap();
        assert!(
            close(p.position.x, 1.0) && close(p.position.y, 2.0),
            "{p:?}"
        );
        assert!(close(p.orientation.z, std::f64::consts::FRAC_1_SQRT_2));
        assert_eq!(tf.pose_in("map", "map", &goal, 0, 0), Ok(goal));
        assert!(matches!(
            tf.pose_in("map", "elsewhere", &goal, 0, 0),
            Err(TfError::Unconnected { .. })
        ));
    }

    #[test]
    fn the_latest_transform_counts_and_an_older_one_is_ignored() {
        let mut tf = TfBuffer::default();
        tf.insert("map", "base_link", yawed(1.0, 1.0, 0.0), 100, false);
        tf.insert("map", "base_link", yawed(5.0, 5.0, 0.0), 50, false);
        assert!(close(
            tf.pose("map", "base_link", 100, 0).unwrap().position.x,
            1.0
        ));
        tf.insert("map", "base_link", yawed(2.0, 1.0, 0.0), 200, false);
        assert!(close(
            tf.pose("map", "base_link", 200, 0).unwrap().position.x,
            2.0
        ));
    }

    #[test]
    fn stale_and_unconnected_frames_are_refused_with_the_reason() {
        let mut tf = TfBuffer::default();
        tf.insert("map", "odom", yawed(0.0, 0.0, 0.0), 0, false);
        tf.insert(
            "odom",
            "base_link",
            yawed(0.0, 0.0, 0.0),
            900_000_000,
            false,
        );
        let e = tf
            .pose("map", "base_link", 1_000_000_000, 300_000_000)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "the transform map -> odom is 1.000 s old, more than transform_tolerance (0.300 s)"
        );
        let e = tf.pose("map", "laser", 0, 0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "no transform from map to laser (frames known: map -> odom, odom -> base_link)"
        );
        // A frame is its own pose, whatever the buffer holds.
        let p = TfBuffer::default().pose("map", "map", 0, 0).unwrap();
        assert_eq!(p, Pose::default());
    }
}
