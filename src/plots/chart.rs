//! Study plots as PNG, on the CPU (plotters' bitmap backend, egui's Ubuntu
//! font through ab_glyph, our png encoder): line charts, one curve per
//! series, and heat maps with a colour bar. No GPU and no system fonts, so a
//! sweep plots on any machine.

use std::ops::Range;
use std::path::Path;
use std::sync::Once;

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;

use super::smooth::Smooth;

/// Pixels of every plot.
pub const SIZE: (u32, u32) = (1200, 760);

#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error("cannot draw {path}: {message}")]
    Draw { path: String, message: String },
    #[error("cannot write {path}")]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
}

/// One curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    /// sRGB.
    pub color: [u8; 3],
    /// (x, y); a NaN y breaks the curve.
    pub points: Vec<(f64, f64)>,
    pub dashed: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// A logarithmic x axis (a time step over decades).
    pub log_x: bool,
    /// A deflection, positive along gravity: drawn downward, as the beam
    /// droops and as the window draws it (the axis label says "+ down").
    pub y_down: bool,
    /// A small line along the foot: what made the plot (the beam, the
    /// program, the scenario's digest, the command).
    pub footer: String,
}

/// Values on a grid: `values[row * xs.len() + column]`, row along `ys`.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub value_label: String,
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    pub values: Vec<f64>,
    /// As [`LineChart::footer`].
    pub footer: String,
}

const FONT: &str = "sans-serif";
const INK: RGBColor = RGBColor(40, 44, 52);
const GRID: RGBColor = RGBColor(226, 230, 236);

