//! The study of the open choices: the configurations `evolver results --choices`
//! replicates, each named by its folder under `results/choices/`, in the README's order
//! (its table is tested against this list).

/// A row of the study of the open choices (the README's table).
pub struct OpenChoice {
    /// Its folder under `<out>/choices/`.
    pub name: &'static str,
    /// The options that make it.
    pub options: &'static [&'static str],
    /// A candidate for the default (or the former default): also run on the fresh seed
    /// set.
    pub candidate: bool,
}

const fn row(name: &'static str, options: &'static [&'static str]) -> OpenChoice {
    OpenChoice {
        name,
        options,
        candidate: false,
    }
}

const fn candidate(name: &'static str, options: &'static [&'static str]) -> OpenChoice {
    OpenChoice {
        name,
        options,
        candidate: true,
    }
}

/// The first seed of the second seed set (101-115 for 15 runs), on which the default and
/// every candidate for it are replicated too, into `<dir>/seeds-101`: a configuration
/// counts only if it holds on both, so that the study cannot tune the model to seeds
/// 1-15.
pub const FRESH_SEED: u64 = 101;

/// The study of the open choices, in the README's order. Every row names the tie rule and
/// the step limit it was run with, so that it keeps its configuration whatever the
/// defaults are: the rows before `random-ties` vary one choice of the former defaults
/// (first ties, 100 moves: the `first-ties-100` row), the later ones the tie rule and the
/// step limit that became the defaults (decision record 0004).
pub const CHOICES: &[OpenChoice] = &[
    candidate(
        "first-ties-100",
        &["--move-ties", "first", "--step-limit", "100"],
    ),
    row("plateau-stay", &[F, "first", L, "100", "--plateau", "stay"]),
    row(
        "until-failure",
        &[F, "first", L, "100", "--evaluation", "until-failure"],
    ),
    row(
        "weights-distance",
        &[F, "first", L, "100", "--weights", "distance"],
    ),
    row("stones-20", &[F, "first", L, "100", "--stones", "20"]),
    row("step-limit-200", &[F, "first", L, "200"]),
    row("traps-5", &[F, "first", L, "100", "--traps", "5"]),
    row(
        "init-range-0.5",
        &[F, "first", L, "100", "--init-range", "0.5"],
    ),
    row(
        "one-decision",
        &[F, "first", L, "100", "--step-order", "one-decision"],
    ),
    row(
        "spare-all-tied",
        &[F, "first", L, "100", "--ties", "spare-all-tied"],
    ),
    row("staged", &[F, "first", L, "100", "--curriculum", "staged"]),
    row(
        "iota-zero-insulate",
        &[F, "first", L, "100", "--iota-zero", "insulate"],
    ),
    row(
        "iota-zero-insulate-plateau-stay",
        &[
            F,
            "first",
            L,
            "100",
            "--iota-zero",
            "insulate",
            "--plateau",
            "stay",
        ],
    ),
    row("random-ties", &[F, "random", L, "100"]),
    row(
        "random-ties-stay",
        &[F, "random", L, "100", "--plateau", "stay"],
    ),
    row(
        "random-ties-peak",
        &[F, "random", L, "100", "--plateau", "stay-at-peak"],
    ),
    row(
        "random-ties-stay-200",
        &[F, "random", L, "200", "--plateau", "stay"],
    ),
    candidate(
        "random-ties-peak-200",
        &[F, "random", L, "200", "--plateau", "stay-at-peak"],
    ),
    row(
        "random-ties-200-traps-5",
        &[F, "random", L, "200", "--traps", "5"],
    ),
    row(
        "random-ties-200-until-failure",
        &[F, "random", L, "200", "--evaluation", "until-failure"],
    ),
    row(
        "init-range-0.75",
        &[F, "random", L, "200", "--init-range", "0.75"],
    ),
    candidate(
        "population-500",
        &[F, "random", L, "200", "--population", "500"],
    ),
];

/// The two options every row of [`CHOICES`] names.
const F: &str = "--move-ties";
const L: &str = "--step-limit";

/// Rows of the study whose figures are drawn too (the README shows their champion).
pub const DRAWN: &[&str] = &["iota-zero-insulate"];
