//! Topic name resolution: the contract's relative names against the node's namespace,
//! then the user's remaps (a rule matches the name as written or fully qualified, and
//! its target is resolved the same way).

/// The fully qualified name of `name` in `namespace` (`/` or `/a/b`).
pub fn qualify(namespace: &str, name: &str) -> String {
    if name.starts_with('/') {
        name.to_string()
    } else if namespace == "/" || namespace.is_empty() {
        format!("/{name}")
    } else {
        format!("{}/{name}", namespace.trim_end_matches('/'))
    }
}

/// The fully qualified topic a node in `namespace` uses for the contract's `name`.
pub fn resolve(namespace: &str, name: &str, remaps: &[(String, String)]) -> String {
    let full = qualify(namespace, name);
    for (from, to) in remaps {
        if from == name || qualify(namespace, from) == full {
            return qualify(namespace, to);
        }
    }
    full
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_names_follow_the_namespace() {
        assert_eq!(resolve("/", "world/state", &[]), "/world/state");
        assert_eq!(
            resolve("/suite1", "world/state", &[]),
            "/suite1/world/state"
        );
        assert_eq!(resolve("/a/b/", "clock", &[]), "/a/b/clock");
    }

    #[test]
    fn remaps_match_as_written_or_qualified() {
        let r = vec![
            ("world/state".to_string(), "other/state".to_string()),
            ("/n/clock".to_string(), "/clock".to_string()),
        ];
        assert_eq!(resolve("/n", "world/state", &r), "/n/other/state");
        assert_eq!(resolve("/n", "clock", &r), "/clock");
        assert_eq!(resolve("/m", "clock", &r), "/m/clock");
    }
}
