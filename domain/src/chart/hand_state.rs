//! The hand-state chart: opening degree above compliance, on one shared time axis, each panel
//! with a legend beside it naming its traces (and the shading of a lost connection). Ground truth
//! is dashed, so that it tells from an estimate without colour; the opening is in the view's unit
//! (degrees unless chosen otherwise).

use std::f64::consts::FRAC_PI_2;
use std::ops::Range;

use handscope_locale::{Arg, Locale};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::decimate::decimate_min_max;
use super::legend::{LegendEntry, Swatch, with_entries};
use super::review::{ChartTable, Reading, panel_sentence, reading_label, window_sentence};
use super::theme;
use crate::features::FeatureSet;
use crate::units::AngleUnit;

/// What a trace stands for; it decides the trace's colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceRole {
    /// Recorded ground truth.
    Truth,
    /// A model's estimate.
    Estimate,
    /// One of several models' estimates, told apart by the feature set they use (the paper's
    /// colours: f_exo green, f_emg red, f black).
    Features(FeatureSet),
}

impl TraceRole {
    fn color(self) -> RGBColor {
        match self {
            TraceRole::Truth => theme::TRUTH,
            TraceRole::Estimate => theme::ESTIMATE,
            TraceRole::Features(set) => theme::feature_set_color(set),
        }
    }

    /// Ground truth is dashed, estimates solid.
    fn swatch(self) -> Swatch {
        match self {
            TraceRole::Truth => Swatch::Dashed,
            TraceRole::Estimate | TraceRole::Features(_) => Swatch::Line,
        }
    }
}

/// One line on a panel: `(time_secs, value)` points in time order.
#[derive(Clone, Debug)]
pub struct Trace<'a> {
    /// Legend text.
    pub label: String,
    /// Truth or estimate.
    pub role: TraceRole,
    /// Points as `(time_secs, value)`, sorted by time.
    pub points: &'a [(f64, f64)],
}

/// Everything the hand-state chart draws: a time window and the traces of both targets.
#[derive(Clone, Debug)]
pub struct HandStateView<'a> {
    /// The visible time range, in seconds of the recording's own clock.
    pub window_secs: Range<f64>,
    /// Traces of the opening degree y_o, in radians (0 open, π/2 closed).
    pub opening: Vec<Trace<'a>>,
    /// Traces of the compliance y_c (-1 stiff, 0 passive, 1 helping).
    pub compliance: Vec<Trace<'a>>,
    /// Stretches where a device's connection was lost, shaded behind the traces.
    pub gaps: Vec<Range<f64>>,
    /// The unit the opening is shown in.
    pub angles: AngleUnit,
    /// The language of its titles, legends and numbers.
    pub locale: Locale,
}

/// Draws the opening panel above the compliance panel on `area`.
///
/// Returns the backend's error if drawing fails (for example a canvas that went away).
pub fn draw_hand_state<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &HandStateView<'_>,
) -> DrawResult<(), DB> {
    area.fill(&theme::BACKGROUND)?;
    let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 / 2);
    let angles = view.angles;
    // A little room beyond the targets' ranges, so that a trace at a limit stays visible.
    let pad = angles.of_radians(0.05);
    let locale = view.locale;
    let unit = Arg::from(angles.symbol());
    let opening = Panel {
        y_title: &locale.t_args("chart-hand-opening-axis", &[("unit", unit)]),
        y_range: -pad..angles.of_radians(FRAC_PI_2) + pad,
        scale: angles.of_radians(1.0),
        traces: &view.opening,
    };
    let compliance = Panel {
        y_title: &locale.t("chart-compliance-axis"),
        y_range: -1.1..1.1,
        scale: 1.0,
        traces: &view.compliance,
    };
    draw_panel(&top, view, &opening)?;
    draw_panel(&bottom, view, &compliance)?;
    area.present()
}

/// One target's panel: its axis and the traces on it.
struct Panel<'v, 'a> {
    y_title: &'v str,
    /// In the shown unit.
    y_range: Range<f64>,
    /// What a stored value is multiplied by to be shown (radians to the view's unit).
    scale: f64,
    traces: &'v [Trace<'a>],
}

