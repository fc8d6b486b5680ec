//! The hand-state chart: opening degree above compliance, on one shared time axis.

use std::f64::consts::FRAC_PI_2;
use std::ops::Range;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::decimate::decimate_min_max;
use super::legend::with_legend;
use super::theme;
use crate::features::FeatureSet;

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
}

/// One line on a panel: `(time_secs, value)` points in time order.
#[derive(Clone, Copy, Debug)]
pub struct Trace<'a> {
    /// Legend text.
    pub label: &'a str,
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
}

/// Draws the opening panel above the compliance panel on `area`.
///
/// Returns the backend's error if drawing fails (for example a canvas that went away).
pub fn draw_hand_state<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &HandStateView<'_>,
) -> DrawResult<(), DB> {
    area.fill(&theme::BACKGROUND)?;
    // One legend for both panels when there is more than one trace to tell apart.
    let mut entries: Vec<(&str, RGBColor)> = Vec::new();
    for trace in view.opening.iter().chain(&view.compliance) {
        if !entries.iter().any(|(label, _)| *label == trace.label) {
            entries.push((trace.label, trace.role.color()));
        }
    }
    if entries.len() < 2 {
        entries.clear();
    }
    let area = with_legend(area, &entries)?;
    let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 / 2);
    // A little room beyond the targets' ranges, so that a trace at a limit stays visible.
    draw_panel(
        &top,
        view,
        "opening y_o (rad)",
        -0.05..FRAC_PI_2 + 0.05,
        &view.opening,
    )?;
    draw_panel(&bottom, view, "compliance y_c", -1.1..1.1, &view.compliance)?;
    area.present()
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &HandStateView<'_>,
    y_label: &str,
    y_range: Range<f64>,
    traces: &[Trace<'_>],
) -> DrawResult<(), DB> {
    let mut chart = ChartBuilder::on(area)
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(44)
        .build_cartesian_2d(view.window_secs.clone(), y_range.clone())?;
    theme::mesh(&mut chart, 13)
        .x_desc("time (s)")
        .y_desc(y_label)
        .x_labels(8)
        .y_labels(5)
        .draw()?;
    let (y_low, y_high) = (y_range.start, y_range.end);
    for gap in &view.gaps {
        let (from, to) = (
            gap.start.max(view.window_secs.start),
            gap.end.min(view.window_secs.end),
        );
        if from < to {
            chart.draw_series(std::iter::once(Rectangle::new(
                [(from, y_low), (to, y_high)],
                theme::GAP.filled(),
            )))?;
        }
    }
    let n_columns = theme::line_columns(area);
    for trace in traces {
        let color = trace.role.color();
        let visible: Vec<(f64, f64)> = trace
            .points
            .iter()
            .copied()
            .filter(|(t, _)| view.window_secs.contains(t))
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
            chart.draw_series(LineSeries::new(
                points,
                color.stroke_width(theme::LINE_WIDTH),
            ))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use plotters_svg::SVGBackend;

    use super::*;

    /// The `points` attribute of every data line (mesh lines are 1 px wide, data lines 2 px).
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
            .collect()
    }

    fn render(view: &HandStateView<'_>) -> String {
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (400, 300)).into_drawing_area();
            draw_hand_state(&area, view).unwrap();
        }
        svg
    }

    #[test]
    fn draws_one_polyline_per_trace_in_its_role_colour() {
        let truth = [(0.0, 0.1), (1.0, 1.2), (2.0, 0.3)];
        let estimate = [(0.0, 0.0), (1.0, 1.0), (2.0, 0.5)];
        let label = [(0.0, 1.0), (2.0, 1.0)];
        let svg = render(&HandStateView {
            window_secs: 0.0..2.0,
            opening: vec![
                Trace {
                    label: "true",
                    role: TraceRole::Truth,
                    points: &truth,
                },
                Trace {
                    label: "estimate",
                    role: TraceRole::Estimate,
                    points: &estimate,
                },
            ],
            compliance: vec![Trace {
                label: "label",
                role: TraceRole::Truth,
                points: &label,
            }],
            gaps: vec![],
        });
        let strokes: Vec<String> = data_lines(&svg)
            .into_iter()
            .map(|(stroke, _)| stroke)
            .collect();
        assert_eq!(strokes, ["#969696", "#141820", "#969696"]);
    }

    #[test]
    fn a_missing_value_breaks_the_line_and_estimates_take_their_feature_set_colour() {
        let points = [(0.0, 0.2), (0.5, f64::NAN), (1.0, 0.4), (1.5, 0.5)];
        let svg = render(&HandStateView {
            window_secs: 0.0..2.0,
            opening: vec![Trace {
                label: "lstm f_emg",
                role: TraceRole::Features(FeatureSet::Emg),
                points: &points,
            }],
            compliance: vec![],
            gaps: vec![],
        });
        let lines = data_lines(&svg);
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert!(
            lines.iter().all(|(stroke, _)| stroke == "#D62728"),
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
            opening: vec![Trace {
                label: "x",
                role: TraceRole::Estimate,
                points: &points,
            }],
            compliance: vec![],
            gaps: vec![],
        });
        let lines = data_lines(&svg);
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].1.split_whitespace().count(), 1, "{:?}", lines[0].1);
    }

    #[test]
    fn a_lost_connection_is_shaded_where_it_is_in_the_window() {
        let points = [(0.0, 0.2), (4.0, 0.4)];
        let view = |gaps| HandStateView {
            window_secs: 0.0..4.0,
            opening: vec![Trace {
                label: "x",
                role: TraceRole::Estimate,
                points: &points,
            }],
            compliance: vec![],
            gaps,
        };
        // GAP's colour, #FDE2C8, once per panel for the gap in the window, never for one outside.
        let shaded = |svg: &str| svg.matches("fill=\"#FDE2C8\"").count();
        assert_eq!(shaded(&render(&view(vec![1.0..2.0, 5.0..6.0]))), 2);
        assert_eq!(shaded(&render(&view(vec![]))), 0);
    }
}
