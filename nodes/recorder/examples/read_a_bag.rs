//! Reads a bag the suite recorded: its topics and the episodes it holds, then the
//! animat's path in the first episode, decoded from `world/state`. `cargo run --release
//! -p rc_recorder --example read_a_bag [BAG_DIR]` (the committed sample by default).
use rc_msgs::cdr::from_cdr;
use rc_msgs::rc::AnimatState;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "bags/sample".into());
    let name = std::path::Path::new(&dir)
        .file_name()
        .ok_or("not a bag directory")?;
    let file = format!("{dir}/{}_0.mcap", name.to_string_lossy());
    let bytes = std::fs::read(&file)?;

    let info = rc_recorder::read_info(&bytes);
    for t in &info.topics {
        println!(
            "{:<28} {:<34} {:>6} messages",
            t.name, t.type_name, t.messages
        );
    }
    for e in &info.episodes {
        println!(
            "episode {}: {} in {} steps, {} bridge cells",
            e.episode_id, e.outcome, e.steps, e.bridges
        );
    }

    // Every message in file order: (topic, type, log time, CDR bytes).
    let first = info.episodes.first().map(|e| e.episode_id);
    let mut path = Vec::new();
    rc_recorder::for_each_message(&bytes, |topic, _type, _time, cdr| {
        if topic.ends_with("world/state")
            && let Ok(s) = from_cdr::<AnimatState>(cdr)
            && Some(s.episode_id) == first
            && path.last() != Some(&(s.x, s.y))
        {
            path.push((s.x, s.y));
        }
    });
    println!("episode {first:?}'s path: {path:?}");
    Ok(())
}
