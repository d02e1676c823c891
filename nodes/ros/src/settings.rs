//! A node's settings as ROS parameters.
//!
//! Each node keeps its settings in one serde struct whose `Default` is the single
//! source of its defaults. Its leaves, named by their dotted path (`shunting.a`), are
//! the node's parameters: `-p` assigns them (the value parsed to the leaf's type), and
//! the node declares them so that `ros2 param list/get` shows what it runs with.

use rc_msgs::parameters::{Described, Sections};
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};
use thiserror::Error;

/// Parameters a node's settings refuse.
#[derive(Debug, Error, PartialEq, Eq)]
#[allow(missing_docs)] // the fields: what the message names
pub enum SettingsError {
    /// A parameter the node does not have.
    #[error("unknown parameter {name:?}; the parameters are: {known}")]
    Unknown { name: String, known: String },
    /// A value of the wrong type for its parameter.
    #[error("parameter {name}: {value:?} is not {expected}")]
    Type {
        name: String,
        value: String,
        expected: &'static str,
    },
    /// Values the settings' own checks refuse.
    #[error("parameters: {0}")]
    Invalid(String),
    /// A defect of the node, not of its input: its settings type and its descriptions
    /// disagree.
    #[error(
        "parameters without exactly one description: {missing:?}; descriptions of no parameter: {stray:?}"
    )]
    Undescribed {
        missing: Vec<String>,
        stray: Vec<String>,
    },
}

/// Every leaf of a settings value, by dotted path, in field order.
pub fn leaves(value: &Value) -> Vec<(String, Value)> {
    fn walk(prefix: &str, v: &Value, out: &mut Vec<(String, Value)>) {
        match v {
            Value::Object(m) => {
                for (k, v) in m {
                    let p = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    walk(&p, v, out);
                }
            }
            _ => out.push((prefix.to_string(), v.clone())),
        }
    }
    let mut out = Vec::new();
    walk("", value, &mut out);
    out
}

/// Every leaf of a settings value with its description, in field order. Refused unless
/// `descriptions` has exactly one entry per leaf (a defect of the node, caught by every
/// `--print-parameters` and every start).
pub fn described<'d>(
    value: &Value,
    descriptions: &[(String, &'d str)],
) -> Result<Vec<(String, Value, &'d str)>, SettingsError> {
    let all = leaves(value);
    let described = |k: &str| descriptions.iter().filter(|(p, _)| p == k).count();
    let missing: Vec<String> = all
        .iter()
        .filter(|(k, _)| described(k) != 1)
        .map(|(k, _)| k.clone())
        .collect();
    let stray: Vec<String> = descriptions
        .iter()
        .filter(|(p, _)| !all.iter().any(|(k, _)| k == p))
        .map(|(p, _)| p.clone())
        .collect();
    if !missing.is_empty() || !stray.is_empty() {
        return Err(SettingsError::Undescribed { missing, stray });
    }
    Ok(all
        .into_iter()
        .map(|(k, v)| {
            let d = descriptions
                .iter()
                .find(|(p, _)| *p == k)
                .map_or("", |(_, d)| *d);
            (k, v, d)
        })
        .collect())
}

/// The leaves of a settings value as YAML, one `name: value` line each (JSON scalars are
/// YAML) under a `# description` line: what `--print-parameters` prints, and the parameter
/// blocks of the crate READMEs.
pub fn yaml(value: &Value, descriptions: &[(String, &str)]) -> Result<String, SettingsError> {
    Ok(described(value, descriptions)?
        .into_iter()
        .map(|(k, v, d)| format!("# {d}\n{k}: {v}\n"))
        .collect())
}

fn slot<'a>(root: &'a mut Value, path: &str) -> Option<&'a mut Value> {
    path.split('.').try_fold(root, |v, k| match v {
        Value::Object(m) => m.get_mut(k),
        _ => None,
    })
}

/// ROS 2's own parameter, which every node has: its time from `/clock` (a simulator's)
/// instead of the system clock.
pub const USE_SIM_TIME: &str = "use_sim_time";

/// What `use_sim_time` does in the suite's nodes (`--print-parameters`, `ros2 param
/// describe`).
pub const USE_SIM_TIME_ABOUT: &str = "ROS 2's: the node's time is /clock's (the world's simulated time, or a simulator's), not the system clock's: the stamps it writes and the time it looks transforms up at. The world stamps on its own simulated time either way. Read at start-up.";

