//! A plotters backend for figures in a report: plotters' bitmap backend
//! draws its lines without anti-aliasing and places each glyph without its
//! side bearing ("En velope", "m /s"). This one wraps it and draws strokes
//! by their coverage of each pixel (so a slanted line is smooth and an
//! axis-aligned one at whole pixels stays crisp), and text laid out by
//! ab_glyph with advances, bearings and kerning. Everything else (fills,
//! circles, the pixels themselves) is the bitmap backend's.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};
use plotters::backend::{BitMapBackend, DrawingBackend};
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontTransform,
};

/// A bitmap, anti-aliased strokes, text with its real spacing.
pub struct Smooth<'a> {
    inner: BitMapBackend<'a>,
    /// egui's Ubuntu Light, shipped inside the program (a valid TTF: the
    /// parse cannot fail; were it to, the figures would have no text).
    font: Option<FontRef<'static>>,
}

impl<'a> Smooth<'a> {
    /// Draws into `pixels` (RGB, `size` pixels).
    pub fn with_buffer(pixels: &'a mut [u8], size: (u32, u32)) -> Smooth<'a> {
        Smooth {
            inner: BitMapBackend::with_buffer(pixels, size),
            font: FontRef::try_from_slice(epaint_default_fonts::UBUNTU_LIGHT).ok(),
        }
    }

    /// A stroke of `width` pixels from `a` to `b`, round at its ends: each
    /// pixel near it blended by how much of it the stroke covers.
    fn stroke(
        &mut self,
        a: (f64, f64),
        b: (f64, f64),
        width: f64,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<<Self as DrawingBackend>::ErrorType>> {
        let half = 0.5 * width.max(1.0);
        let (w, h) = self.inner.get_size();
        let reach = half + 1.0;
        let x0 = (a.0.min(b.0) - reach).floor().max(0.0) as i32;
        let x1 = (a.0.max(b.0) + reach).ceil().min(f64::from(w) - 1.0) as i32;
        let y0 = (a.1.min(b.1) - reach).floor().max(0.0) as i32;
        let y1 = (a.1.max(b.1) + reach).ceil().min(f64::from(h) - 1.0) as i32;
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let length_sq = dx * dx + dy * dy;
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (px, py) = (f64::from(x), f64::from(y));
                let t = if length_sq > 0.0 {
                    (((px - a.0) * dx + (py - a.1) * dy) / length_sq).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let (cx, cy) = (a.0 + t * dx, a.1 + t * dy);
                let distance = ((px - cx).powi(2) + (py - cy).powi(2)).sqrt();
                let coverage = (half + 0.5 - distance).clamp(0.0, 1.0);
                if coverage > 0.0 {
                    self.inner.draw_pixel((x, y), color.mix(coverage))?;
                }
            }
        }
        Ok(())
    }

    /// The pen positions of `text`'s glyphs at `size`, and its advance.
    fn layout(&self, text: &str, size: f32) -> (Vec<(ab_glyph::GlyphId, f32)>, f32) {
        let Some(font) = &self.font else {
            return (Vec::new(), 0.0);
        };
        let scaled = font.as_scaled(PxScale::from(size));
        let mut pen = 0.0;
        let mut previous = None;
        let mut glyphs = Vec::with_capacity(text.len());
        for c in text.chars() {
            let id = scaled.glyph_id(c);
            if let Some(p) = previous {
                pen += scaled.kern(p, id);
            }
            glyphs.push((id, pen));
            pen += scaled.h_advance(id);
            previous = Some(id);
        }
        (glyphs, pen)
    }
}

impl DrawingBackend for Smooth<'_> {
    type ErrorType = <BitMapBackend<'static> as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        self.stroke(
            (f64::from(from.0), f64::from(from.1)),
            (f64::from(to.0), f64::from(to.1)),
            f64::from(style.stroke_width()),
            color,
        )
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let mut previous: Option<BackendCoord> = None;
        for point in path {
            if let Some(from) = previous {
                self.draw_line(from, point, style)?;
            }
            previous = Some(point);
        }
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.fill_polygon(vert, style)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        (iw, ih): (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.blit_bitmap(pos, (iw, ih), src)
    }

    fn estimate_text_size<TStyle: BackendTextStyle>(
        &self,
        text: &str,
        style: &TStyle,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let size = style.size() as f32;
        let (_, advance) = self.layout(text, size);
        Ok((advance.ceil() as u32, size.ceil() as u32))
    }

    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let Some(font) = self.font.clone() else {
            return Ok(());
        };
        let size = style.size() as f32;
        let (glyphs, advance) = self.layout(text, size);
        let scaled = font.as_scaled(PxScale::from(size));
        // The box is the advance by the font's height, its top at the
        // ascent above the baseline; the anchor places it at `pos`.
        let height = scaled.ascent() - scaled.descent();
        let dx = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Right => -advance,
            HPos::Center => -0.5 * advance,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0.0,
            VPos::Center => -0.5 * height,
            VPos::Bottom => -height,
        };
        let transform = style.transform();
        let (w, h) = self.inner.get_size();
        for (id, pen) in glyphs {
            let glyph = id.with_scale_and_position(
                PxScale::from(size),
                point(pen + dx, scaled.ascent() + dy),
            );
            let Some(outline) = font.outline_glyph(glyph) else {
                continue;
            };
            let bounds = outline.px_bounds();
            let mut covered = Vec::new();
            outline.draw(|x, y, c| covered.push((x, y, c)));
            for (x, y, c) in covered {
                let (gx, gy) = (
                    bounds.min.x as i32 + x as i32,
                    bounds.min.y as i32 + y as i32,
                );
                let (tx, ty) = match transform {
                    FontTransform::None => (gx, gy),
                    _ => transform.transform(gx, gy),
                };
                let (px, py) = (pos.0 + tx, pos.1 + ty);
                if px >= 0 && py >= 0 && (px as u32) < w && (py as u32) < h && c > 0.0 {
                    self.inner.draw_pixel((px, py), color.mix(f64::from(c)))?;
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use plotters::prelude::*;

    use super::Smooth;

    const SIZE: (u32, u32) = (120, 60);

    fn drawn(draw: impl FnOnce(&DrawingArea<Smooth<'_>, plotters::coord::Shift>)) -> Vec<u8> {
        let mut pixels = vec![255u8; (SIZE.0 * SIZE.1 * 3) as usize];
        {
            let root = Smooth::with_buffer(&mut pixels, SIZE).into_drawing_area();
            draw(&root);
            root.present().expect("presents");
        }
        pixels
    }

    /// A slanted black line, thin or thick, has grey pixels along its edges
    /// (coverage); a horizontal one at whole pixels has none (crisp).
    #[test]
    fn slanted_strokes_are_anti_aliased_and_straight_ones_crisp() {
        let grey = |p: &[u8]| p.iter().filter(|&&v| v > 20 && v < 235).count();
        for width in [1, 2, 3] {
            let style = ShapeStyle::from(BLACK).stroke_width(width);
            let slanted = drawn(|a| {
                a.draw(&PathElement::new(vec![(5, 5), (110, 40)], style))
                    .expect("draws");
            });
            assert!(
                grey(&slanted) > 100,
                "width {width}: {} grey values",
                grey(&slanted)
            );
        }
        let straight = drawn(|a| {
            a.draw(&PathElement::new(
                vec![(5, 30), (110, 30)],
                BLACK.stroke_width(1),
            ))
            .expect("draws");
        });
        assert_eq!(grey(&straight), 0);
        assert!(straight.contains(&0), "the line is drawn");
    }

    /// A thick curve (a sine of 400 vertices at whole pixels, 3 px wide, as
    /// a plot's line series arrives) is a smooth band: its ink per column
    /// varies from column to column by 6 % of the ink on this backend,
    /// by 9 % on plotters' bitmap one (its joints are notched polygons);
    /// held below 7.5 %.
    #[test]
    fn a_thick_curve_is_a_smooth_band() {
        let (w, h) = (400u32, 200u32);
        let points: Vec<(i32, i32)> = (0..400)
            .map(|i| {
                (
                    i,
                    (100.0 + 60.0 * (f64::from(i) / 60.0).sin()).round() as i32,
                )
            })
            .collect();
        let mut pixels = vec![255u8; (w * h * 3) as usize];
        {
            let root = Smooth::with_buffer(&mut pixels, (w, h)).into_drawing_area();
            root.draw(&PathElement::new(
                points,
                ShapeStyle::from(BLACK).stroke_width(3),
            ))
            .expect("draws");
            root.present().expect("presents");
        }
        let ink: Vec<f64> = (20..w - 20)
            .map(|x| {
                (0..h)
                    .map(|y| 255.0 - f64::from(pixels[((y * w + x) * 3) as usize]))
                    .sum()
            })
            .collect();
        let total: f64 = ink.iter().sum();
        let variation: f64 = ink.windows(2).map(|p| (p[1] - p[0]).abs()).sum();
        assert!(variation / total < 0.075, "{}", variation / total);
    }

    /// Glyphs keep their side bearings: in "nv" at 30 px the ink of the n
    /// and of the v are at most 3 px apart (plotters' own layout left a gap
    /// of a letter's bearing and more: "En velope").
    #[test]
    fn text_keeps_its_letter_spacing() {
        let pixels = drawn(|a| {
            a.draw_text(
                "nv",
                &("sans-serif", 30).into_font().color(&BLACK),
                (10, 10),
            )
            .expect("draws");
        });
        let inked: Vec<bool> = (0..SIZE.0)
            .map(|x| {
                (0..SIZE.1).any(|y| {
                    let i = ((y * SIZE.0 + x) * 3) as usize;
                    pixels[i] < 128
                })
            })
            .collect();
        let first = inked.iter().position(|&i| i).expect("ink");
        let last = inked.iter().rposition(|&i| i).expect("ink");
        // The widest run of blank columns between the first and last ink.
        let mut widest = 0;
        let mut run = 0;
        for &i in &inked[first..=last] {
            run = if i { 0 } else { run + 1 };
            widest = widest.max(run);
        }
        assert!(widest <= 3, "a gap of {widest} px between n and v");
    }
}
