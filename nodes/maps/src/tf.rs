//! A small transform buffer, as nav2 asks TF for poses: each frame's transform to its
//! parent, from `/tf` (moving) and `/tf_static` (fixed), chained up to the frame asked
//! for (`map` <- `odom` <- `base_link`). nav2's planner asks for the robot's pose now
//! (tf2's time 0: the latest of each transform), refused when a moving one is older
//! than `transform_tolerance` ([`TfBuffer::lookup`]); and for a goal stamped at a time,
//! each moving transform at that time, interpolated between the two kept around it as
//! tf2 does, from the last [`HISTORY_NS`] of each ([`TfBuffer::lookup_at`]).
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

use std::collections::{HashMap, VecDeque};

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
    /// A time outside what is kept of a moving transform: before the oldest, or after
    /// the newest by more than the tolerance (tf2 would not extrapolate either).
    #[error(
        "the transform {parent} -> {child} is not known at {at_s:.3} s: it is kept from {oldest_s:.3} s to {newest_s:.3} s"
    )]
    OutOfRange {
        parent: String,
        child: String,
        at_s: f64,
        oldest_s: f64,
        newest_s: f64,
    },
}

/// How long each moving transform's history is kept, behind its newest: tf2's default
/// cache time, 10 s.
pub const HISTORY_NS: i64 = 10_000_000_000;

#[derive(Clone, Debug)]
struct Link {
    parent: String,
    /// The newest transform.
    transform: Transform,
    /// Its time in nanoseconds; `None` for a static transform, which never ages.
    stamp: Option<i64>,
    /// A moving transform's last [`HISTORY_NS`], oldest first (the newest last).
    history: VecDeque<(i64, Transform)>,
}

/// `a` and `b` mixed by `f` (0: `a`, 1: `b`): the translation along the line, the
/// rotation along the great circle (slerp), as tf2 interpolates.
fn interpolate(a: &Transform, b: &Transform, f: f64) -> Transform {
    let lerp = |x: f64, y: f64| x + (y - x) * f;
    let (p, mut q) = (a.rotation, b.rotation);
    let mut dot = p.x * q.x + p.y * q.y + p.z * q.z + p.w * q.w;
    if dot < 0.0 {
        // The shorter way round.
        q = Quaternion {
            x: -q.x,
            y: -q.y,
            z: -q.z,
            w: -q.w,
        };
        dot = -dot;
    }
    let (wa, wb) = if dot > 0.9995 {
        (1.0 - f, f)
    } else {
        let theta = dot.min(1.0).acos();
        (
            ((1.0 - f) * theta).sin() / theta.sin(),
            (f * theta).sin() / theta.sin(),
        )
    };
    let r = Quaternion {
        x: wa * p.x + wb * q.x,
        y: wa * p.y + wb * q.y,
        z: wa * p.z + wb * q.z,
        w: wa * p.w + wb * q.w,
    };
    let n = (r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w).sqrt();
    Transform {
        translation: Vector3 {
            x: lerp(a.translation.x, b.translation.x),
            y: lerp(a.translation.y, b.translation.y),
            z: lerp(a.translation.z, b.translation.z),
        },
        rotation: Quaternion {
            x: r.x / n,
            y: r.y / n,
            z: r.z / n,
            w: r.w / n,
        },
    }
}

