//! The river-crossing task's use of the field: which sign each object class puts into
//! Eq. 1 under the decision network's iota, and the inputs of a whole grid.

use rc_core::{Class, ClassIota, Grid, Iota};
use rc_shunting::{Inputs, ShuntingParams, Sign, ZeroIota};

/// The sign of an iota value.
pub fn sign_of(iota: Iota) -> Sign {
    match iota {
        Iota::Negative => Sign::Negative,
        Iota::Zero => Sign::Zero,
        Iota::Positive => Sign::Positive,
    }
}

/// The sign each class gets under `iota` (indexed by [`Class::index`]): grass is
/// background (no input, conducts); an object class of iota 0 is held under
/// [`ZeroIota::Insulate`].
pub fn class_signs(iota: &ClassIota, params: &ShuntingParams) -> [Sign; Class::ALL.len()] {
    Class::ALL.map(|c| {
        let v = iota.get(c);
        if v == Iota::Zero && c != Class::Grass && params.zero_iota == ZeroIota::Insulate {
            Sign::Held
        } else {
            sign_of(v)
        }
    })
}

/// The task's inputs: `iota(class) * E` for each cell's class, grass 0, with
/// `params.zero_iota` applied.
pub fn inputs_from_grid(grid: &Grid, iota: &ClassIota, params: &ShuntingParams) -> Inputs {
    let mut inputs = Inputs::zeros(grid.width(), grid.height());
    fill_inputs_from_grid(&mut inputs, grid, iota, params);
    inputs
}

/// As [`inputs_from_grid`], reusing `inputs` (which must have the grid's size).
pub fn fill_inputs_from_grid(
    inputs: &mut Inputs,
    grid: &Grid,
    iota: &ClassIota,
    params: &ShuntingParams,
) {
    assert_eq!(inputs.size(), (grid.width(), grid.height()));
    let per_class = class_signs(iota, params);
    let signs: Vec<Sign> = grid.cells().iter().map(|&c| per_class[c.index()]).collect();
    inputs.fill_from_signs(&signs, params.e);
}

#[cfg(test)]
mod tests {
    use super::*;
    use rc_lattice::Cell;
    use rc_shunting::Shunting;

    #[test]
    fn held_cells_are_zero_and_pass_nothing() {
        // A target left of a wall-to-wall column of water, the far side beyond it.
        let rows = ["..w..", ".rw..", "..w.."];
        let grid = Grid::parse(&rows).unwrap();
        let iota = ClassIota {
            water: Iota::Zero,
            ..ClassIota::FIG2_A
        };
        let conduct = ShuntingParams::default();
        let insulate = ShuntingParams {
            zero_iota: ZeroIota::Insulate,
            ..conduct
        };
        assert_eq!(
            class_signs(&iota, &conduct)[Class::Water.index()],
            Sign::Zero
        );
        assert_eq!(
            class_signs(&iota, &insulate)[Class::Water.index()],
            Sign::Held
        );
        assert_eq!(
            class_signs(&iota, &insulate)[Class::Grass.index()],
            Sign::Zero
        );
        let settle = |params: ShuntingParams| {
            let net = Shunting::new(5, 3, params).unwrap();
            let inputs = inputs_from_grid(&grid, &iota, &params);
            let mut land = net.landscape();
            assert!(net.settle(&inputs, &mut land).converged);
            assert!(net.residual(&inputs, &land) < 1e-8);
            land
        };
        let (c, i) = (settle(conduct), settle(insulate));
        let far = Cell::new(4, 1);
        assert!(c.get(far) > 0.0 && c.get(Cell::new(2, 1)) > 0.0);
        assert_eq!(i.get(far), 0.0);
        for y in 0..3 {
            assert_eq!(i.get(Cell::new(2, y)), 0.0);
        }
        // Exactly the landscape of a negative river, with the river itself at 0.
        let negative = ClassIota {
            water: Iota::Negative,
            ..iota
        };
        let net = Shunting::new(5, 3, conduct).unwrap();
        let mut n = net.landscape();
        net.settle(&inputs_from_grid(&grid, &negative, &conduct), &mut n);
        for (k, (a, b)) in i.to_vec().iter().zip(n.to_vec()).enumerate() {
            if k % 5 == 2 {
                assert!(b < 0.0 && *a == 0.0);
            } else {
                assert_eq!(*a, b);
            }
        }
    }
}
