//! The hand tracker (the paper's Meta Quest 3 headset): the opening degree at 90 Hz, with noise,
//! clock jitter and short tracking losses.
//!
//! The tracker sees the simulated joints and reports their mean flexion (see `hand`), plus two
//! errors: white noise per frame and a slowly wandering error (a first-order autoregressive
//! process), as a camera-based pose fit makes. Now and then it loses the hand for a fraction of a
//! second and reports nothing; a closed hand hides its fingers, so losses start more often the more
//! closed the hand is. Reported values are clipped to [0, π/2].
//!
//! With the occlusion effect on, the fit also underestimates the flexion of a closing hand, whose
//! fingers hide each other and are partly covered by the exoskeleton, and grows noisier there;
//! how much depends on the head's view of the hand, which wanders as the user moves their head.
//! Camera-based hand tracking is least accurate under such self-occlusion (Abdlkarim et al.,
//! 2024, measured the Quest 2's); the sizes here are assumed. With the jitter effect on, the fit
//! wanders about the true pose by as much as such a tracker's: Abdlkarim et al. found fingertip
//! errors of about a centimetre, a tenth of a radian over a finger's length, part of it steady.

use std::f64::consts::FRAC_PI_2;

use super::clock::{Clock, ClockParams};
use super::effects::Effects;
use rand::{RngCore, SeedableRng};

use super::random::{SimRng, chance, derive_seed, normal, uniform};

/// The tracker as a device.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackerParams {
    /// Frame rate, Hz. The paper's headset: 90.
    pub rate_hz: f64,
    /// Standard deviation of the per-frame error of the opening, rad. Range 0–0.03.
    pub white_noise_rad: f64,
    /// Standard deviation of the slowly wandering error, rad. Range 0–0.05.
    pub drift_noise_rad: f64,
    /// Correlation time of the wandering error, s. Range 0.1–1.
    pub drift_secs: f64,
    /// Rate at which tracking losses start with the hand open, per second. Range 0–0.2.
    pub loss_rate_per_s: f64,
    /// How many times more often losses start with the hand closed; the rate grows linearly
    /// with the opening in between. Range 1–10.
    pub closed_loss_factor: f64,
    /// Shortest tracking loss, s. Range 0.05–0.2.
    pub loss_min_secs: f64,
    /// Longest tracking loss, s (durations are uniform in between). Range 0.2–1.
    pub loss_max_secs: f64,
    /// How much the tracker underestimates the flexion of a fist the fingers and the
    /// exoskeleton hide, rad; it grows with the square of the closure and with the view (below).
    /// Default 0.15. Range 0–0.3.
    pub occlusion_bias_rad: f64,
    /// Extra per-frame error at the fist, rad (standard deviation, in proportion to the
    /// closure). Default 0.04. Range 0–0.08.
    pub occlusion_noise_rad: f64,
    /// Relative variation of the occlusion with the head's view of the hand (standard deviation
    /// of a first-order autoregressive factor). Default 0.5. Range 0–1.
    pub view_variation: f64,
    /// Correlation time of the view (the head moves), s. Default 3. Range 1–10.
    pub view_secs: f64,
    /// The hand model's fit error about the true pose at the Quest's accuracy, rad (standard
    /// deviation of a first-order autoregressive error, on top of `drift_noise_rad`).
    /// Default 0.07. Range 0–0.12.
    pub fit_error_rad: f64,
    /// Its correlation time, s. Default 0.8. Range 0.2–2.
    pub fit_error_secs: f64,
    /// Rate of the camera frames the poses come from, Hz; the 90 Hz stream repeats the latest.
    /// Default 30 (the Quest's default hand-tracking mode).
    pub camera_hz: f64,
    /// Delay from the hand's movement to the reported pose, s. Default 0.045.
    pub latency_secs: f64,
    /// The headset's clock and link.
    pub clock: ClockParams,
}

