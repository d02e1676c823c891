use super::*;

/// Eq. 1's inputs on a map: blocked cells obstacles, `target` the only target. (Not
/// `GridMap::goal_signs`: rc_maps links its own build of this crate, whose `Sign` is
/// another type than the one under test.)
fn signs_of(blocked: &[bool], target: usize) -> Vec<Sign> {
    let mut signs: Vec<Sign> = blocked
        .iter()
        .map(|&b| if b { Sign::Negative } else { Sign::Zero })
        .collect();
    signs[target] = Sign::Positive;
    signs
}

/// A `size` x `size` map, 10% obstacles, the target in one corner.
fn random_signs(size: u16, seed: u64) -> Vec<Sign> {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    signs_of(
        &rc_maps::GridMap::random(size, size, 0.1, &mut rng).blocked,
        0,
    )
}

#[test]
fn both_steps_share_one_sweep_budget() {
    let p = ShuntingParams {
        max_sweeps: 10,
        ..ShuntingParams::default()
    };
    let signs = random_signs(96, 3);
    let (_, settle) = LogField::settle(&p, 96, 96, &signs).unwrap();
    // The map needs more than 20 pairs; the linear ones use the whole budget.
    assert!(
        (20 * 96 * 96 * 8 / 10..20 * 96 * 96).contains(&(settle.updates as usize)),
        "{settle:?}"
    );
    assert_eq!(
        settle,
        LogSettle {
            linear_sweeps: 10,
            sweeps: 0,
            converged: false,
            scales: 1,
            // Ten pairs over the cells the bound reached (about 90% of them).
            updates: settle.updates,
        }
    );
}

/// A `size` x `size` serpentine: walls on every other row, open at alternate ends,
/// the target in one corner; the corridor is about `size * size / 2` cells long.
fn serpentine_signs(size: u16) -> Vec<Sign> {
    let n = size as usize;
    let mut signs = vec![Sign::Zero; n * n];
    for y in (1..n).step_by(2) {
        let gap = if y % 4 == 1 { n - 1 } else { 0 };
        for x in (0..n).filter(|&x| x != gap) {
            signs[y * n + x] = Sign::Negative;
        }
    }
    signs[0] = Sign::Positive;
    signs
}

/// Asserts that two settles of one map agree: positive logs within 1e-6 (each settled
/// to the tolerance, from different starts), negative activities within
/// `negative_within`, zeros alike, and the same move from every cell.
fn assert_same_field(
    plain: &LogField,
    fast: &LogField,
    p: &ShuntingParams,
    negative_within: f64,
    name: &str,
) {
    for y in 0..plain.height() {
        for x in 0..plain.width() {
            let c = Cell::new(x, y);
            match (plain.get(c), fast.get(c)) {
                (Activity::Positive { log: a }, Activity::Positive { log: b }) => {
                    assert!((a - b).abs() < 1e-6, "{name}: at {c:?}, logs {a} and {b}")
                }
                (Activity::Negative(a), Activity::Negative(b)) => assert!(
                    (a - b).abs() <= negative_within,
                    "{name}: at {c:?}, activities {a} and {b}"
                ),
                (a, b) => assert_eq!(a, b, "{name}: at {c:?}"),
            }
            assert_eq!(
                plain.next_cell(c, p),
                fast.next_cell(c, p),
                "{name}: from {c:?}"
            );
        }
    }
}

