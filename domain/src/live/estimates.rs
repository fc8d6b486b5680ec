//! A live session's estimates as they come back from the model: kept for the last
//! [`LIVE_MEMORY_SECS`](crate::live::LIVE_MEMORY_SECS) (for the chart and an export of the
//! recent past; a recording run through the model gives the rest), and shown as a chart over a
//! sliding window, with the delay from each frame's new input sample to its drawn estimate.

use std::ops::Range;

use handscope_locale::Locale;

use crate::chart::{HandStateView, Trace, TraceRole};
use crate::recording::Modality;
use crate::stream::Timestamp;
use crate::units::AngleUnit;

/// How many recent delays the median and 99th percentile look back over.
const DELAY_WINDOW: usize = 500;

/// The estimates of a live run's recent frames, in frame order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LiveEstimates {
    /// Each frame's time.
    pub times: Vec<Timestamp>,
    /// Each frame's `[y_o, y_c]`; NaN for a frame with a gap.
    pub values: Vec<[f32; 2]>,
    opening: Vec<(f64, f64)>,
    compliance: Vec<(f64, f64)>,
    truth_opening: Vec<(f64, f64)>,
    truth_compliance: Vec<(f64, f64)>,
    /// Frames estimated in all, forgotten or not.
    estimated: usize,
    /// The new input's arrival of each estimate not yet drawn that has one.
    undrawn: Vec<Timestamp>,
    /// From a frame's newest input sample to its estimate on the chart, in seconds.
    delays: std::collections::VecDeque<f64>,
}

impl LiveEstimates {
    /// Appends the estimates of frames at `times`, whose new input samples arrived at
    /// `newest_inputs` (`None` for a frame with none, whose delay is not measured;
    /// [`LiveFrames`](crate::live::LiveFrames)). Returns how many were appended.
    pub fn push(
        &mut self,
        times: &[Timestamp],
        newest_inputs: &[Option<Timestamp>],
        values: &[[f32; 2]],
    ) -> usize {
        for (&time, value) in times.iter().zip(values) {
            self.times.push(time);
            self.values.push(*value);
            if value.iter().all(|v| v.is_finite()) {
                self.opening.push((time, f64::from(value[0])));
                self.compliance.push((time, f64::from(value[1])));
            }
        }
        self.undrawn.extend(newest_inputs.iter().flatten());
        let added = times.len().min(values.len());
        self.estimated += added;
        added
    }

    /// The chart was drawn at `now` with every estimate so far: their delays are measured.
    pub fn drawn(&mut self, now: Timestamp) {
        for arrival in self.undrawn.drain(..) {
            if self.delays.len() == DELAY_WINDOW {
                self.delays.pop_front();
            }
            self.delays.push_back(now - arrival);
        }
    }

    /// Forgets the estimates and ground truth of frames before `time`.
    pub fn forget_before(&mut self, time: Timestamp) {
        let frames = self.times.partition_point(|&t| t < time);
        self.times.drain(..frames);
        self.values.drain(..frames);
        for points in [
            &mut self.opening,
            &mut self.compliance,
            &mut self.truth_opening,
            &mut self.truth_compliance,
        ] {
            let before = points.partition_point(|p| p.0 < time);
            points.drain(..before);
        }
    }

    /// Adds a ground-truth sample (a simulated patient's hand tracker and modality), drawn
    /// beside the estimates.
    pub fn push_truth(&mut self, time: Timestamp, opening: f32, compliance: f32) {
        self.truth_opening.push((time, f64::from(opening)));
        self.truth_compliance.push((time, f64::from(compliance)));
    }

    /// Number of frames kept (with a gap or not).
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Frames estimated in all, including those forgotten.
    pub fn estimated(&self) -> usize {
        self.estimated
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// The latest frame with an estimate: its time and `[y_o, y_c]`.
    pub fn latest(&self) -> Option<(Timestamp, [f32; 2])> {
        self.opening
            .last()
            .zip(self.compliance.last())
            .map(|(&(time, y_o), &(_, y_c))| (time, [y_o as f32, y_c as f32]))
    }

    /// The median and 99th percentile of the recent delays from a frame's new input sample
    /// to its estimate drawn, in seconds.
    pub fn delay_percentiles(&self) -> Option<(f64, f64)> {
        let mut sorted: Vec<f64> = self.delays.iter().copied().collect();
        sorted.sort_by(f64::total_cmp);
        let at = |q: f64| sorted[((sorted.len() - 1) as f64 * q).round() as usize];
        (!sorted.is_empty()).then(|| (at(0.5), at(0.99)))
    }

    /// Writes one row per frame, `time_s,y_o_hat,y_c_hat`, at full precision (a frame with a gap
    /// has empty estimates): the columns `handscope predict` writes for the same frames.
    pub fn write_csv(&self, mut writer: impl std::io::Write) -> std::io::Result<()> {
        writeln!(writer, "time_s,y_o_hat,y_c_hat")?;
        for (time, value) in self.times.iter().zip(&self.values) {
            let cell = |v: f32| {
                if v.is_finite() {
                    v.to_string()
                } else {
                    String::new()
                }
            };
            writeln!(writer, "{time},{},{}", cell(value[0]), cell(value[1]))?;
        }
        writer.flush()
    }

    /// The chart of the `window_secs` ending at `now`, with `gaps` (where a device was lost)
    /// shaded, the opening in `angles` and its texts in `locale`.
    pub fn view<'a>(
        &'a self,
        now: Timestamp,
        window_secs: f64,
        gaps: Vec<std::ops::Range<Timestamp>>,
        angles: AngleUnit,
        locale: Locale,
    ) -> HandStateView<'a> {
        let window = now - window_secs..now;
        let with_truth = |estimate: &'a [(f64, f64)], truth: &'a [(f64, f64)], truth_label| {
            let mut traces = Vec::new();
            if !truth.is_empty() {
                traces.push(trace(truth, &window, truth_label, TraceRole::Truth));
            }
            let label = locale.t("chart-estimate");
            traces.push(trace(estimate, &window, label, TraceRole::Estimate));
            traces
        };
        let tracker = locale.t("chart-tracker-truth");
        let label = locale.t("chart-label-truth");
        HandStateView {
            opening: with_truth(&self.opening, &self.truth_opening, tracker),
            compliance: with_truth(&self.compliance, &self.truth_compliance, label),
            window_secs: window,
            gaps,
            angles,
            locale,
        }
    }
}

