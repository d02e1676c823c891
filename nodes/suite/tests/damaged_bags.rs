//! Damaged bags: the committed sample truncated at every point, with bytes flipped (the
//! flips found a crasher: a corrupt length inside a chunk made the mcap crate try to
//! allocate 2 EB; the reader now bounds record lengths), and
//! replaced by garbage. Reading never panics; `bag info` says what is wrong and after
//! which message, and exits 2; `bag recover` keeps exactly the messages that could be
//! read, in order, byte for byte.

use std::path::{Path, PathBuf};
use std::process::Command;

use rc_recorder::{for_each_message, salvage};

fn sample() -> Vec<u8> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bags/sample");
    std::fs::read(dir.join("sample_0.mcap")).expect("the committed sample bag")
}

type Record = (String, String, u64, Vec<u8>);

fn messages(bytes: &[u8]) -> (Vec<Record>, Option<String>) {
    let mut all = Vec::new();
    let info = for_each_message(bytes, |topic, ty, ns, cdr| {
        all.push((topic.to_string(), ty.to_string(), ns, cdr.to_vec()));
    });
    assert_eq!(info.messages as usize, all.len());
    (all, info.stopped)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rc-damaged-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn truncated_anywhere_the_readable_prefix_is_salvaged_exactly() {
    let bytes = sample();
    let (whole, stopped) = messages(&bytes);
    assert_eq!((whole.len(), stopped), (1146, None));
    let mut last = 0;
    // Every 997th byte (a prime, so cuts land at every offset within records).
    for cut in (0..bytes.len()).step_by(997) {
        let (read, stopped) = messages(&bytes[..cut]);
        assert!(stopped.is_some(), "a file cut at {cut} reads as complete");
        // What can be read is a prefix of the whole, and grows with the cut.
        assert_eq!(read[..], whole[..read.len()], "cut at {cut}");
        assert!(read.len() >= last, "cut at {cut}: {} < {last}", read.len());
        last = read.len();
        let mut out = std::io::Cursor::new(Vec::new());
        let (meta, why) = salvage(&bytes[..cut], &mut out, "x.mcap").unwrap();
        assert_eq!(why, stopped);
        assert_eq!(meta.message_count(), read.len() as u64);
        let (again, clean) = messages(out.get_ref());
        assert_eq!(
            (again, clean),
            (read, None),
            "the salvaged copy of the cut at {cut}"
        );
    }
    assert!(last > 1000, "the last cut kept only {last} messages");
}

#[test]
fn flipped_bytes_and_garbage_never_panic() {
    let bytes = sample();
    let (whole, _) = messages(&bytes);
    let mut rng = 0x2545_f491_4f6c_dd1du64;
    for round in 0..300 {
        let mut b = bytes.clone();
        for _ in 0..1 + round % 8 {
            // xorshift: deterministic, no dependency.
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            let i = (rng % b.len() as u64) as usize;
            b[i] ^= (rng >> 32) as u8 | 1;
        }
        let (read, _) = messages(&b);
        let mut out = std::io::Cursor::new(Vec::new());
        if let Ok((meta, _)) = salvage(&b, &mut out, "x.mcap") {
            assert_eq!(meta.message_count(), read.len() as u64);
        }
        assert!(read.len() <= whole.len() + 1);
    }
    for junk in [&b""[..], b"\x89MCAP0\r\n", b"not a bag at all"] {
        let (read, stopped) = messages(junk);
        assert!(read.is_empty() && stopped.is_some());
    }
}

#[test]
fn bag_info_says_what_is_wrong_and_where_and_recover_mends_it() {
    let bytes = sample();
    let dir = scratch("cut");
    std::fs::write(dir.join("cut_0.mcap"), &bytes[..bytes.len() / 2]).unwrap();
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bags/sample/metadata.yaml"),
        dir.join("metadata.yaml"),
    )
    .unwrap();
    let bag = env!("CARGO_BIN_EXE_bag");
    let info = Command::new(bag).arg("info").arg(&dir).output().unwrap();
    let text = String::from_utf8_lossy(&info.stdout);
    assert_eq!(info.status.code(), Some(2), "{text}");
    let (read, _) = messages(&bytes[..bytes.len() / 2]);
    let (topic, _, ns, _) = read.last().unwrap();
    assert!(
        text.contains(&format!(
            "damaged:  reading stopped after {} messages (the last read: {topic} at log time {ns} ns): MCAP file ended in the middle of a record, in a file of {} bytes",
            read.len(),
            bytes.len() / 2
        )),
        "{text}"
    );
    assert!(
        text.contains(&format!(
            "metadata.yaml says 1146 messages, the file holds {}",
            read.len()
        )),
        "{text}"
    );
    let fixed = dir.with_file_name(format!(
        "{}-fixed",
        dir.file_name().unwrap().to_str().unwrap()
    ));
    let _ = std::fs::remove_dir_all(&fixed);
    let out = Command::new(bag)
        .arg("recover")
        .arg(&dir)
        .arg(&fixed)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let info = Command::new(bag).arg("info").arg(&fixed).output().unwrap();
    let text = String::from_utf8_lossy(&info.stdout);
    assert!(info.status.success(), "{text}");
    assert!(
        text.contains(&format!("messages: {}", read.len())),
        "{text}"
    );
    assert!(
        !text.contains("damaged:") && !text.contains("note:"),
        "{text}"
    );
    // Garbage: refused with the reason, still exit 2.
    let junk = scratch("junk");
    std::fs::write(junk.join("junk.mcap"), b"not a bag at all").unwrap();
    let info = Command::new(bag).arg("info").arg(&junk).output().unwrap();
    let text = String::from_utf8_lossy(&info.stdout);
    assert_eq!(info.status.code(), Some(2), "{text}");
    assert!(text.contains("damaged:  reading stopped"), "{text}");
}

/// A recorder killed between two chunks leaves a file that ends on a whole record, with
/// no summary and no footer: every message reads, and it is still a damaged file.
#[test]
fn a_file_cut_between_two_records_is_damaged_too() {
    let bytes = sample();
    let cut = mcap::read::footer(&bytes).unwrap().summary_start as usize;
    assert!(0 < cut && cut < bytes.len(), "summary at {cut}");
    let (read, stopped) = messages(&bytes[..cut]);
    assert_eq!(read.len(), 1146);
    let why = stopped.expect("flagged");
    assert!(
        why.ends_with(
            "MCAP file ended between two records, before its footer (it was never finished)"
        ),
        "{why}"
    );
}