/// Registers egui's Ubuntu Light as plotters' sans-serif font, once.
fn fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TTF, shipped with egui: this cannot fail.
        let _ = plotters::style::register_font(
            FONT,
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

fn draw_error(path: &Path, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// Pixels along the foot for each line of the footer.
const FOOTER_HEIGHT: u32 = 22;

/// The footer in lines that fit `width` pixels (about 7 per character of
/// the 14 px font), broken at its " · " separators.
fn footer_lines(footer: &str, width: u32) -> Vec<String> {
    let fits = (width.saturating_sub(24) / 7) as usize;
    let mut lines: Vec<String> = Vec::new();
    for part in footer.split(" · ") {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 3 + part.chars().count() <= fits => {
                line.push_str(" · ");
                line.push_str(part);
            }
            _ => lines.push(part.to_string()),
        }
    }
    lines.retain(|l| !l.is_empty());
    lines
}

/// Draws into an RGB buffer, the footer along its foot, and writes it as PNG.
fn render(
    path: &Path,
    (w, h): (u32, u32),
    footer: &str,
    draw: impl FnOnce(DrawingArea<Smooth<'_>, plotters::coord::Shift>) -> Result<(), String>,
) -> Result<(), PlotError> {
    fonts();
    let mut pixels = vec![255u8; (w * h * 3) as usize];
    {
        let root = Smooth::with_buffer(&mut pixels, (w, h)).into_drawing_area();
        let lines = footer_lines(footer, w);
        let (main, foot) = root.split_vertically(h - FOOTER_HEIGHT * lines.len().max(1) as u32);
        draw(main).map_err(|e| draw_error(path, e))?;
        let style = (FONT, 14).into_font().color(&RGBColor(120, 126, 136));
        for (i, line) in lines.iter().enumerate() {
            foot.draw_text(line, &style, (12, 4 + 20 * i as i32))
                .map_err(|e| draw_error(path, e))?;
        }
        root.present().map_err(|e| draw_error(path, e))?;
    }
    let write = |source| PlotError::Write {
        path: path.display().to_string(),
        source,
    };
    crate::files::write_atomically(path, |file| {
        let mut encoder = png::Encoder::new(file, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(std::io::Error::other)?;
        writer
            .write_image_data(&pixels)
            .map_err(std::io::Error::other)?;
        writer.finish().map_err(std::io::Error::other)
    })
    .map_err(write)
}

/// The finite range of some values, padded by 6 %, never empty.
fn padded_range(values: impl Iterator<Item = f64>) -> Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.06 * span
    } else {
        0.1 * lo.abs().max(1e-12)
    };
    (lo - pad)..(hi + pad)
}

/// A tick label with up to 4 significant digits, exponent form when small or large.
fn tick(v: f64) -> String {
    // A tick at zero computed as 1e-17 is zero.
    if v.abs() < 1e-12 {
        "0".into()
    } else if v.abs() >= 1e5 || v.abs() < 1e-2 {
        format!("{v:.2e}")
    } else {
        let text = format!("{v:.4}");
        let text = text.trim_end_matches('0').trim_end_matches('.');
        text.to_string()
    }
}

type Area<'a> = DrawingArea<Smooth<'a>, plotters::coord::Shift>;

/// Pixels above a chart for its title.
const TITLE_HEIGHT: u32 = 52;

/// Draws `title` centred along the top of `area`, with `_X` set as a
/// subscript X (λ_I, y_g: the font has no subscript letters), and returns
/// the area below it.
fn titled<'a>(area: Area<'a>, title: &str) -> Result<Area<'a>, String> {
    let (top, rest) = area.split_vertically(TITLE_HEIGHT);
    let normal = (FONT, 30).into_font().color(&INK);
    let small = (FONT, 20).into_font().color(&INK);
    // Runs of (text, subscript?): "_" and the letters or digits after it.
    let mut runs: Vec<(String, bool)> = Vec::new();
    let mut chars = title.chars().peekable();
    let mut current = String::new();
    while let Some(c) = chars.next() {
        if c == '_' && chars.peek().is_some_and(|n| n.is_alphanumeric()) {
            runs.push((std::mem::take(&mut current), false));
            let mut sub = String::new();
            while let Some(&n) = chars.peek() {
                if !n.is_alphanumeric() {
                    break;
                }
                sub.push(n);
                chars.next();
            }
            runs.push((sub, true));
        } else {
            current.push(c);
        }
    }
    runs.push((current, false));
    let width = |text: &str, sub: bool| {
        top.estimate_text_size(text, if sub { &small } else { &normal })
            .map_or(0, |(w, _)| w as i32)
    };
    let total: i32 = runs.iter().map(|(t, sub)| width(t, *sub)).sum();
    let mut x = (top.dim_in_pixel().0 as i32 - total).max(0) / 2;
    for (text, sub) in &runs {
        if text.is_empty() {
            continue;
        }
        let (style, y) = if *sub { (&small, 26) } else { (&normal, 12) };
        top.draw_text(text, style, (x, y))
            .map_err(|e| e.to_string())?;
        x += width(text, *sub);
    }
    Ok(rest)
}

/// An axis label without the subscript notation it cannot set sideways:
/// "λ_I (%)" reads "λ (%)" there, the title giving the symbol in full.
fn plain(label: &str) -> String {
    label
        .replace(" λ_I", "")
        .replace("λ_I ", "")
        .replace("λ_I", "λ")
}

/// Tick labels for an axis over `range`: one number of decimals for all of
/// them (13.70 beside 13.72, not 13.7), from the axis's span (about ten
/// ticks); an exponent where the values are very small or very large.
fn ticks_over(range: &Range<f64>) -> impl Fn(&f64) -> String + use<> {
    let span = (range.end - range.start).abs();
    let largest = range.start.abs().max(range.end.abs());
    let decimals = if span > 0.0 {
        (-(span / 10.0).log10()).ceil().clamp(0.0, 6.0) as usize
    } else {
        2
    };
    move |v: &f64| {
        if v.abs() < 1e-12 * largest.max(1e-300) {
            "0".into()
        } else if !(1e-2..1e5).contains(&largest) {
            format!("{v:.2e}")
        } else {
            format!("{v:.decimals$}")
        }
    }
}

