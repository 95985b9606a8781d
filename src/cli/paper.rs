//! `stepbeam paper`: the paper's studies regenerated into a folder, with a
//! Markdown report that checks its claims.

use std::collections::HashMap;
use std::time::Instant;

use super::out::{Out, say};
use super::output::{Stamp, provenance, transit_summary};
use super::sweep::write_outputs;
use super::{CliError, PaperArgs, progress};
use crate::files::StagedFolder;
use crate::modal::MAX_MODES;
use crate::studies::paper::{self, Verdict};

pub fn execute(args: &PaperArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    if !(1..=MAX_MODES).contains(&args.modes) {
        return Err(CliError::Flag {
            flag: "--modes",
            value: args.modes.to_string(),
            reason: format!("must be a whole number from 1 to {MAX_MODES}"),
        });
    }
    progress::catch_interrupt();
    let started = Instant::now();
    let write_error = |path: &std::path::Path| {
        let path = path.display().to_string();
        move |source| CliError::Write { path, source }
    };
    // Everything is written into a fresh folder, which replaces the old one
    // only once it is whole: no mix of two runs.
    let staged = StagedFolder::new(&args.output)?;
    let dir = staged.path().to_path_buf();
    let dir = &dir;

    let studies = paper::studies(args.modes)?;
    let mut results = HashMap::new();
    let mut figures = HashMap::new();
    let mut points = 0;
    let mut interrupted = None;
    for study in &studies {
        let (result, _) = progress::run(&study.sweep, study.name)?;
        let folder = dir.join(study.name);
        let written = write_outputs(
            &result,
            &[],
            false,
            &folder,
            Stamp {
                provenance: &provenance(study.sweep.base()),
                no_comment: false,
            },
            &transit_summary(
                study.sweep.base(),
                crate::analysis::Method::TransferMatrix(crate::model::BeamTheory::Timoshenko),
            ),
            None,
        )?;
        figures.insert(
            study.name,
            written
                .iter()
                .filter(|p| p.extension().is_some_and(|e| e == "png"))
                .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
                .collect::<Vec<_>>(),
        );
        points += result.points.len();
        if result.cancelled {
            // Its points are written; a part of a study is not enough to
            // judge a claim on, so the report leaves it out.
            interrupted = Some(CliError::Interrupted {
                done: result.points.len(),
                total: result.total,
            });
            break;
        }
        results.insert(study.name, result);
    }

    let table = paper::table4()?;
    let path = dir.join("table4.csv");
    write_table4(&path, &table).map_err(write_error(&path))?;
    let models = paper::four_models(args.modes)?;
    let mut report = paper::report(args.modes, &studies, &results, &figures, &table, &models);
    let status = match &interrupted {
        Some(CliError::Interrupted { done, total }) => {
            let note = format!(
                "interrupted: {done} of {total} points of one study done; the studies from there on are missing, and the claims that need them are not judged"
            );
            report = format!("> **This run was {note}.**\n\n{report}");
            note
        }
        _ => "complete".to_string(),
    };
    if let Some(study) = studies.first() {
        let made = provenance(study.sweep.base());
        report.push_str(&format!(
            "\n---\nMade by {}, `{}`; the Table 1 scenario's SHA-256 is `{}`.\n",
            made.program, made.command, made.scenario_sha256
        ));
    }
    let path = dir.join("report.md");
    crate::files::write_bytes(&path, report.as_bytes()).map_err(write_error(&path))?;
    staged
        .commit(
            &format!("stepbeam {} paper", env!("CARGO_PKG_VERSION")),
            &status,
        )
        .map_err(write_error(&args.output))?;
    let path = args.output.join("report.md");

    say!(
        out,
        "The paper's studies: {points} points and Table 4 in {:.1} s",
        started.elapsed().as_secs_f64()
    );
    for claim in paper::claims(&results, &table) {
        let mark = match claim.verdict {
            Verdict::Holds => "holds        ",
            Verdict::HoldsInTrend => "in trend only",
            Verdict::DoesNotHold => "DOES NOT HOLD",
        };
        say!(out, "  {mark}  {} ({})", claim.statement, claim.source);
    }
    say!(out, "wrote {} and the studies' folders", path.display());
    interrupted.map_or(Ok(()), Err)
}

fn write_table4(path: &std::path::Path, table: &[paper::Table4Entry]) -> std::io::Result<()> {
    crate::files::write_atomically(path, |file| {
        crate::export::write_comment(
            file,
            &format!(
                "stepbeam {} · Table 4's six beams, the presets table4-* · stepbeam paper",
                env!("CARGO_PKG_VERSION")
            ),
        )?;
        write_table4_to(file, table)
    })
}

fn write_table4_to(
    file: &mut dyn std::io::Write,
    table: &[paper::Table4Entry],
) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(file);
    w.write_record([
        "beam",
        "mode",
        "paper_fem_hz",
        "paper_timoshenko_hz",
        "paper_euler_hz",
        "fem_hz",
        "timoshenko_hz",
        "euler_hz",
        "timoshenko_cowper_hz",
    ])
    .map_err(std::io::Error::from)?;
    for e in table {
        let mut row = vec![e.beam.to_string(), e.mode.to_string()];
        row.extend(
            e.paper
                .iter()
                .chain(&e.ours)
                .map(|v| crate::text::exact(*v)),
        );
        row.push(crate::text::exact(e.cowper_hz));
        w.write_record(&row).map_err(std::io::Error::from)?;
    }
    w.flush()
}
