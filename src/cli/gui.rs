//! `stepbeam gui` (and no command): the window on a scenario, at a rate
//! or a lesson's pace, each checked before a window opens.

use super::args::GuiArgs;
use super::errors::CliError;
use super::out::{Out, say};
use crate::app::panels::{PACE_RANGE_S, SLOW_MOTION_RANGE_MS_PER_S, Source};
use crate::app::window::Options as WindowOptions;
use crate::scenario::Draft;

pub(super) fn gui(args: &GuiArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    let (draft, source) = match (&args.scenario, &args.preset) {
        (Some(path), _) => (Draft::from_file(path)?, Source::File(path.clone())),
        (None, Some(name)) => (Draft::preset(name)?, Source::Preset(name.clone())),
        (None, None) => (Draft::preset("paper")?, Source::Preset("paper".into())),
    };
    let scenario = draft.validate()?;
    let (slowest, fastest) = SLOW_MOTION_RANGE_MS_PER_S;
    let slow_motion_ms_per_s = match args.slow_motion {
        None => WindowOptions::default().slow_motion_ms_per_s,
        Some(rate) if (slowest..=fastest).contains(&rate) => rate,
        Some(rate) => {
            return Err(CliError::Flag {
                flag: "--slow-motion",
                value: crate::text::number(rate),
                reason: format!(
                    "must be from {slowest} to {fastest} ms of the transit per second (1000 is real time)"
                ),
            });
        }
    };
    let (shortest, longest) = PACE_RANGE_S;
    let pace_s = match args.pace {
        Some(pace) if !(shortest..=longest).contains(&pace) => {
            return Err(CliError::Flag {
                flag: "--pace",
                value: crate::text::number(pace),
                reason: format!("must be from {shortest} to {longest} s for the transit"),
            });
        }
        pace => pace,
    };
    let options = WindowOptions {
        source,
        slow_motion_ms_per_s,
        pace_s,
        exit_after_frames: args.exit_after_frames,
        log_frames: args.log_frames,
    };
    let summary = crate::app::window::run(scenario, options)?;
    if args.exit_after_frames.is_some() {
        say!(
            out,
            "drew {} frames on {}, {:.2} ms each on average{}",
            summary.frames,
            summary.adapter,
            summary.mean_frame.as_secs_f64() * 1e3,
            summary
                .last_scenario_latency
                .map_or(String::new(), |l| format!(
                    "; scenario analysed in {:.3} ms",
                    l.as_secs_f64() * 1e3
                ))
        );
        for (wall_s, caption) in &summary.frame_log {
            say!(out, "frame at {wall_s:.4} s: {caption}");
        }
    }
    Ok(())
}
