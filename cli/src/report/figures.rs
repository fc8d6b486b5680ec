//! The report's figures, drawn as SVG by the shared chart code: bars with error bars per table
//! (like the paper's result figures), and estimates against ground truth over time.

use anyhow::{Result, anyhow};
use handscope_domain::chart::{
    Bar, BarSeries, BarsView, HandStateView, Trace, TraceRole, draw_bars, draw_hand_state,
};
use handscope_domain::features::FeatureSet;
use handscope_domain::units::AngleUnit;
use handscope_locale::Locale;
use handscope_trainer::ModelKind;
use handscope_trainer::evaluate::{Evaluation, Spread, TARGETS, Table, Traces};
use plotters::prelude::*;
use plotters_svg::SVGBackend;

/// One figure: its file name under `figures/`, its caption and its SVG text.
pub struct Figure {
    /// The table it belongs to, for bar figures.
    pub table: Option<Table>,
    /// E.g. `cross-validation.svg`.
    pub file_name: String,
    /// What it shows.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
}

/// Every figure of the report.
pub fn draw(evaluation: &Evaluation) -> Result<Vec<Figure>> {
    let mut figures = Vec::new();
    for table in Table::ALL {
        if let Some(figure) = bars(evaluation, table)? {
            figures.push(figure);
        }
    }
    for traces in &evaluation.later_day_traces {
        let modality = traces.modality.map_or("mixed", |m| m.name());
        figures.push(Figure {
            table: None,
            file_name: format!("later-day-{modality}.svg"),
            caption: format!(
                "{}'s later-day {modality} sequence ({}): ground truth (grey) and the fold-averaged estimates per feature set",
                traces.patient, traces.recording
            ),
            svg: hand_state(traces)?,
        });
    }
    for traces in &evaluation.online_traces {
        figures.push(Figure {
            table: None,
            file_name: "online.svg".to_owned(),
            caption: format!(
                "{}'s online run ({}), switching modality: ground truth (grey) and the estimate of the model trained on their first day",
                traces.patient, traces.recording
            ),
            svg: hand_state(traces)?,
        });
    }
    Ok(figures)
}

/// R² and RMSE of both targets as four bar panels, models down the side, feature sets in colour.
fn bars(evaluation: &Evaluation, table: Table) -> Result<Option<Figure>> {
    let rows: Vec<_> = evaluation
        .rows
        .iter()
        .filter(|r| r.table == table)
        .collect();
    if rows.is_empty() {
        return Ok(None);
    }
    let kinds: Vec<ModelKind> = ModelKind::ALL
        .into_iter()
        .filter(|kind| rows.iter().any(|r| r.kind == *kind))
        .collect();
    let sets: Vec<FeatureSet> = FeatureSet::ALL
        .into_iter()
        .filter(|set| rows.iter().any(|r| r.features == *set))
        .collect();
    let panel = |metric: &str,
                 target: usize,
                 pick: fn(&handscope_trainer::evaluate::Row, usize) -> Spread| {
        let series: Vec<BarSeries> = sets
            .iter()
            .map(|&features| BarSeries {
                features,
                bars: kinds
                    .iter()
                    .map(|&kind| {
                        let row = rows
                            .iter()
                            .find(|r| r.kind == kind && r.features == features)?;
                        let spread = pick(row, target);
                        Some(Bar {
                            mean: spread.mean,
                            interval: spread.interval,
                        })
                    })
                    .collect(),
            })
            .collect();
        let values = series
            .iter()
            .flat_map(|s| s.bars.iter().flatten())
            .flat_map(|bar| {
                [
                    bar.mean,
                    bar.interval.map_or(bar.mean, |i| i.0),
                    bar.interval.map_or(bar.mean, |i| i.1),
                ]
            });
        let (low, high) = values.fold((0.0_f64, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let range = if metric == "R²" {
            low.max(-1.0)..1.0
        } else {
            0.0..(high * 1.1).max(0.05)
        };
        (format!("{metric} of {}", TARGETS[target]), series, range)
    };
    let panels = [
        panel("R²", 0, |row, t| row.r2[t]),
        panel("RMSE", 0, |row, t| row.rmse[t]),
        panel("R²", 1, |row, t| row.r2[t]),
        panel("RMSE", 1, |row, t| row.rmse[t]),
    ];
    let groups: Vec<&str> = kinds.iter().map(|k| k.name()).collect();
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (900, 620)).into_drawing_area();
        for (cell, (title, series, value_range)) in area.split_evenly((2, 2)).iter().zip(panels) {
            let view = BarsView {
                title: &title,
                groups: groups.clone(),
                series,
                value_range,
            };
            draw_bars(cell, &view)
                .map_err(|e| anyhow!("drawing the {} bars: {e}", table.name()))?;
        }
        area.present()
            .map_err(|e| anyhow!("drawing the {} bars: {e}", table.name()))?;
    }
    let level = (evaluation.interval_level * 100.0).round();
    Ok(Some(Figure {
        table: Some(table),
        file_name: format!("{}.svg", table.name().replace(' ', "-")),
        caption: format!(
            "{}: R² and RMSE per target, model and feature set, mean over patients with {level} % intervals",
            table.name()
        ),
        svg,
    }))
}

/// `(time, value)` points of y_o and of y_c.
type TargetPoints = [Vec<(f64, f64)>; 2];

/// Opening above compliance over the recording, truth and every estimate.
fn hand_state(traces: &Traces) -> Result<String> {
    let points = |values: &[[f32; 2]], target: usize| -> Vec<(f64, f64)> {
        traces
            .times
            .iter()
            .zip(values)
            .map(|(&t, v)| (t, f64::from(v[target])))
            .collect()
    };
    let truth = [points(&traces.truth, 0), points(&traces.truth, 1)];
    let estimates: Vec<(String, FeatureSet, TargetPoints)> = traces
        .estimates
        .iter()
        .map(|e| {
            let label = format!("{} {}", e.kind.name(), e.features);
            (
                label,
                e.features,
                [points(&e.values, 0), points(&e.values, 1)],
            )
        })
        .collect();
    let panel = |target: usize| -> Vec<Trace<'_>> {
        let mut panel = vec![Trace {
            label: Locale::En.t(["chart-tracker-truth", "chart-label-truth"][target]),
            role: TraceRole::Truth,
            points: &truth[target],
        }];
        panel.extend(estimates.iter().map(|(label, features, points)| Trace {
            label: label.clone(),
            role: TraceRole::Features(*features),
            points: &points[target],
        }));
        panel
    };
    let end = traces.times.last().copied().unwrap_or(1.0).max(1e-3);
    let view = HandStateView {
        window_secs: 0.0..end,
        opening: panel(0),
        compliance: panel(1),
        gaps: Vec::new(),
        // In the paper's unit, as the report's scores are.
        angles: AngleUnit::Radians,
        locale: Locale::En,
    };
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (900, 420)).into_drawing_area();
        draw_hand_state(&area, &view).map_err(|e| anyhow!("drawing {}: {e}", traces.recording))?;
    }
    Ok(svg)
}
