//! Gradient ascent on settled landscapes: shortest paths round obstacles, the two
//! landscapes of the paper's Fig. 2, and the tie and plateau rules.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_core::{Class, Grid};
use rc_core::{ClassIota, Iota};
use rc_lattice::Cell;
use rc_planner::inputs_from_grid;
use rc_shunting::{
    Landscape, MoveTies, Plateau, Shunting, ShuntingParams, WeightRule, distances, next_cell,
    tie_draw,
};
use rc_world::{Instance, MapConfig, MapKind};

use Iota::Negative as N;

/// Resource attracts, traps repel: the maze tests' setting.
const SEEK: ClassIota = ClassIota::FIG2_A;

/// Follows the gradient from `start` until it stands on a cell for which `arrived`
/// holds; returns the path (start included). Panics on a loop, a trap or a dead end.
fn ascend(
    grid: &Grid,
    iota: &ClassIota,
    params: ShuntingParams,
    start: Cell,
    arrived: impl Fn(Cell) -> bool,
) -> Vec<Cell> {
    let net = Shunting::new(grid.width(), grid.height(), params).unwrap();
    let mut land = net.landscape();
    assert!(
        net.settle(&inputs_from_grid(grid, iota, net.params()), &mut land)
            .converged
    );
    let mut path = vec![start];
    let mut at = start;
    while !arrived(at) {
        let next = next_cell(&land, at, &params, 0);
        assert_ne!(next, at, "stuck at {at:?}");
        assert_ne!(
            iota.get(grid.get(next)),
            N,
            "stepped onto an obstacle at {next:?}"
        );
        assert!(
            path.len() < grid.len(),
            "no arrival after {} moves: {path:?}",
            path.len()
        );
        path.push(next);
        at = next;
    }
    path
}

fn find(grid: &Grid, class: Class) -> Vec<Cell> {
    (0..grid.len())
        .map(|i| grid.cell(i))
        .filter(|&c| grid.get(c) == class)
        .collect()
}

/// Moves of a breadth-first shortest path from `start` to the resource, avoiding traps.
fn bfs_moves(grid: &Grid, start: Cell) -> u32 {
    let d = distances(
        grid.width(),
        grid.height(),
        find(grid, Class::Resource),
        |c| grid.get(c) != Class::Trap,
    );
    d[grid.index(start)]
}

fn assert_shortest(rows: &[&str], start: Cell) {
    let grid = Grid::parse(rows).unwrap();
    for weights in [WeightRule::InverseDistance, WeightRule::Distance] {
        let params = ShuntingParams {
            weights,
            ..ShuntingParams::default()
        };
        let path = ascend(&grid, &SEEK, params, start, |c| {
            grid.get(c) == Class::Resource
        });
        let moves = path.len() as u32 - 1;
        assert_eq!(moves, bfs_moves(&grid, start), "{weights:?}: {path:?}");
        assert!(path.windows(2).all(|p| p[0].is_neighbour(p[1])));
    }
}

#[test]
fn wall_with_a_gap() {
    let mut rows = vec!["..........t........."; 20];
    rows[16] = "...................."; // the gap
    rows[4] = "..........t......r..";
    assert_shortest(&rows, Cell::new(2, 3));
}

#[test]
fn u_shape_that_traps_a_potential_field() {
    // A cup of traps open to the left, away from the resource; the animat starts inside,
    // where a potential field would leave it at a local minimum against the bottom.
    let rows = [
        "....................",
        "....................",
        "....................",
        "....................",
        "....................",
        "......ttttttttt.....",
        "..............t.....",
        "..............t.....",
        "..............t.....",
        "..............t...r.",
        "..............t.....",
        "..............t.....",
        "..............t.....",
        "..............t.....",
        "......ttttttttt.....",
        "....................",
        "....................",
        "....................",
        "....................",
        "....................",
    ];
    assert_shortest(&rows, Cell::new(12, 9));
}

