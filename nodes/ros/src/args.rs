//! The `--ros-args` grammar of ROS 2 (the subset a node binary needs).
//!
//! `--ros-args` opens a block that runs to `--` or the end; there may be several.
//! Inside: `-r`/`--remap FROM:=TO` (with the special `__ns` and `__node`),
//! `-p`/`--param NAME:=VALUE`, `--params-file FILE` ([`crate::params_file`]),
//! `--log-level LEVEL`, `-e`/`--enclave ENCLAVE` (SROS2's
//! credentials, [`crate::security`]), and the flags `--enable-rosout-logs`,
//! `--disable-rosout-logs`, `--enable-stdout-logs`, `--disable-stdout-logs` (accepted;
//! the suite always logs to both). Anything else inside a block is an error, so a
//! typo never passes silently. Arguments outside the blocks are the node's own.

use thiserror::Error;

/// What a node's `--ros-args` say.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RosArgs {
    /// Topic remaps, in order (the first match wins, as in ROS 2).
    pub remaps: Vec<(String, String)>,
    /// `-r __ns:=/NAME`: the node's namespace.
    pub namespace: Option<String>,
    /// `-r __node:=NAME`: the node's name.
    pub node_name: Option<String>,
    /// `-p` assignments, in order (a later one overrides an earlier one).
    pub params: Vec<(String, String)>,
    /// `--params-file` paths, in order. Their sections for the node apply before every
    /// `-p`, whatever the order on the command line: one rule that says which value a
    /// node runs with (rcl files `-p` under `/**`, so there a file's section for the
    /// node by name would override it).
    pub params_files: Vec<String>,
    /// `--log-level LEVEL`.
    pub log_level: Option<String>,
    /// The SROS2 enclave whose credentials the node joins with.
    pub enclave: Option<String>,
    /// ROS 2's `use_sim_time`, which [`crate::node::start`] takes out of the `-p`
    /// assignments and the params files: the node's time is `/clock`'s.
    pub use_sim_time: bool,
}

/// `--ros-args` that do not parse.
#[derive(Debug, Error, PartialEq, Eq)]
#[allow(missing_docs)] // the fields: what the message names
pub enum ArgsError {
    /// A flag at the end, without its value.
    #[error("--ros-args: {flag} needs a value")]
    Missing { flag: String },
    /// A remap or parameter without `:=`.
    #[error("--ros-args: {flag} {value:?} is not of the form NAME:=VALUE")]
    NotAssignment { flag: String, value: String },
    /// An argument the suite's nodes do not take.
    #[error(
        "--ros-args: unsupported argument {0:?} (supported: -r/--remap, -p/--param, --params-file, --log-level, -e/--enclave)"
    )]
    Unsupported(String),
    /// A namespace that does not start with `/`.
    #[error("--ros-args: namespace {0:?} must be absolute (start with '/')")]
    RelativeNamespace(String),
    /// A log level ROS 2 does not have.
    #[error("--ros-args: log level {0:?} is not one of debug, info, warn, error, fatal")]
    LogLevel(String),
}

const FLAGS: &[&str] = &[
    "--enable-rosout-logs",
    "--disable-rosout-logs",
    "--enable-stdout-logs",
    "--disable-stdout-logs",
];

impl RosArgs {
    /// Splits a command line into the node's own arguments (the program name first)
    /// and the ROS arguments.
    pub fn split(
        args: impl IntoIterator<Item = String>,
    ) -> Result<(Vec<String>, RosArgs), ArgsError> {
        let mut own = Vec::new();
        let mut ros = RosArgs::default();
        let mut it = args.into_iter();
        let mut inside = false;
        while let Some(a) = it.next() {
            if !inside {
                if a == "--ros-args" {
                    inside = true;
                } else {
                    own.push(a);
                }
                continue;
            }
            let mut value = |flag: &str| {
                it.next()
                    .ok_or_else(|| ArgsError::Missing { flag: flag.into() })
            };
            match a.as_str() {
                "--" => inside = false,
                "--ros-args" => {}
                "-r" | "--remap" => {
                    let v = value(&a)?;
                    let (from, to) = assignment(&a, &v)?;
                    match from.as_str() {
                        "__ns" => {
                            if !to.starts_with('/') {
                                return Err(ArgsError::RelativeNamespace(to));
                            }
                            ros.namespace = Some(to);
                        }
                        "__node" | "__name" => ros.node_name = Some(to),
                        _ => ros.remaps.push((from, to)),
                    }
                }
                "-p" | "--param" => {
                    let v = value(&a)?;
                    ros.params.push(assignment(&a, &v)?);
                }
                "--params-file" => ros.params_files.push(value(&a)?),
                "--log-level" => {
                    let v = value(&a)?;
                    let level = v.rsplit(':').next().unwrap_or(&v).to_ascii_lowercase();
                    if !["debug", "info", "warn", "error", "fatal"].contains(&level.as_str()) {
                        return Err(ArgsError::LogLevel(v));
                    }
                    ros.log_level = Some(level);
                }
                "-e" | "--enclave" => ros.enclave = Some(value(&a)?),
                f if FLAGS.contains(&f) => {}
                _ => return Err(ArgsError::Unsupported(a)),
            }
        }
        Ok((own, ros))
    }
}

