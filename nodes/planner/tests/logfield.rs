//! The log-space settle against the linear one on the RC maps, where the linear one
//! does not underflow: the same activities (to the settle's tolerance), the same sign
//! everywhere, and the same gradient-ascent move from every cell.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_core::{ClassIota, Iota};
use rc_lattice::Cell;
use rc_planner::{class_signs, inputs_from_grid};
use rc_shunting::{
    Activity, LogField, MoveTies, Plateau, Shunting, ShuntingParams, ZeroIota, next_cell,
};
use rc_world::{Instance, MapConfig, MapKind};

fn all_iotas() -> Vec<ClassIota> {
    let v = [Iota::Negative, Iota::Zero, Iota::Positive];
    let mut all = Vec::new();
    for resource in v {
        for stone in v {
            for water in v {
                for trap in v {
                    all.push(ClassIota {
                        resource,
                        stone,
                        water,
                        trap,
                    });
                }
            }
        }
    }
    all
}

#[test]
fn log_space_has_the_linear_fixed_point_and_the_same_moves() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut compared = 0;
    // Log-space fields plan between poses, with ties to the first neighbour.
    let first = ShuntingParams {
        move_ties: MoveTies::First,
        ..ShuntingParams::default()
    };
    for params in [
        first,
        ShuntingParams {
            zero_iota: ZeroIota::Insulate,
            plateau: Plateau::Stay,
            ..first
        },
    ] {
        let net = Shunting::new(20, 20, params).unwrap();
        for kind in [
            MapKind::Bridged,
            MapKind::Narrow,
            MapKind::Wide,
            MapKind::Dynamic,
        ] {
            let inst = Instance::generate(kind, &MapConfig::default(), &mut rng).unwrap();
            for iota in all_iotas() {
                let code = iota.code();
                let mut lin = net.landscape();
                assert!(
                    net.settle(&inputs_from_grid(&inst.grid, &iota, net.params()), &mut lin)
                        .converged
                );
                let per = class_signs(&iota, &params);
                let signs: Vec<rc_shunting::Sign> =
                    inst.grid.cells().iter().map(|c| per[c.index()]).collect();
                let (log, s) = LogField::settle(&params, 20, 20, &signs).unwrap();
                assert!(s.converged, "{kind:?} {code}: {s:?}");
                for y in 0..20 {
                    for x in 0..20 {
                        let c = Cell::new(x, y);
                        let v = lin.get(c);
                        match log.get(c) {
                            Activity::Positive { log } => {
                                assert!(v > 0.0, "{kind:?} {code} {c}: {v} vs e^{log}");
                                assert!(
                                    (v.ln() - log).abs() < 1e-7,
                                    "{kind:?} {code} {c}: ln {v} vs {log}"
                                );
                            }
                            Activity::Zero => assert_eq!(
                                v,
                                0.0,
                                "{kind:?} {code} {c} sign {:?} settle {s:?} log {:?}",
                                signs[c.y as usize * 20 + c.x as usize],
                                log.get(Cell::new(1, 0))
                            ),
                            Activity::Negative(n) => {
                                assert!((v - n).abs() < 1e-8, "{kind:?} {code} {c}: {v} vs {n}")
                            }
                        }
                        assert_eq!(
                            log.next_cell(c, &params),
                            next_cell(&lin, c, &params, 0),
                            "{kind:?} iota {code} from {c}"
                        );
                        compared += 1;
                    }
                }
            }
        }
    }
    assert_eq!(compared, 2 * 4 * 81 * 400);
}