pub fn write_line_chart(path: &Path, chart: &LineChart) -> Result<(), PlotError> {
    let xs = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0));
    let x = padded_range(xs.clone());
    let y = padded_range(
        chart
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1)),
    );
    render(path, SIZE, &chart.footer, |root| {
        if chart.log_x {
            let lo = xs
                .clone()
                .filter(|v| *v > 0.0)
                .fold(f64::INFINITY, f64::min);
            let hi = xs.fold(0.0_f64, f64::max);
            // A tick at every value computed: a decade or two has too few
            // round numbers for the default ticks.
            let mut keys: Vec<f64> = chart
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0))
                .filter(|v| *v > 0.0)
                .collect();
            keys.sort_by(f64::total_cmp);
            keys.dedup();
            let x = (lo / 1.2..hi * 1.2).log_scale().with_key_points(keys);
            line_chart_on(root, chart, x, y)
        } else {
            line_chart_on(root, chart, x, y)
        }
    })
}

/// Several line charts stacked one above the other in one PNG (linear x
/// axes), each with its own y axis: fields along the beam, say.
pub fn write_stacked_charts(
    path: &Path,
    charts: &[LineChart],
    footer: &str,
) -> Result<(), PlotError> {
    let size = (SIZE.0, 340 * charts.len().max(1) as u32 + 30);
    render(path, size, footer, |root| {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let areas = root.split_evenly((charts.len().max(1), 1));
        for (chart, area) in charts.iter().zip(areas) {
            let x = padded_range(
                chart
                    .series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p.0)),
            );
            let y = padded_range(
                chart
                    .series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p.1)),
            );
            line_chart_on(area, chart, x, y)?;
        }
        Ok(())
    })
}

fn line_chart_on<X>(
    root: DrawingArea<Smooth<'_>, plotters::coord::Shift>,
    chart: &LineChart,
    x: X,
    y: Range<f64>,
) -> Result<(), String>
where
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
{
    // Positive down: the values drawn negated, their ticks labelled back.
    let flipped;
    let (chart, y) = if chart.y_down {
        flipped = LineChart {
            series: chart
                .series
                .iter()
                .map(|s| Series {
                    points: s.points.iter().map(|&(x, y)| (x, -y)).collect(),
                    ..s.clone()
                })
                .collect(),
            ..chart.clone()
        };
        (&flipped, -y.end..-y.start)
    } else {
        (chart, y)
    };
    let sign = if chart.y_down { -1.0 } else { 1.0 };
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    // Many curves (a family over a second parameter): the legend beside
    // the plot, every curve in it, the axis not stretched to make room.
    let beside = chart.series.len() > SIDE_LEGEND_FROM;
    let (root, side) = if beside {
        let width = root.dim_in_pixel().0;
        let (plot, side) = root.split_horizontally(width.saturating_sub(SIDE_LEGEND_WIDTH));
        (plot, Some(side))
    } else {
        (root, None)
    };
    // The plotting area's height (less the title, margins and x labels),
    // by which a legend's rows take their share.
    let plot_height_px = root
        .dim_in_pixel()
        .1
        .saturating_sub(TITLE_HEIGHT + 2 * 24 + 64);
    let y = if beside {
        y
    } else {
        with_room_for_legend(chart, y, plot_height_px)
    };
    let y_range = y.clone();
    let x_ticks = ticks_over(&padded_range(
        chart
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0)),
    ));
    let y_ticks = ticks_over(&y);
    let root = titled(root, &chart.title)?;
    let mut c = ChartBuilder::on(&root)
        .margin(24)
        .x_label_area_size(64)
        .y_label_area_size(110)
        .build_cartesian_2d(x, y)
        .map_err(|e| e.to_string())?;
    c.configure_mesh()
        .light_line_style(TRANSPARENT)
        .bold_line_style(GRID)
        .axis_style(INK)
        .x_desc(plain(&chart.x_label))
        .y_desc(plain(&chart.y_label))
        .label_style((FONT, 18).into_font().color(&INK))
        .axis_desc_style((FONT, 21).into_font().color(&INK))
        .x_label_formatter(&|v| {
            if chart.log_x { tick(*v) } else { x_ticks(v) }
        })
        .y_label_formatter(&|v| y_ticks(&(sign * v)))
        .draw()
        .map_err(|e| e.to_string())?;
    for s in &chart.series {
        let color = RGBColor(s.color[0], s.color[1], s.color[2]);
        let style = ShapeStyle::from(color).stroke_width(if s.dashed { 2 } else { 3 });
        // Runs of finite points: a NaN (an undefined result) breaks the line.
        let runs: Vec<Vec<(f64, f64)>> = s
            .points
            .split(|p| !p.1.is_finite())
            .filter(|r| !r.is_empty())
            .map(<[_]>::to_vec)
            .collect();
        for (k, run) in runs.iter().enumerate() {
            if run.len() == 1 {
                // A lone point (its neighbours undefined): a dot.
                c.draw_series(std::iter::once(Circle::new(run[0], 4, style.filled())))
                    .map_err(|e| e.to_string())?;
            }
            // Few points (a convergence study, a short sweep): each marked.
            if s.points.len() <= 40 {
                c.draw_series(run.iter().map(|&p| Circle::new(p, 4, style.filled())))
                    .map_err(|e| e.to_string())?;
            }
            let drawn = if s.dashed {
                c.draw_series(DashedLineSeries::new(run.clone(), 10, 6, style))
            } else {
                c.draw_series(LineSeries::new(run.clone(), style))
            }
            .map_err(|e| e.to_string())?;
            if k == 0 {
                // The sample drawn as the curve is: two dashes, or a line.
                let gap = if s.dashed { 8 } else { 0 };
                drawn.label(&s.label).legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (10, 0)], style)
                        + PathElement::new(vec![(10 + gap, 0), (28, 0)], style)
                });
            }
        }
    }
    if let Some(side) = side {
        side_legend(&side, &chart.series)?;
    } else if chart.series.len() > 1 {
        c.configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(GRID)
            .label_font((FONT, 18).into_font().color(&INK))
            .position(legend_corner(chart, chart.series.len(), &y_range, plot_height_px).0)
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}