#[test]
fn the_linear_sweeps_reach_the_log_space_fixed_point_in_every_scale() {
    let p = ShuntingParams::default();
    // On the random map all activities end in one scale (the far corner is about
    // e^-166), though the bound starts some in the next; along the serpentine's
    // 2,000 cells of corridor activity falls to about e^-4,634: 14 scales of
    // 2^512 (e^355) each, with cells on every contour between them.
    for (name, size, signs, scales) in [
        ("random", 96, random_signs(96, 3), 1),
        ("serpentine", 64, serpentine_signs(64), 14),
    ] {
        for corners in [Corners::Cut, Corners::Avoid] {
            let name = &format!("{name}, {corners:?}");
            let (plain, plain_settle) =
                LogField::settle_with(&p, size, size, &signs, &[], corners, false, 1).unwrap();
            assert!(plain_settle.converged, "{name}: {plain_settle:?}");
            let (fast, settle) =
                LogField::settle_with(&p, size, size, &signs, &[], corners, true, 1).unwrap();
            assert!(settle.converged, "{name}: {settle:?}");
            // The log-space sweeps find nothing left to do.
            assert_eq!(settle.sweeps, 1, "{name}: {settle:?}");
            if corners == Corners::Cut {
                assert_eq!(settle.scales, scales, "{name}: {settle:?}");
            }
            assert_same_field(&plain, &fast, &p, 0.0, name);
        }
    }
}

#[test]
fn a_warm_resettle_after_a_map_change_is_the_cold_settle() {
    use rand::SeedableRng;
    use rc_maps::GridMap;
    let p = ShuntingParams::default();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
    for (name, map) in [
        ("random", GridMap::random(80, 80, 0.1, &mut rng)),
        ("rooms", GridMap::rooms(80, 80, 10, &mut rng)),
        ("maze", GridMap::maze(63, 63, &mut rng)),
    ] {
        let (w, h) = (map.width, map.height);
        let n = w as usize;
        // A 6 x 6 block of obstacles placed at (x, y), the goal's cell kept free.
        let with_block = |x: usize, y: usize| {
            let mut b = map.blocked.clone();
            for yy in y..y + 6 {
                for xx in x..x + 6 {
                    b[yy * n + xx] = true;
                }
            }
            b[n + 1] = false;
            b
        };
        let (c, m) = (n / 2, n / 2 + 4);
        let changes = [
            ("appears", map.blocked.clone(), with_block(c, c)),
            ("vanishes", with_block(c, c), map.blocked.clone()),
            ("moves", with_block(c, c), with_block(m, c)),
        ];
        for corners in [Corners::Cut, Corners::Avoid] {
            for (change, before, after) in &changes {
                let label = format!("{name}, {corners:?}, a block {change}");
                let (old, _) =
                    LogField::settle_on(&p, w, h, &signs_of(before, n + 1), corners, 1).unwrap();
                let signs = signs_of(after, n + 1);
                let (cold, cold_settle) =
                    LogField::settle_on(&p, w, h, &signs, corners, 1).unwrap();
                let (warm, warm_settle) = old.resettle(&p, &signs, &[], corners).unwrap().unwrap();
                assert!(warm_settle.converged, "{label}: {warm_settle:?}");
                assert_same_field(&cold, &warm, &p, 1e-6, &label);
                // The bound and order it repaired are the cold settle's to the bit, and
                // so is a repair of a repair (the change undone).
                assert_eq!(warm.bound, cold.bound, "{label}: the repaired bound");
                let (back, _) = warm
                    .resettle(&p, &signs_of(before, n + 1), &[], corners)
                    .unwrap()
                    .unwrap();
                assert_eq!(back.bound, old.bound, "{label}: the bound repaired back");
                // Where the change is local it does less work than the cold settle
                // (not always fewer sweeps: on an 80 x 80 map the cold one needs
                // about 20). In the maze a block opening corridors reaches most of
                // it, and the cold settle needs 8 sweeps there.
                assert!(
                    name == "maze" || warm_settle.updates < cold_settle.updates,
                    "{label}: warm {warm_settle:?}, cold {cold_settle:?}"
                );
            }
        }
    }
    // Another grid's field is no start, nor another goal's.
    let (small, _) = LogField::settle(&p, 4, 4, &[Sign::Positive; 16]).unwrap();
    assert!(
        small
            .resettle(&p, &[Sign::Zero; 25], &[], Corners::Cut)
            .is_none()
    );
    let mut moved = [Sign::Positive; 16];
    moved[5] = Sign::Zero;
    assert!(small.resettle(&p, &moved, &[], Corners::Cut).is_none());
}

