//! DDS Security as ROS 2 configures it (SROS2): whether a node joins the domain with
//! credentials, and which.
//!
//! The rules are rcl's: security is on when `ROS_SECURITY_ENABLE` is exactly `true`; the
//! credentials are the enclave's directory `ROS_SECURITY_KEYSTORE/enclaves/ENCLAVE`, the
//! enclave being `ROS_SECURITY_ENCLAVE_OVERRIDE`, else `--ros-args --enclave`, else `/`.
//! With `ROS_SECURITY_STRATEGY=Enforce` missing credentials are an error; otherwise the
//! node warns and joins without (rcl's "permissive" strategy). `launch_scripts/keystore.sh`
//! makes a keystore in this layout.

use std::path::{Path, PathBuf};

use thiserror::Error;

/// The files an enclave's directory holds, as SROS2 names them.
pub const ENCLAVE_FILES: [&str; 6] = [
    "identity_ca.cert.pem",
    "cert.pem",
    "key.pem",
    "permissions_ca.cert.pem",
    "governance.p7s",
    "permissions.p7s",
];

/// SROS2 settings a node cannot join with.
#[derive(Debug, Error, PartialEq, Eq)]
#[allow(missing_docs)] // the fields: what the message names
pub enum SecurityError {
    /// Security asked for without a keystore.
    #[error("ROS_SECURITY_ENABLE=true but ROS_SECURITY_KEYSTORE is not set")]
    NoKeystore,
    /// An enclave name that does not start with `/`.
    #[error("enclave {0:?} must be absolute (start with '/')")]
    RelativeEnclave(String),
    /// Under `Enforce`, an enclave without one of its files.
    #[error(
        "ROS_SECURITY_STRATEGY=Enforce: enclave {enclave} has no {file} in {} (make the keystore with launch_scripts/keystore.sh)",
        dir.display()
    )]
    Missing {
        enclave: String,
        dir: PathBuf,
        file: &'static str,
    },
    /// Security asked of a build without it.
    #[cfg(not(feature = "security"))]
    #[error(
        "ROS_SECURITY_ENABLE=true: this build has no DDS Security (built without rc_ros's `security` feature)"
    )]
    NotBuilt,
}

/// What the environment asks for.
#[derive(Clone, Debug, PartialEq, Eq)]
#[allow(missing_docs)] // the fields: the enclave's name, its directory, the missing file
pub enum Credentials {
    /// Join without security.
    None,
    /// Join with the credentials in this enclave directory.
    Enclave { enclave: String, dir: PathBuf },
    /// Security was asked for, permissively, and the enclave lacks a file: join
    /// without, and say so.
    Lacking { enclave: String, file: &'static str },
}

/// The environment's values, as [`credentials`] reads them.
#[derive(Clone, Debug, Default)]
pub struct Env<'a> {
    /// `ROS_SECURITY_ENABLE`.
    pub enable: Option<&'a str>,
    /// `ROS_SECURITY_STRATEGY`.
    pub strategy: Option<&'a str>,
    /// `ROS_SECURITY_KEYSTORE`.
    pub keystore: Option<&'a str>,
    /// `ROS_SECURITY_ENCLAVE_OVERRIDE`.
    pub enclave_override: Option<&'a str>,
}

/// The credentials for a node given `--enclave` (`None`: not given), the environment,
/// and `exists`, which says whether a file is there.
pub fn credentials(
    env: &Env,
    enclave_arg: Option<&str>,
    exists: impl Fn(&Path) -> bool,
) -> Result<Credentials, SecurityError> {
    if env.enable != Some("true") {
        return Ok(Credentials::None);
    }
    let keystore = env
        .keystore
        .filter(|k| !k.is_empty())
        .ok_or(SecurityError::NoKeystore)?;
    let enclave = env
        .enclave_override
        .filter(|e| !e.is_empty())
        .or(enclave_arg)
        .unwrap_or("/");
    if !enclave.starts_with('/') {
        return Err(SecurityError::RelativeEnclave(enclave.into()));
    }
    let dir = Path::new(keystore)
        .join("enclaves")
        .join(enclave.trim_start_matches('/'));
    if let Some(&file) = ENCLAVE_FILES.iter().find(|f| !exists(&dir.join(f))) {
        return if env.strategy == Some("Enforce") {
            Err(SecurityError::Missing {
                enclave: enclave.into(),
                dir,
                file,
            })
        } else {
            Ok(Credentials::Lacking {
                enclave: enclave.into(),
                file,
            })
        };
    }
    Ok(Credentials::Enclave {
        enclave: enclave.into(),
        dir,
    })
}

