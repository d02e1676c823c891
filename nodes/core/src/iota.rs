//! Iota: the sign of the external input a class of objects gets in the shunting network.

use crate::grid::Class;
use serde::{Deserialize, Serialize};

/// A decision-network output after thresholding: -1, 0 or +1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(into = "i8", try_from = "i8")]
#[repr(i8)]
pub enum Iota {
    /// The class repels: its cells get input -E.
    Negative = -1,
    /// The class gets no external input; its cells take their neighbours' activity.
    Zero = 0,
    /// The class attracts: its cells get input +E.
    Positive = 1,
}

impl Iota {
    /// -1, 0 or +1.
    pub fn value(self) -> i8 {
        self as i8
    }

    /// The iota of value `v`, if `v` is -1, 0 or +1.
    pub fn from_value(v: i8) -> Option<Iota> {
        match v {
            -1 => Some(Iota::Negative),
            0 => Some(Iota::Zero),
            1 => Some(Iota::Positive),
            _ => None,
        }
    }
}

impl From<Iota> for i8 {
    fn from(i: Iota) -> i8 {
        i.value()
    }
}

impl TryFrom<i8> for Iota {
    type Error = String;
    fn try_from(v: i8) -> Result<Iota, String> {
        Iota::from_value(v).ok_or_else(|| format!("iota must be -1, 0 or 1, got {v}"))
    }
}

/// The iota of each non-grass class. Grass never gets external input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct ClassIota {
    /// The resource's.
    pub resource: Iota,
    /// The stones'.
    pub stone: Iota,
    /// The water's.
    pub water: Iota,
    /// The traps'.
    pub trap: Iota,
}

impl ClassIota {
    /// Number of distinct settings (3^4).
    pub const COUNT: usize = 81;

    /// The paper's Fig. 2a: resource +15, stone 0, water 0, trap -15 ("head for the
    /// resource, avoid traps"). Also the "correct" strategy while carrying a stone.
    pub const FIG2_A: ClassIota = ClassIota {
        resource: Iota::Positive,
        stone: Iota::Zero,
        water: Iota::Zero,
        trap: Iota::Negative,
    };

    /// The paper's Fig. 2b: resource +15, stone +15, water -15, trap -15 ("head for the
    /// nearest stone, avoid the river and traps").
    pub const FIG2_B: ClassIota = ClassIota {
        resource: Iota::Positive,
        stone: Iota::Positive,
        water: Iota::Negative,
        trap: Iota::Negative,
    };

    /// Every class 0: no external input anywhere.
    pub const ZERO: ClassIota = ClassIota {
        resource: Iota::Zero,
        stone: Iota::Zero,
        water: Iota::Zero,
        trap: Iota::Zero,
    };

    /// The iota of `class` (grass: always 0).
    pub fn get(&self, class: Class) -> Iota {
        match class {
            Class::Grass => Iota::Zero,
            Class::Resource => self.resource,
            Class::Stone => self.stone,
            Class::Water => self.water,
            Class::Trap => self.trap,
        }
    }

    /// A dense code in `0..COUNT`, for tables and caches.
    pub fn code(&self) -> usize {
        [self.resource, self.stone, self.water, self.trap]
            .iter()
            .fold(0, |acc, i| acc * 3 + (i.value() + 1) as usize)
    }

    /// Whether any class attracts: without one the landscape has no positive activity.
    pub fn any_positive(&self) -> bool {
        [self.resource, self.stone, self.water, self.trap].contains(&Iota::Positive)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_dense_and_distinct() {
        let all = [Iota::Negative, Iota::Zero, Iota::Positive];
        let mut seen = [false; ClassIota::COUNT];
        for r in all {
            for s in all {
                for w in all {
                    for t in all {
                        let c = ClassIota {
                            resource: r,
                            stone: s,
                            water: w,
                            trap: t,
                        }
                        .code();
                        assert!(!seen[c]);
                        seen[c] = true;
                    }
                }
            }
        }
        assert!(seen.iter().all(|&s| s));
        assert_eq!(ClassIota::ZERO.code(), 40);
    }

    #[test]
    fn iota_serialises_as_a_number_and_rejects_others() {
        assert_eq!(serde_json::to_string(&Iota::Negative).unwrap(), "-1");
        assert_eq!(serde_json::from_str::<Iota>("1").unwrap(), Iota::Positive);
        assert!(serde_json::from_str::<Iota>("2").is_err());
    }
}