#[test]
fn the_field_is_the_same_to_the_bit_on_any_number_of_threads() {
    use rand::SeedableRng;
    use rc_maps::GridMap;
    let p = ShuntingParams::default();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    // Levels wide enough to split over threads (the random map's reach 300 cells),
    // with activities over two scales, so that updates in a split level rescale
    // cells; the maze's levels are too small to split.
    for (name, map, corners, threads) in [
        (
            "random",
            GridMap::random(256, 256, 0.1, &mut rng),
            Corners::Avoid,
            &[2, 3][..],
        ),
        (
            "rooms",
            GridMap::rooms(300, 200, 12, &mut rng),
            Corners::Cut,
            &[2],
        ),
        (
            "maze",
            GridMap::maze(127, 127, &mut rng),
            Corners::Avoid,
            &[2],
        ),
    ] {
        let n = map.width as usize;
        let signs = signs_of(&map.blocked, n + 1);
        // Below `MIN_PARALLEL_CELLS`: `settle_with` takes the threads it is given.
        let settle = |threads| {
            LogField::settle_with(
                &p,
                map.width,
                map.height,
                &signs,
                &[],
                corners,
                true,
                threads,
            )
            .unwrap()
        };
        let (one, one_settle) = settle(1);
        assert!(one_settle.converged, "{name}: {one_settle:?}");
        assert!(one_settle.scales >= 2, "{name}: {one_settle:?}");
        for &threads in threads {
            let (many, many_settle) = settle(threads);
            assert_eq!(many_settle, one_settle, "{name}, {threads} threads");
            assert!(
                many.log
                    .iter()
                    .zip(&one.log)
                    .all(|(a, b)| a.to_bits() == b.to_bits())
                    && many == one,
                "{name}: the field on {threads} threads differs"
            );
        }
    }
}

#[test]
fn without_corner_cutting_no_step_passes_an_obstacle() {
    let p = ShuntingParams::default();
    let signs = random_signs(64, 9);
    let blocked = |x: i32, y: i32| {
        (0..64).contains(&x)
            && (0..64).contains(&y)
            && signs[y as usize * 64 + x as usize] == Sign::Negative
    };
    let (cut, _) = LogField::settle_on(&p, 64, 64, &signs, Corners::Cut, 1).unwrap();
    let (avoid, _) = LogField::settle_on(&p, 64, 64, &signs, Corners::Avoid, 1).unwrap();
    let (mut passed, mut differ) = (0, 0);
    for y in 0..64u16 {
        for x in 0..64u16 {
            let c = Cell::new(x, y);
            if signs[y as usize * 64 + x as usize] == Sign::Negative {
                continue;
            }
            let (dx, dy) = {
                let n = avoid.next_cell(c, &p);
                (n.x as i32 - x as i32, n.y as i32 - y as i32)
            };
            if dx != 0 && dy != 0 {
                let (x, y) = (x as i32, y as i32);
                assert!(
                    !blocked(x + dx, y) && !blocked(x, y + dy),
                    "{c:?} steps by ({dx}, {dy}) past a corner"
                );
            }
            let n = cut.next_cell(c, &p);
            let (ex, ey) = (n.x as i32 - x as i32, n.y as i32 - y as i32);
            if ex != 0
                && ey != 0
                && (blocked(x as i32 + ex, y as i32) || blocked(x as i32, y as i32 + ey))
            {
                passed += 1;
            }
            differ += usize::from(cut.get(c) != avoid.get(c));
        }
    }
    // The rule matters here: with corners cut, some moves pass one.
    assert!(
        passed > 0 && differ > 0,
        "{passed} corner moves, {differ} cells differ"
    );
    // Without obstacles there is no corner to keep off: the same field, bit for bit.
    let open: Vec<Sign> = signs
        .iter()
        .map(|&s| if s == Sign::Negative { Sign::Zero } else { s })
        .collect();
    let (a, a_settle) = LogField::settle_on(&p, 64, 64, &open, Corners::Avoid, 1).unwrap();
    let (c, c_settle) = LogField::settle_on(&p, 64, 64, &open, Corners::Cut, 1).unwrap();
    assert_eq!(a_settle, c_settle);
    assert!(
        a.log == c.log && a.negative == c.negative,
        "the open fields differ"
    );
}