#[test]
fn winding_maze() {
    // A serpentine: every fourth row is a wall with a gap at alternating ends.
    let rows = [
        "r...................",
        "....................",
        "....................",
        "ttttttttttttttttttt.",
        "....................",
        "....................",
        "....................",
        ".ttttttttttttttttttt",
        "....................",
        "....................",
        "....................",
        "ttttttttttttttttttt.",
        "....................",
        "....................",
        "....................",
        ".ttttttttttttttttttt",
        "....................",
        "....................",
        "....................",
        "....................",
    ];
    assert_shortest(&rows, Cell::new(0, 19));
    assert_eq!(
        bfs_moves(&Grid::parse(&rows).unwrap(), Cell::new(0, 19)),
        80
    );
}

fn map3(seed: u64) -> Instance {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    Instance::generate(MapKind::Wide, &MapConfig::default(), &mut rng).unwrap()
}

#[test]
fn fig2_a_resource_attracts_traps_repel() {
    // Iota a: resource +15, stone 0, water 0, trap -15. The river carries activity, so
    // the gradient leads straight to the resource (through the water, which is what
    // drowns an animat that has not learnt to avoid it).
    for seed in 0..20 {
        let i = map3(seed);
        let path = ascend(&i.grid, &SEEK, ShuntingParams::default(), i.start, |c| {
            c == i.resource
        });
        assert_eq!(
            path.len() as u32 - 1,
            bfs_moves(&i.grid, i.start),
            "seed {seed}"
        );
        assert!(path.iter().any(|&c| i.grid.get(c) == Class::Water));
    }
}

#[test]
fn fig2_b_no_activity_crosses_the_river_and_the_animat_heads_for_the_nearest_stone() {
    // Iota b: resource +15, stone +15, water -15, trap -15.
    let b = ClassIota::FIG2_B;
    let net = Shunting::new(20, 20, ShuntingParams::default()).unwrap();
    for seed in 0..20 {
        let i = map3(seed);
        let mut land = net.landscape();
        net.settle(&inputs_from_grid(&i.grid, &b, net.params()), &mut land);
        for c in find(&i.grid, Class::Water) {
            assert!(
                land.get(c) < 0.0,
                "seed {seed}: water at {c:?} has {}",
                land.get(c)
            );
        }
        // The left bank is the same with nothing at all right of the river.
        let mut left_only = i.grid.clone();
        for k in 0..left_only.len() {
            let c = left_only.cell(k);
            if c.x >= 14 {
                left_only.set(c, Class::Grass);
            }
        }
        let mut land2 = net.landscape();
        net.settle(&inputs_from_grid(&left_only, &b, net.params()), &mut land2);
        for y in 0..20 {
            for x in 0..12 {
                let c = Cell::new(x, y);
                let (a, z) = (land.get(c), land2.get(c));
                assert!(
                    (a - z).abs() <= 1e-9 * a.abs(),
                    "seed {seed} {c:?}: {a} vs {z}"
                );
            }
        }
        // Gradient ascent goes to a nearest stone, by a shortest path.
        let stones = find(&i.grid, Class::Stone);
        let passable = |c: Cell| !matches!(i.grid.get(c), Class::Water | Class::Trap);
        let d = distances(i.grid.width(), i.grid.height(), [i.start], passable);
        let nearest = stones.iter().map(|&s| d[i.grid.index(s)]).min().unwrap();
        let path = ascend(&i.grid, &b, ShuntingParams::default(), i.start, |c| {
            stones.contains(&c)
        });
        assert_eq!(path.len() as u32 - 1, nearest, "seed {seed}: {path:?}");
    }
}

/// The plateau rule `plateau` with ties to the first neighbour clockwise from north.
fn navigation(plateau: Plateau) -> ShuntingParams {
    ShuntingParams {
        plateau,
        move_ties: MoveTies::First,
        ..ShuntingParams::default()
    }
}

