//! The review chart: a model's estimates against the recorded ground truth, above the inputs it
//! saw (EMG envelopes, motor position and current), on one shared time axis, with modality
//! segments shaded, markers drawn and an optional cursor line. Each panel has a legend beside it
//! naming its series (and the segments' bands); ground truth is dashed, so that it tells from the
//! estimate without colour; angles are in the view's unit (degrees unless chosen otherwise).
//!
//! Every series is decimated to at most four points per pixel column ([`decimate_min_max`]), so a
//! one-hour recording draws as fast as a minute. [`draw_review`] returns the layout that maps a
//! pixel column back to a time, and [`read_out`] gives every series' value at a time, so the app
//! converts a mouse position into a cursor read-out without knowing how the panels are laid out.

use std::f64::consts::FRAC_PI_2;
use std::ops::Range;

use handscope_locale::{Arg, Locale};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::decimate::decimate_min_max;
use super::legend::{LegendEntry, Swatch, with_entries};
use super::theme;
use super::viewport::format_clock;
use crate::recording::{Modality, Recording};
use crate::stream::{StreamKind, Timestamp};
use crate::units::AngleUnit;

/// A model's estimates: `(y_o, y_c)` per frame, NaN where a frame had no estimate.
#[derive(Clone, Copy, Debug)]
pub struct EstimateSeries<'a> {
    /// Frame times, sorted.
    pub times: &'a [Timestamp],
    /// `[y_o, y_c]` of each frame.
    pub values: &'a [[f32; 2]],
}

/// What the review chart shows.
#[derive(Clone, Debug)]
pub struct ReviewView<'a> {
    /// The recording: ground truth, inputs, segments and markers.
    pub recording: &'a Recording,
    /// The model's estimates over it, once they are there.
    pub estimates: Option<EstimateSeries<'a>>,
    /// The visible time range, in seconds of the recording's clock.
    pub window_secs: Range<f64>,
    /// A vertical line at this time (the playhead or the mouse cursor).
    pub cursor_secs: Option<f64>,
    /// The unit of the opening and the motor position.
    pub angles: AngleUnit,
    /// The language of its titles, legends and numbers.
    pub locale: Locale,
}

impl<'a> ReviewView<'a> {
    /// The recording's own streams, segments and markers over `window_secs`, without estimates
    /// or cursor: the Live page's inputs, a tracker file's alignment, `handscope plot`.
    pub fn recording(
        recording: &'a Recording,
        window_secs: Range<f64>,
        angles: AngleUnit,
        locale: Locale,
    ) -> ReviewView<'a> {
        ReviewView {
            recording,
            estimates: None,
            window_secs,
            cursor_secs: None,
            angles,
            locale,
        }
    }

    /// [`ReviewView::recording`] over the recording's whole length.
    pub fn whole(recording: &'a Recording, angles: AngleUnit, locale: Locale) -> ReviewView<'a> {
        let (start, end) = recording.time_span().unwrap_or((0.0, 1.0));
        ReviewView::recording(recording, start..end.max(start + 1e-3), angles, locale)
    }
}

/// Where the chart put its time axis: pixel columns to times and back.
#[derive(Clone, Debug, PartialEq)]
pub struct ReviewLayout {
    /// The plot area's pixel columns, left inclusive, right exclusive.
    pub plot_x_px: Range<i32>,
    /// The time at the left and right edge of the plot area.
    pub window_secs: Range<f64>,
}

impl ReviewLayout {
    /// The time at pixel column `x_px`, clamped to the visible window.
    pub fn time_at(&self, x_px: f64) -> f64 {
        let width = f64::from((self.plot_x_px.end - self.plot_x_px.start).max(1));
        let fraction = ((x_px - f64::from(self.plot_x_px.start)) / width).clamp(0.0, 1.0);
        self.window_secs.start + fraction * (self.window_secs.end - self.window_secs.start)
    }
}

/// One series' value at a time, for the cursor read-out.
#[derive(Clone, Debug, PartialEq)]
pub struct Reading {
    /// The series, as its panel and legend name it, e.g. `hand opening, estimate`.
    pub label: String,
    /// The value of the last sample at or before the time, in the unit the chart shows; `None`
    /// before the first sample, in a gap, or where the series has no value.
    pub value: Option<f64>,
    /// The value's unit as the chart shows it (`°`, `A`, or empty).
    pub unit: &'static str,
    /// Decimals worth showing.
    pub decimals: usize,
}