impl Link {
    /// The transform at `at_ns`: interpolated within the history, the newest up to
    /// `tolerance_ns` after it, refused beyond; a static one at any time.
    fn at(&self, child: &str, at_ns: i64, tolerance_ns: i64) -> Result<Transform, TfError> {
        let (Some(&(oldest, _)), Some(&(newest, _))) = (self.history.front(), self.history.back())
        else {
            return Ok(self.transform);
        };
        if at_ns >= newest && at_ns - newest <= tolerance_ns {
            return Ok(self.transform);
        }
        if at_ns < oldest || at_ns > newest {
            return Err(TfError::OutOfRange {
                parent: self.parent.clone(),
                child: child.to_string(),
                at_s: at_ns as f64 * 1e-9,
                oldest_s: oldest as f64 * 1e-9,
                newest_s: newest as f64 * 1e-9,
            });
        }
        let after = self.history.partition_point(|(t, _)| *t < at_ns);
        let (t1, b) = &self.history[after];
        if *t1 == at_ns || after == 0 {
            return Ok(*b);
        }
        let (t0, a) = &self.history[after - 1];
        Ok(interpolate(a, b, (at_ns - t0) as f64 / (t1 - t0) as f64))
    }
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
    /// (`/tf_static`) never ages. A moving transform older than the newest joins the
    /// history in its place (messages from several publishers arrive in any order);
    /// one with another parent starts the frame afresh.
    pub fn insert(
        &mut self,
        parent: &str,
        child: &str,
        transform: Transform,
        stamp_ns: i64,
        fixed: bool,
    ) {
        let fresh = || Link {
            parent: parent.to_string(),
            transform,
            stamp: (!fixed).then_some(stamp_ns),
            history: if fixed {
                VecDeque::new()
            } else {
                VecDeque::from([(stamp_ns, transform)])
            },
        };
        let link = match self.links.get_mut(child) {
            Some(l) if !fixed && l.stamp.is_some() && l.parent == parent => l,
            _ => {
                self.links.insert(child.to_string(), fresh());
                return;
            }
        };
        let at = link.history.partition_point(|(t, _)| *t <= stamp_ns);
        if at > 0 && link.history[at - 1].0 == stamp_ns {
            link.history[at - 1].1 = transform;
        } else {
            link.history.insert(at, (stamp_ns, transform));
        }
        if let Some(&(newest, t)) = link.history.back() {
            (link.stamp, link.transform) = (Some(newest), t);
            while link
                .history
                .front()
                .is_some_and(|(old, _)| newest - old > HISTORY_NS)
            {
                link.history.pop_front();
            }
        }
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

    /// The transform of `source` in `target` now (`now_ns`): the newest of each link,
    /// each moving one on the way no older than `tolerance_ns`.
    pub fn lookup(
        &self,
        target: &str,
        source: &str,
        now_ns: i64,
        tolerance_ns: i64,
    ) -> Result<Transform, TfError> {
        self.chain(target, source, |child, link| match link.stamp {
            Some(stamp) if now_ns - stamp > tolerance_ns => Err(TfError::Stale {
                parent: link.parent.clone(),
                child: child.to_string(),
                age_s: (now_ns - stamp) as f64 * 1e-9,
                tolerance_s: tolerance_ns as f64 * 1e-9,
            }),
            _ => Ok(link.transform),
        })
    }

    /// The transform of `source` in `target` at `at_ns`: each moving link on the way at
    /// that time ([`HISTORY_NS`] of each is kept), interpolated between the two around
    /// it, the newest up to `tolerance_ns` after it, and refused outside.
    pub fn lookup_at(
        &self,
        target: &str,
        source: &str,
        at_ns: i64,
        tolerance_ns: i64,
    ) -> Result<Transform, TfError> {
        self.chain(target, source, |child, link| {
            link.at(child, at_ns, tolerance_ns)
        })
    }

    /// The transform of `source` in `target`, each link taken by `at`.
    fn chain(
        &self,
        target: &str,
        source: &str,
        at: impl Fn(&str, &Link) -> Result<Transform, TfError>,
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
        // source in the common frame, then the common frame in target.
        let up = |links: &[(&str, &Link)]| -> Result<Transform, TfError> {
            links
                .iter()
                .rev()
                .try_fold(Transform::default(), |acc, (child, l)| {
                    Ok(compose(&acc, &at(child, l)?))
                })
        };
        let in_common = up(&from_source[..i])?;
        let target_in_common = up(&from_target[..j])?;
        Ok(compose(&inverse(&target_in_common), &in_common))
    }

    /// `pose`, given in frame `source` at `stamp_ns`, in `target` (a goal in another
    /// frame than the map's): at its stamp as tf2 transforms a stamped pose, or now
    /// (`now_ns`) for a stamp of 0, tf2's "latest"; itself where the two frames are one.
    pub fn pose_in(
        &self,
        target: &str,
        source: &str,
        (pose, stamp_ns): (&Pose, i64),
        now_ns: i64,
        tolerance_ns: i64,
    ) -> Result<Pose, TfError> {
        if target == source {
            return Ok(*pose);
        }
        let t = if stamp_ns == 0 {
            self.lookup(target, source, now_ns, tolerance_ns)?
        } else {
            self.lookup_at(target, source, stamp_ns, tolerance_ns)?
        };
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
        let p = tf.pose_in("map", "odom", (&goal, 0), 0, 0).unwrap();
        assert!(
            close(p.position.x, 1.0) && close(p.position.y, 2.0),
            "{p:?}"
        );
        assert!(close(p.orientation.z, std::f64::consts::FRAC_1_SQRT_2));
        assert_eq!(tf.pose_in("map", "map", (&goal, 0), 0, 0), Ok(goal));
        assert!(matches!(
            tf.pose_in("map", "elsewhere", (&goal, 0), 0, 0),
            Err(TfError::Unconnected { .. })
        ));
    }

    #[test]
    fn a_stamped_lookup_interpolates_between_the_transforms_around_it() {
        let s = 1_000_000_000i64;
        let mut tf = TfBuffer::default();
        tf.insert("map", "odom", yawed(1.0, 0.0, 0.0), 0, true);
        tf.insert(
            "odom",
            "base_link",
            yawed(2.0, 0.0, std::f64::consts::FRAC_PI_2),
            s,
            false,
        );
        tf.insert("odom", "base_link", yawed(0.0, 0.0, 0.0), 0, false);
        // Half way: x 1 (in odom), turned an eighth; then map's offset.
        let t = tf.lookup_at("map", "base_link", s / 2, 0).unwrap();
        assert!(
            close(t.translation.x, 2.0) && close(t.translation.y, 0.0),
            "{t:?}"
        );
        assert!(
            close(t.rotation.z, (std::f64::consts::FRAC_PI_8).sin()),
            "{t:?}"
        );
        // The newest up to the tolerance after it; the latest for a lookup now.
        let newest = tf
            .lookup_at("map", "base_link", s + s / 20, s / 10)
            .unwrap();
        assert!(close(newest.translation.x, 3.0));
        assert_eq!(tf.lookup("map", "base_link", s, 0).unwrap(), newest);
        for at in [s + s / 5, -1] {
            assert!(
                matches!(
                    tf.lookup_at("map", "base_link", at, s / 10),
                    Err(TfError::OutOfRange { .. })
                ),
                "{at}"
            );
        }
        // 10 s behind the newest are kept, no more.
        tf.insert("odom", "base_link", yawed(5.0, 0.0, 0.0), 11 * s, false);
        assert!(tf.lookup_at("map", "base_link", s / 2, 0).is_err());
        let t = tf.lookup_at("map", "base_link", 6 * s, 0).unwrap();
        assert!(close(t.translation.x, 1.0 + 2.0 + 1.5), "{t:?}");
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