/// The modality a compliance estimate is nearest to: opposing below -1/3, helping above 1/3,
/// passive between (a reader is told it in words by [`Modality::label`]).
pub fn nearest_modality(y_c: f32) -> Modality {
    if y_c > 1.0 / 3.0 {
        Modality::Helping
    } else if y_c < -1.0 / 3.0 {
        Modality::Opposing
    } else {
        Modality::Passive
    }
}

fn trace<'a>(
    points: &'a [(f64, f64)],
    window: &Range<f64>,
    label: String,
    role: TraceRole,
) -> Trace<'a> {
    // One point either side of the window, so lines reach its edges.
    let first = points
        .partition_point(|p| p.0 < window.start)
        .saturating_sub(1);
    let last = (points.partition_point(|p| p.0 <= window.end) + 1).min(points.len());
    Trace {
        label,
        role,
        points: &points[first..last.max(first)],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_every_frame_and_draws_those_with_an_estimate_in_the_window() {
        let mut estimates = LiveEstimates::default();
        let times: Vec<f64> = (0..100).map(|idx| f64::from(idx) * 0.1).collect();
        let values: Vec<[f32; 2]> = (0..100)
            .map(|idx| {
                if idx == 95 {
                    [f32::NAN; 2]
                } else {
                    [idx as f32 / 100.0, 0.5]
                }
            })
            .collect();
        // Each frame's newest input arrived 5 ms before the frame's time.
        let inputs: Vec<Option<f64>> = times.iter().map(|t| Some(t - 0.005)).collect();
        assert_eq!(
            estimates.push(&times[..50], &inputs[..50], &values[..50]),
            50
        );
        assert_eq!(estimates.delay_percentiles(), None, "none drawn yet");
        estimates.drawn(4.91);
        assert_eq!(
            estimates.push(&times[50..], &inputs[50..], &values[50..]),
            50
        );
        estimates.drawn(9.93);
        assert_eq!(estimates.len(), 100);
        assert_eq!(estimates.latest(), Some((9.9, [0.99, 0.5])));
        let view = estimates.view(9.95, 2.0, Vec::new(), AngleUnit::Degrees, Locale::En);
        assert_eq!(view.opening.len(), 1, "no ground truth, no truth trace");
        let points = view.opening[0].points;
        assert_eq!(
            points.first().unwrap().0,
            7.9,
            "one point before the window"
        );
        assert_eq!(
            points.len(),
            20,
            "7.9 to 9.9, without the frame that had a gap"
        );
        estimates.push_truth(9.0, 0.5, -1.0);
        let view = estimates.view(9.95, 2.0, Vec::new(), AngleUnit::Degrees, Locale::En);
        assert_eq!(
            (
                view.opening.len(),
                view.compliance[0].points,
                view.compliance[0].role
            ),
            (2, &[(9.0, -1.0)][..], TraceRole::Truth)
        );

        let mut csv = Vec::new();
        estimates.write_csv(&mut csv).unwrap();
        let csv = String::from_utf8(csv).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "time_s,y_o_hat,y_c_hat");
        assert_eq!(lines[2], "0.1,0.01,0.5");
        assert_eq!(lines[96], "9.5,,");
        assert_eq!(
            [0.9, 0.1, -0.5].map(nearest_modality),
            [Modality::Helping, Modality::Passive, Modality::Opposing]
        );
        // From each newest input to the chart that first showed its estimate: the first
        // batch's 50 delays from 4.915 s down to 0.015 s, the second's from 4.935 s to 0.035 s.
        let (median, p99) = estimates.delay_percentiles().unwrap();
        assert!((median - 2.485).abs() < 0.11, "median {median}");
        assert!((p99 - 4.935).abs() < 0.11, "p99 {p99}");

        // Forgetting keeps the frames from 5 s on, with their ground truth.
        estimates.forget_before(5.0);
        assert_eq!((estimates.len(), estimates.estimated()), (50, 100));
        assert_eq!(estimates.times.first(), Some(&5.0));
        assert_eq!(estimates.latest(), Some((9.9, [0.99, 0.5])));
        let view = estimates.view(9.95, 10.0, Vec::new(), AngleUnit::Degrees, Locale::En);
        assert_eq!(
            view.opening[0].points,
            &[(9.0, 0.5)][..],
            "the truth at 9 s kept"
        );
        assert_eq!(view.opening[1].points.first().unwrap().0, 5.0);
        estimates.forget_before(9.5);
        assert_eq!(
            estimates
                .view(9.95, 10.0, Vec::new(), AngleUnit::Degrees, Locale::En)
                .opening
                .len(),
            1,
            "truth forgotten"
        );
    }
}