#[test]
fn thin_and_empty_grids_settle_as_in_log_space() {
    let p = ShuntingParams::default();
    use Sign::{Held as H, Negative as N, Positive as P, Zero as Z};
    let cases: [(u16, u16, Vec<Sign>); 6] = [
        (1, 1, vec![P]),
        (1, 1, vec![Z]),
        (1, 6, vec![Z, Z, N, Z, Z, P]),
        (7, 1, vec![P, Z, Z, Z, Z, Z, Z]),
        (3, 3, vec![Z; 9]),
        (3, 2, vec![N, P, N, H, Z, N]),
    ];
    for (w, h, signs) in cases {
        let (plain, _) =
            LogField::settle_with(&p, w, h, &signs, &[], Corners::Cut, false, 1).unwrap();
        let (fast, settle) =
            LogField::settle_with(&p, w, h, &signs, &[], Corners::Cut, true, 1).unwrap();
        assert!(settle.converged, "{w}x{h} {signs:?}: {settle:?}");
        // Obstacles next to the target settle up to about 2e-9 apart here.
        assert_same_field(&plain, &fast, &p, 1e-6, &format!("{w}x{h} {signs:?}"));
    }
}

/// Attenuations like an inflated costmap's: each free cell within 4 cells of an
/// obstacle attenuated by up to 6 (falling off with the distance), the rest 0.
fn inflation(signs: &[Sign], size: usize) -> Vec<f64> {
    let blocked: Vec<bool> = signs.iter().map(|s| *s == Sign::Negative).collect();
    (0..size * size)
        .map(|i| {
            if blocked[i] || signs[i] == Sign::Positive {
                return 0.0;
            }
            let (x, y) = ((i % size) as i64, (i / size) as i64);
            let mut near = f64::INFINITY;
            for dy in -4i64..=4 {
                for dx in -4i64..=4 {
                    let (u, v) = (x + dx, y + dy);
                    if u >= 0
                        && v >= 0
                        && u < size as i64
                        && v < size as i64
                        && blocked[(v * size as i64 + u) as usize]
                    {
                        near = near.min(((dx * dx + dy * dy) as f64).sqrt());
                    }
                }
            }
            if near.is_finite() {
                6.0 * (-(near - 1.0)).exp()
            } else {
                0.0
            }
        })
        .collect()
}

