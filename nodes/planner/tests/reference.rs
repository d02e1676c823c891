//! The optimised settle against a plain, obviously-correct implementation of the same
//! sweep: the results must be identical to the bit. On a machine with AVX2 (this one)
//! the optimised settle runs its AVX2 build, so this also shows that the AVX2 and
//! baseline builds compute the same numbers.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_core::Grid;
use rc_core::{ClassIota, Iota};
use rc_lattice::Cell;
use rc_planner::inputs_from_grid;
use rc_shunting::{Shunting, ShuntingParams, WeightRule};
use rc_world::{Instance, MapConfig, MapKind};

/// Over-relaxed symmetric Gauss-Seidel, one cell at a time, in the documented order of
/// operations: `rest = I/A + wo (up + down + ahead) + wd (four diagonals)`, then
/// `new = ((1 - w) old + w rest) + (w wo) [behind]^+`.
fn reference(grid: &Grid, iota: &ClassIota, p: &ShuntingParams) -> (Vec<f64>, u32) {
    let (w, h) = (grid.width() as usize, grid.height() as usize);
    let s = w + 2;
    let (o, d) = p.weights();
    let (wo, wd, inv_a) = (o / p.a, d / p.a, 1.0 / p.a);
    let (keep, gain, chain) = (1.0 - p.relaxation, p.relaxation, p.relaxation * wo);
    let mut input = vec![0.0; s * (h + 2)];
    for y in 0..h {
        for x in 0..w {
            let c = grid.get(Cell::new(x as u16, y as u16));
            input[(y + 1) * s + x + 1] = f64::from(iota.get(c).value()) * p.e;
        }
    }
    let mut x = vec![0.0f64; s * (h + 2)];
    if !input.iter().any(|&v| v > 0.0) {
        return (input.iter().map(|i| i * inv_a).collect(), 0);
    }
    let pos = |v: f64| if v > 0.0 { v } else { 0.0 };
    for sweep in 1..=p.max_sweeps {
        let mut converged = true;
        for backward in [false, true] {
            for row in 0..h {
                let yy = if backward { h - row } else { row + 1 };
                let mut behind = 0.0;
                for col in 0..w {
                    let xx = if backward { w - col } else { col + 1 };
                    let i = yy * s + xx;
                    let ahead = if backward { i - 1 } else { i + 1 };
                    let rest = input[i] * inv_a
                        + wo * (pos(x[i - s]) + pos(x[i + s]) + pos(x[ahead]))
                        + wd * (pos(x[i - s - 1])
                            + pos(x[i - s + 1])
                            + pos(x[i + s - 1])
                            + pos(x[i + s + 1]));
                    let new = (keep * x[i] + gain * rest) + chain * behind;
                    if backward && (new - x[i]).abs() - p.tolerance * new.abs() > 0.0 {
                        converged = false;
                    }
                    x[i] = new;
                    behind = pos(new);
                }
            }
        }
        if converged {
            return (x, sweep);
        }
    }
    (x, p.max_sweeps)
}

fn unpad(v: &[f64], w: usize, h: usize) -> Vec<f64> {
    (0..h)
        .flat_map(|y| v[(y + 1) * (w + 2) + 1..(y + 1) * (w + 2) + 1 + w].to_vec())
        .collect()
}

#[test]
fn settle_is_bit_identical_to_the_plain_sweep() {
    let (p, z, n) = (Iota::Positive, Iota::Zero, Iota::Negative);
    let settings = [
        ClassIota::FIG2_A,
        ClassIota::FIG2_B,
        ClassIota {
            resource: z,
            stone: p,
            water: z,
            trap: p,
        },
        ClassIota {
            resource: n,
            stone: n,
            water: n,
            trap: n,
        },
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let mut checked = 0;
    for weights in [WeightRule::InverseDistance, WeightRule::Distance] {
        let params = ShuntingParams {
            weights,
            ..ShuntingParams::default()
        };
        let net = Shunting::new(20, 20, params).unwrap();
        for k in 0..12 {
            let kind = [
                MapKind::Bridged,
                MapKind::Narrow,
                MapKind::Wide,
                MapKind::Dynamic,
            ][k % 4];
            let i = Instance::generate(kind, &MapConfig::default(), &mut rng).unwrap();
            for iota in &settings {
                let mut land = net.landscape();
                let s = net.settle(&inputs_from_grid(&i.grid, iota, net.params()), &mut land);
                let (expect, sweeps) = reference(&i.grid, iota, &params);
                assert_eq!(s.sweeps, sweeps);
                let got: Vec<u64> = land.to_vec().iter().map(|v| v.to_bits()).collect();
                let want: Vec<u64> = unpad(&expect, 20, 20).iter().map(|v| v.to_bits()).collect();
                assert_eq!(got, want, "{kind:?} {iota:?} {weights:?}");
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 96);
}