impl Panel<'_, '_> {
    /// One entry per trace label, drawn as the trace is, and the shading when a gap is in view.
    fn legend(&self, view: &HandStateView<'_>) -> Vec<LegendEntry> {
        let mut entries: Vec<LegendEntry> = Vec::new();
        for trace in self.traces {
            if !entries.iter().any(|entry| entry.label == trace.label) {
                entries.push(LegendEntry::new(
                    trace.label.clone(),
                    trace.role.color(),
                    trace.role.swatch(),
                ));
            }
        }
        if visible_gaps(view).next().is_some() {
            let label = view.locale.t("chart-device-lost");
            entries.push(LegendEntry::new(label, theme::GAP, Swatch::Band));
        }
        entries
    }
}

/// The lost stretches clipped to the window, those in it only.
fn visible_gaps<'v>(view: &'v HandStateView<'_>) -> impl Iterator<Item = Range<f64>> + 'v {
    view.gaps.iter().filter_map(|gap| {
        let from = gap.start.max(view.window_secs.start);
        let to = gap.end.min(view.window_secs.end);
        (from < to).then_some(from..to)
    })
}

/// Width of the y axis's tick labels, in pixels.
const Y_LABELS_PX: i32 = 44;

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &HandStateView<'_>,
    panel: &Panel<'_, '_>,
) -> DrawResult<(), DB> {
    let area = with_entries(area, &panel.legend(view))?;
    let area = theme::titled(&area, panel.y_title, Y_LABELS_PX + 8)?;
    let mut chart = ChartBuilder::on(&area)
        .margin(8)
        .margin_top(2)
        .x_label_area_size(36)
        .y_label_area_size(Y_LABELS_PX as u32)
        .build_cartesian_2d(view.window_secs.clone(), panel.y_range.clone())?;
    let tick = |value: &f64| theme::tick_label(view.locale, *value);
    theme::mesh(&mut chart, 12)
        .x_desc(view.locale.t("chart-time-axis"))
        .x_labels(8)
        .y_labels(5)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .draw()?;
    let (y_low, y_high) = (panel.y_range.start, panel.y_range.end);
    for gap in visible_gaps(view) {
        chart.draw_series(std::iter::once(Rectangle::new(
            [(gap.start, y_low), (gap.end, y_high)],
            theme::GAP.filled(),
        )))?;
    }
    let n_columns = theme::line_columns(&area);
    for trace in panel.traces {
        let style = trace.role.color().stroke_width(theme::LINE_WIDTH);
        let visible: Vec<(f64, f64)> = trace
            .points
            .iter()
            .map(|&(t, value)| (t, value * panel.scale))
            .filter(|(t, _)| (view.window_secs.start..=view.window_secs.end).contains(t))
            .collect();
        // A missing value (NaN: tracking lost, a stream gap) breaks the line rather than
        // bridging it.
        let runs = visible.split(|(_, value)| !value.is_finite());
        for run in runs.filter(|run| !run.is_empty()) {
            let points = if run.len() > 4 * n_columns {
                let times: Vec<f64> = run.iter().map(|&(t, _)| t).collect();
                let values = run.iter().map(|&(_, v)| v as f32);
                decimate_min_max(&times, values, &view.window_secs, n_columns)
            } else {
                run.to_vec()
            };
            if trace.role == TraceRole::Truth {
                chart.draw_series(DashedLineSeries::new(points, 6, 4, style))?;
            } else {
                chart.draw_series(LineSeries::new(points, style))?;
            }
        }
    }
    Ok(())
}

/// The hand-state chart in a few sentences, as [`super::summary`] says the Review chart: the
/// span shown, and each panel's range of every trace there.
pub fn hand_state_summary(view: &HandStateView<'_>) -> String {
    let locale = view.locale;
    let mut sentences = vec![window_sentence(locale, &view.window_secs)];
    for (panel, traces, unit, decimals, scale) in text_panels(view) {
        let ranges = traces.iter().filter_map(|trace| {
            let (low, high) = visible_values(view, trace, scale)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                });
            (low <= high).then(|| {
                let reading = |value| Reading {
                    label: String::new(),
                    value: Some(value),
                    unit,
                    decimals,
                };
                (trace.label.clone(), reading(low), reading(high))
            })
        });
        sentences.extend(panel_sentence(locale, &panel, ranges));
    }
    sentences.join(" ")
}

