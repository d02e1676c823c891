//! What the planner's two nav2 actions share: their results' form, and answering cancel
//! requests while a goal is planned.

use std::pin::pin;
use std::time::Duration;

use rc_msgs::standard::builtin_interfaces::Duration as RosDuration;
use rc_msgs::standard::nav_msgs::Path;
use rc_msgs::standard::nav2_msgs::{
    ComputePathThroughPosesResult as WaypointsOutcome, ComputePathToPoseFeedback as Feedback,
    ComputePathToPoseResult as Outcome,
};
use rc_ros::action::Server;
use rc_ros::ros2_client::action::GoalId;
use rc_ros::ros2_client::ros2::LogLevel;
use tokio::sync::mpsc::UnboundedSender;

use crate::map_planning::Line;

/// A part of an action (its goal, its result), as the action server carries it.
pub trait Part: Clone + serde::Serialize + serde::de::DeserializeOwned + 'static {}
impl<T: Clone + serde::Serialize + serde::de::DeserializeOwned + 'static> Part for T {}

/// A result of nav2's planner actions: a path, or a code and why.
pub trait PlannerResult: Default {
    fn done(path: Path, took: Duration) -> Self;
    fn failed(code: u16, why: String) -> Self;
    fn code(&self) -> u16;
    fn message(&self) -> &str;
    fn path(&self) -> &Path;
}

fn ros_duration(d: Duration) -> RosDuration {
    RosDuration {
        sec: d.as_secs().min(i32::MAX as u64) as i32,
        nanosec: d.subsec_nanos(),
    }
}

macro_rules! answer {
    ($t:ty) => {
        impl PlannerResult for $t {
            fn done(path: Path, took: Duration) -> Self {
                Self {
                    path,
                    planning_time: ros_duration(took),
                    error_code: Self::NONE,
                    error_msg: String::new(),
                }
            }
            fn failed(error_code: u16, error_msg: String) -> Self {
                Self {
                    error_code,
                    error_msg,
                    ..Default::default()
                }
            }
            fn code(&self) -> u16 {
                self.error_code
            }
            fn message(&self) -> &str {
                &self.error_msg
            }
            fn path(&self) -> &Path {
                &self.path
            }
        }
    };
}
answer!(Outcome);
answer!(WaypointsOutcome);

/// `work` (a goal's planning), answering cancel requests on `server` meanwhile: its
/// output, or `None` once the goal `id` is cancelled (the request answered at once; a
/// settle already running goes on to its end on its blocking thread, and its field is
/// not kept). Requests for other goals are refused.
pub async fn cancellable<G: Part, R: Part, T>(
    server: &Server<G, R, Feedback>,
    name: &str,
    id: GoalId,
    log: &UnboundedSender<Line>,
    work: impl std::future::Future<Output = T>,
) -> Option<T> {
    let mut work = pin!(work);
    loop {
        tokio::select! {
            out = &mut work => return Some(out),
            c = server.receive_cancel_request() => match c {
                Ok(c) if c.contains_goal(&id) => {
                    if let Err(e) = server.respond_to_cancel_requests(&c, std::iter::once(id)).await {
                        let _ = log.send((LogLevel::Warn, format!("{name}: cancel not answered: {e:?}")));
                    }
                    return None;
                }
                c => refuse_cancel(server, c, log).await,
            },
        }
    }
}

/// Answers a cancel request for no goal that is running: refused.
pub async fn refuse_cancel<G: Part, R: Part>(
    server: &Server<G, R, Feedback>,
    c: rc_ros::ros2_client::ReadResult<rc_ros::ros2_client::action::CancelHandle>,
    log: &UnboundedSender<Line>,
) {
    let answered = match c {
        Ok(c) => server
            .respond_to_cancel_requests(&c, std::iter::empty())
            .await
            .map_err(|e| format!("{e:?}")),
        Err(e) => Err(format!("{e:?}")),
    };
    if let Err(e) = answered {
        let _ = log.send((LogLevel::Warn, format!("cancel request: {e}")));
    }
}