#[test]
fn activities_equal_up_to_settling_noise_are_ties() {
    // West is higher than north only by 1e-9 relative: noise, so north (first) wins;
    // by 1e-3 it is a real difference.
    #[rustfmt::skip]
    let v = [
        0.0, 1.0, 0.0,
        1.0 + 1e-9, 0.5, 0.0,
        0.0, 0.0, 0.0,
    ];
    let land = Landscape::from_values(3, 3, &v).unwrap();
    assert_eq!(
        next_cell(&land, Cell::new(1, 1), &navigation(Plateau::Move), 0),
        Cell::new(1, 0)
    );
    let mut v = v;
    v[3] = 1.001;
    let land = Landscape::from_values(3, 3, &v).unwrap();
    assert_eq!(
        next_cell(&land, Cell::new(1, 1), &navigation(Plateau::Move), 0),
        Cell::new(0, 1)
    );
    // Stay needs a clearly higher neighbour to move.
    let mut v = [0.0; 9];
    v[4] = 1.0;
    v[1] = 1.0 + 1e-9;
    let land = Landscape::from_values(3, 3, &v).unwrap();
    assert_eq!(
        next_cell(&land, Cell::new(1, 1), &navigation(Plateau::Stay), 0),
        Cell::new(1, 1)
    );
}

#[test]
fn ties_go_to_the_first_neighbour_clockwise_from_north() {
    let flat = Landscape::from_values(3, 3, &[0.0; 9]).unwrap();
    assert_eq!(
        next_cell(&flat, Cell::new(1, 1), &navigation(Plateau::Move), 0),
        Cell::new(1, 0)
    );
    // East and west tie above the rest: east comes first.
    #[rustfmt::skip]
    let v = [
        0.0, 0.0, 0.0,
        2.0, 1.0, 2.0,
        0.0, 0.0, 0.0,
    ];
    let land = Landscape::from_values(3, 3, &v).unwrap();
    assert_eq!(
        next_cell(&land, Cell::new(1, 1), &navigation(Plateau::Move), 0),
        Cell::new(2, 1)
    );
    // In a corner only in-grid neighbours count (E, SE, S): E wins the tie.
    assert_eq!(
        next_cell(&flat, Cell::new(0, 0), &navigation(Plateau::Move), 0),
        Cell::new(1, 0)
    );
    assert!(Landscape::from_values(3, 3, &[0.0; 8]).is_none());
}

/// A strict local maximum at the centre; west is its best neighbour.
#[rustfmt::skip]
const PEAK: [f64; 9] = [
    0.1, 0.2, 0.1,
    0.3, 1.0, 0.1,
    0.1, 0.1, 0.1,
];

#[test]
fn when_no_neighbour_is_higher_move_anyway_or_stay() {
    let peak = Landscape::from_values(3, 3, &PEAK).unwrap();
    let centre = Cell::new(1, 1);
    assert_eq!(
        next_cell(&peak, centre, &navigation(Plateau::Move), 0),
        Cell::new(0, 1)
    );
    assert_eq!(
        next_cell(&peak, centre, &navigation(Plateau::Stay), 0),
        centre
    );
    // Equal to the current cell is not higher.
    let level = Landscape::from_values(3, 3, &[1.0; 9]).unwrap();
    assert_eq!(
        next_cell(&level, centre, &navigation(Plateau::Stay), 0),
        centre
    );
    assert_eq!(
        next_cell(&level, centre, &navigation(Plateau::Move), 0),
        Cell::new(1, 0)
    );
}

#[test]
fn stay_at_peak_stays_only_where_every_neighbour_is_clearly_lower() {
    let peak = Landscape::from_values(3, 3, &PEAK).unwrap();
    let centre = Cell::new(1, 1);
    let p = navigation(Plateau::StayAtPeak);
    assert_eq!(next_cell(&peak, centre, &p, 0), centre);
    // Level with its best neighbour is no peak: it moves (where Stay would not).
    let level = Landscape::from_values(3, 3, &[1.0; 9]).unwrap();
    assert_eq!(next_cell(&level, centre, &p, 0), Cell::new(1, 0));
    // Within the tie tolerance above its best neighbour is no peak either.
    let mut v = [1.0; 9];
    v[4] = 1.0 + 1e-9;
    let nearly = Landscape::from_values(3, 3, &v).unwrap();
    assert_eq!(next_cell(&nearly, centre, &p, 0), Cell::new(1, 0));
    // A clearly higher neighbour is followed under every rule.
    let mut v = [0.0; 9];
    v[5] = 2.0;
    let slope = Landscape::from_values(3, 3, &v).unwrap();
    for plateau in [Plateau::Move, Plateau::Stay, Plateau::StayAtPeak] {
        assert_eq!(
            next_cell(&slope, centre, &navigation(plateau), 0),
            Cell::new(2, 1)
        );
    }
}