/// Takes every `use_sim_time` assignment out of `assignments` (ROS 2's own parameter, not
/// one of the node's settings); the last one's value, `false` without one.
pub fn take_use_sim_time(assignments: &mut Vec<(String, String)>) -> Result<bool, SettingsError> {
    let mut value = false;
    for (_, raw) in assignments.iter().filter(|(n, _)| n == USE_SIM_TIME) {
        value = coerce(USE_SIM_TIME, raw, &Value::Bool(false))? == Value::Bool(true);
    }
    assignments.retain(|(n, _)| n != USE_SIM_TIME);
    Ok(value)
}

/// `raw` parsed as the type of `current`.
fn coerce(name: &str, raw: &str, current: &Value) -> Result<Value, SettingsError> {
    let bad = |expected| SettingsError::Type {
        name: name.into(),
        value: raw.into(),
        expected,
    };
    Ok(match current {
        Value::Bool(_) => match raw {
            // rcl's YAML booleans, and 1 and 0.
            "true" | "True" | "TRUE" | "yes" | "Yes" | "YES" | "on" | "On" | "ON" | "y" | "Y"
            | "1" => Value::Bool(true),
            "false" | "False" | "FALSE" | "no" | "No" | "NO" | "off" | "Off" | "OFF" | "n"
            | "N" | "0" => Value::Bool(false),
            _ => return Err(bad("a boolean (true or false)")),
        },
        Value::Number(n) if n.is_f64() => {
            let f: f64 = raw.parse().map_err(|_| bad("a number"))?;
            serde_json::Number::from_f64(f)
                .map(Value::Number)
                .ok_or_else(|| bad("a finite number"))?
        }
        Value::Number(n) if n.is_u64() => Value::from(
            raw.parse::<u64>()
                .map_err(|_| bad("a non-negative integer"))?,
        ),
        Value::Number(_) => Value::from(raw.parse::<i64>().map_err(|_| bad("an integer"))?),
        Value::Null | Value::String(_) => {
            let s = raw.trim_matches(|c| c == '"' || c == '\'');
            if s.is_empty() && current.is_null() {
                Value::Null
            } else {
                Value::String(s.into())
            }
        }
        Value::Array(_) => serde_json::from_str(raw)
            .ok()
            .filter(Value::is_array)
            .or_else(|| flow_list(raw))
            .ok_or_else(|| bad("a list ([a, b] or a JSON array)"))?,
        Value::Object(_) => serde_json::from_str(raw).map_err(|_| bad("a JSON object"))?,
    })
}

/// A YAML flow list as ROS 2 command lines write it (`[/a, '/b', 3]`), which a launch
/// file's shell-like splitting leaves without its double quotes: each item as JSON
/// where it is (numbers, booleans, quoted strings), else as a string.
fn flow_list(raw: &str) -> Option<Value> {
    let inner = raw.trim().strip_prefix('[')?.strip_suffix(']')?.trim();
    if inner.is_empty() {
        return Some(Value::Array(Vec::new()));
    }
    let items = inner
        .split(',')
        .map(str::trim)
        .map(|item| {
            serde_json::from_str(item).unwrap_or_else(|_| {
                Value::String(item.trim_matches(|c| c == '"' || c == '\'').to_string())
            })
        })
        .collect();
    Some(Value::Array(items))
}

/// The defaults with every assignment (`-p`, a parameter file's) applied, in order;
/// each must name a leaf. Assignments to `T`'s sections apply after all the others, so
/// that the list naming the sections is read first, wherever it stands.
pub fn apply<T: Serialize + DeserializeOwned + Default + Described>(
    params: &[(String, String)],
) -> Result<T, SettingsError> {
    let defaults = root_defaults::<T>();
    let mut root = defaults.clone();
    let sections = T::sections();
    // The names that are `T`'s own fields, not sections.
    let fields: Vec<String> = match (&defaults, &sections) {
        (Value::Object(m), s) => {
            let opened = s.as_ref().map(|s| s.names(&defaults)).unwrap_or_default();
            m.keys().filter(|k| !opened.contains(k)).cloned().collect()
        }
        _ => Vec::new(),
    };
    let own = |name: &str| {
        fields
            .iter()
            .any(|f| f == name.split('.').next().unwrap_or(""))
    };
    let (first, then): (Vec<_>, Vec<_>) = params.iter().partition(|(name, _)| own(name));
    for (name, raw) in first {
        assign(&mut root, name, raw)?;
    }
    if let Some(sections) = &sections {
        open_sections(&mut root, &fields, sections)?;
    }
    for (name, raw) in then {
        assign(&mut root, name, raw)?;
    }
    serde_json::from_value(root).map_err(|e| SettingsError::Invalid(e.to_string()))
}