/// The hand-state chart as a table: every trace read at `n_rows` evenly spaced times across
/// the window (the last point at or before each time, as the Review chart's read-out reads).
pub fn hand_state_table(view: &HandStateView<'_>, n_rows: usize) -> ChartTable {
    let locale = view.locale;
    let window = &view.window_secs;
    let step = (window.end - window.start) / n_rows.saturating_sub(1).max(1) as f64;
    let panels = text_panels(view);
    let columns = panels
        .iter()
        .flat_map(|(panel, traces, unit, _, _)| {
            traces.iter().map(move |trace| {
                let label = reading_label(locale, panel, &trace.label);
                match *unit {
                    "" => label,
                    unit => format!("{label} ({unit})"),
                }
            })
        })
        .collect();
    let rows = (0..n_rows)
        .map(|idx| {
            let time = window.start + step * idx as f64;
            let cells = panels
                .iter()
                .flat_map(|(_, traces, unit, decimals, scale)| {
                    traces.iter().map(move |trace| {
                        let value = value_at(trace, time).map(|value| value * scale);
                        let reading = Reading {
                            label: String::new(),
                            value,
                            unit,
                            decimals: *decimals,
                        };
                        reading.text(locale)
                    })
                })
                .collect();
            (time, cells)
        })
        .collect();
    ChartTable { columns, rows }
}

/// Each panel as the text says it: its name, traces, unit, decimals and the scale from stored
/// values to shown ones.
type TextPanel<'v, 'a> = (String, &'v [Trace<'a>], &'static str, usize, f64);

fn text_panels<'v, 'a>(view: &'v HandStateView<'a>) -> Vec<TextPanel<'v, 'a>> {
    let locale = view.locale;
    let angles = view.angles;
    [
        (
            locale.t("chart-hand-opening"),
            view.opening.as_slice(),
            angles.symbol(),
            angles.decimals(),
            angles.of_radians(1.0),
        ),
        (
            locale.t("chart-compliance"),
            view.compliance.as_slice(),
            "",
            2,
            1.0,
        ),
    ]
    .into_iter()
    .filter(|(_, traces, ..)| !traces.is_empty())
    .collect()
}

/// The trace's finite values in the window, in the shown unit.
fn visible_values<'t>(
    view: &HandStateView<'_>,
    trace: &'t Trace<'_>,
    scale: f64,
) -> impl Iterator<Item = f64> + 't {
    let window = view.window_secs.clone();
    trace
        .points
        .iter()
        .filter(move |(t, _)| window.contains(t) || *t == window.end)
        .map(move |&(_, value)| value * scale)
        .filter(|value| value.is_finite())
}

/// The value of the trace's last point at or before `time`; none before its first point or
/// where it has no value.
fn value_at(trace: &Trace<'_>, time: f64) -> Option<f64> {
    let after = trace.points.partition_point(|&(t, _)| t <= time);
    let (_, value) = trace.points.get(after.checked_sub(1)?)?;
    value.is_finite().then_some(*value)
}

#[cfg(test)]
mod tests {
    use plotters_svg::SVGBackend;

    use super::*;

    /// `#RRGGBB` of `color`, as the SVG backend writes it.
    fn hex(color: RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", color.0, color.1, color.2)
    }

    /// Width of the rendered chart; its legend strip is the right 130 px.
    const WIDTH: u32 = 600;

