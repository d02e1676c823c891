//! ROS 2's Python side for the tests: rclpy scripts and the `ros2` command, from the venv
//! and the rosidl-built messages that tests/run.sh makes.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use crate::Procs;

/// An rclpy (ROS 2 Jazzy, rmw_fastrtps_cpp) process running `tests/interop/<script>` on
/// `domain`, loopback only, able to import the `rc_msgs` and `nav2_msgs` that
/// tests/run.sh builds with rosidl (`RC_ROS_MSGS`) and the wheels of its venv
/// (`RC_PYTHON`).
pub fn rclpy(script: &str, domain: u16) -> Command {
    let (python, _) = ros_python();
    let mut cmd = Command::new(&python);
    cmd.arg(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("interop")
            .join(script),
    );
    ros_env(&mut cmd, domain);
    cmd
}

/// ROS 2's own `ros2` command (ros2cli and ros2launch from tests/interop/ros2_tools,
/// installed into tests/run.sh's venv) on `domain`, in the environment of [`rclpy`].
pub fn ros2(domain: u16) -> Command {
    let (_, venv) = ros_python();
    let ros2 = venv.join("bin").join("ros2");
    assert!(
        ros2.exists(),
        "{} is missing: tests/run.sh installs ROS 2's tools (tests/interop/ros2_tools) into its venv",
        ros2.display()
    );
    let mut cmd = Command::new(ros2);
    ros_env(&mut cmd, domain);
    cmd
}

/// `ros2` as in a shell that has sourced the colcon install tests/run.sh makes
/// (`RC_COLCON_INSTALL`, docs/colcon.md): the suite's packages on the ament index, so
/// that `ros2 run` and `ros2 launch PACKAGE FILE` find them.
pub fn ros2_installed(domain: u16) -> Command {
    let install = colcon_install();
    let plain = ros2(domain);
    let mut cmd = Command::new("sh");
    cmd.args(["-c", ". \"$0/local_setup.sh\" && exec \"$@\""])
        .arg(&install)
        .arg(plain.get_program());
    for (key, value) in plain.get_envs() {
        if let Some(value) = value {
            cmd.env(key, value);
        }
    }
    cmd
}

/// The colcon install of the suite's packages (`RC_COLCON_INSTALL`).
pub fn colcon_install() -> PathBuf {
    let install = PathBuf::from(std::env::var("RC_COLCON_INSTALL").unwrap_or_else(|_| {
        panic!(
            "RC_COLCON_INSTALL is not set: tests/run.sh builds the suite with colcon \
             (docs/colcon.md) and sets it"
        )
    }));
    assert!(
        install.join("local_setup.sh").is_file(),
        "{} has no local_setup.sh: tests/run.sh makes it with colcon build",
        install.display()
    );
    install
}

/// The parameter services every ROS 2 node offers, by name, with their rcl_interfaces
/// types.
pub const PARAMETER_SERVICES: &[(&str, &str)] = &[
    ("describe_parameters", "DescribeParameters"),
    ("get_parameter_types", "GetParameterTypes"),
    ("get_parameters", "GetParameters"),
    ("list_parameters", "ListParameters"),
    ("set_parameters", "SetParameters"),
    ("set_parameters_atomically", "SetParametersAtomically"),
];

impl Procs {
    /// `ros2 ARGS` on the test's domain, again until it exits 0 and what it prints
    /// satisfies `done`, within `limit`: a fresh ros2 process sees the graph only once
    /// its discovery has (until then it says "Node not found", or lists less). What it
    /// printed on stdout and on stderr.
    pub fn ros2_until(
        &mut self,
        args: &[&str],
        done: impl Fn(&str) -> bool,
        limit: Duration,
    ) -> (String, String) {
        let label = format!("ros2 {}", args.join(" "));
        let start = Instant::now();
        loop {
            let mut cmd = ros2(self.domain);
            cmd.args(args);
            let out = self.run(&label, cmd, Duration::from_secs(60));
            let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
            let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
            if out.status.success() && done(&stdout) {
                return (stdout, stderr);
            }
            assert!(
                start.elapsed() < limit,
                "`{label}` did not give what the test waits for within {limit:?} ({}); it printed:\n{stdout}\n{stderr}",
                out.status
            );
            std::thread::sleep(Duration::from_millis(250));
        }
    }
}

/// The venv tests/run.sh makes (`RC_PYTHON` is its Python).
pub fn ros_venv() -> PathBuf {
    ros_python().1
}

/// Where tests/run.sh installs the rosidl-built messages (`RC_ROS_MSGS`).
pub fn ros_msgs() -> PathBuf {
    PathBuf::from(std::env::var("RC_ROS_MSGS").unwrap_or_else(|_| {
        panic!(
            "RC_ROS_MSGS is not set: tests/run.sh builds rc_msgs and nav2_msgs with rosidl \
             (tests/interop/build_ros_msgs.sh) and sets it"
        )
    }))
}

/// The venv's Python (`RC_PYTHON`) and the venv.
fn ros_python() -> (PathBuf, PathBuf) {
    let python = PathBuf::from(std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into()));
    let venv = python
        .parent()
        .and_then(Path::parent)
        .expect("RC_PYTHON is VENV/bin/python")
        .to_path_buf();
    (python, venv)
}

/// What a ROS 2 Python process of the tests needs: the rosidl-built messages, the venv's
/// packages on the ament index, the test's domain, Fast DDS, loopback only.
pub fn ros_env(cmd: &mut Command, domain: u16) {
    let venv = ros_venv();
    let install = ros_msgs();
    let site = std::fs::read_dir(install.join("lib"))
        .unwrap_or_else(|e| panic!("{}: {e}", install.display()))
        .filter_map(|e| e.ok().map(|e| e.path().join("site-packages")))
        .find(|p| p.join("rc_msgs").is_dir())
        .unwrap_or_else(|| panic!("no rc_msgs Python package under {}", install.display()));
    cmd.env("PYTHONPATH", site)
        .env("LD_LIBRARY_PATH", install.join("lib"))
        .env(
            "AMENT_PREFIX_PATH",
            format!("{}:{}", install.display(), venv.display()),
        )
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST");
}