fn assign(root: &mut Value, name: &str, raw: &str) -> Result<(), SettingsError> {
    if slot(root, name).is_none_or(|v| v.is_object()) {
        return Err(SettingsError::Unknown {
            name: name.into(),
            known: leaves(root)
                .into_iter()
                .map(|(k, _)| k)
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    if let Some(current) = slot(root, name) {
        *current = coerce(name, raw, current)?;
    }
    Ok(())
}

/// The sections the list names, each from the defaults where it was not there; the
/// sections of names no longer listed go.
fn open_sections(
    root: &mut Value,
    fields: &[String],
    sections: &Sections,
) -> Result<(), SettingsError> {
    let names = sections.names(root);
    let Value::Object(m) = root else {
        return Ok(());
    };
    for (i, name) in names.iter().enumerate() {
        if fields.contains(name) || name.is_empty() || name.contains('.') {
            return Err(SettingsError::Invalid(format!(
                "{}: {name:?} cannot name a section (it is empty, dotted, or another parameter's name)",
                sections.list
            )));
        }
        if names[..i].contains(name) {
            return Err(SettingsError::Invalid(format!(
                "{}: {name:?} is listed twice",
                sections.list
            )));
        }
    }
    m.retain(|k, _| fields.contains(k) || names.contains(k));
    for name in names {
        m.entry(name).or_insert_with(|| sections.defaults.clone());
    }
    Ok(())
}

fn root_defaults<T: Serialize + Default>() -> Value {
    serde_json::to_value(T::default()).unwrap_or(Value::Object(Map::new()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
    struct Inner {
        a: f64,
        n: u32,
    }

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    struct S {
        inner: Inner,
        on: bool,
        file: Option<String>,
        name: String,
    }

    impl Default for S {
        fn default() -> Self {
            S {
                inner: Inner { a: 10.0, n: 3 },
                on: false,
                file: None,
                name: "w".into(),
            }
        }
    }

    fn p(v: &[(&str, &str)]) -> Vec<(String, String)> {
        v.iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect()
    }

    #[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
    struct Lists {
        names: Vec<String>,
    }

    impl Described for S {
        fn descriptions() -> Vec<(String, &'static str)> {
            Vec::new()
        }
    }

    impl Described for Lists {
        fn descriptions() -> Vec<(String, &'static str)> {
            Vec::new()
        }
    }

    /// nav2's layout: a list naming sections of one type.
    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    #[serde(default)]
    struct Plugins {
        rate: f64,
        plugins: Vec<String>,
        #[serde(flatten)]
        each: std::collections::BTreeMap<String, Inner>,
    }

    impl Default for Plugins {
        fn default() -> Self {
            Plugins {
                rate: 1.0,
                plugins: vec!["A".into()],
                each: [("A".to_string(), Inner::default())].into(),
            }
        }
    }

    impl Described for Plugins {
        fn descriptions() -> Vec<(String, &'static str)> {
            rc_msgs::parameters::leaves(&[("rate", "r"), ("plugins", "p")]).collect()
        }
        fn sections() -> Option<Sections> {
            Some(Sections::of::<Inner>("plugins"))
        }
    }

    impl Described for Inner {
        fn descriptions() -> Vec<(String, &'static str)> {
            rc_msgs::parameters::leaves(&[("a", "a"), ("n", "n")]).collect()
        }
    }

    #[test]
    fn a_list_opens_the_sections_it_names_wherever_it_stands() {
        let inner = |a, n| Inner { a, n };
        let s: Plugins = apply(&p(&[("B.a", "2"), ("plugins", "[B, C]"), ("C.n", "4")])).unwrap();
        assert_eq!(
            s,
            Plugins {
                rate: 1.0,
                plugins: vec!["B".into(), "C".into()],
                each: [("B".into(), inner(2.0, 0)), ("C".into(), inner(0.0, 4))].into(),
            }
        );
        // The default section A is gone with its name.
        assert_eq!(
            apply::<Plugins>(&p(&[("plugins", "[B]"), ("A.a", "1")])).unwrap_err(),
            SettingsError::Unknown {
                name: "A.a".into(),
                known: "rate, plugins, B.a, B.n".into()
            }
        );
        let d: Vec<String> =
            rc_msgs::parameters::all_descriptions::<Plugins>(&serde_json::to_value(&s).unwrap())
                .into_iter()
                .map(|(k, _)| k)
                .collect();
        assert_eq!(d, ["rate", "plugins", "B.a", "B.n", "C.a", "C.n"]);
        for (list, why) in [
            ("[rate]", "cannot name a section"),
            ("[a.b]", "cannot name a section"),
            ("[B, B]", "listed twice"),
        ] {
            let e = apply::<Plugins>(&p(&[("plugins", list)])).unwrap_err();
            assert!(e.to_string().contains(why), "{list}: {e}");
        }
    }

    #[test]
    fn booleans_are_rcls() {
        for (raw, want) in [
            ("yes", true),
            ("On", true),
            ("Y", true),
            ("off", false),
            ("NO", false),
        ] {
            let s: S = apply(&p(&[("on", raw)])).unwrap();
            assert_eq!(s.on, want, "{raw}");
        }
    }

    #[test]
    fn lists_are_json_arrays_or_yaml_flow_lists() {
        for (raw, want) in [
            (r#"["/a","/b/*"]"#, vec!["/a", "/b/*"]),
            ("[/a, '/b/*']", vec!["/a", "/b/*"]),
            ("[]", vec![]),
            ("[ /only ]", vec!["/only"]),
        ] {
            let s: Lists = apply(&p(&[("names", raw)])).unwrap();
            assert_eq!(s.names, want, "{raw}");
        }
        assert_eq!(
            apply::<Lists>(&p(&[("names", "/a")])),
            Err(SettingsError::Type {
                name: "names".into(),
                value: "/a".into(),
                expected: "a list ([a, b] or a JSON array)"
            })
        );
    }

    #[test]
    fn assigns_leaves_by_path_and_type() {
        let s: S = apply(&p(&[
            ("inner.a", "12"),
            ("inner.n", "7"),
            ("on", "true"),
            ("file", "g.json"),
        ]))
        .unwrap();
        assert_eq!(
            s,
            S {
                inner: Inner { a: 12.0, n: 7 },
                on: true,
                file: Some("g.json".into()),
                name: "w".into()
            }
        );
        let names: Vec<String> = leaves(&serde_json::to_value(S::default()).unwrap())
            .into_iter()
            .map(|(k, _)| k)
            .collect();
        assert_eq!(names, ["inner.a", "inner.n", "on", "file", "name"]);
    }

    #[test]
    fn prints_every_leaf_as_a_yaml_line_under_its_description() {
        let value = serde_json::to_value(S::default()).unwrap();
        let d = |list: &[&'static str]| -> Vec<(String, &'static str)> {
            list.iter()
                .map(|&p| (p.to_string(), "what it is"))
                .collect()
        };
        let all = ["inner.a", "inner.n", "on", "file", "name"];
        assert_eq!(
            yaml(&value, &d(&all)).unwrap(),
            "# what it is\ninner.a: 10.0\n# what it is\ninner.n: 3\n# what it is\non: false\n\
             # what it is\nfile: null\n# what it is\nname: \"w\"\n"
        );
        assert_eq!(
            yaml(
                &value,
                &d(&["inner.a", "inner.n", "on", "file", "name", "gone", "on"])
            ),
            Err(SettingsError::Undescribed {
                missing: vec!["on".into()],
                stray: vec!["gone".into()]
            })
        );
        assert_eq!(
            yaml(&value, &d(&all[1..])),
            Err(SettingsError::Undescribed {
                missing: vec!["inner.a".into()],
                stray: vec![]
            })
        );
    }

    #[test]
    fn names_the_bad_parameter() {
        let e = apply::<S>(&p(&[("inner.b", "1")])).unwrap_err();
        assert_eq!(
            e,
            SettingsError::Unknown {
                name: "inner.b".into(),
                known: "inner.a, inner.n, on, file, name".into()
            }
        );
        assert!(matches!(
            apply::<S>(&p(&[("inner", "1")])),
            Err(SettingsError::Unknown { .. })
        ));
        assert_eq!(
            apply::<S>(&p(&[("inner.n", "-1")])).unwrap_err(),
            SettingsError::Type {
                name: "inner.n".into(),
                value: "-1".into(),
                expected: "a non-negative integer"
            }
        );
        assert!(matches!(
            apply::<S>(&p(&[("on", "maybe")])),
            Err(SettingsError::Type { .. })
        ));
        assert!(matches!(
            apply::<S>(&p(&[("inner.a", "nan")])),
            Err(SettingsError::Type { .. })
        ));
    }
}
