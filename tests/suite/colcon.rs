//! colcon (docs/colcon.md): rc_suite, the crate of every binary, is the ROS package whose
//! `package.xml` says what its `Cargo.toml` says, and the install that tests/run.sh makes
//! with `colcon build` holds what the crate builds, where ROS 2's own tools find it:
//! `ros2 pkg`, `ros2 run`, `ros2 interface` (`ros2 launch`: tests/suite/launch.rs).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::time::Duration;

use rc_suite_tests::{Procs, colcon_install, release_bin, ros2_installed, workspace_metadata};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// A workspace crate: its name, directory and binaries.
struct Crate {
    name: String,
    dir: PathBuf,
    bins: BTreeSet<String>,
    share: Vec<String>,
}

fn crates() -> Vec<Crate> {
    let meta = workspace_metadata();
    meta["packages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let manifest = PathBuf::from(p["manifest_path"].as_str().unwrap());
            let bins = p["targets"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|t| t["kind"][0] == "bin")
                .map(|t| t["name"].as_str().unwrap().to_string())
                .collect();
            let share = p["metadata"]["ros"]["install_to_share"]
                .as_array()
                .map(|files| {
                    files
                        .iter()
                        .map(|f| f.as_str().unwrap().to_string())
                        .collect()
                })
                .unwrap_or_default();
            Crate {
                name: p["name"].as_str().unwrap().to_string(),
                dir: manifest.parent().unwrap().to_path_buf(),
                bins,
                share,
            }
        })
        .collect()
}

/// The crates that colcon builds: those with a node binary (rc_suite).
fn ros_packages() -> Vec<Crate> {
    crates()
        .into_iter()
        .filter(|c| c.bins.iter().any(|b| b.ends_with("_node")))
        .collect()
}

/// The text of the one `<tag>` element of a package.xml.
fn element<'a>(xml: &'a str, tag: &str) -> &'a str {
    let open = format!("<{tag}>");
    let mut parts = xml.split(&open);
    parts.next();
    let value = parts
        .next()
        .and_then(|rest| rest.split(&format!("</{tag}>")).next())
        .unwrap_or_else(|| panic!("no <{tag}> in\n{xml}"));
    assert!(parts.next().is_none(), "more than one <{tag}> in\n{xml}");
    value
}

#[test]
fn each_node_crate_is_a_ros_package_and_colcon_ignores_the_rest() {
    let meta = workspace_metadata();
    let version = meta["packages"][0]["version"].as_str().unwrap().to_string();
    let packages: Vec<String> = ros_packages().into_iter().map(|c| c.name).collect();
    assert_eq!(packages, ["rc_suite"]);
    for c in crates() {
        let xml_path = c.dir.join("package.xml");
        let ignored = c.dir.join("COLCON_IGNORE").exists();
        if packages.contains(&c.name) {
            assert!(
                !ignored,
                "{} is a ROS package and has a COLCON_IGNORE",
                c.name
            );
            let xml = std::fs::read_to_string(&xml_path)
                .unwrap_or_else(|e| panic!("{}: {e}", xml_path.display()));
            assert_eq!(element(&xml, "name"), c.name);
            assert_eq!(element(&xml, "version"), version, "{}", c.name);
            assert_eq!(element(&xml, "license"), "MIT OR Apache-2.0", "{}", c.name);
            assert_eq!(element(&xml, "build_type"), "ament_cargo", "{}", c.name);
        } else {
            assert!(
                ignored && !xml_path.exists(),
                "{}: a crate that is not a ROS package needs a COLCON_IGNORE (docs/colcon.md)",
                c.name
            );
        }
    }
    let xml = std::fs::read_to_string(format!("{ROOT}/msgs/rc_msgs/package.xml")).unwrap();
    assert_eq!(element(&xml, "version"), version);
    assert_eq!(element(&xml, "license"), "MIT OR Apache-2.0");
}

fn same_bytes(installed: &Path, source: &Path) {
    let read = |p: &Path| std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    assert!(
        read(installed) == read(source),
        "{} is not {}",
        installed.display(),
        source.display()
    );
}

/// The names of the files in `dir`.
fn names(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}

/// The package's prefix holds the release binaries this test run built (the same bytes), its
/// package.xml, the files its Cargo.toml installs to share, and its ament index entry;
/// rc_msgs holds the .msg files.
#[test]
fn the_install_holds_what_the_crates_build() {
    let install = colcon_install();
    for c in ros_packages() {
        let prefix = install.join(&c.name);
        let lib = prefix.join("lib").join(&c.name);
        assert_eq!(names(&lib), c.bins, "{}", lib.display());
        for b in &c.bins {
            same_bytes(&lib.join(b), &release_bin(b));
        }
        let share = prefix.join("share").join(&c.name);
        same_bytes(&share.join("package.xml"), &c.dir.join("package.xml"));
        for file in &c.share {
            let source = c.dir.join(file);
            same_bytes(&share.join(source.file_name().unwrap()), &source);
        }
        let index = prefix.join("share/ament_index/resource_index");
        assert!(index.join("packages").join(&c.name).is_file());
        assert!(
            !index.join("rust_packages").exists(),
            "{}: installed with a rust_packages marker (docs/colcon.md says why not)",
            c.name
        );
    }
    let msg = Path::new(ROOT).join("msgs/rc_msgs/msg");
    for name in names(&msg) {
        same_bytes(
            &install.join("rc_msgs/share/rc_msgs/msg").join(&name),
            &msg.join(&name),
        );
    }
}

/// `ros2 pkg executables` lists the package's binaries, `ros2 run` starts them, and
/// `ros2 pkg prefix` and `ros2 interface list` find rc_msgs in the install.
#[test]
fn ros2_finds_runs_and_reads_the_installed_packages() {
    let mut p = Procs::new("colcon-ros2", 167);
    let install = colcon_install();
    let ros2 = |p: &mut Procs, args: &[&str]| -> String {
        let mut cmd = ros2_installed(p.domain);
        cmd.args(args);
        let out = p.run_ok(
            &format!("ros2 {}", args.join(" ")),
            cmd,
            Duration::from_secs(60),
        );
        String::from_utf8(out.stdout).unwrap()
    };
    for c in ros_packages() {
        let listed = ros2(&mut p, &["pkg", "executables", &c.name]);
        let want: String = c.bins.iter().map(|b| format!("{} {b}\n", c.name)).collect();
        assert_eq!(listed, want);
        let prefix = ros2(&mut p, &["pkg", "prefix", &c.name]);
        assert_eq!(prefix.trim_end(), install.join(&c.name).to_str().unwrap());
    }
    let printed = ros2(
        &mut p,
        &["run", "rc_suite", "planner_node", "--print-parameters"],
    );
    let built = std::process::Command::new(release_bin("planner_node"))
        .arg("--print-parameters")
        .output()
        .unwrap();
    assert_eq!(printed, String::from_utf8(built.stdout).unwrap());

    let prefix = ros2(&mut p, &["pkg", "prefix", "rc_msgs"]);
    assert_eq!(prefix.trim_end(), install.join("rc_msgs").to_str().unwrap());
    let listed = ros2(&mut p, &["interface", "package", "rc_msgs"]);
    let listed: BTreeSet<&str> = listed.lines().collect();
    let want: BTreeSet<String> = names(&Path::new(ROOT).join("msgs/rc_msgs/msg"))
        .iter()
        .map(|f| format!("rc_msgs/msg/{}", f.trim_end_matches(".msg")))
        .collect();
    assert_eq!(listed, want.iter().map(String::as_str).collect());
}
