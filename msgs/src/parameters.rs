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
    /// `(path, description)` for every leaf, paths relative to this value, except the
    /// leaves of [`Self::sections`].
    fn descriptions() -> Vec<(String, &'static str)>;

    /// Sections named by a list parameter's values, as nav2's `planner_plugins: [A, B]`
    /// opens `A.*` and `B.*`; none by default.
    fn sections() -> Option<Sections> {
        None
    }
}

/// Parameter sections named by the values of a list parameter. Each is its own copy of
/// `defaults`; a name of the list that is no other parameter's opens one, and the
/// sections of names not in the list are not there.
#[derive(Clone, Debug)]
pub struct Sections {
    /// The list parameter's path.
    pub list: &'static str,
    /// One section's defaults.
    pub defaults: serde_json::Value,
    /// One section's leaves' descriptions, paths relative to the section.
    pub descriptions: Vec<(String, &'static str)>,
}

impl Sections {
    /// The sections of `T`, a section type whose `Default` is each one's defaults.
    pub fn of<T: Described + serde::Serialize + Default>(list: &'static str) -> Sections {
        Sections {
            list,
            defaults: serde_json::to_value(T::default()).unwrap_or(serde_json::Value::Null),
            descriptions: T::descriptions(),
        }
    }

    /// The names the list holds in `root`, a settings value.
    pub fn names(&self, root: &serde_json::Value) -> Vec<String> {
        root.get(self.list)
            .and_then(serde_json::Value::as_array)
            .map(|names| {
                names
                    .iter()
                    .filter_map(|n| n.as_str().map(String::from))
                    .collect()
            })
            .unwrap_or_default()
    }
}

/// Every leaf's description of a settings value: `T`'s own, then each of its sections'
/// under the section's name.
pub fn all_descriptions<T: Described>(value: &serde_json::Value) -> Vec<(String, &'static str)> {
    let mut all = T::descriptions();
    if let Some(sections) = T::sections() {
        for name in sections.names(value) {
            all.extend(
                sections
                    .descriptions
                    .iter()
                    .map(|(path, d)| (format!("{name}.{path}"), *d)),
            );
        }
    }
    all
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