    /// The stroke and `points` of every data line, in the plot (mesh lines are 1 px wide, data
    /// lines 2 px; a dashed line comes as many short ones; the legend's swatches are right of
    /// the plot).
    fn data_lines(svg: &str) -> Vec<(String, String)> {
        svg.split("<polyline")
            .skip(1)
            .filter(|element| element.contains("stroke-width=\"2\""))
            .map(|element| {
                let attr = |name: &str| {
                    element
                        .split(&format!("{name}=\""))
                        .nth(1)
                        .unwrap()
                        .split('"')
                        .next()
                        .unwrap()
                        .to_owned()
                };
                (attr("stroke"), attr("points"))
            })
            .filter(|(_, points)| {
                let x: u32 = points.split(',').next().unwrap().parse().unwrap();
                x < WIDTH - 130
            })
            .collect()
    }

    fn render(view: &HandStateView<'_>) -> String {
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (WIDTH, 300)).into_drawing_area();
            draw_hand_state(&area, view).unwrap();
        }
        svg
    }

    fn one_trace(points: &[(f64, f64)], role: TraceRole) -> HandStateView<'_> {
        HandStateView {
            window_secs: 0.0..2.0,
            opening: vec![Trace {
                label: "x".to_owned(),
                role,
                points,
            }],
            compliance: vec![],
            gaps: vec![],
            angles: AngleUnit::Degrees,
            locale: Locale::En,
        }
    }

    #[test]
    fn names_every_trace_and_axis_and_dashes_the_truth() {
        let truth = [(0.0, 0.1), (1.0, 1.2), (2.0, 0.3)];
        let estimate = [(0.0, 0.0), (1.0, 1.0), (2.0, 0.5)];
        let label = [(0.0, 1.0), (2.0, 1.0)];
        let svg = render(&HandStateView {
            window_secs: 0.0..2.0,
            opening: vec![
                Trace {
                    label: "tracker (truth)".to_owned(),
                    role: TraceRole::Truth,
                    points: &truth,
                },
                Trace {
                    label: "estimate".to_owned(),
                    role: TraceRole::Estimate,
                    points: &estimate,
                },
            ],
            compliance: vec![Trace {
                label: "label (truth)".to_owned(),
                role: TraceRole::Truth,
                points: &label,
            }],
            gaps: vec![],
            angles: AngleUnit::Degrees,
            locale: Locale::En,
        });
        for text in [
            "hand opening (°), 0 = open",
            "compliance, −1 opposing … 1 helping",
            "time (s)",
            "tracker (truth)",
            "estimate",
            "label (truth)",
        ] {
            assert!(svg.contains(text), "{text} missing");
        }
        assert!(!svg.contains("device lost"), "no gap to name");
        // The estimate is one line in its colour through all its points, to the window's end;
        // the truth is many short dashes.
        let lines = data_lines(&svg);
        let estimates: Vec<&(String, String)> = lines
            .iter()
            .filter(|(stroke, _)| *stroke == hex(theme::ESTIMATE))
            .collect();
        assert_eq!(estimates.len(), 1, "{lines:?}");
        assert_eq!(estimates[0].1.split_whitespace().count(), 3);
        let dashes = lines
            .iter()
            .filter(|(stroke, _)| *stroke == hex(theme::TRUTH));
        assert!(dashes.count() > 20, "{lines:?}");
        // Whole-degree ticks read as whole numbers.
        assert!(svg.contains("\n80\n") && !svg.contains("80.0"), "{svg}");
    }

    #[test]
    fn the_opening_is_drawn_in_the_chosen_unit() {
        let points = [(0.0, 0.5), (2.0, 0.5)];
        let height = |angles| {
            let svg = render(&HandStateView {
                angles,
                ..one_trace(&points, TraceRole::Estimate)
            });
            let (_, points) = data_lines(&svg).remove(0);
            let y: f64 = points.split([' ', ',']).nth(1).unwrap().parse().unwrap();
            (y, svg)
        };
        let (in_degrees, degrees_svg) = height(AngleUnit::Degrees);
        let (in_radians, radians_svg) = height(AngleUnit::Radians);
        // The same angle sits at the same height in either unit; only the axis reads differently.
        assert!(
            (in_degrees - in_radians).abs() <= 1.0,
            "{in_degrees} {in_radians}"
        );
        assert!(degrees_svg.contains("hand opening (°)"));
        assert!(radians_svg.contains("hand opening (rad)"));
    }

    #[test]
    fn a_missing_value_breaks_the_line_and_estimates_take_their_feature_set_colour() {
        let points = [(0.0, 0.2), (0.5, f64::NAN), (1.0, 0.4), (1.5, 0.5)];
        let svg = render(&one_trace(&points, TraceRole::Features(FeatureSet::Emg)));
        let lines = data_lines(&svg);
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert!(
            lines
                .iter()
                .all(|(stroke, _)| *stroke == hex(theme::feature_set_color(FeatureSet::Emg))),
            "{lines:?}"
        );
        assert_eq!(lines[1].1.split_whitespace().count(), 2);
        assert!(!svg.contains("NaN"));
    }

    #[test]
    fn points_outside_the_window_are_not_drawn() {
        let points = [(-5.0, 0.2), (0.5, 0.4), (9.0, 1.0)];
        let svg = render(&HandStateView {
            window_secs: 0.0..1.0,
            ..one_trace(&points, TraceRole::Estimate)
        });
        let lines = data_lines(&svg);
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].1.split_whitespace().count(), 1, "{:?}", lines[0].1);
    }

    #[test]
    fn a_lost_connection_is_shaded_and_named_where_it_is_in_the_window() {
        let points = [(0.0, 0.2), (4.0, 0.4)];
        let view = |gaps| HandStateView {
            window_secs: 0.0..4.0,
            gaps,
            ..one_trace(&points, TraceRole::Estimate)
        };
        // GAP's colour, #FDE2C8: once per panel for the gap in the window and once in the
        // opening panel's legend (the compliance panel has no trace, but shows the gap too).
        let shaded = |svg: &str| svg.matches("fill=\"#FDE2C8\"").count();
        let with_gap = render(&view(vec![1.0..2.0, 5.0..6.0]));
        assert_eq!(shaded(&with_gap), 4);
        assert!(with_gap.contains("device lost"));
        let without = render(&view(vec![5.0..6.0]));
        assert_eq!(shaded(&without), 0);
        assert!(!without.contains("device lost"));
    }

    #[test]
    fn the_held_out_chart_in_words_and_as_a_table_gives_each_traces_values() {
        let truth = [(0.0, 0.0), (1.0, FRAC_PI_2), (2.0, f64::NAN), (3.0, 0.5)];
        let estimate = [(0.0, 0.1), (1.0, 1.4), (2.0, 1.0), (3.0, 0.6)];
        let compliance = [(0.0, -1.0), (3.0, 1.0)];
        let view = |locale| HandStateView {
            window_secs: 0.0..3.0,
            opening: vec![
                Trace {
                    label: "truth".to_owned(),
                    role: TraceRole::Truth,
                    points: &truth,
                },
                Trace {
                    label: "estimate".to_owned(),
                    role: TraceRole::Estimate,
                    points: &estimate,
                },
            ],
            compliance: vec![Trace {
                label: "label".to_owned(),
                role: TraceRole::Truth,
                points: &compliance,
            }],
            gaps: vec![],
            angles: AngleUnit::Degrees,
            locale,
        };
        let english = hand_state_summary(&view(Locale::En));
        assert_eq!(
            english,
            "From 00:00.0 to 00:03.0 of the recording. Hand opening: truth 0.0° to 90.0°; \
             estimate 5.7° to 80.2°. Compliance: label -1.00 to 1.00."
        );
        assert!(hand_state_summary(&view(Locale::De)).contains("80,2°"));

        let table = hand_state_table(&view(Locale::En), 4);
        assert_eq!(table.columns.len(), 3);
        assert!(table.columns[0].ends_with("(°)"), "{:?}", table.columns);
        let times: Vec<f64> = table.rows.iter().map(|(t, _)| *t).collect();
        assert_eq!(times, [0.0, 1.0, 2.0, 3.0]);
        // At 2 s the truth has no value (tracking lost); the estimate has one.
        assert_eq!(table.rows[2].1[0], Locale::En.t("chart-no-value"));
        assert_eq!(table.rows[2].1[1], "57.3°");
        assert_eq!(table.rows[3].1[2], "1.00");
    }
}
