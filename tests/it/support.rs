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
