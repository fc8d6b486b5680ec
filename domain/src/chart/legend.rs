//! The legend beside a chart: a strip on the right with a swatch and a label per series, so it
//! never hides data.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::theme;

/// Width of the legend strip, in pixels.
const WIDTH: u32 = 110;

/// Splits `area` into the chart's part and, when there are `entries`, a legend strip on its
/// right listing them (label and colour) from the top; returns the chart's part.
pub fn with_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(&str, RGBColor)],
) -> DrawResult<DrawingArea<DB, Shift>, DB> {
    if entries.is_empty() {
        return Ok(area.clone());
    }
    let width = area.dim_in_pixel().0;
    let (chart, legend) = area.split_horizontally(width.saturating_sub(WIDTH));
    let font = theme::text(12);
    for (idx, (label, color)) in entries.iter().enumerate() {
        let y = 16 + 18 * idx as i32;
        legend.draw(&Rectangle::new([(4, y - 4), (18, y + 4)], color.filled()))?;
        legend.draw(&Text::new(
            (*label).to_owned(),
            (24, y),
            font.clone().pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    Ok(chart)
}
