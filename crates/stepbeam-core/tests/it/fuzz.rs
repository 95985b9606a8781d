//! The scenario reader against arbitrary input: random text, and the
//! paper's file with random edits (values replaced by other types, huge and
//! tiny numbers, NaN, keys renamed, lines dropped or repeated). Never a
//! panic, never a hang; every refusal names its place (a line and column,
//! or the file as a whole for what is missing from it), and a scenario that
//! reads is either valid or refused the same way by its checks.

use proptest::prelude::*;
use stepbeam_core::scenario::{Draft, Origin, ScenarioError};

const PAPER: &str = include_str!("../../../../assets/paper-table1.toml");

/// Whether a refusal says where.
fn located(error: &ScenarioError) -> Result<(), TestCaseError> {
    match error {
        ScenarioError::Syntax { origin, .. } => {
            prop_assert!(
                matches!(origin, Origin::File { .. } | Origin::Source(_)),
                "{error}"
            );
        }
        ScenarioError::Invalid { problems } => {
            prop_assert!(!problems.is_empty());
            for p in problems {
                prop_assert!(
                    matches!(p.origin, Origin::File { .. } | Origin::Source(_)),
                    "no place: {p}"
                );
            }
        }
        other => prop_assert!(false, "unexpected refusal: {other}"),
    }
    Ok(())
}

/// Reads and checks `text` as a user's file would be.
fn read(text: &str) -> Result<(), TestCaseError> {
    match Draft::from_toml(text, "fuzz.toml") {
        Err(e) => located(&e),
        Ok(draft) => match draft.validate() {
            Ok(_) => Ok(()),
            Err(e) => located(&e),
        },
    }
}

/// A replacement for a value: other types, extremes, the malformed.
fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e-308".to_string()),
        Just("0".to_string()),
        Just("\"cowper\"".to_string()),
        Just("\"Free\"".to_string()),
        Just("[1, 2, 3]".to_string()),
        Just("{ a = 1 }".to_string()),
        Just("true".to_string()),
        Just("1979-05-27".to_string()),
        Just("0x10".to_string()),
        Just("9223372036854775807".to_string()),
        Just("".to_string()),
        (-1e6_f64..1e6).prop_map(|v| v.to_string()),
        "\"[a-z]{0,8}\"",
    ]
}

/// The paper's file with one edit per line picked.
fn edited() -> impl Strategy<Value = String> {
    let lines: Vec<String> = PAPER.lines().map(str::to_string).collect();
    let n = lines.len();
    prop::collection::vec((0..n, 0u8..5, value(), "[a-z_]{1,10}"), 1..6).prop_map(move |edits| {
        let mut lines = lines.clone();
        for (i, kind, v, key) in edits {
            let i = i.min(lines.len().saturating_sub(1));
            if lines.is_empty() {
                break;
            }
            match kind {
                // The value of a key = value line replaced.
                0 => {
                    if let Some((k, _)) = lines[i].split_once('=') {
                        lines[i] = format!("{k}= {v}");
                    }
                }
                // The key renamed.
                1 => {
                    if let Some((_, rest)) = lines[i].split_once('=') {
                        lines[i] = format!("{key} ={rest}");
                    }
                }
                2 => {
                    lines.remove(i);
                }
                3 => {
                    let copy = lines[i].clone();
                    lines.insert(i, copy);
                }
                _ => lines.insert(i, format!("{key} = {v}")),
            }
        }
        lines.join("\n")
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_is_read_or_refused_with_a_place(text in "\\PC{0,400}") {
        read(&text)?;
    }

    #[test]
    fn edited_scenarios_are_read_or_refused_with_a_place(text in edited()) {
        read(&text)?;
    }
}

/// The reader against what is not a file: a device that never ends, one
/// that is empty, a FIFO no one writes to, a folder, a name that is not
/// there. Each is refused, at once (a FIFO is not opened: opening it
/// would wait for a writer), with the path named.
#[test]
fn special_files_are_refused_at_once() {
    let dir = std::env::temp_dir().join(format!("stepbeam-fuzz-special-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    let fifo = dir.join("pipe.toml");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    let mut paths = vec![
        std::path::PathBuf::from("/dev/zero"),
        std::path::PathBuf::from("/dev/null"),
        dir.clone(),
        dir.join("missing.toml"),
    ];
    if made {
        paths.push(fifo);
    }
    for path in paths {
        let (sender, receiver) = std::sync::mpsc::channel();
        let read = path.clone();
        std::thread::spawn(move || {
            let _ = sender.send(Draft::from_file(&read).map(|_| ()));
        });
        let result = receiver
            .recv_timeout(std::time::Duration::from_secs(10))
            .unwrap_or_else(|_| panic!("{} still being read after 10 s", path.display()));
        let error = result.expect_err("refused").to_string();
        assert!(error.contains(&path.display().to_string()), "{error}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
