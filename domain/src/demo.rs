//! A short, deterministic hand-state trace for the app's landing page. It is drawn, not estimated:
//! the simulator (`sim`) and the worker now exist, and issue #14 replaces this trace with the demo
//! recording played through the demo model.

use std::f64::consts::{FRAC_PI_2, PI};

use crate::chart::{HandStateView, Trace, TraceRole};

/// The exoskeleton's open-close period in the paper's protocol, in seconds.
const CYCLE_SECS: f64 = 10.0;
/// How long each modality lasts in the paper's online run, in seconds.
const MODALITY_SECS: f64 = 30.0;

/// True and estimated opening and compliance, sampled on one clock.
#[derive(Clone, Debug, Default)]
pub struct HandStateTrace {
    /// `(time_secs, y_o)` of the ground truth.
    pub opening_true: Vec<(f64, f64)>,
    /// `(time_secs, ŷ_o)` of an estimate.
    pub opening_estimate: Vec<(f64, f64)>,
    /// `(time_secs, y_c)` of the modality label.
    pub compliance_true: Vec<(f64, f64)>,
    /// `(time_secs, ŷ_c)` of an estimate.
    pub compliance_estimate: Vec<(f64, f64)>,
}

/// Generates `duration_secs` of a session that cycles helping, passive and opposing every 30 s,
/// sampled at `rate_hz`.
pub fn hand_state_trace(duration_secs: f64, rate_hz: f64) -> HandStateTrace {
    let n_samples = (duration_secs * rate_hz).floor() as usize;
    let mut trace = HandStateTrace::default();
    for sample_idx in 0..n_samples {
        let t = sample_idx as f64 / rate_hz;
        // Helping (1), passive (0), opposing (-1), then back.
        let compliance = match ((t / MODALITY_SECS) as usize) % 3 {
            0 => 1.0,
            1 => 0.0,
            _ => -1.0,
        };
        // Opposing hands close less: the range shrinks with stiffness.
        let range = FRAC_PI_2 * (0.75 + 0.2 * compliance);
        let phase = (1.0 - (2.0 * PI * t / CYCLE_SECS).cos()) / 2.0;
        let opening = range * phase;
        // A smooth, deterministic error stands in for a model's estimate.
        let wobble = (1.7 * t).sin() * (0.37 * t).cos();
        trace.opening_true.push((t, opening));
        trace
            .opening_estimate
            .push((t, (opening + 0.08 * wobble).clamp(0.0, FRAC_PI_2)));
        trace.compliance_true.push((t, compliance));
        trace
            .compliance_estimate
            .push((t, (0.8 * compliance + 0.25 * wobble).clamp(-1.0, 1.0)));
    }
    trace
}

/// The chart view of a whole trace.
pub fn view(trace: &HandStateTrace) -> HandStateView<'_> {
    let end_secs = trace.opening_true.last().map_or(1.0, |&(t, _)| t);
    HandStateView {
        window_secs: 0.0..end_secs,
        opening: vec![
            Trace {
                label: "tracker",
                role: TraceRole::Truth,
                points: &trace.opening_true,
            },
            Trace {
                label: "estimate",
                role: TraceRole::Estimate,
                points: &trace.opening_estimate,
            },
        ],
        compliance: vec![
            Trace {
                label: "label",
                role: TraceRole::Truth,
                points: &trace.compliance_true,
            },
            Trace {
                label: "estimate",
                role: TraceRole::Estimate,
                points: &trace.compliance_estimate,
            },
        ],
        gaps: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trace_stays_in_the_targets_ranges_and_cycles_modalities() {
        let trace = hand_state_trace(90.0, 50.0);
        assert_eq!(trace.opening_true.len(), 4500);
        assert!(
            trace
                .opening_estimate
                .iter()
                .all(|&(_, y)| (0.0..=FRAC_PI_2).contains(&y))
        );
        assert!(
            trace
                .compliance_estimate
                .iter()
                .all(|&(_, y)| (-1.0..=1.0).contains(&y))
        );
        let labels: Vec<f64> = [10.0, 40.0, 70.0]
            .iter()
            .map(|&t| trace.compliance_true[(t * 50.0) as usize].1)
            .collect();
        assert_eq!(labels, [1.0, 0.0, -1.0]);
    }
}
