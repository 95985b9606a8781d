//! Every `$ stepbeam …` example of the README and of every document in
//! `docs/`, run and compared with what it shows, so that no document can
//! drift from the program.
//!
//! In a ```text block, a line `$ stepbeam ARGS` is a command, and the lines
//! up to the next command or the block's end are what it prints (standard
//! output, then standard error). `…` stands for anything: a line that is
//! only `…` for any number of lines, and `…` inside a line for any text
//! there. Each command runs in a fresh folder, where `barrel.toml` is the
//! paper's beam with a typing error in it (the errors document's bad-input example).

use std::path::Path;
use std::process::Command;

/// The documents whose examples are run: (name, text). (Their Python
/// examples are run by the Python package's tests.)
const DOCUMENTS: [(&str, &str); 9] = [
    ("README.md", include_str!("../../README.md")),
    ("docs/guide.md", include_str!("../../docs/guide.md")),
    ("docs/scenario.md", include_str!("../../docs/scenario.md")),
    ("docs/errors.md", include_str!("../../docs/errors.md")),
    ("docs/python.md", include_str!("../../docs/python.md")),
    (
        "docs/architecture.md",
        include_str!("../../docs/architecture.md"),
    ),
    (
        "docs/performance.md",
        include_str!("../../docs/performance.md"),
    ),
    ("docs/theory.md", include_str!("../../docs/theory.md")),
    (
        "docs/verification.md",
        include_str!("../../docs/verification.md"),
    ),
];
const ELLIPSIS: &str = "…";

/// One example: the command's arguments and the lines it should print.
struct Example {
    document: &'static str,
    line: usize,
    args: Vec<String>,
    expected: Vec<String>,
}

fn examples() -> Vec<Example> {
    DOCUMENTS
        .iter()
        .flat_map(|&(name, text)| examples_of(name, text))
        .collect()
}

fn examples_of(document: &'static str, text: &str) -> Vec<Example> {
    let mut out: Vec<Example> = Vec::new();
    let mut in_text = false;
    // Whether the last example is still open: its block has not ended.
    let mut open = false;
    for (i, line) in text.lines().enumerate() {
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
                document,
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

/// The errors document's example file: the paper's beam with segment 3's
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
fn every_documented_example_prints_what_the_document_shows() {
    let examples = examples();
    assert!(
        examples.len() >= 20,
        "only {} examples found in the documents",
        examples.len()
    );
    assert!(
        examples
            .iter()
            .filter(|e| e.document == "README.md")
            .count()
            >= 5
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
                "{} line {}: `stepbeam {}`\n--- it shows:\n{}\n--- the program prints:\n{}",
                example.document,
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

/// Where docs/scenario.md holds the reference made from the registry.
const KEYS_BEGIN: &str = "<!-- every key: made from the field registry, kept by the tests -->";
const KEYS_END: &str = "<!-- end of every key -->";

/// `docs/scenario.md`'s table of every key is the field registry's, so
/// that the document misses no key and keeps no stale one
/// (`UPDATE_DOCS=1` writes it afresh).
#[test]
fn the_scenario_reference_is_the_registry() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/scenario.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let (Some(begin), Some(end)) = (text.find(KEYS_BEGIN), text.find(KEYS_END)) else {
        panic!("docs/scenario.md has no {KEYS_BEGIN} … {KEYS_END} block");
    };
    let held = &text[begin + KEYS_BEGIN.len()..end];
    let made = stepbeam::scenario::reference_markdown();
    if held.trim() != made.trim() {
        if std::env::var_os("UPDATE_DOCS").is_some() {
            let updated = format!(
                "{}{KEYS_BEGIN}\n{}\n{}",
                &text[..begin],
                made.trim(),
                &text[end..]
            );
            std::fs::write(&path, updated).unwrap();
        } else {
            panic!(
                "docs/scenario.md's keys differ from the registry (UPDATE_DOCS=1 writes them):\n{made}"
            );
        }
    }
}