impl Default for TrackerParams {
    fn default() -> TrackerParams {
        TrackerParams {
            rate_hz: 90.0,
            white_noise_rad: 0.01,
            drift_noise_rad: 0.02,
            drift_secs: 0.3,
            loss_rate_per_s: 0.04,
            closed_loss_factor: 4.0,
            loss_min_secs: 0.1,
            loss_max_secs: 0.6,
            occlusion_bias_rad: 0.15,
            occlusion_noise_rad: 0.04,
            view_variation: 0.5,
            view_secs: 3.0,
            fit_error_rad: 0.07,
            fit_error_secs: 0.8,
            camera_hz: 30.0,
            latency_secs: 0.045,
            clock: ClockParams {
                drift_ppm: 50.0,
                jitter_secs: 0.0005,
            },
        }
    }
}

/// A running tracker.
#[derive(Clone, Debug)]
pub(crate) struct Tracker {
    drift_rad: f64,
    drift_keep: f64,
    lost_until_secs: f64,
    frame_secs: f64,
    effects: Effects,
    view: f64,
    view_keep: f64,
    fit_error_rad: f64,
    fit_error_keep: f64,
    clock: Clock,
    rng: SimRng,
    view_rng: SimRng,
    fit_rng: SimRng,
}

impl Tracker {
    /// A tracker drawing its errors from `rng`, with the occlusion and fit errors `effects`
    /// switch on.
    pub(crate) fn new(params: &TrackerParams, effects: Effects, mut rng: SimRng) -> Tracker {
        let frame_secs = 1.0 / params.rate_hz;
        let mut view_rng = SimRng::seed_from_u64(derive_seed(rng.next_u64(), &[1]));
        let mut fit_rng = SimRng::seed_from_u64(derive_seed(rng.next_u64(), &[2]));
        Tracker {
            drift_rad: params.drift_noise_rad * normal(&mut rng),
            drift_keep: (-frame_secs / params.drift_secs.max(1e-6)).exp(),
            lost_until_secs: f64::NEG_INFINITY,
            frame_secs,
            effects,
            view: params.view_variation * normal(&mut view_rng),
            view_keep: (-frame_secs / params.view_secs.max(1e-6)).exp(),
            fit_error_rad: params.fit_error_rad * normal(&mut fit_rng),
            fit_error_keep: (-frame_secs / params.fit_error_secs.max(1e-6)).exp(),
            clock: Clock::new(&params.clock, params.rate_hz, &mut rng),
            rng,
            view_rng,
            fit_rng,
        }
    }

    /// When the next frame is taken, s.
    pub(crate) fn next_instant(&self) -> f64 {
        self.clock.next_instant()
    }

    /// The instant whose pose the next frame reports: with the latency effect, that of the
    /// latest camera frame processed by then; otherwise the frame's own.
    pub(crate) fn next_pose_instant(&self, params: &TrackerParams) -> f64 {
        let instant = self.next_instant();
        if !self.effects.tracker_latency {
            return instant;
        }
        let seen = instant - params.latency_secs;
        (seen * params.camera_hz).floor() / params.camera_hz.max(1e-3)
    }