impl Reading {
    /// The value with its unit the locale's way, e.g. `14.3°`, or `no value here` where there
    /// is none.
    pub fn text(&self, locale: Locale) -> String {
        match self.value {
            None => locale.t("chart-no-value"),
            Some(value) => {
                let number = locale.number(value, self.decimals);
                match self.unit {
                    "" => number,
                    "°" => format!("{number}°"),
                    unit => format!("{number} {unit}"),
                }
            }
        }
    }
}

/// Draws the panels the view has data for: opening, compliance, EMG, motor position and current.
///
/// Returns where the time axis lies, or the backend's error.
pub fn draw_review<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &ReviewView<'_>,
) -> Result<ReviewLayout, DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&theme::BACKGROUND)?;
    let panels = panels(view);
    let mut layout = ReviewLayout {
        plot_x_px: 0..area.dim_in_pixel().0 as i32,
        window_secs: view.window_secs.clone(),
    };
    if panels.is_empty() {
        area.present()?;
        return Ok(layout);
    }
    let rows = area.split_evenly((panels.len(), 1));
    for (idx, (panel, row)) in panels.iter().zip(&rows).enumerate() {
        let last = idx + 1 == panels.len();
        let x_px = draw_panel(row, view, panel, last)?;
        layout.plot_x_px = x_px;
    }
    area.present()?;
    Ok(layout)
}

/// Every series' value at `time`: estimates, ground truth, then each input channel.
pub fn read_out(view: &ReviewView<'_>, time: f64) -> Vec<Reading> {
    let mut readings = Vec::new();
    for panel in panels(view) {
        for series in &panel.series {
            let label = reading_label(view.locale, &panel.name, &series.label);
            readings.push(Reading {
                label,
                value: series.value_at(view, time),
                unit: panel.unit,
                decimals: series.decimals,
            });
        }
    }
    readings
}

/// The chart as a table: every series read at evenly spaced times across the window, for
/// readers who cannot see the chart (and anyone who wants the numbers).
#[derive(Clone, Debug, PartialEq)]
pub struct ChartTable {
    /// The column titles after the time's: each series as the read-out names it, with its unit.
    pub columns: Vec<String>,
    /// One row per time: the time in seconds and each series' value there, as the read-out
    /// writes it.
    pub rows: Vec<(f64, Vec<String>)>,
}

/// [`ChartTable`] of `view` with `n_rows` rows, from the window's start to its end.
pub fn table(view: &ReviewView<'_>, n_rows: usize) -> ChartTable {
    let window = &view.window_secs;
    let step = (window.end - window.start) / n_rows.saturating_sub(1).max(1) as f64;
    let rows: Vec<(f64, Vec<String>)> = (0..n_rows)
        .map(|idx| {
            let time = window.start + step * idx as f64;
            let cells = read_out(view, time)
                .iter()
                .map(|reading| reading.text(view.locale))
                .collect();
            (time, cells)
        })
        .collect();
    let columns = read_out(view, window.start)
        .into_iter()
        .map(|reading| match reading.unit {
            "" => reading.label,
            unit => format!("{} ({unit})", reading.label),
        })
        .collect();
    ChartTable { columns, rows }
}

/// The chart in a few sentences: the window shown, what was asked in it, and the range of every
/// series there.
pub fn summary(view: &ReviewView<'_>) -> String {
    let window = &view.window_secs;
    let locale = view.locale;
    let mut sentences = vec![window_sentence(locale, window)];
    let asked: Vec<String> = Modality::ALL
        .into_iter()
        .filter_map(|modality| {
            let n = view
                .recording
                .segments
                .iter()
                .filter(|s| s.modality == modality && s.end > window.start && s.start < window.end)
                .count();
            (n > 0).then(|| {
                let modality = Arg::from(modality.label(locale));
                locale.t_args(
                    "chart-summary-asked-count",
                    &[("modality", modality), ("count", n.into())],
                )
            })
        })
        .collect();
    if !asked.is_empty() {
        let modalities = Arg::from(asked.join(", "));
        sentences.push(locale.t_args("chart-summary-asked", &[("modalities", modalities)]));
    }
    for panel in panels(view) {
        let ranges = panel.series.iter().filter_map(|series| {
            // Min–max decimation keeps every extreme, so a few hundred columns suffice.
            let lines = series.points(view, SUMMARY_COLUMNS);
            let (low, high) = lines
                .iter()
                .flatten()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(_, v)| {
                    (lo.min(v), hi.max(v))
                });
            let reading = |value| Reading {
                label: String::new(),
                value: Some(value),
                unit: panel.unit,
                decimals: series.decimals,
            };
            (low <= high).then(|| (series.label.clone(), reading(low), reading(high)))
        });
        sentences.extend(panel_sentence(locale, &panel.name, ranges));
    }
    sentences.join(" ")
}

