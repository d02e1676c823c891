//! The vendored crates are exactly their registry releases plus the patch series in
//! `vendor/patches/` (`vendor/vendor.sh`), and the check notices a hand edit of either.
//! `tests/run.sh` fetches the releases first (`vendor.sh fetch`): these tests run offline.

use std::path::Path;
use std::process::{Command, Output};

use rc_suite_tests::{ROOT, scratch};

fn check(vendor: &Path) -> Output {
    Command::new("bash")
        .arg(vendor.join("vendor.sh"))
        .arg("check")
        .output()
        .expect("bash runs vendor.sh")
}

/// A copy of `vendor/` to spoil.
fn copy_of_vendor(test: &str) -> std::path::PathBuf {
    let dir = scratch(test).join("vendor");
    let _ = std::fs::remove_dir_all(&dir);
    let status = Command::new("cp")
        .args(["-r", &format!("{ROOT}/vendor")])
        .arg(&dir)
        .status()
        .expect("cp runs");
    assert!(status.success(), "copying vendor/ failed");
    dir
}

fn replace_in(path: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(path).expect("readable");
    assert_eq!(
        text.matches(from).count(),
        1,
        "{from:?} once in {}",
        path.display()
    );
    std::fs::write(path, text.replace(from, to)).expect("writable");
}

const SILENT_AFTER: &str = "std::time::Duration::from_secs(2);";
/// A line that patch 0007 adds and no later patch touches (a line a later patch has as
/// context would stop the series applying when spoiled, a failure of another kind).
const HOLD_TIME: &str =
    "UNMATCHED_HOLD_TIME: std::time::Duration = std::time::Duration::from_secs(5);";

#[test]
fn the_vendored_trees_are_the_releases_plus_their_patches() {
    let out = check(Path::new(&format!("{ROOT}/vendor")));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "vendor.sh check failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let patches = |krate: &str| {
        std::fs::read_dir(format!("{ROOT}/vendor/patches/{krate}"))
            .expect("the series")
            .count()
    };
    assert_eq!(
        stdout,
        format!(
            "vendor/rustdds: rustdds 0.15.1 plus {} patches, exactly\n\
             vendor/ros2-client: ros2-client 0.12.1 plus {} patches, exactly\n",
            patches("rustdds"),
            patches("ros2-client")
        )
    );
}

#[test]
fn a_patch_changed_by_hand_fails_the_check() {
    let vendor = copy_of_vendor("vendor-patch");
    let patches = vendor.join("patches/rustdds");
    let series: Vec<_> = std::fs::read_dir(&patches)
        .expect("the series")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.to_string_lossy().contains("0007-"))
        .collect();
    assert_eq!(series.len(), 1, "one patch 0007 in {}", patches.display());
    replace_in(
        &series[0],
        HOLD_TIME,
        "UNMATCHED_HOLD_TIME: std::time::Duration = std::time::Duration::from_secs(6);",
    );
    let out = check(&vendor);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(!out.status.success(), "a changed patch passed:\n{stdout}");
    assert!(
        stdout.contains("vendor/rustdds differs from rustdds 0.15.1 plus its patches")
            && stdout.contains("src/rtps/constant.rs"),
        "the failure names the crate and the file:\n{stdout}"
    );
}

#[test]
fn a_vendored_file_changed_by_hand_fails_the_check() {
    let vendor = copy_of_vendor("vendor-tree");
    replace_in(
        &vendor.join("rustdds/src/rtps/constant.rs"),
        SILENT_AFTER,
        "std::time::Duration::from_secs(3);",
    );
    let out = check(&vendor);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        !out.status.success(),
        "a changed vendored file passed:\n{stdout}"
    );
    assert!(
        stdout.contains("vendor/rustdds differs") && stdout.contains("from_secs(3)"),
        "the failure shows the change:\n{stdout}"
    );
}

#[test]
fn the_vendor_readme_lists_every_patch() {
    let readme = std::fs::read_to_string(format!("{ROOT}/vendor/README.md")).expect("README");
    for krate in ["rustdds", "ros2-client"] {
        for entry in std::fs::read_dir(format!("{ROOT}/vendor/patches/{krate}")).expect("series") {
            let name = entry
                .expect("entry")
                .file_name()
                .to_string_lossy()
                .into_owned();
            let stem = name.strip_suffix(".patch").expect("a .patch file");
            assert!(
                readme.contains(&format!("`{stem}`")),
                "vendor/README.md lacks {stem}"
            );
        }
    }
}
