//! The exoskeleton's open-close protocol: the motor's target over time.
//!
//! In the paper the exoskeleton cycles between open and closed every 10 s (docs/design.md, The paper's evaluation). A cycle here
//! closes, holds closed, opens and holds open; each move follows a half cosine, so the target has
//! no jumps in velocity, as a firmware trajectory generator would make it.

use std::f64::consts::PI;

/// The cycle the exoskeleton runs during a sequence.
#[derive(Clone, Debug, PartialEq)]
pub struct Protocol {
    /// Period of one open-close cycle, s. The paper's protocol: 10. Range 4–30.
    pub cycle_secs: f64,
    /// Fraction of the cycle that each move (closing, then opening) takes; the rest of each half
    /// cycle holds the position. Default 0.35. Range 0.1–0.5 (0.5: no hold).
    pub move_fraction: f64,
    /// Motor target when open, rad at the output shaft. Default 0.3.
    pub open_target_rad: f64,
    /// Motor target when closed, rad at the output shaft. Default 3.3: 3 rad of travel, 24 mm of
    /// tendon on the default 8 mm spool. Range: open target + 1.5 to open target + 4.
    pub closed_target_rad: f64,
}

impl Default for Protocol {
    fn default() -> Protocol {
        Protocol {
            cycle_secs: 10.0,
            move_fraction: 0.35,
            open_target_rad: 0.3,
            closed_target_rad: 3.3,
        }
    }
}

impl Protocol {
    /// How closed the cycle is at `time_secs` (0 open, 1 closed), and its rate of change in 1/s.
    /// Each cycle starts open and closes first.
    pub(crate) fn closure(&self, time_secs: f64) -> (f64, f64) {
        let period = self.cycle_secs.max(1e-3);
        let fraction = self.move_fraction.clamp(1e-3, 0.5);
        let u = (time_secs / period).rem_euclid(1.0);
        let (s, closing) = if u < fraction {
            (u / fraction, true)
        } else if u < 0.5 {
            return (1.0, 0.0);
        } else if u < 0.5 + fraction {
            ((u - 0.5) / fraction, false)
        } else {
            return (0.0, 0.0);
        };
        let value = (1.0 - (PI * s).cos()) / 2.0;
        let rate = PI / 2.0 * (PI * s).sin() / (fraction * period);
        if closing {
            (value, rate)
        } else {
            (1.0 - value, -rate)
        }
    }

    /// The motor's target angle (rad) and target speed (rad/s) at `time_secs`.
    pub(crate) fn motor_target(&self, time_secs: f64) -> (f64, f64) {
        let (closure, rate) = self.closure(time_secs);
        let travel = self.closed_target_rad - self.open_target_rad;
        (self.open_target_rad + travel * closure, travel * rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cycle_closes_holds_opens_and_holds() {
        let protocol = Protocol::default();
        let at = |t: f64| protocol.closure(t).0;
        assert_eq!(at(0.0), 0.0);
        assert!((at(1.75) - 0.5).abs() < 1e-12);
        assert_eq!(at(4.0), 1.0);
        assert!((at(6.75) - 0.5).abs() < 1e-12);
        assert_eq!(at(9.0), 0.0);
        assert_eq!(at(10.0), 0.0);
        assert_eq!(protocol.motor_target(4.5), (3.3, 0.0));
        // The rate is the derivative of the closure.
        for t in [0.3, 1.0, 2.9, 5.2, 6.0, 8.1] {
            let h = 1e-5;
            let numeric = (at(t + h) - at(t - h)) / (2.0 * h);
            assert!((numeric - protocol.closure(t).1).abs() < 1e-6, "t {t}");
        }
        // Peak motor speed: 3 rad over 3.5 s with a half-cosine profile.
        let peak = protocol.motor_target(1.75).1;
        assert!((peak - 3.0 * PI / 2.0 / 3.5).abs() < 1e-9, "peak {peak}");
    }
}