/// A read-out's or table column's name for a series: its panel's and its own.
pub(super) fn reading_label(locale: Locale, panel: &str, series: &str) -> String {
    locale.t_args(
        "chart-reading",
        &[("panel", Arg::from(panel)), ("series", Arg::from(series))],
    )
}

/// "From 00:12.0 to 00:42.0 of the recording."
pub(super) fn window_sentence(locale: Locale, window: &Range<f64>) -> String {
    locale.t_args(
        "chart-summary-window",
        &[
            ("start", Arg::from(format_clock(locale, window.start))),
            ("end", Arg::from(format_clock(locale, window.end))),
        ],
    )
}

/// A panel's sentence of its series' ranges (`label`, lowest, highest); none without any.
pub(super) fn panel_sentence(
    locale: Locale,
    panel: &str,
    ranges: impl Iterator<Item = (String, Reading, Reading)>,
) -> Option<String> {
    let ranges: Vec<String> = ranges
        .map(|(series, low, high)| {
            locale.t_args(
                "chart-summary-range",
                &[
                    ("series", Arg::from(series)),
                    ("low", Arg::from(low.text(locale))),
                    ("high", Arg::from(high.text(locale))),
                ],
            )
        })
        .collect();
    (!ranges.is_empty()).then(|| {
        locale.t_args(
            "chart-summary-panel",
            &[
                ("panel", Arg::from(capitalised(panel))),
                ("ranges", Arg::from(ranges.join("; "))),
            ],
        )
    })
}

/// Columns the summary decimates a series to.
const SUMMARY_COLUMNS: usize = 400;

fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    chars
        .next()
        .map(|first| first.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

/// Where a series' points come from.
#[derive(Clone, Copy, Debug)]
enum Source {
    /// One channel of a recorded stream.
    Stream(StreamKind, usize),
    /// One target of the estimates.
    Estimate(usize),
    /// The compliance label of the modality segments.
    Label,
}

#[derive(Clone, Debug)]
struct Series {
    label: String,
    source: Source,
    color: RGBColor,
    width: u32,
    /// Drawn dashed: recorded ground truth.
    dashed: bool,
    /// What the stored value is multiplied by to be shown (radians to the view's unit).
    scale: f64,
    decimals: usize,
}

impl Series {
    fn points(&self, view: &ReviewView<'_>, n_columns: usize) -> Lines {
        let mut lines = self.stored_points(view, n_columns);
        if self.scale != 1.0 {
            for point in lines.iter_mut().flatten() {
                point.1 *= self.scale;
            }
        }
        lines
    }

    fn stored_points(&self, view: &ReviewView<'_>, n_columns: usize) -> Lines {
        let window = &view.window_secs;
        match self.source {
            Source::Stream(kind, channel) => view
                .recording
                .stream(kind)
                .map(|stream| {
                    vec![decimate_min_max(
                        stream.times(),
                        stream.channel(channel),
                        window,
                        n_columns,
                    )]
                })
                .unwrap_or_default(),
            Source::Estimate(target) => view
                .estimates
                .map(|estimates| {
                    let values = estimates.values.iter().map(|v| v[target]);
                    split_at_gaps(decimate_min_max(estimates.times, values, window, n_columns))
                })
                .unwrap_or_default(),
            Source::Label => view
                .recording
                .segments
                .iter()
                .filter(|s| s.end >= window.start && s.start <= window.end)
                .map(|s| {
                    let y = s.modality.compliance();
                    vec![(s.start.max(window.start), y), (s.end.min(window.end), y)]
                })
                .collect(),
        }
    }

    fn value_at(&self, view: &ReviewView<'_>, time: f64) -> Option<f64> {
        let at = |times: &[f64]| times.partition_point(|&t| t <= time).checked_sub(1);
        let value = match self.source {
            Source::Stream(kind, channel) => {
                let stream = view.recording.stream(kind)?;
                let sample = stream.sample(at(stream.times())?)?;
                f64::from(*sample.get(channel)?)
            }
            Source::Estimate(target) => {
                let estimates = view.estimates?;
                f64::from(estimates.values.get(at(estimates.times)?)?[target])
            }
            Source::Label => view.recording.modality_at(time)?.compliance(),
        };
        (value * self.scale)
            .is_finite()
            .then_some(value * self.scale)
    }
}

/// The polylines of one series.
type Lines = Vec<Vec<(f64, f64)>>;

/// A line of frames broken where the estimates skip a frame (a gap), so no line bridges it.
fn split_at_gaps(points: Vec<(f64, f64)>) -> Lines {
    let mut lines: Lines = Vec::new();
    let mut previous: Option<f64> = None;
    for point in points {
        let jump = previous.is_some_and(|t| point.0 - t > GAP_SECS);
        if jump || lines.is_empty() {
            lines.push(Vec::new());
        }
        if let Some(line) = lines.last_mut() {
            line.push(point);
        }
        previous = Some(point.0);
    }
    lines
}

/// Estimates further apart than this are drawn as separate lines.
const GAP_SECS: f64 = 0.5;

struct Panel {
    /// What the panel shows, in plain words (the read-out's prefix).
    name: String,
    /// The y axis title, with the unit.
    y_title: String,
    /// The unit of its values as the read-out writes it.
    unit: &'static str,
    y_range: Option<Range<f64>>,
    series: Vec<Series>,
    /// Whether its legend lists the modality segments' bands.
    bands: bool,
}

impl Panel {
    fn legend(&self, view: &ReviewView<'_>) -> Vec<LegendEntry> {
        let mut entries: Vec<LegendEntry> = self
            .series
            .iter()
            .map(|series| {
                let swatch = if series.dashed {
                    Swatch::Dashed
                } else {
                    Swatch::Line
                };
                LegendEntry::new(series.label.clone(), series.color, swatch)
            })
            .collect();
        if self.bands {
            for modality in Modality::ALL {
                if view
                    .recording
                    .segments
                    .iter()
                    .any(|s| s.modality == modality)
                {
                    let band = theme::modality_fill(modality);
                    // The band's colour, opaque enough to read beside its label.
                    let color = RGBAColor(band.0, band.1, band.2, (band.3 * 3.0).min(1.0));
                    let modality = Arg::from(modality.label(view.locale));
                    let label = view.locale.t_args("chart-asked", &[("modality", modality)]);
                    entries.push(LegendEntry::new(label, color, Swatch::Band));
                }
            }
        }
        entries
    }
}

fn panels(view: &ReviewView<'_>) -> Vec<Panel> {
    let has = |kind| view.recording.stream(kind).is_some_and(|s| !s.is_empty());
    let estimated = view.estimates.is_some();
    let angles = view.angles;
    let t = |id| view.locale.t(id);
    let unit = |id, symbol: &str| {
        view.locale
            .t_args(id, &[("unit", Arg::from(symbol.to_owned()))])
    };
    let angle_scale = angles.of_radians(1.0);
    let estimate = |target, scale, decimals| Series {
        label: t("chart-estimate"),
        source: Source::Estimate(target),
        color: theme::ESTIMATE,
        width: theme::LINE_WIDTH,
        dashed: false,
        scale,
        decimals,
    };
    let truth = |source, label: String, scale, decimals| Series {
        label,
        source,
        color: theme::TRUTH,
        width: theme::LINE_WIDTH,
        dashed: true,
        scale,
        decimals,
    };
    let channel = |kind, channel, label: String, color_idx, scale, decimals| Series {
        label,
        source: Source::Stream(kind, channel),
        color: theme::channel_color(color_idx),
        width: 1,
        dashed: false,
        scale,
        decimals,
    };
    let mut panels = Vec::new();
    let mut opening = Vec::new();
    if has(StreamKind::Tracker) {
        let source = Source::Stream(StreamKind::Tracker, 0);
        opening.push(truth(
            source,
            t("chart-tracker-truth"),
            angle_scale,
            angles.decimals(),
        ));
    }
    if estimated {
        opening.push(estimate(0, angle_scale, angles.decimals()));
    }
    if !opening.is_empty() {
        let closed = angles.of_radians(FRAC_PI_2);
        let pad = angles.of_radians(0.1);
        panels.push(Panel {
            name: t("chart-hand-opening"),
            y_title: unit("chart-hand-opening-axis", angles.symbol()),
            unit: angles.symbol(),
            y_range: Some(-pad..closed + pad),
            series: opening,
            bands: false,
        });
    }
    let mut compliance = Vec::new();
    if !view.recording.segments.is_empty() {
        compliance.push(truth(Source::Label, t("chart-label-truth"), 1.0, 2));
    }
    if estimated {
        compliance.push(estimate(1, 1.0, 2));
    }
    if !compliance.is_empty() {
        panels.push(Panel {
            name: t("chart-compliance"),
            y_title: t("chart-compliance-axis"),
            unit: "",
            y_range: Some(-1.4..1.4),
            series: compliance,
            bands: true,
        });
    }
    if has(StreamKind::Emg) {
        let series = (0..StreamKind::Emg.n_channels())
            .map(|idx| {
                channel(
                    StreamKind::Emg,
                    idx,
                    view.locale
                        .t_args("chart-emg-channel", &[("channel", (idx + 1).into())]),
                    idx,
                    1.0,
                    0,
                )
            })
            .collect();
        panels.push(Panel {
            name: t("chart-emg-envelope"),
            y_title: t("chart-emg-envelope-axis"),
            unit: "",
            y_range: None,
            series,
            bands: false,
        });
    }
    if has(StreamKind::Exo) {
        let position = channel(
            StreamKind::Exo,
            0,
            t("chart-motor"),
            0,
            angle_scale,
            angles.decimals(),
        );
        panels.push(Panel {
            name: t("chart-motor-position"),
            y_title: unit("chart-motor-position-axis", angles.symbol()),
            unit: angles.symbol(),
            y_range: None,
            series: vec![position],
            bands: false,
        });
        panels.push(Panel {
            name: t("chart-motor-current"),
            y_title: t("chart-motor-current-axis"),
            unit: "A",
            y_range: None,
            series: vec![channel(StreamKind::Exo, 1, t("chart-motor"), 1, 1.0, 3)],
            bands: false,
        });
    }
    panels
}

/// Width of the y axis's tick labels, in pixels.
const Y_LABELS_PX: i32 = 48;

/// Draws one panel and returns its plot area's pixel columns.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &ReviewView<'_>,
    panel: &Panel,
    with_time_axis: bool,
) -> Result<Range<i32>, DrawingAreaErrorKind<DB::ErrorType>> {
    let area = with_entries(area, &panel.legend(view))?;
    let area = theme::titled(&area, &panel.y_title, Y_LABELS_PX + 6)?;
    let n_columns = theme::line_columns(&area);
    let lines: Vec<(&Series, Lines)> = panel
        .series
        .iter()
        .map(|series| (series, series.points(view, n_columns)))
        .collect();
    let y_range = panel
        .y_range
        .clone()
        .unwrap_or_else(|| fit_range(lines.iter().flat_map(|(_, l)| l.iter().flatten())));
    let mut chart = ChartBuilder::on(&area)
        .margin_left(6)
        .margin_right(12)
        .margin_top(4)
        .x_label_area_size(if with_time_axis { 36 } else { 4 })
        .y_label_area_size(Y_LABELS_PX as u32)
        .build_cartesian_2d(view.window_secs.clone(), y_range.clone())?;
    let locale = view.locale;
    let tick = |value: &f64| theme::tick_label(locale, *value);
    let time_title = locale.t("chart-time-axis");
    let mut mesh = theme::mesh(&mut chart, 12);
    mesh.x_labels(10).y_labels(4).y_label_formatter(&tick);
    if with_time_axis {
        mesh.x_desc(time_title).x_label_formatter(&tick);
    } else {
        mesh.x_label_formatter(&|_| String::new());
    }
    mesh.draw()?;
    let (y_low, y_high) = (y_range.start, y_range.end);
    let window = &view.window_secs;
    for segment in &view.recording.segments {
        if segment.end < window.start || segment.start > window.end {
            continue;
        }
        let (start, end) = (segment.start.max(window.start), segment.end.min(window.end));
        chart.draw_series([Rectangle::new(
            [(start, y_low), (end, y_high)],
            theme::modality_fill(segment.modality).filled(),
        )])?;
    }
    for marker in view
        .recording
        .markers
        .iter()
        .filter(|m| window.contains(&m.time))
    {
        let line = [(marker.time, y_low), (marker.time, y_high)];
        chart.draw_series([PathElement::new(line, theme::MARKER.stroke_width(1))])?;
    }
    for (series, lines) in lines {
        let style = series.color.stroke_width(series.width);
        for line in lines {
            if series.dashed {
                chart.draw_series(DashedLineSeries::new(line, 6, 4, style))?;
            } else {
                chart.draw_series(LineSeries::new(line, style))?;
            }
        }
    }
    if let Some(cursor) = view.cursor_secs.filter(|t| window.contains(t)) {
        let line = [(cursor, y_low), (cursor, y_high)];
        chart.draw_series([PathElement::new(line, theme::CURSOR.stroke_width(1))])?;
    }
    Ok(chart.plotting_area().get_pixel_range().0)
}