/// [`credentials`] from the process's environment and file system.
pub fn credentials_from_env(enclave_arg: Option<&str>) -> Result<Credentials, SecurityError> {
    let vars: Vec<Option<String>> = [
        "ROS_SECURITY_ENABLE",
        "ROS_SECURITY_STRATEGY",
        "ROS_SECURITY_KEYSTORE",
        "ROS_SECURITY_ENCLAVE_OVERRIDE",
    ]
    .iter()
    .map(|v| std::env::var(v).ok())
    .collect();
    let env = Env {
        enable: vars[0].as_deref(),
        strategy: vars[1].as_deref(),
        keystore: vars[2].as_deref(),
        enclave_override: vars[3].as_deref(),
    };
    credentials(&env, enclave_arg, Path::exists)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(enable: &'a str, strategy: &'a str, keystore: &'a str) -> Env<'a> {
        Env {
            enable: Some(enable),
            strategy: Some(strategy),
            keystore: Some(keystore),
            enclave_override: None,
        }
    }

    #[test]
    fn security_is_on_only_when_enable_is_exactly_true() {
        for enable in ["false", "True", "1", ""] {
            let got = credentials(&env(enable, "Enforce", "/ks"), None, |_| false);
            assert_eq!(got, Ok(Credentials::None), "{enable}");
        }
        assert_eq!(
            credentials(&Env::default(), Some("/rc/world"), |_| true),
            Ok(Credentials::None)
        );
    }

    #[test]
    fn the_enclave_is_the_override_then_the_argument_then_the_root() {
        let all = |_: &Path| true;
        let dir = |e: &str| -> Result<Credentials, SecurityError> {
            Ok(Credentials::Enclave {
                enclave: e.into(),
                dir: PathBuf::from(format!("/ks/enclaves{}", if e == "/" { "/" } else { e })),
            })
        };
        let e = env("true", "Enforce", "/ks");
        assert_eq!(credentials(&e, Some("/rc/world"), all), dir("/rc/world"));
        assert_eq!(credentials(&e, None, all), dir("/"));
        let o = Env {
            enclave_override: Some("/rc/other"),
            ..e.clone()
        };
        assert_eq!(credentials(&o, Some("/rc/world"), all), dir("/rc/other"));
        assert_eq!(
            credentials(&e, Some("rc/world"), all),
            Err(SecurityError::RelativeEnclave("rc/world".into()))
        );
    }

    #[test]
    fn missing_files_fail_when_enforced_and_are_said_when_permissive() {
        let no_key = |p: &Path| !p.ends_with("key.pem");
        assert_eq!(
            credentials(&env("true", "Enforce", "/ks"), Some("/a"), no_key),
            Err(SecurityError::Missing {
                enclave: "/a".into(),
                dir: PathBuf::from("/ks/enclaves/a"),
                file: "key.pem"
            })
        );
        assert_eq!(
            credentials(&env("true", "Permissive", "/ks"), Some("/a"), no_key),
            Ok(Credentials::Lacking {
                enclave: "/a".into(),
                file: "key.pem"
            })
        );
        let no_keystore = Env {
            keystore: None,
            ..env("true", "Enforce", "")
        };
        assert_eq!(
            credentials(&no_keystore, None, |_| true),
            Err(SecurityError::NoKeystore)
        );
    }
}
