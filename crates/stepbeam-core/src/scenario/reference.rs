//! The scenario file's reference, made from the field registry: every key
//! of every table, its unit, its rule, the flag that sets it and what it
//! does. `docs/scenario.md` holds this text, and a test keeps the two
//! the same, so that the document can miss no key and keep no stale one.

use super::fields::{
    AttachmentKey, FollowerKey, LoadKey, MaterialKey, NameField, NumberField, SegmentKey,
    SolverKey, Spec,
};
use crate::model::NumberRule;

/// The reference as Markdown: one table per TOML table, one row per key.
pub fn reference_markdown() -> String {
    let mut out = String::new();
    let mut table = |title: &str, specs: Vec<&'static Spec>| {
        out.push_str(&format!(
            "\n**{title}**\n\n| key | unit | rule | flag | what it is |\n|---|---|---|---|---|\n"
        ));
        for spec in specs {
            out.push_str(&format!(
                "| `{}` | {} | {} | {} | {} |\n",
                spec.key,
                if spec.unit.is_empty() {
                    "—"
                } else {
                    spec.unit
                },
                rule_text(spec.rule),
                spec.flag.map_or("—".to_string(), |f| format!("`{f}`")),
                spec.help.replace('|', "\\|"),
            ));
        }
    };
    table(
        "[material]",
        MaterialKey::ALL.iter().map(|k| k.spec()).collect(),
    );
    table(
        "[[segment]] (each also takes the [material] keys, its own values)",
        SegmentKey::GEOMETRY
            .into_iter()
            .chain(SegmentKey::SHAPE)
            .map(|k| k.spec())
            .collect(),
    );
    table("[load]", LoadKey::ALL.iter().map(|k| k.spec()).collect());
    table(
        "[[load.follower]]",
        FollowerKey::ALL.iter().map(|k| k.spec()).collect(),
    );
    table(
        "[[attachment]]",
        AttachmentKey::ALL.iter().map(|k| k.spec()).collect(),
    );
    table(
        "[[supports.intermediate]]",
        vec![NumberField::IntermediateSupport(0).spec()],
    );
    table(
        "[solver]",
        SolverKey::ALL.iter().map(|k| k.spec()).collect(),
    );
    out.push_str("\n**Names** (any case; the aliases beside the canonical name)\n\n| key | names |\n|---|---|\n");
    for field in NameField::ALL {
        out.push_str(&format!("| `{}` | {} |\n", field.path(), field.spellings()));
    }
    out
}

/// A rule as the reference writes it.
fn rule_text(rule: NumberRule) -> String {
    let n = crate::text::number;
    match rule {
        NumberRule::Any => "any number".into(),
        NumberRule::Positive => "> 0".into(),
        NumberRule::NonNegative => "≥ 0".into(),
        NumberRule::Range { min, max } => format!("{} to {}", n(min), n(max)),
        NumberRule::OpenRange { min, max } => format!("between {} and {}, open", n(min), n(max)),
        NumberRule::Whole { min, max } => format!("whole, {min} to {max}"),
    }
}