/// More curves than this: the legend beside the plot.
const SIDE_LEGEND_FROM: usize = 6;
/// The width (pixels) of a legend beside the plot.
const SIDE_LEGEND_WIDTH: u32 = 250;

/// Every series' sample and label, a row each, down the strip beside the
/// plot (below the title's height, so that the first row faces the plot's
/// top).
fn side_legend(area: &Area<'_>, series: &[Series]) -> Result<(), String> {
    let font = (FONT, 18).into_font().color(&INK);
    for (i, s) in series.iter().enumerate() {
        let y = TITLE_HEIGHT as i32 + 30 + 28 * i as i32;
        let color = RGBColor(s.color[0], s.color[1], s.color[2]);
        let style = ShapeStyle::from(color).stroke_width(3);
        let gap = if s.dashed { 8 } else { 0 };
        area.draw(&PathElement::new(vec![(8, y), (18, y)], style))
            .and_then(|()| area.draw(&PathElement::new(vec![(18 + gap, y), (36, y)], style)))
            .and_then(|()| area.draw_text(&s.label, &font, (44, y - 10)))
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// The corner of the plot the curves leave emptiest, for the legend (about
/// 30 % of the width, and its rows' share of the height), and how many
/// points lie under it there.
fn legend_corner(
    chart: &LineChart,
    entries: usize,
    y: &Range<f64>,
    plot_height_px: u32,
) -> (SeriesLabelPosition, usize) {
    let points: Vec<(f64, f64)> = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let x = padded_range(points.iter().map(|p| p.0));
    let (w, h) = (0.3, legend_share(entries, plot_height_px));
    let share = |p: &(f64, f64)| {
        (
            (p.0 - x.start) / (x.end - x.start),
            (p.1 - y.start) / (y.end - y.start),
        )
    };
    let corners = [
        (SeriesLabelPosition::UpperLeft, (0.0, w), (1.0 - h, 1.0)),
        (
            SeriesLabelPosition::UpperRight,
            (1.0 - w, 1.0),
            (1.0 - h, 1.0),
        ),
        (SeriesLabelPosition::LowerRight, (1.0 - w, 1.0), (0.0, h)),
        (SeriesLabelPosition::LowerLeft, (0.0, w), (0.0, h)),
    ];
    let mut best = (SeriesLabelPosition::UpperRight, usize::MAX);
    for (corner, (x0, x1), (y0, y1)) in corners {
        let inside = points
            .iter()
            .map(share)
            .filter(|&(u, v)| u >= x0 && u <= x1 && v >= y0 && v <= y1)
            .count();
        if inside < best.1 {
            best = (corner, inside);
        }
    }
    best
}

/// The share of the plot's height a legend of `entries` rows takes.
fn legend_share(entries: usize, plot_height_px: u32) -> f64 {
    // A row of the 18 px legend font is about 26 px, with 12 px of frame.
    ((26.0 * entries as f64 + 12.0) / f64::from(plot_height_px.max(1))).min(0.9)
}

/// The y range with room at the top for the legend where every corner of
/// `y` has data in it: the legend then covers no curve.
fn with_room_for_legend(chart: &LineChart, y: Range<f64>, plot_height_px: u32) -> Range<f64> {
    let entries = chart.series.len();
    if entries < 2 || legend_corner(chart, entries, &y, plot_height_px).1 == 0 {
        return y;
    }
    let h = legend_share(entries, plot_height_px);
    let span = y.end - y.start;
    y.start..y.end + span * h / (1.0 - h)
}

pub fn write_heat_map(path: &Path, map: &HeatMap) -> Result<(), PlotError> {
    let (lo, hi) = map
        .values
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    let (lo, hi) = if lo.is_finite() {
        (lo, if hi > lo { hi } else { lo + 1.0 })
    } else {
        (0.0, 1.0)
    };
    // Cells of one size by index, ticked at the values computed (at most
    // about ten of them): a grid of 5, 10, 20 and 50 kg is four rows, not
    // bands with edges at 15, 35 and 75 kg.
    let label_at = |values: &[f64], v: f64| -> String {
        let i = v.round();
        if (v - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < values.len() {
            tick(values[i as usize])
        } else {
            String::new()
        }
    };
    let (nx, ny) = (map.xs.len().max(1), map.ys.len().max(1));
    let (x_cells, y_cells) = (-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5);
    render(path, SIZE, &map.footer, |root| {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (main, bar) = root.split_horizontally(SIZE.0 - 180);
        let main = titled(main, &map.title)?;
        let mut c = ChartBuilder::on(&main)
            .margin(24)
            .x_label_area_size(64)
            .y_label_area_size(110)
            .build_cartesian_2d(x_cells, y_cells)
            .map_err(|e| e.to_string())?;
        c.configure_mesh()
            .disable_mesh()
            .axis_style(INK)
            .x_desc(plain(&map.x_label))
            .y_desc(plain(&map.y_label))
            .label_style((FONT, 18).into_font().color(&INK))
            .axis_desc_style((FONT, 21).into_font().color(&INK))
            // Whole indices only (plotters picks round steps of them).
            .x_labels(nx.min(10))
            .y_labels(ny.min(10))
            .x_label_formatter(&|v| label_at(&map.xs, *v))
            .y_label_formatter(&|v| label_at(&map.ys, *v))
            .draw()
            .map_err(|e| e.to_string())?;
        c.draw_series(map.values.iter().enumerate().map(|(k, &v)| {
            let (row, col) = (k / nx, k % nx);
            let color = if v.is_finite() {
                let [r, g, b] = crate::palette::viridis((v - lo) / (hi - lo));
                RGBColor(r, g, b)
            } else {
                RGBColor(200, 200, 200)
            };
            let (x, y) = (col as f64, row as f64);
            Rectangle::new([(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)], color.filled())
        }))
        .map_err(|e| e.to_string())?;

        // The colour bar, its scale and what it shows.
        let mut b = ChartBuilder::on(&bar)
            .margin_top(80)
            .margin_bottom(88)
            .margin_right(40)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..1.0, lo..hi)
            .map_err(|e| e.to_string())?;
        b.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .axis_style(INK)
            .label_style((FONT, 16).into_font().color(&INK))
            .y_label_formatter(&|v| tick(*v))
            .draw()
            .map_err(|e| e.to_string())?;
        let steps = 120;
        b.draw_series((0..steps).map(|k| {
            let (a, z) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
            let [r, g, bl] = crate::palette::viridis(a);
            Rectangle::new(
                [(0.0, lo + a * (hi - lo)), (1.0, lo + z * (hi - lo))],
                RGBColor(r, g, bl).filled(),
            )
        }))
        .map_err(|e| e.to_string())?;
        // What the colours mean, along the bar.
        let style = (FONT, 18)
            .into_font()
            .transform(FontTransform::Rotate270)
            .color(&INK);
        bar.draw_text(
            &plain(&map.value_label),
            &style,
            (150, (SIZE.1 / 2 + 160) as i32),
        )
        .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())
    })
}

#[cfg(test)]
mod tests {
    use super::{HeatMap, write_heat_map};

    fn read_png(path: &std::path::Path) -> (u32, u32, Vec<u8>) {
        let decoder = png::Decoder::new(std::io::BufReader::new(
            std::fs::File::open(path).expect("written"),
        ));
        let mut reader = decoder.read_info().expect("a PNG");
        let mut pixels = vec![0; reader.output_buffer_size().expect("a size")];
        let info = reader.next_frame(&mut pixels).expect("a frame");
        (info.width, info.height, pixels)
    }

    /// A grid of four uneven masses (5, 10, 20, 50 kg) is drawn as four
    /// rows of one height, not as bands with edges halfway between the
    /// values (which made the 50 kg row six times the 5 kg one).
    #[test]
    fn a_heat_maps_values_are_cells_of_one_size() {
        let path = std::env::temp_dir().join(format!("stepbeam-map-{}.png", std::process::id()));
        let (xs, ys) = (vec![100.0, 200.0, 300.0], vec![5.0, 10.0, 20.0, 50.0]);
        write_heat_map(
            &path,
            &HeatMap {
                title: "map".into(),
                x_label: "speed (m/s)".into(),
                y_label: "mass (kg)".into(),
                value_label: "value".into(),
                // Each row its own value, so that a row is one colour.
                values: (0..12).map(|k| (k / 3) as f64).collect(),
                xs,
                ys,
                footer: String::new(),
            },
        )
        .expect("drawn");
        let (w, h, pixels) = read_png(&path);
        // Down a column through the middle of the map, where the colour
        // changes: the rows' edges.
        let x = w / 3;
        let colour = |y: u32| {
            let i = ((y * w + x) * 3) as usize;
            [pixels[i], pixels[i + 1], pixels[i + 2]]
        };
        let changes: Vec<u32> = (1..h).filter(|&y| colour(y) != colour(y - 1)).collect();
        // The map's top and bottom edges and the three between the rows.
        assert!(changes.len() >= 5, "{changes:?}");
        let rows: Vec<u32> = changes
            .windows(2)
            .map(|p| p[1] - p[0])
            .filter(|&d| d > 20)
            .collect();
        assert_eq!(rows.len(), 4, "{changes:?}");
        let (lo, hi) = (
            rows.iter().min().expect("rows"),
            rows.iter().max().expect("rows"),
        );
        assert!(hi - lo <= 2, "rows {rows:?} px");
        let _ = std::fs::remove_file(path);
    }
}
