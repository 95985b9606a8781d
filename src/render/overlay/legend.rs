//! The plot's legend above it: a row of entries per curve, or, where the
//! curves are grouped, each model once by its style and each place once by
//! its colour, with its value.

use egui::{Align2, Shape, Stroke, pos2};

use super::curves::{stroke_of, styled_line};
use super::{INK, PlotLayout, Writer, decimals_of, fixed, nice_ticks, step_of};
use crate::render::scene::{CurveStyle, Plot, PlotCurve};

/// What a legend entry shows.
pub(super) enum Swatch {
    /// A curve: its own style and colour, label and value.
    Curve(usize),
    /// A model, where curves are grouped: its line style in ink.
    Model(&'static str, CurveStyle),
    /// A place, where curves are grouped: its colour, and the value of its
    /// own curve (`main`).
    Place { label: String, main: usize },
}

/// A legend entry: what it shows, measured.
pub(super) struct LegendEntry {
    swatch: Swatch,
    width: f32,
}

pub(super) fn legend_entries(plot: &Plot, writer: &Writer) -> Vec<LegendEntry> {
    let measure = |label: &str, value: bool| {
        32.0 + writer.galley(label, 12.0, INK).size().x + if value { 86.0 } else { 14.0 }
    };
    let grouped = plot.curves.iter().any(|c| c.key.is_some());
    if !grouped {
        return plot
            .curves
            .iter()
            .enumerate()
            .map(|(i, c)| LegendEntry {
                swatch: Swatch::Curve(i),
                // The swatch, the label and room for its value.
                width: measure(&c.label, true),
            })
            .collect();
    }
    // Each model once, by its style; each place once, by its colour; the
    // run before the last change as itself.
    let mut entries: Vec<LegendEntry> = Vec::new();
    let mut models: Vec<&'static str> = Vec::new();
    for c in &plot.curves {
        if let Some(k) = &c.key
            && !models.contains(&k.model)
        {
            models.push(k.model);
            entries.push(LegendEntry {
                swatch: Swatch::Model(k.model, c.style),
                width: measure(k.model, false),
            });
        }
    }
    for (i, c) in plot.curves.iter().enumerate() {
        match &c.key {
            Some(k) if k.main => entries.push(LegendEntry {
                swatch: Swatch::Place {
                    label: k.place.clone(),
                    main: i,
                },
                width: measure(&k.place, true),
            }),
            Some(_) => {}
            None => entries.push(LegendEntry {
                swatch: Swatch::Curve(i),
                width: measure(&c.label, false),
            }),
        }
    }
    entries
}

/// The entries of each legend row, filling rows of `width` points.
pub(super) fn legend_rows(entries: &[LegendEntry], width: f32) -> Vec<Vec<usize>> {
    let mut rows: Vec<Vec<usize>> = Vec::new();
    let mut used = f32::INFINITY;
    for (i, e) in entries.iter().enumerate() {
        if used + e.width > width {
            rows.push(Vec::new());
            used = 0.0;
        }
        if let Some(row) = rows.last_mut() {
            row.push(i);
        }
        used += e.width;
    }
    rows
}

/// The legend above the plot: each curve's swatch, label and value at its
/// last point, to the axis's precision.
pub(super) fn draw_legend(
    out: &mut Vec<Shape>,
    plot: &Plot,
    p: &PlotLayout,
    entries: &[LegendEntry],
    rows: &[Vec<usize>],
    top: f32,
    writer: &Writer,
) {
    let decimals = decimals_of(step_of(&nice_ticks(p.y_range.0, p.y_range.1, 5))) + 2;
    // A curve's last value, to the axis's precision.
    let value_of = |c: &PlotCurve| {
        c.points
            .last()
            .filter(|(_, v)| plot.legend_values && v.is_finite())
            .map_or(String::new(), |&(_, v)| {
                let unit = if p.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", p.unit)
                };
                format!("  {}{unit}", fixed(v * p.unit_per_m, decimals))
            })
    };
    for (r, row) in rows.iter().enumerate() {
        let y = top + 17.0 * r as f32 + 4.0;
        let mut x = p.rect.left();
        for &i in row {
            let entry = &entries[i];
            let swatch = [pos2(x, y), pos2(x + 26.0, y)];
            let text = match &entry.swatch {
                Swatch::Curve(k) => {
                    let c = &plot.curves[*k];
                    styled_line(out, &swatch, c.style, stroke_of(c.style, c.color));
                    format!("{}{}", c.label, value_of(c))
                }
                Swatch::Model(model, style) => {
                    styled_line(out, &swatch, *style, Stroke::new(1.8, INK));
                    (*model).to_string()
                }
                Swatch::Place { label, main } => {
                    let c = &plot.curves[*main];
                    styled_line(
                        out,
                        &swatch,
                        CurveStyle::Solid,
                        stroke_of(CurveStyle::Solid, c.color),
                    );
                    format!("{label}{}", value_of(c))
                }
            };
            writer.text(
                out,
                pos2(x + 32.0, y),
                Align2::LEFT_CENTER,
                &text,
                12.0,
                INK,
            );
            x += entry.width;
        }
    }
}