/// A value range around every point, padded by 5 %, or ±1 around a constant.
fn fit_range<'a>(points: impl Iterator<Item = &'a (f64, f64)>) -> Range<f64> {
    let (low, high) = points.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(_, v)| {
        (lo.min(v), hi.max(v))
    });
    if low >= high || !low.is_finite() || !high.is_finite() {
        let centre = if low.is_finite() { low } else { 0.0 };
        return (centre - 1.0)..(centre + 1.0);
    }
    let pad = (high - low) * 0.05;
    (low - pad)..(high + pad)
}

#[cfg(test)]
mod tests {
    use plotters_svg::SVGBackend;

    use super::*;
    use crate::recording::{Modality, Segment};
    use crate::stream::Stream;

    fn recording() -> Recording {
        let mut exo = Stream::new(StreamKind::Exo);
        let mut tracker = Stream::new(StreamKind::Tracker);
        for idx in 0..100 {
            let t = idx as f64 * 0.1;
            exo.push(t, &[t as f32, 0.5]).unwrap();
            tracker.push(t, &[0.25]).unwrap();
        }
        Recording {
            streams: [(StreamKind::Exo, exo), (StreamKind::Tracker, tracker)].into(),
            segments: vec![Segment {
                start: 0.0,
                end: 5.0,
                modality: Modality::Opposing,
            }],
            ..Recording::default()
        }
    }

