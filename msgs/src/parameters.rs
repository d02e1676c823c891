//! What a node's parameters mean: the line `--print-parameters` prints above each one
//! (and so the commented parameter blocks of the crate READMEs).
//!
//! A node's settings are one serde struct whose leaves, by dotted path (`shunting.a`),
//! are its parameters; each settings type says what its own leaves are, and a type that
//! holds another takes that one's under its field name ([`nested`]). The node refuses to
//! print its parameters when a leaf has no description or a description no leaf, so the
//! two cannot drift apart (the README test runs every node's `--print-parameters`).

/// Settings whose leaves are ROS parameters, each with one line saying what it is.
pub trait Described {
    /// `(path, description)` for every leaf, paths relative to this value.
    fn descriptions() -> Vec<(String, &'static str)>;
}

/// `T`'s descriptions under `field.`.
pub fn nested<T: Described>(field: &str) -> impl Iterator<Item = (String, &'static str)> + '_ {
    T::descriptions()
        .into_iter()
        .map(move |(path, d)| (format!("{field}.{path}"), d))
}

/// Descriptions of leaves written out by path, under `field.`: for a type whose crate
/// lists its fields' descriptions without depending on this one.
pub fn under<'a>(
    field: &'a str,
    list: &'a [(&'static str, &'static str)],
) -> impl Iterator<Item = (String, &'static str)> + 'a {
    list.iter()
        .map(move |&(path, d)| (format!("{field}.{path}"), d))
}

/// Descriptions of leaves written out by path.
pub fn leaves<'a>(
    list: &'a [(&'static str, &'static str)],
) -> impl Iterator<Item = (String, &'static str)> + 'a {
    list.iter().map(|&(path, d)| (path.to_string(), d))
}
