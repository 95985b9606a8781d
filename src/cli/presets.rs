//! `stepbeam presets`: the built-in scenarios listed, or one written out.

use super::args::PresetsArgs;
use super::errors::CliError;
use super::out::{Out, say};
use crate::scenario::PRESETS;

/// `stepbeam presets`: the list, or one written out to start from.
pub(super) fn presets(args: &PresetsArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    let [name, file] = args.write.as_slice() else {
        for p in PRESETS {
            say!(out, "{:<20} {}", p.name, p.description);
        }
        return Ok(());
    };
    let Some(preset) = PRESETS.iter().find(|p| p.name == name) else {
        return Err(CliError::Flag {
            flag: "--write",
            value: name.clone(),
            reason: format!(
                "no such preset; the presets are {}",
                PRESETS
                    .iter()
                    .map(|p| p.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        });
    };
    let path = std::path::Path::new(file);
    if path.exists() {
        return Err(CliError::Flag {
            flag: "--write",
            value: file.clone(),
            reason: "the file exists; stepbeam does not overwrite a scenario: name a new file"
                .into(),
        });
    }
    crate::files::write_bytes(path, preset.toml.as_bytes()).map_err(|source| CliError::Write {
        path: file.clone(),
        source,
    })?;
    say!(out, "wrote {file} (preset {name}: {})", preset.description);
    Ok(())
}