    #[test]
    fn draws_the_panels_it_has_data_for_and_maps_pixels_to_times() {
        let recording = recording();
        let times = [0.0, 1.0, 2.0, 5.0, 6.0];
        let values = [
            [0.2, -1.0],
            [0.3, -0.5],
            [f32::NAN, f32::NAN],
            [0.4, 0.0],
            [0.5, 0.1],
        ];
        let view = ReviewView {
            recording: &recording,
            estimates: Some(EstimateSeries {
                times: &times,
                values: &values,
            }),
            window_secs: 0.0..10.0,
            cursor_secs: Some(2.5),
            angles: AngleUnit::Degrees,
            locale: Locale::En,
        };
        let mut svg = String::new();
        let layout = {
            let area = SVGBackend::with_string(&mut svg, (800, 600)).into_drawing_area();
            draw_review(&area, &view).unwrap()
        };
        for label in [
            "hand opening (°), 0 = open",
            "compliance, −1 opposing … 1 helping",
            "motor position (°)",
            "motor current (A)",
            // The legends: each series and the one band the recording has.
            "tracker (truth)",
            "estimate",
            "label (truth)",
            "asked: opposing",
        ] {
            assert!(svg.contains(label), "{label} missing");
        }
        assert!(
            !svg.contains("asked: helping"),
            "no helping segment to name"
        );
        // Ground truth is dashed: its line is drawn in many short pieces, the estimate in one.
        let grey = format!(
            "stroke=\"#{:02X}{:02X}{:02X}\"",
            theme::TRUTH.0,
            theme::TRUTH.1,
            theme::TRUTH.2
        );
        assert!(
            svg.matches(&grey).count() > 20,
            "{} grey strokes",
            svg.matches(&grey).count()
        );
        assert!(!svg.contains("EMG envelope"));
        assert!(layout.plot_x_px.start > 0 && layout.plot_x_px.end <= 800);
        let middle = f64::from(layout.plot_x_px.start + layout.plot_x_px.end) / 2.0;
        assert!((layout.time_at(middle) - 5.0).abs() < 0.05);
        assert_eq!(layout.time_at(-100.0), 0.0);

        let readings = read_out(&view, 1.05);
        let value = |label: &str| {
            readings
                .iter()
                .find(|reading| reading.label == label)
                .unwrap()
                .value
        };
        assert_eq!(
            value("hand opening, tracker (truth)"),
            Some(0.25f64.to_degrees())
        );
        let estimate = readings
            .iter()
            .find(|r| r.label == "hand opening, estimate")
            .unwrap();
        assert_eq!(estimate.value, Some(f64::from(0.3f32).to_degrees()));
        assert_eq!(estimate.text(Locale::En), "17.2°");
        assert_eq!(value("compliance, label (truth)"), Some(-1.0));
        assert_eq!(
            value("motor position, motor"),
            Some(f64::from(1.0f32).to_degrees())
        );
        let current = readings
            .iter()
            .find(|r| r.label == "motor current, motor")
            .unwrap();
        assert_eq!(current.text(Locale::En), "0.500 A");
        assert_eq!(
            read_out(&view, 2.5)[1].value,
            None,
            "a frame without estimate"
        );
        assert_eq!(read_out(&view, 7.0)[2].value, None, "no segment at 7 s");
        assert_eq!(read_out(&view, 7.0)[2].text(Locale::En), "no value here");

        let radians = ReviewView {
            angles: AngleUnit::Radians,
            ..view
        };
        assert_eq!(read_out(&radians, 1.05)[0].value, Some(0.25));
        assert_eq!(read_out(&radians, 1.05)[0].text(Locale::En), "0.250 rad");
    }

