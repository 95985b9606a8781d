//! Inputs that are not files, outputs that would replace an input or a
//! special file, and messages that blame the right thing with enough
//! digits: what the command line does with them, as users run it.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{csv_file, folder, path_str, stderr, stepbeam};

#[track_caller]
fn refused(o: &std::process::Output, expected: &str) {
    assert_eq!(o.status.code(), Some(2), "{}", stderr(o));
    assert!(stderr(o).contains(expected), "{}", stderr(o));
    assert!(!stderr(o).contains("panicked"), "{}", stderr(o));
}

/// The program run with a deadline: a hang is a failure, not a stuck test.
fn stepbeam_within(args: &[&str], seconds: u64) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_stepbeam"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let start = Instant::now();
    while child.try_wait().expect("waits").is_none() {
        if start.elapsed() > Duration::from_secs(seconds) {
            let _ = child.kill();
            panic!("stepbeam {args:?} still running after {seconds} s");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().expect("output")
}

fn make_fifo(path: &Path) {
    let status = Command::new("mkfifo").arg(path).status().expect("mkfifo");
    assert!(status.success());
}

const TRAVEL: &str = "time_s,position_m\n0,0\n0.01,1\n0.05,4.5\n";

/// A device or a FIFO as an input is refused at once, named, with exit 2:
/// `/dev/zero` as a travel table allocated 2 GiB, a FIFO blocked forever.
#[test]
fn an_input_that_is_not_a_file_is_refused_at_once() {
    let dir = folder("special-inputs");
    let fifo = dir.join("pipe");
    make_fifo(&fifo);
    for args in [
        vec!["run", "--travel", "/dev/zero"],
        vec!["run", "--travel", path_str(&fifo)],
        vec!["run", path_str(&fifo)],
        vec!["modes", "/dev/zero"],
    ] {
        let o = stepbeam_within(&args, 20);
        refused(&o, "it is not a regular file");
    }
}

/// No output may replace an input other than the scenario either, by any
/// name that resolves to it: the travel table named again, through a
/// symbolic link or a hard link, given on the command line or by the
/// scenario. The table is left as it was.
#[test]
fn no_output_replaces_an_input() {
    let dir = folder("outputs-on-inputs");
    let table = dir.join("t.csv");
    std::fs::write(&table, TRAVEL).expect("write");
    let link = dir.join("link.csv");
    std::os::unix::fs::symlink(&table, &link).expect("symlink");
    let hard = dir.join("hard.csv");
    std::fs::hard_link(&table, &hard).expect("hard link");
    let scenario = dir.join("s.toml");
    let paper = include_str!("../../assets/paper-table1.toml")
        .replace("speed = 100.0                # m/s at the start\n", "")
        .replace("acceleration = 0.0           # m/s^2\n", "")
        .replace("start = 0.0                  # m from the left end\n", "")
        .replace("[load]\n", "[load]\ntravel = \"t.csv\"\n");
    std::fs::write(&scenario, paper).expect("write");
    let s = path_str(&scenario);
    for args in [
        vec![
            "run",
            "--travel",
            path_str(&table),
            "--history",
            path_str(&table),
        ],
        vec![
            "run",
            "--travel",
            path_str(&table),
            "--history",
            path_str(&link),
        ],
        vec![
            "run",
            "--travel",
            path_str(&table),
            "--envelope",
            path_str(&hard),
        ],
        vec!["run", s, "--envelope", path_str(&table)],
        vec!["modes", s, "--shapes", path_str(&table)],
    ] {
        refused(
            &stepbeam(&args),
            "that is the travel table being read; writing it would destroy the input",
        );
    }
    assert_eq!(std::fs::read_to_string(&table).expect("read"), TRAVEL);
}

/// An output that is a FIFO, a character device or a symbolic link: the
/// FIFO and the device are written to as streams (not replaced by a file),
/// and a link's target is replaced, the link left a link.
#[test]
fn an_output_that_is_a_stream_or_a_link_is_written_through() {
    let dir = folder("special-outputs");
    // A FIFO: a reader takes the history as it is written.
    let fifo = dir.join("history");
    make_fifo(&fifo);
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).expect("reads the FIFO"))
    };
    let o = stepbeam_within(&["run", "--history", path_str(&fifo)], 60);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = reader.join().expect("reader");
    assert!(text.contains("time_s,load_position_m"), "{text}");
    let kind = std::fs::symlink_metadata(&fifo).expect("still there");
    assert!(std::os::unix::fs::FileTypeExt::is_fifo(&kind.file_type()));

    // A character device.
    let o = stepbeam(&["run", "--history", "/dev/null"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let null = std::fs::metadata("/dev/null").expect("/dev/null");
    assert!(std::os::unix::fs::FileTypeExt::is_char_device(
        &null.file_type()
    ));

    // A link: its target gets the file, the link stays.
    let target = dir.join("target.csv");
    let link = dir.join("link.csv");
    std::os::unix::fs::symlink("target.csv", &link).expect("symlink");
    let o = stepbeam(&["run", "--history", path_str(&link)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::symlink_metadata(&link)
            .expect("link")
            .file_type()
            .is_symlink()
    );
    assert!(csv_file(&target).starts_with("time_s,"));
}

/// The messages the trust issue found blaming the wrong thing, or
/// contradicting themselves for want of digits, each as it reads now.
#[test]
fn messages_blame_what_is_out_of_the_ordinary() {
    let dir = folder("messages");
    let slow = dir.join("slow.csv");
    std::fs::write(&slow, "time_s,position_m\n0,0\n1000,4.5\n").expect("write");
    let fast = dir.join("fast.csv");
    std::fs::write(&fast, "time_s,position_m\n0,0\n1e-9,4.5\n").expect("write");
    let attachment = |lines: &str| {
        let file = dir.join(format!("a{}.toml", lines.len()));
        let text = format!(
            "{}\n[[attachment]]\n{lines}\n",
            include_str!("../../assets/paper-table1.toml")
        );
        std::fs::write(&file, text).expect("write");
        file
    };
    let stiff = attachment("x = 2.0\nstiffness = 1e30");
    let heavy = attachment("x = 4.0\nmass = 1e15");
    let beyond = attachment("x = 4.0000001\nmass = 1");
    for (args, expected) in [
        (
            vec!["run", "--follower", "1e6,10"],
            "follower.1.offset = 1e6: the record would take",
        ),
        (
            vec!["run", "--contact-length", "1e6"],
            "load.contact_length = 1e6: the record would take",
        ),
        (
            vec!["run", "--travel", path_str(&slow)],
            "the table takes 888.889 s to carry the load off the beam",
        ),
        (
            vec!["run", "--travel", path_str(&fast)],
            "fast.csv: the load would leave at",
        ),
        (
            vec!["run", "--elevation", "90.0000001"],
            "load.elevation_deg = 90.0000001: must be between -90 and 90",
        ),
        (
            vec!["run", path_str(&beyond)],
            "attachment.1.x = 4.0000001: must lie on the beam",
        ),
        (
            vec!["run", path_str(&stiff)],
            "attachment.1.stiffness = 1e30: k·L³/EI = 2.5869e23, more than the 1e12",
        ),
        (
            vec!["run", path_str(&heavy)],
            "attachment.1.mass = 1e15: its mass over the beam's",
        ),
        (
            vec![
                "sweep",
                "--vary",
                "segment.2.height=0.1:0.2:0.05",
                "--output",
                "x",
            ],
            "segment 2 is a tube section, which has no such dimension",
        ),
        (
            vec!["sweep", "--vary", "mass=1e-300:1:1e-300", "--output", "x"],
            "load.mass: 1e300 values, more than the limit",
        ),
        (
            vec![
                "run",
                "--sprung-mass",
                "100",
                "--suspension-stiffness",
                "1e5",
                "--suspension-damping",
                "1e300",
            ],
            "load.suspension_damping = 1e300: a damping ratio",
        ),
    ] {
        refused(&stepbeam(&args), expected);
    }
    // `compare`'s load line keeps the modes on the transit's line.
    let o = stepbeam(&["compare", "--follower", "0.5,20"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = crate::support::stdout(&o);
    assert!(
        text.contains("Followers behind the lead: 20 kg at 0.5 m\n"),
        "{text}"
    );
}

/// An observation point on a support: its static maximum is 0 and its
/// amplification and λ_I undefined, not ratios of rounding (1.0000).
#[test]
fn a_point_on_a_support_has_no_amplification() {
    let v = crate::support::json(&stepbeam(&[
        "run",
        "--preset",
        "two-span-girder",
        "--probe",
        "15",
        "--format",
        "json",
    ]));
    let probe = &v["probes"][0];
    assert_eq!(probe["static_max_deflection_m"], 0.0, "{probe}");
    assert!(probe["dynamic_amplification"].is_null(), "{probe}");
    assert!(probe["inertia_coefficient_percent"].is_null(), "{probe}");
}
