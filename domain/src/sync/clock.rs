//! When frames fall: at the model's rate, each as soon after the samples it holds as the rule
//! allows (docs/design.md, Streams).
//!
//! A frame at time `t` can only be built once the session clock has passed `t` (every sample is
//! stamped with its arrival, so by then every sample at or before `t` is in). On a plain clock,
//! frame `k` at `start + k / rate`, a sample waits for the next frame: half a frame on average,
//! 10 ms at 50 Hz, before the model even sees it. So when an input stream arrives at the model's
//! rate (the armband's 50 Hz EMG for a 50 Hz model), that stream **paces** the frames: each frame
//! is at the arrival of one of its samples, and is built at that arrival.
//!
//! The paced rule, for frame `k > 0` after frame `k − 1` at `t`, with period `P` and the plain
//! clock's time `g = start + k · P`: the frame is at the pacing stream's first arrival in
//! `(max(t + P/2, g − P), t + 3P/2]`, or, when none arrives there, at `t + P` (built at `t + 3P/2`,
//! once it is sure that none will). Frames follow the device's own rate, drift included; a lost
//! packet makes one frame that holds the sample before it; `g − P` keeps a stream that arrives
//! faster than its nominal rate (the Myo's raw 200 Hz mode) from making more frames than the
//! plain clock. Frame 0 is at `start` in both rules.

use crate::stream::{StreamKind, Timestamp};

/// How close to the model's rate a stream's nominal rate must be for it to pace the frames.
const PACING_TOLERANCE: f64 = 0.05;

/// The stream that paces frames at `rate_hz` from `inputs` (in their order, EMG first): the
/// first whose nominal rate is the model's, within 5 %; `None` for the plain clock.
pub fn pacing_stream(inputs: &[StreamKind], rate_hz: f64) -> Option<StreamKind> {
    inputs
        .iter()
        .copied()
        .find(|kind| ((kind.nominal_rate_hz() - rate_hz) / rate_hz).abs() <= PACING_TOLERANCE)
}

/// The times of a run's frames, one after another, settled by what has arrived.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameClock {
    start: Timestamp,
    period: f64,
    paced: bool,
    next_idx: usize,
    previous: Option<Timestamp>,
}

impl FrameClock {
    /// A clock whose first frame is at `start`, `rate_hz` frames a second, paced by the arrivals
    /// given to [`FrameClock::next`] when `paced`.
    pub fn new(start: Timestamp, rate_hz: f64, paced: bool) -> FrameClock {
        FrameClock {
            start,
            period: 1.0 / rate_hz,
            paced,
            next_idx: 0,
            previous: None,
        }
    }

    /// The first frame's time.
    pub fn start(&self) -> Timestamp {
        self.start
    }

    /// How many frame times have been settled so far.
    pub fn settled(&self) -> usize {
        self.next_idx
    }

    /// The last settled frame's time.
    pub fn previous(&self) -> Option<Timestamp> {
        self.previous
    }

    /// The next frame's time, once what has arrived by `now` settles it; `arrivals` are the
    /// pacing stream's sample times so far, in order (unused by a plain clock). A settled time
    /// is handed out once.
    pub fn next(&mut self, arrivals: &[Timestamp], now: Timestamp) -> Option<Timestamp> {
        let time = match self.previous {
            None => (self.start <= now).then_some(self.start)?,
            Some(previous) if self.paced => {
                let grid = self.start + self.next_idx as f64 * self.period;
                let after = (previous + self.period / 2.0).max(grid - self.period);
                let until = previous + 1.5 * self.period;
                let first = arrivals.partition_point(|&t| t <= after);
                match arrivals.get(first) {
                    Some(&arrival) if arrival <= until => arrival,
                    _ if now >= until => previous + self.period,
                    _ => return None,
                }
            }
            Some(_) => {
                let time = self.start + self.next_idx as f64 * self.period;
                (time <= now).then_some(time)?
            }
        };
        self.previous = Some(time);
        self.next_idx += 1;
        Some(time)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every frame time `clock` settles over `arrivals`, with everything in.
    fn all(mut clock: FrameClock, arrivals: &[f64], end: f64) -> Vec<f64> {
        std::iter::from_fn(|| clock.next(arrivals, f64::INFINITY))
            .take_while(|&t| t <= end)
            .collect()
    }

    fn round(times: &[f64]) -> Vec<f64> {
        times.iter().map(|t| (t * 1e4).round() / 1e4).collect()
    }

    #[test]
    fn the_stream_at_the_models_rate_paces() {
        let inputs = [StreamKind::Emg, StreamKind::Exo];
        assert_eq!(pacing_stream(&inputs, 50.0), Some(StreamKind::Emg));
        assert_eq!(pacing_stream(&inputs, 20.0), Some(StreamKind::Exo));
        assert_eq!(pacing_stream(&[StreamKind::Exo], 50.0), None);
        assert_eq!(pacing_stream(&inputs, 100.0), None);
    }

    #[test]
    fn a_plain_clock_ticks_at_the_rate() {
        let clock = FrameClock::new(1.0, 50.0, false);
        assert_eq!(round(&all(clock, &[], 1.07)), [1.0, 1.02, 1.04, 1.06]);
    }

    #[test]
    fn paced_frames_fall_on_the_arrivals_jitter_and_drift_included() {
        // A 50 Hz stream 0.1 % fast with ±3 ms of jitter.
        let arrivals: Vec<f64> = (0..500)
            .map(|k| 0.007 + k as f64 * 0.02 * 0.999 + 0.003 * ((k * 7 % 5) as f64 - 2.0) / 2.0)
            .collect();
        let times = all(FrameClock::new(arrivals[0], 50.0, true), &arrivals, 9.9);
        assert!(times.len() > 490, "{} frames", times.len());
        assert_eq!(times, arrivals[..times.len()], "one frame per arrival");
    }

    #[test]
    fn a_lost_sample_makes_a_frame_one_period_on() {
        let arrivals = [0.0, 0.02, 0.04, 0.1, 0.12];
        let times = all(FrameClock::new(0.0, 50.0, true), &arrivals, 0.13);
        assert_eq!(round(&times), [0.0, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12]);
    }

    #[test]
    fn a_faster_stream_makes_no_more_frames_than_the_plain_clock() {
        // 200 Hz samples pacing a 50 Hz model: one frame per period, not one per sample (the
        // first frames settle one period ahead of the plain clock, then keep its pace).
        let arrivals: Vec<f64> = (0..400).map(|k| 0.001 + k as f64 * 0.005).collect();
        let times = all(FrameClock::new(0.0, 50.0, true), &arrivals, 1.999);
        assert_eq!(times.len(), 101);
        for pair in times[3..].windows(2) {
            assert!((0.015..=0.025).contains(&(pair[1] - pair[0])), "{pair:?}");
        }
    }

    #[test]
    fn a_frame_waits_until_nothing_can_change_it() {
        let mut clock = FrameClock::new(0.0, 50.0, true);
        assert_eq!(clock.next(&[], -0.001), None, "before the start");
        assert_eq!(clock.next(&[], 0.0), Some(0.0));
        assert_eq!(clock.next(&[], 0.025), None, "a sample may still come");
        assert_eq!(
            clock.next(&[0.026], 0.026),
            Some(0.026),
            "built at its arrival"
        );
        assert_eq!(clock.next(&[0.026], 0.055), None);
        let fallback = clock.next(&[0.026], 0.056).unwrap();
        assert!((fallback - 0.046).abs() < 1e-12, "{fallback}");
    }
}
