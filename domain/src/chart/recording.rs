//! The recording chart: every stream of a recording on one shared time axis, with modality
//! segments shaded and markers drawn.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::decimate::decimate_min_max;
use super::theme;
use crate::recording::Recording;
use crate::stream::{Stream, StreamKind};

/// A recording and the time range to show.
#[derive(Clone, Debug)]
pub struct RecordingView<'a> {
    /// The recording.
    pub recording: &'a Recording,
    /// The visible time range, in seconds of the recording's clock.
    pub window_secs: Range<f64>,
}

impl<'a> RecordingView<'a> {
    /// The whole recording.
    pub fn whole(recording: &'a Recording) -> RecordingView<'a> {
        let (start, end) = recording.time_span().unwrap_or((0.0, 1.0));
        RecordingView {
            recording,
            window_secs: start..end.max(start + 1e-3),
        }
    }
}

/// One panel: which stream and channels it shows, its label and value range.
struct Panel {
    kind: StreamKind,
    channels: Range<usize>,
    label: &'static str,
}

const PANELS: [Panel; 4] = [
    Panel {
        kind: StreamKind::Emg,
        channels: 0..8,
        label: "EMG envelope",
    },
    Panel {
        kind: StreamKind::Exo,
        channels: 0..1,
        label: "motor position (rad)",
    },
    Panel {
        kind: StreamKind::Exo,
        channels: 1..2,
        label: "motor current (A)",
    },
    Panel {
        kind: StreamKind::Tracker,
        channels: 0..1,
        label: "opening y_o (rad)",
    },
];

/// Draws one panel per stream channel group (EMG, motor position, motor current, opening) that
/// the recording has, stacked on one time axis.
pub fn draw_recording<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &RecordingView<'_>,
) -> DrawResult<(), DB> {
    area.fill(&theme::BACKGROUND)?;
    let panels: Vec<(&Panel, &Stream)> = PANELS
        .iter()
        .filter_map(|panel| Some((panel, view.recording.stream(panel.kind)?)))
        .filter(|(_, stream)| !stream.is_empty())
        .collect();
    if panels.is_empty() {
        return area.present();
    }
    let rows = area.split_evenly((panels.len(), 1));
    for ((panel, stream), row) in panels.into_iter().zip(&rows) {
        draw_panel(row, view, panel, stream)?;
    }
    area.present()
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &RecordingView<'_>,
    panel: &Panel,
    stream: &Stream,
) -> DrawResult<(), DB> {
    let n_columns = theme::line_columns(area);
    let series: Vec<Vec<(f64, f64)>> = panel
        .channels
        .clone()
        .map(|channel| {
            decimate_min_max(
                stream.times(),
                stream.channel(channel),
                &view.window_secs,
                n_columns,
            )
        })
        .collect();
    let (low, high) = series
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(_, v)| {
            (lo.min(v), hi.max(v))
        });
    let (low, high) = if low < high {
        (low, high)
    } else {
        (low - 1.0, low + 1.0)
    };
    let pad = (high - low) * 0.05;
    let mut chart = ChartBuilder::on(area)
        .margin(6)
        .x_label_area_size(22)
        .y_label_area_size(56)
        .build_cartesian_2d(view.window_secs.clone(), (low - pad)..(high + pad))?;
    theme::mesh(&mut chart, 12)
        .y_desc(panel.label)
        .x_labels(10)
        .y_labels(4)
        .draw()?;
    let (y_low, y_high) = (low - pad, high + pad);
    for segment in &view.recording.segments {
        let color = theme::modality_fill(segment.modality);
        chart.draw_series([Rectangle::new(
            [(segment.start, y_low), (segment.end, y_high)],
            color.filled(),
        )])?;
    }
    for marker in &view.recording.markers {
        let line = [(marker.time, y_low), (marker.time, y_high)];
        chart.draw_series([PathElement::new(line, theme::MARKER.stroke_width(1))])?;
    }
    for (channel_idx, points) in series.into_iter().enumerate() {
        let color = theme::channel_color(channel_idx);
        chart.draw_series(LineSeries::new(points, color.stroke_width(1)))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use plotters_svg::SVGBackend;

    use super::*;
    use crate::recording::{Marker, Modality, Segment};

    #[test]
    fn draws_a_panel_per_stream_with_segments_and_markers() {
        let mut exo = Stream::new(StreamKind::Exo);
        let mut tracker = Stream::new(StreamKind::Tracker);
        for idx in 0..200 {
            let t = idx as f64 * 0.05;
            exo.push(t, &[(t.sin()) as f32, 0.2]).unwrap();
            tracker.push(t, &[(t.cos().abs()) as f32]).unwrap();
        }
        let recording = Recording {
            streams: [(StreamKind::Exo, exo), (StreamKind::Tracker, tracker)].into(),
            segments: vec![Segment {
                start: 1.0,
                end: 4.0,
                modality: Modality::Opposing,
            }],
            markers: vec![Marker {
                time: 2.5,
                label: "cue".into(),
            }],
            ..Recording::default()
        };
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (800, 600)).into_drawing_area();
            draw_recording(&area, &RecordingView::whole(&recording)).unwrap();
        }
        for label in [
            "motor position (rad)",
            "motor current (A)",
            "opening y_o (rad)",
        ] {
            assert!(svg.contains(label), "{label} panel missing");
        }
        assert!(!svg.contains("EMG envelope"), "no EMG stream, no EMG panel");
        let opposing = theme::modality_fill(Modality::Opposing).to_rgba();
        let fill = format!("#{:02X}{:02X}{:02X}", opposing.0, opposing.1, opposing.2);
        assert_eq!(
            svg.matches(&fill).count(),
            3,
            "one segment rectangle per panel"
        );
    }
}
