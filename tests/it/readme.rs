//! Every `$ stepbeam …` example of the README, run and compared with what
//! the README shows, so that the README cannot drift from the program.
//!
//! In a ```text block, a line `$ stepbeam ARGS` is a command, and the lines
//! up to the next command or the block's end are what it prints (standard
//! output, then standard error). `…` stands for anything: a line that is
//! only `…` for any number of lines, and `…` inside a line for any text
//! there. Each command runs in a fresh folder, where `barrel.toml` is the
//! paper's beam with a typing error in it (the README's bad-input example).

use std::path::Path;
use std::process::Command;

const README: &str = include_str!("../../README.md");
const ELLIPSIS: &str = "…";

/// One example: the command's arguments and the lines it should print.
struct Example {
    line: usize,
    args: Vec<String>,
    expected: Vec<String>,
}

fn examples() -> Vec<Example> {
    let mut out: Vec<Example> = Vec::new();
    let mut in_text = false;
    // Whether the last example is still open: its block has not ended.
    let mut open = false;
    for (i, line) in README.lines().enumerate() {
        if line.starts_with("```") {
            in_text = !in_text && line.trim() == "```text";
            open = false;
            continue;
        }
        if !in_text {
            continue;
        }
        if let Some(command) = line.strip_prefix("$ stepbeam") {
            out.push(Example {
                line: i + 1,
                args: command.split_whitespace().map(str::to_string).collect(),
                expected: Vec::new(),
            });
            open = true;
        } else if open && let Some(example) = out.last_mut() {
            example.expected.push(line.to_string());
        }
    }
    out
}

/// Whether `actual` matches the `pattern` line, `…` matching any text.
fn line_matches(pattern: &str, actual: &str) -> bool {
    let mut pieces = pattern.split(ELLIPSIS);
    let first = pieces.next().unwrap_or("");
    let Some(mut rest) = actual.strip_prefix(first) else {
        return false;
    };
    let pieces: Vec<&str> = pieces.collect();
    for (n, piece) in pieces.iter().enumerate() {
        if n + 1 == pieces.len() {
            return rest.ends_with(piece);
        }
        match rest.find(piece) {
            Some(at) => rest = &rest[at + piece.len()..],
            None => return false,
        }
    }
    rest.is_empty()
}

/// Whether the lines match the pattern's, a `…` line matching any number.
fn lines_match(pattern: &[String], actual: &[&str]) -> bool {
    match pattern.split_first() {
        None => actual.is_empty(),
        Some((p, rest)) if p.trim() == ELLIPSIS => {
            (0..=actual.len()).any(|skip| lines_match(rest, &actual[skip..]))
        }
        Some((p, rest)) => {
            !actual.is_empty() && line_matches(p, actual[0]) && lines_match(rest, &actual[1..])
        }
    }
}

/// The README's bad-input example file: the paper's beam with segment 3's
/// outer diameter typed as −0.3.
fn write_barrel(folder: &Path) {
    let paper = include_str!("../../assets/paper-table1.toml");
    let mut lines: Vec<String> = paper.lines().map(str::to_string).collect();
    let outer = lines
        .iter()
        .enumerate()
        .filter(|(_, l)| l.starts_with("outer_diameter"))
        .nth(2)
        .map(|(i, _)| i)
        .unwrap();
    lines[outer] = lines[outer].replace("= 0.3", "= -0.3");
    std::fs::write(folder.join("barrel.toml"), lines.join("\n") + "\n").unwrap();
}

#[test]
fn every_readme_example_prints_what_the_readme_shows() {
    let examples = examples();
    assert!(
        examples.len() >= 10,
        "only {} examples found in the README",
        examples.len()
    );
    let mut failures = Vec::new();
    for (n, example) in examples.iter().enumerate() {
        let folder = crate::support::temp_path(&format!("readme-{n}"));
        let _ = std::fs::remove_dir_all(&folder);
        std::fs::create_dir_all(&folder).unwrap();
        write_barrel(&folder);
        let output = Command::new(env!("CARGO_BIN_EXE_stepbeam"))
            .args(&example.args)
            .current_dir(&folder)
            .output()
            .unwrap();
        let printed = format!(
            "{}{}",
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        );
        let _ = std::fs::remove_dir_all(&folder);
        let mut expected = example.expected.clone();
        while expected.last().is_some_and(|l| l.trim().is_empty()) {
            expected.pop();
        }
        // Trailing spaces are invisible in the README: a printed line is
        // compared without them (and the program should print none).
        let actual: Vec<&str> = printed.trim_end().lines().map(str::trim_end).collect();
        if !lines_match(&expected, &actual) {
            failures.push(format!(
                "README line {}: `stepbeam {}`\n--- README shows:\n{}\n--- the program prints:\n{}",
                example.line,
                example.args.join(" "),
                expected.join("\n"),
                printed.trim_end()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn the_ellipsis_matches_what_it_should_and_nothing_else() {
    assert!(line_matches("t = 0.0333…, v", "t = 0.03333333, v"));
    assert!(line_matches(
        "264 points in … s (…)",
        "264 points in 0.02 s (13,000/s)"
    ));
    assert!(!line_matches("264 points in … s", "265 points in 0.02 s"));
    assert!(!line_matches("exact", "exact and more"));
    let pattern: Vec<String> = ["a", "…", "d"].iter().map(|s| s.to_string()).collect();
    assert!(lines_match(&pattern, &["a", "b", "c", "d"]));
    assert!(lines_match(&pattern, &["a", "d"]));
    assert!(!lines_match(&pattern, &["a", "b", "c"]));
}
