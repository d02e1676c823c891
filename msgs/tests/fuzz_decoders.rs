//! Property tests of the CDR decoders on input from outside: random bytes, valid
//! payloads mutated (bytes flipped, truncated, lengths made absurd). A decoder may
//! refuse a payload, never panic or allocate what the payload only claims to hold.

use proptest::prelude::*;
use rc_msgs::Message;
use rc_msgs::cdr::{from_cdr, to_cdr};
use rc_msgs::rc::{
    ActivityLandscape, AnimatState, Decision, EpisodeResult, EpisodeSpec, NextCell, ObjectGrid,
    WindowStats,
};
use rc_msgs::standard::nav_msgs::OccupancyGrid;
use rc_msgs::standard::rosgraph_msgs::Clock;

/// A message type's name, a valid payload of it, and its decoder (true: decoded).
type Sample = (&'static str, Vec<u8>, fn(&[u8]) -> bool);

/// Payloads for every message type the nodes receive, with some content each.
fn samples() -> Vec<Sample> {
    fn decodes<M: Message>(bytes: &[u8]) -> bool {
        from_cdr::<M>(bytes).is_ok()
    }
    let spec = EpisodeSpec {
        episode_id: 7,
        width: 3,
        height: 2,
        cells: vec![0, 1, 2, 3, 4, 0],
        genome: vec![0.5; 44],
        hidden: 4,
        ..Default::default()
    };
    let grid = ObjectGrid {
        width: 3,
        height: 2,
        cells: vec![1; 6],
        ..Default::default()
    };
    let result = EpisodeResult {
        episode_id: 7,
        path_x: vec![1, 2],
        path_y: vec![3, 4],
        ..Default::default()
    };
    let land = ActivityLandscape {
        width: 2,
        height: 1,
        activity: vec![1.0, -1.0],
        ..Default::default()
    };
    vec![
        (
            "EpisodeSpec",
            to_cdr(&spec).unwrap(),
            decodes::<EpisodeSpec>,
        ),
        ("ObjectGrid", to_cdr(&grid).unwrap(), decodes::<ObjectGrid>),
        (
            "AnimatState",
            to_cdr(&AnimatState::default()).unwrap(),
            decodes::<AnimatState>,
        ),
        (
            "Decision",
            to_cdr(&Decision::default()).unwrap(),
            decodes::<Decision>,
        ),
        (
            "NextCell",
            to_cdr(&NextCell::default()).unwrap(),
            decodes::<NextCell>,
        ),
        (
            "EpisodeResult",
            to_cdr(&result).unwrap(),
            decodes::<EpisodeResult>,
        ),
        (
            "ActivityLandscape",
            to_cdr(&land).unwrap(),
            decodes::<ActivityLandscape>,
        ),
        (
            "WindowStats",
            to_cdr(&WindowStats::default()).unwrap(),
            decodes::<WindowStats>,
        ),
        (
            "OccupancyGrid",
            to_cdr(&OccupancyGrid::default()).unwrap(),
            decodes::<OccupancyGrid>,
        ),
        (
            "Clock",
            to_cdr(&Clock::default()).unwrap(),
            decodes::<Clock>,
        ),
    ]
}

#[test]
fn the_samples_decode() {
    for (name, bytes, decodes) in samples() {
        assert!(decodes(&bytes), "{name}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 2000,
        // The same cases every run: a failure is one anyone can re-run.
        rng_seed: proptest::test_runner::RngSeed::Fixed(1),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_bytes_never_panic(body in proptest::collection::vec(any::<u8>(), 0..600), le in any::<bool>()) {
        let mut bytes = if le { vec![0, 1, 0, 0] } else { vec![0, 0, 0, 0] };
        bytes.extend(body);
        for (_, _, decodes) in samples() {
            decodes(&bytes);
            decodes(&bytes[..bytes.len().min(3)]);
        }
    }

    #[test]
    fn mutated_payloads_never_panic(
        which in 0usize..10,
        flips in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..8),
        cut in any::<prop::sample::Index>(),
        huge in any::<prop::sample::Index>(),
        huge_value in prop_oneof![Just(u32::MAX), Just(0x7fff_ffff), Just(0x1000_0000), any::<u32>()],
    ) {
        let (_, sample, decodes) = samples().swap_remove(which);
        let mut bytes = sample.clone();
        for (at, value) in &flips {
            let i = at.index(bytes.len());
            bytes[i] = *value;
        }
        decodes(&bytes);
        decodes(&bytes[..cut.index(bytes.len() + 1)]);
        // A length prefix (4-aligned u32 after the header) claiming billions of elements.
        let mut claims = sample;
        if claims.len() >= 8 {
            let words = (claims.len() - 4) / 4;
            let at = 4 + 4 * huge.index(words);
            claims[at..at + 4].copy_from_slice(&huge_value.to_le_bytes());
            decodes(&claims);
        }
    }
}