/// The moves of `draws` consecutive tie-stream words from `seed`, counted per cell of
/// a 3 x 3 grid (row-major), from the centre.
fn random_moves(land: &Landscape, plateau: Plateau, seed: u64, draws: u32) -> [u32; 9] {
    let p = ShuntingParams {
        move_ties: MoveTies::Random,
        ..navigation(plateau)
    };
    let mut counts = [0; 9];
    for step in 0..draws {
        let c = next_cell(land, Cell::new(1, 1), &p, tie_draw(seed, step));
        counts[c.y as usize * 3 + c.x as usize] += 1;
    }
    counts
}

#[test]
fn random_ties_are_uniform_over_the_tied_neighbours_and_reproducible() {
    // The four orthogonal neighbours tie above the diagonals (and the centre).
    #[rustfmt::skip]
    let v = [
        0.5, 2.0, 0.5,
        2.0, 1.0, 2.0 * (1.0 + 1e-9),
        0.5, 2.0, 0.5,
    ];
    let cross = Landscape::from_values(3, 3, &v).unwrap();
    let n = 40_000;
    let counts = random_moves(&cross, Plateau::Move, 7, n);
    assert_eq!(
        counts,
        random_moves(&cross, Plateau::Move, 7, n),
        "same seed"
    );
    assert_ne!(
        counts,
        random_moves(&cross, Plateau::Move, 8, n),
        "other seed"
    );
    for (i, &k) in counts.iter().enumerate() {
        if [1, 3, 5, 7].contains(&i) {
            // Binomial(40000, 1/4): sd about 87; 5 sd either way.
            assert!((9_565..=10_435).contains(&k), "cell {i}: {k} of {n}");
        } else {
            assert_eq!(k, 0, "cell {i} is not among the best");
        }
    }
    assert_eq!(counts.iter().sum::<u32>(), n);
    // The exact first moves of seed 7 (N, E, S, W are cells 1, 5, 7, 3).
    let p = ShuntingParams {
        move_ties: MoveTies::Random,
        ..ShuntingParams::default()
    };
    let first: Vec<Cell> = (0..6)
        .map(|s| next_cell(&cross, Cell::new(1, 1), &p, tie_draw(7, s)))
        .collect();
    assert_eq!(first, FIRST_RANDOM_MOVES.map(|(x, y)| Cell::new(x, y)));
    // On a flat grid all eight tie; Stay keeps the animat where it is, StayAtPeak and
    // Move spread it over all eight.
    let flat = Landscape::from_values(3, 3, &[0.0; 9]).unwrap();
    assert_eq!(random_moves(&flat, Plateau::Stay, 3, 100)[4], 100);
    for plateau in [Plateau::Move, Plateau::StayAtPeak] {
        let c = random_moves(&flat, plateau, 3, 8_000);
        assert_eq!(c[4], 0);
        for (i, &k) in c.iter().enumerate().filter(|&(i, _)| i != 4) {
            // Binomial(8000, 1/8): sd about 30.
            assert!((850..=1_150).contains(&k), "{plateau:?} cell {i}: {k}");
        }
    }
}

/// Seed 7's first six moves among the tied N, E, S, W (in that scan order), worked out
/// outside this code: index `(splitmix64(7, step) * 4) >> 64` into that list, with
/// SplitMix64 as published (`z = seed + (step + 1) * 0x9e3779b97f4a7c15`, then its two
/// xor-shift-multiply rounds and a final xor-shift).
const FIRST_RANDOM_MOVES: [(u16, u16); 6] = [(2, 1), (1, 0), (0, 1), (1, 2), (2, 1), (1, 0)];
