//! Helpers shared by the tests.

use std::path::PathBuf;
use std::process::{Command, Output};

/// |a − b| ≤ tolerance · |b|, with a message naming what is compared.
#[track_caller]
pub fn assert_relative(what: &str, actual: f64, expected: f64, tolerance: f64) {
    let error = ((actual - expected) / expected).abs();
    assert!(
        error <= tolerance,
        "{what}: {actual} vs {expected}, relative error {error:.3e} > {tolerance:.1e}"
    );
}

/// The binary, run as a user runs it.
pub fn stepbeam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_stepbeam"))
        .args(args)
        .output()
        .expect("the binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

pub fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "failed: {}", stderr(o));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

/// A path in the temp folder, unique to this test run.
pub fn temp_path(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("stepbeam-cli-{}-{name}", std::process::id()))
}

/// A folder of its own for one test's files, empty.
pub fn folder(name: &str) -> PathBuf {
    let dir = temp_path(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// A path as the argument a command takes.
pub fn path_str(p: &std::path::Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// A CSV file the program wrote, without its first line, which must say
/// what made it (`# stepbeam <version> · scenario sha256 <64 hex> · <command>`;
/// a file of several scenarios, such as Table 4, names them instead).
#[track_caller]
pub fn csv_file(path: &std::path::Path) -> String {
    let text = std::fs::read_to_string(path).expect("written");
    let (first, rest) = text.split_once('\n').expect("more than one line");
    let digest = first
        .split(" · ")
        .nth(1)
        .and_then(|d| d.strip_prefix("scenario sha256 "))
        .unwrap_or("");
    let one_scenario = first.contains("scenario sha256");
    assert!(
        first.starts_with(&format!("# stepbeam {} · ", env!("CARGO_PKG_VERSION")))
            && (!one_scenario
                || (digest.len() == 64 && digest.chars().all(|c| c.is_ascii_hexdigit()))),
        "{} does not say what made it: {first}",
        path.display()
    );
    rest.to_string()
}
