//! The legend beside a chart: a strip on the right with a swatch and a label per series or band,
//! so it never hides data.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::theme;

/// Width of the legend strip, in pixels.
const WIDTH: u32 = 130;

/// How an entry's swatch looks: as its series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Swatch {
    /// A solid line (an estimate, a signal).
    Line,
    /// A dashed line (recorded ground truth), told apart from a solid one without colour.
    Dashed,
    /// A filled box (a shaded band, a bar).
    Band,
    /// A point marker of a trend, in its shape, so that trends tell apart without colour.
    Marker(MarkerShape),
}

/// The shape of a trend's point markers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkerShape {
    /// A filled disc.
    Circle,
    /// A hollow ring (a recorded truth beside its filled estimate).
    Ring,
    /// A filled triangle.
    Triangle,
    /// A filled square.
    Square,
}

/// Draws a marker of `shape` centred on `at`, `size` pixels from centre to edge.
pub fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    at: (i32, i32),
    shape: MarkerShape,
    size: i32,
    color: RGBAColor,
) -> DrawResult<(), DB> {
    let (x, y) = at;
    match shape {
        MarkerShape::Circle => area.draw(&Circle::new(at, size, color.filled())),
        MarkerShape::Ring => area.draw(&Circle::new(
            at,
            size,
            color.stroke_width(theme::LINE_WIDTH),
        )),
        MarkerShape::Triangle => area.draw(&Polygon::new(
            vec![
                (x, y - size - 1),
                (x - size - 1, y + size),
                (x + size + 1, y + size),
            ],
            color.filled(),
        )),
        MarkerShape::Square => area.draw(&Rectangle::new(
            [(x - size, y - size), (x + size, y + size)],
            color.filled(),
        )),
    }
}

/// One legend entry.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    /// What the entry names.
    pub label: String,
    /// Its colour.
    pub color: RGBAColor,
    /// How its swatch is drawn.
    pub swatch: Swatch,
}

impl LegendEntry {
    /// An entry with a swatch of `swatch` in `color`.
    pub fn new(label: impl Into<String>, color: impl Color, swatch: Swatch) -> LegendEntry {
        LegendEntry {
            label: label.into(),
            color: color.to_rgba(),
            swatch,
        }
    }
}

/// Splits `area` into the chart's part and, when there are `entries`, a legend strip on its
/// right listing them (label and colour, a filled box each) from the top; returns the chart's part.
pub fn with_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(&str, RGBColor)],
) -> DrawResult<DrawingArea<DB, Shift>, DB> {
    let entries: Vec<LegendEntry> = entries
        .iter()
        .map(|(label, color)| LegendEntry::new(*label, *color, Swatch::Band))
        .collect();
    with_entries(area, &entries)
}

/// [`with_legend`] with each entry's swatch drawn as its series is.
pub fn with_entries<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
) -> DrawResult<DrawingArea<DB, Shift>, DB> {
    if entries.is_empty() {
        return Ok(area.clone());
    }
    let (width, height) = area.dim_in_pixel();
    let (chart, legend) = area.split_horizontally(width.saturating_sub(WIDTH));
    let font = theme::text(12);
    // Entries share the strip's height when it is short (a panel of eight EMG channels).
    let step = (height.saturating_sub(16) / entries.len() as u32).clamp(11, 18) as i32;
    for (idx, entry) in entries.iter().enumerate() {
        let y = 16 + step * idx as i32;
        match entry.swatch {
            Swatch::Band => {
                legend.draw(&Rectangle::new(
                    [(4, y - 4), (18, y + 4)],
                    entry.color.filled(),
                ))?;
            }
            Swatch::Line => {
                legend.draw(&PathElement::new(
                    [(4, y), (22, y)],
                    entry.color.stroke_width(theme::LINE_WIDTH),
                ))?;
            }
            Swatch::Marker(shape) => {
                legend.draw(&PathElement::new(
                    [(4, y), (22, y)],
                    entry.color.stroke_width(1),
                ))?;
                draw_marker(&legend, (13, y), shape, 4, entry.color)?;
            }
            Swatch::Dashed => {
                for x in [4, 12, 20] {
                    legend.draw(&PathElement::new(
                        [(x, y), ((x + 4).min(22), y)],
                        entry.color.stroke_width(theme::LINE_WIDTH),
                    ))?;
                }
            }
        }
        legend.draw(&Text::new(
            entry.label.clone(),
            (28, y),
            font.clone().pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    Ok(chart)
}
