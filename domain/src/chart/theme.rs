//! Colours and strokes of every chart, in one place, so the app and the reports look the same.
//!
//! The hues are Okabe and Ito's palette (Wong, "Points of view: Color blindness", Nature Methods
//! 8, 441, 2011), told apart with every common colour-vision deficiency: green for helping and
//! vermillion for opposing, instead of the red and green a deuteranope cannot tell apart. Its
//! yellow is left out: as a line on white it has too little contrast. Nothing relies on colour
//! alone besides: truth is dashed, bands and series are named in the legends.

use plotters::chart::{ChartContext, MeshStyle};
use plotters::coord::Shift;
use plotters::coord::cartesian::Cartesian2d;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::drawing::DrawingAreaErrorKind;
use plotters::element::Text;
use plotters::prelude::{DrawingArea, DrawingBackend, IntoFont as _};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{RGBAColor, RGBColor, TextStyle};

use handscope_locale::Locale;

use crate::features::FeatureSet;
use crate::recording::Modality;

/// The chart's background, also the colour an empty canvas is cleared to.
pub const BACKGROUND: RGBColor = RGBColor(255, 255, 255);
/// Axis lines, tick labels and captions.
pub const AXIS: RGBColor = RGBColor(60, 64, 72);
/// Light grid lines behind the data.
pub const GRID: RGBColor = RGBColor(228, 231, 236);
/// Recorded ground truth (hand tracker, modality label): grey, as in the paper's figures.
pub const TRUTH: RGBColor = RGBColor(150, 150, 150);
/// The model's estimate: black, as in the paper's figures.
pub const ESTIMATE: RGBColor = RGBColor(20, 24, 32);
/// Stroke width of data lines, in pixels.
pub const LINE_WIDTH: u32 = 2;
/// Font family of all chart text; the browser and the SVG viewer resolve it.
pub const FONT: &str = "sans-serif";
/// The shading of a stretch where a device's connection was lost.
pub const GAP: RGBColor = RGBColor(253, 226, 200);
/// Marker lines.
pub const MARKER: RGBColor = RGBColor(120, 60, 160);
/// Okabe and Ito's vermillion: opposing, stiff, f_emg.
const VERMILLION: RGBColor = RGBColor(213, 94, 0);
/// Okabe and Ito's bluish green: helping, compliant, f_exo.
const BLUISH_GREEN: RGBColor = RGBColor(0, 158, 115);
/// Time spent stiff (opposing), neutral and compliant (helping) on the progress chart.
pub const STIFF: RGBColor = VERMILLION;
/// Neutral.
pub const NEUTRAL: RGBColor = RGBColor(120, 120, 120);
/// Compliant.
pub const COMPLIANT: RGBColor = BLUISH_GREEN;
/// The playhead and the mouse cursor.
pub const CURSOR: RGBColor = RGBColor(230, 120, 0);

/// The colours of EMG channels 1 to 8 (and of any multi-channel panel): Okabe and Ito's seven
/// hues but yellow, then a dark grey; the legend names each.
const CHANNELS: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(230, 159, 0),
    BLUISH_GREEN,
    VERMILLION,
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(110, 110, 110),
];

/// The colour of channel `channel_idx` of a panel.
pub fn channel_color(channel_idx: usize) -> RGBColor {
    CHANNELS[channel_idx % CHANNELS.len()]
}

/// The translucent shading of a modality segment: bluish green helping, grey passive,
/// vermillion opposing.
pub fn modality_fill(modality: Modality) -> RGBAColor {
    let (color, alpha) = match modality {
        Modality::Helping => (BLUISH_GREEN, 0.12),
        Modality::Passive => (NEUTRAL, 0.10),
        Modality::Opposing => (VERMILLION, 0.12),
    };
    RGBAColor(color.0, color.1, color.2, alpha)
}

/// The colour of a model using `set`, the paper's hues made safe for colour-blind readers: f_exo
/// green, f_emg vermillion, f black.
pub fn feature_set_color(set: FeatureSet) -> RGBColor {
    match set {
        FeatureSet::Exo => BLUISH_GREEN,
        FeatureSet::Emg => VERMILLION,
        FeatureSet::All => ESTIMATE,
    }
}

/// Labels and captions at `size` pixels, in the axis colour.
pub fn text(size: u32) -> TextStyle<'static> {
    (FONT, size).into_font().color(&AXIS)
}

/// How many columns a time series over `area` is decimated to: one per [`LINE_WIDTH`] pixels,
/// the width of a data line, so that the drawn line looks the same with far fewer vertices for
/// the browser to rasterise (a live 60 s window holds 3,000 EMG samples a channel).
pub fn line_columns<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>) -> usize {
    (area.dim_in_pixel().0 / LINE_WIDTH).max(1) as usize
}

/// `chart`'s mesh in the house style (light grid lines at the labels only, the axis colour, labels
/// and axis captions in [`text`] of `font_size`), for the caller to add its labels to and draw.
/// No minor grid: it was dense to read and, a line per stroke, much of what a live frame drew.
pub fn mesh<'a, 'b, DB, X, Y, XT, YT>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    font_size: u32,
) -> MeshStyle<'a, 'b, X, Y, DB>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = XT> + ValueFormatter<XT>,
    Y: Ranged<ValueType = YT> + ValueFormatter<YT>,
{
    let mut mesh = chart.configure_mesh();
    mesh.max_light_lines(0)
        .bold_line_style(GRID)
        .axis_style(AXIS)
        .label_style(text(font_size))
        .axis_desc_style(text(font_size));
    mesh
}

/// Height of a panel's title strip, in pixels.
const TITLE_HEIGHT: u32 = 18;

/// Writes `title` across the top of `area`, from `left_px` (where the panel's plot begins), and
/// returns the area below it. A title read across, not up the y axis: a panel a few lines high
/// has no room for a rotated one, which then runs into its neighbours' titles and ticks.
pub fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    left_px: i32,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (strip, below) = area.split_vertically(TITLE_HEIGHT);
    strip.draw(&Text::new(
        title.to_owned(),
        (left_px, TITLE_HEIGHT as i32 / 2 + 1),
        text(12).pos(Pos::new(HPos::Left, VPos::Center)),
    ))?;
    Ok(below)
}

/// A tick label without a decimal mark where the tick is a whole number (`20`, not `20.0`), with
/// the fewest decimals that show it otherwise (`0.5`, `0.25`), written the locale's way (`0,5`).
pub fn tick_label(locale: Locale, value: f64) -> String {
    let value = if value.abs() < 1e-9 { 0.0 } else { value };
    let decimals = (0..=6)
        .find(|&decimals| {
            format!("{value:.decimals$}")
                .parse::<f64>()
                .is_ok_and(|back| (back - value).abs() < 1e-9)
        })
        .unwrap_or(6);
    locale.number(value, decimals)
}

#[cfg(test)]
mod tests {
    use handscope_locale::Locale;

    #[test]
    fn whole_ticks_read_as_whole_numbers() {
        let labels = |locale| -> Vec<String> {
            [20.0, 0.5, -1.0, 0.25, 1e-12, 2.5e-4]
                .into_iter()
                .map(|value| super::tick_label(locale, value))
                .collect()
        };
        assert_eq!(
            labels(Locale::En),
            ["20", "0.5", "-1", "0.25", "0", "0.00025"]
        );
        assert_eq!(labels(Locale::Fr)[1], "0,5");
    }
}
