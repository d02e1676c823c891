//! Processes a benchmark started, killed by id and reaped when it is done with them.

use std::process::Child;

pub struct Kill(pub Vec<Child>);

impl Drop for Kill {
    fn drop(&mut self) {
        for c in &mut self.0 {
            c.kill().ok();
            c.wait().ok();
        }
    }
}