    #[test]
    fn the_chart_reads_as_a_summary_and_a_table() {
        let recording = recording();
        let view = ReviewView::whole(&recording, AngleUnit::Degrees, Locale::En);
        let summary = summary(&view);
        assert_eq!(
            summary,
            "From 00:00.0 to 00:09.9 of the recording. Asked: opposing 1×. \
             Hand opening: tracker (truth) 14.3° to 14.3°. \
             Compliance: label (truth) -1.00 to -1.00. \
             Motor position: motor 0.0° to 567.2°. Motor current: motor 0.500 A to 0.500 A."
        );
        let table = table(&view, 3);
        assert_eq!(
            table.columns,
            [
                "hand opening, tracker (truth) (°)",
                "compliance, label (truth)",
                "motor position, motor (°)",
                "motor current, motor (A)"
            ]
        );
        let times: Vec<f64> = table.rows.iter().map(|(t, _)| *t).collect();
        assert_eq!(times.len(), 3);
        assert!(
            (times[1] - 4.95).abs() < 1e-9 && (times[2] - 9.9).abs() < 1e-9,
            "{times:?}"
        );
        assert_eq!(table.rows[0].1, ["14.3°", "-1.00", "0.0°", "0.500 A"]);
        assert_eq!(table.rows[2].1[1], "no value here", "no segment at 9.9 s");
    }

    #[test]
    fn the_chart_speaks_the_readers_language() {
        let recording = recording();
        let view = ReviewView::whole(&recording, AngleUnit::Degrees, Locale::De);
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (800, 600)).into_drawing_area();
            draw_review(&area, &view).unwrap();
        }
        for label in [
            "Handöffnung (°), 0 = offen",
            "Zeit (s)",
            "Tracker (Referenz)",
        ] {
            assert!(svg.contains(label), "{label} missing");
        }
        assert!(
            !svg.contains("hand opening"),
            "English left in the German chart"
        );
        assert!(summary(&view).starts_with("Von 00:00,0 bis 00:09,9 der Aufzeichnung."));
        assert_eq!(
            table(&view, 3).rows[0].1,
            ["14,3°", "-1,00", "0,0°", "0,500 A"]
        );
    }
}