fn assignment(flag: &str, v: &str) -> Result<(String, String), ArgsError> {
    match v.split_once(":=") {
        Some((name, value)) if !name.is_empty() => Ok((name.to_string(), value.to_string())),
        _ => Err(ArgsError::NotAssignment {
            flag: flag.into(),
            value: v.into(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn split(s: &str) -> Result<(Vec<String>, RosArgs), ArgsError> {
        RosArgs::split(s.split_whitespace().map(String::from))
    }

    #[test]
    fn separates_own_and_ros_arguments() {
        let (own, ros) = split(
            "node --verbose --ros-args -r __ns:=/a -r world/state:=/x/state -p shunting.a:=12.5 \
             --remap __node:=w2 --param genome:=g.json -- --json out --ros-args --log-level warn",
        )
        .unwrap();
        assert_eq!(own, ["node", "--verbose", "--json", "out"]);
        assert_eq!(ros.namespace.as_deref(), Some("/a"));
        assert_eq!(ros.node_name.as_deref(), Some("w2"));
        assert_eq!(
            ros.remaps,
            [("world/state".to_string(), "/x/state".to_string())]
        );
        assert_eq!(
            ros.params,
            [
                ("shunting.a".to_string(), "12.5".to_string()),
                ("genome".to_string(), "g.json".to_string())
            ]
        );
        assert_eq!(ros.log_level.as_deref(), Some("warn"));
        assert_eq!(ros.enclave, None);
        let (_, ros) =
            split("n --ros-args --params-file a.yaml -p x:=1 --params-file b.yaml").unwrap();
        assert_eq!(ros.params_files, ["a.yaml", "b.yaml"]);
    }

    #[test]
    fn takes_the_enclave_in_either_spelling() {
        let (_, ros) = split("n --ros-args -e /rc/world").unwrap();
        assert_eq!(ros.enclave.as_deref(), Some("/rc/world"));
        let (_, ros) = split("n --ros-args -r __ns:=/a --ros-args --enclave /rc/planner").unwrap();
        assert_eq!(ros.enclave.as_deref(), Some("/rc/planner"));
        assert_eq!(
            split("n --ros-args --enclave").unwrap_err(),
            ArgsError::Missing {
                flag: "--enclave".into()
            }
        );
    }

    #[test]
    fn rejects_what_it_does_not_understand() {
        assert_eq!(
            split("n --ros-args -p a=1").unwrap_err(),
            ArgsError::NotAssignment {
                flag: "-p".into(),
                value: "a=1".into()
            }
        );
        assert_eq!(
            split("n --ros-args -r").unwrap_err(),
            ArgsError::Missing { flag: "-r".into() }
        );
        assert_eq!(
            split("n --ros-args --remap-file r.yaml").unwrap_err(),
            ArgsError::Unsupported("--remap-file".into())
        );
        assert_eq!(
            split("n --ros-args --params-file").unwrap_err(),
            ArgsError::Missing {
                flag: "--params-file".into()
            }
        );
        assert_eq!(
            split("n --ros-args -r __ns:=rel").unwrap_err(),
            ArgsError::RelativeNamespace("rel".into())
        );
        assert_eq!(
            split("n --ros-args --log-level loud").unwrap_err(),
            ArgsError::LogLevel("loud".into())
        );
        assert!(split("n --ros-args --disable-stdout-logs").is_ok());
    }
}