    /// Takes the frame that is due with the hand's true opening `opening_rad`; returns its
    /// timestamp and reported opening unless the hand is lost.
    pub(crate) fn sample(
        &mut self,
        params: &TrackerParams,
        opening_rad: f64,
    ) -> Option<(f64, f32)> {
        let instant = self.clock.next_instant();
        self.clock.advance();
        let keep = self.drift_keep;
        self.drift_rad = keep * self.drift_rad
            + (1.0 - keep * keep).sqrt() * params.drift_noise_rad * normal(&mut self.rng);
        // Each error wanders on its own random stream, only while its effect is on.
        if self.effects.occlusion {
            let view_keep = self.view_keep;
            self.view = view_keep * self.view
                + (1.0 - view_keep * view_keep).sqrt()
                    * params.view_variation
                    * normal(&mut self.view_rng);
        }
        if self.effects.tracker_jitter {
            let fit_keep = self.fit_error_keep;
            self.fit_error_rad = fit_keep * self.fit_error_rad
                + (1.0 - fit_keep * fit_keep).sqrt()
                    * params.fit_error_rad
                    * normal(&mut self.fit_rng);
        }
        if instant < self.lost_until_secs {
            return None;
        }
        let closed = (opening_rad / FRAC_PI_2).clamp(0.0, 1.0);
        let rate = params.loss_rate_per_s * (1.0 + (params.closed_loss_factor - 1.0) * closed);
        if chance(&mut self.rng, rate * self.frame_secs) {
            let secs = uniform(
                &mut self.rng,
                (
                    params.loss_min_secs,
                    params.loss_max_secs.max(params.loss_min_secs),
                ),
            );
            self.lost_until_secs = instant + secs;
            return None;
        }
        let mut reported =
            opening_rad + self.drift_rad + params.white_noise_rad * normal(&mut self.rng);
        if self.effects.tracker_jitter {
            reported += self.fit_error_rad;
        }
        if self.effects.occlusion {
            let hidden_noise = params.occlusion_noise_rad * closed * normal(&mut self.view_rng);
            let hidden = params.occlusion_bias_rad * closed * closed * (1.0 + self.view).max(0.0);
            reported += hidden_noise - hidden;
        }
        Some((
            self.clock.stamp(instant, &mut self.rng),
            reported.clamp(0.0, FRAC_PI_2) as f32,
        ))
    }
}

/// The hand's recent openings, one per physics step, for a tracker that reports them late.
#[derive(Clone, Debug, Default)]
pub(crate) struct PoseHistory {
    poses: std::collections::VecDeque<(f64, f64)>,
}

impl PoseHistory {
    /// How far back the history reaches, s: the latency and a camera frame, with margin.
    const SPAN_SECS: f64 = 0.2;

    /// Records the opening at `time_secs`, forgetting what is older than the span.
    pub(crate) fn push(&mut self, time_secs: f64, opening_rad: f64) {
        self.poses.push_back((time_secs, opening_rad));
        while self
            .poses
            .front()
            .is_some_and(|&(time, _)| time < time_secs - Self::SPAN_SECS)
        {
            self.poses.pop_front();
        }
    }

    /// The latest opening recorded at or before `time_secs` (the oldest one if none is).
    pub(crate) fn at(&self, time_secs: f64) -> f64 {
        self.poses
            .iter()
            .rev()
            .find(|&&(time, _)| time <= time_secs)
            .or(self.poses.front())
            .map_or(0.0, |&(_, opening)| opening)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::random::rng;

    #[test]
    fn frames_at_90_hz_with_noise_and_short_losses() {
        let params = TrackerParams::default();
        let mut tracker = Tracker::new(&params, Effects::none(), rng(8));
        let secs = 600.0;
        let mut frames = Vec::new();
        while tracker.next_instant() < secs {
            if let Some(frame) = tracker.sample(&params, 0.8) {
                frames.push(frame);
            }
        }
        let expected = 90.0 * secs;
        // Losses: 0.04/s × (1 + 3 × 0.51) ≈ 0.1/s, 0.35 s each: about 3.5 % of frames.
        let received = frames.len() as f64 / expected;
        assert!(received > 0.94 && received < 0.985, "received {received}");
        let gaps: Vec<f64> = frames
            .windows(2)
            .map(|w| w[1].0 - w[0].0)
            .filter(|&gap| gap > 0.05)
            .collect();
        assert!(gaps.len() > 30 && gaps.len() < 90, "{} gaps", gaps.len());
        assert!(gaps.iter().all(|&gap| gap < 0.62), "{gaps:?}");
        let n = frames.len() as f64;
        let mean = frames
            .iter()
            .map(|&(_, value)| f64::from(value))
            .sum::<f64>()
            / n;
        let sd = (frames
            .iter()
            .map(|&(_, value)| (f64::from(value) - mean).powi(2))
            .sum::<f64>()
            / n)
            .sqrt();
        assert!((mean - 0.8).abs() < 0.01, "mean {mean}");
        let expected_sd = (0.01f64.powi(2) + 0.02f64.powi(2)).sqrt();
        assert!((sd - expected_sd).abs() < 0.003, "sd {sd}");
    }
}