/// The costed field: no attenuation is the plain field to the bit; with one, the
/// accelerated settle (costed cells through the linear sweeps' general update) reaches
/// the plain log-space sweeps' fixed point with the same moves, on any number of
/// threads to the bit, and each free cell satisfies its equation with the attenuation.
#[test]
fn an_attenuated_field_is_settled_to_its_own_fixed_point() {
    let p = ShuntingParams::default();
    let size = 96u16;
    let n = size as usize;
    let signs = random_signs(size, 5);
    let zeros = vec![0.0; n * n];
    for corners in [Corners::Cut, Corners::Avoid] {
        let (plain, _) = LogField::settle_on(&p, size, size, &signs, corners, 1).unwrap();
        let (zero, _) =
            LogField::settle_costed(&p, size, size, &signs, &zeros, corners, 1).unwrap();
        assert_eq!(plain.log, zero.log, "{corners:?}");
        assert_eq!(plain.negative, zero.negative);
    }
    let att = inflation(&signs, n);
    assert!(att.iter().filter(|&&a| a > 0.0).count() > n * n / 4);
    let corners = Corners::Avoid;
    let (slow, s) = LogField::settle_with(&p, size, size, &signs, &att, corners, false, 1).unwrap();
    assert!(s.converged, "{s:?}");
    let (fast, f) = LogField::settle_with(&p, size, size, &signs, &att, corners, true, 1).unwrap();
    assert!(f.converged, "{f:?}");
    assert!(f.linear_sweeps > 0 && f.sweeps <= 2, "{f:?}");
    assert_same_field(&slow, &fast, &p, 1e-9, "attenuated");
    let (two, _) = LogField::settle_with(&p, size, size, &signs, &att, corners, true, 2).unwrap();
    assert_eq!(two.log, fast.log);
    // The equations: y_i = ln(sum_j w_ij x_j) - ln A - a_i at every reached free cell.
    let rule = LogRule::new(&p, n, n, &att);
    let mut worst = 0.0f64;
    for i in 0..n * n {
        if signs[i] != Sign::Zero || !fast.log[i].is_finite() {
            continue;
        }
        let terms: Vec<f64> = rule
            .links(i, fast.removed.as_deref())
            .map(|(_, j, lw)| fast.log[j] + lw)
            .filter(|t| t.is_finite())
            .collect();
        let top = terms.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let sum = top + terms.iter().map(|t| (t - top).exp()).sum::<f64>().ln();
        worst = worst.max((fast.log[i] - (sum - p.a.ln() - att[i])).abs());
    }
    assert!(worst < 1e-6, "worst residual {worst}");
    // Attenuation keeps the pull off the costly cells: the field is weaker there than
    // the plain one, relative to the goal, and no weaker anywhere.
    let (plain, _) = LogField::settle_on(&p, size, size, &signs, corners, 1).unwrap();
    for i in 0..n * n {
        if fast.log[i].is_finite() {
            assert!(fast.log[i] <= plain.log[i] + 1e-9, "cell {i}");
        }
    }
}

/// A warm re-settle after the costs change (an obstacle and its inflation appear) is
/// the cold settle of the new costs, with the same moves.
#[test]
fn a_warm_resettle_after_a_cost_change_is_the_cold_settle() {
    let p = ShuntingParams::default();
    let size = 64u16;
    let n = size as usize;
    let before = random_signs(size, 8);
    let mut after = before.clone();
    for y in 30..34 {
        for x in 20..26 {
            if after[y * n + x] == Sign::Zero {
                after[y * n + x] = Sign::Negative;
            }
        }
    }
    let corners = Corners::Avoid;
    let (old, _) =
        LogField::settle_costed(&p, size, size, &before, &inflation(&before, n), corners, 1)
            .unwrap();
    let att = inflation(&after, n);
    let (cold, _) = LogField::settle_costed(&p, size, size, &after, &att, corners, 1).unwrap();
    let (warm, s) = old.resettle(&p, &after, &att, corners).unwrap().unwrap();
    assert!(s.converged, "{s:?}");
    assert_same_field(&cold, &warm, &p, 1e-9, "costs changed");
    assert_eq!(warm.bound, cold.bound, "costs changed: the repaired bound");
    // Costs alone (the same obstacles) change it too.
    let halved: Vec<f64> = att.iter().map(|a| a / 2.0).collect();
    let (cold, _) = LogField::settle_costed(&p, size, size, &after, &halved, corners, 1).unwrap();
    let (warm, _) = old.resettle(&p, &after, &halved, corners).unwrap().unwrap();
    assert_same_field(&cold, &warm, &p, 1e-9, "costs halved");
    assert_eq!(warm.bound, cold.bound, "costs halved: the repaired bound");
    assert!(matches!(
        LogField::settle_costed(&p, size, size, &after, &[-1.0; 4096], corners, 1),
        Err(ParamError::Attenuation { index: 0, .. })
    ));
    assert!(matches!(
        LogField::settle_costed(&p, size, size, &after, &[0.0; 3], corners, 1),
        Err(ParamError::Attenuation { index: 3, .. })
    ));
}
