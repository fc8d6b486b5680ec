//! Muscle fatigue over a session: each muscle group's force capacity falls while it works and
//! recovers while it rests.
//!
//! A fatigue level `F` in [0, 1) per group (flexors, extensors) follows
//! `dF/dt = a (1 − F) / τ_fatigue − (1 − a) F / τ_recovery` with `a` the group's activation, a
//! two-state reduction of compartment models of fatigue such as Xia and Frey Law (2008). A
//! fatigued group gives `1 − F` of its strength for the same drive, so the user needs more drive
//! (and shows more EMG) for the same torque; and its EMG spectrum compresses towards lower
//! frequencies (the median frequency falls with fatigue: De Luca, 1984), which the armband
//! sees as a slower, more correlated raw signal (see `armband`).

use super::random::{SimRng, uniform};

/// How fast a user's muscles tire and recover.
#[derive(Clone, Debug, PartialEq)]
pub struct FatigueParams {
    /// Time constant of fatigue at full activation, s. Range 150–500 (30 % activation held for a
    /// minute tires a group by about 4–11 %).
    pub fatigue_secs: f64,
    /// Time constant of recovery at rest, s. Range 60–240.
    pub recovery_secs: f64,
    /// Relative fall of the EMG's median frequency per unit of fatigue. Range 0.8–1.6 (a group
    /// tired by 20 % slows its EMG by 16–32 %).
    pub frequency_drop: f64,
}

impl FatigueParams {
    /// Fatigue parameters drawn from the documented ranges.
    pub(crate) fn draw(rng: &mut SimRng) -> FatigueParams {
        FatigueParams {
            fatigue_secs: uniform(rng, (150.0, 500.0)),
            recovery_secs: uniform(rng, (60.0, 240.0)),
            frequency_drop: uniform(rng, (0.8, 1.6)),
        }
    }
}

/// The fatigue of the flexors and of the extensors, each in [0, 1).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Fatigue {
    /// The finger flexors' fatigue.
    pub flexor: f64,
    /// The finger extensors' fatigue.
    pub extensor: f64,
}

impl Fatigue {
    /// One step of `dt_secs` with the groups at `flexor` and `extensor` activation.
    pub(crate) fn step(
        &mut self,
        params: &FatigueParams,
        flexor: f64,
        extensor: f64,
        dt_secs: f64,
    ) {
        let rate = |level: f64, activation: f64| {
            activation * (1.0 - level) / params.fatigue_secs
                - (1.0 - activation) * level / params.recovery_secs
        };
        self.flexor = (self.flexor + rate(self.flexor, flexor) * dt_secs).clamp(0.0, 0.95);
        self.extensor = (self.extensor + rate(self.extensor, extensor) * dt_secs).clamp(0.0, 0.95);
    }

    /// The fatigue after `secs` of rest.
    pub(crate) fn rested(self, params: &FatigueParams, secs: f64) -> Fatigue {
        let keep = (-secs / params.recovery_secs).exp();
        Fatigue {
            flexor: self.flexor * keep,
            extensor: self.extensor * keep,
        }
    }

    /// How much the EMG's spectrum is compressed, 0 fresh: the frequency drop of the mean fatigue.
    pub(crate) fn spectral_compression(self, params: &FatigueParams) -> f64 {
        (params.frequency_drop * (self.flexor + self.extensor) / 2.0).clamp(0.0, 0.6)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_contraction_tires_and_rest_recovers() {
        let params = FatigueParams {
            fatigue_secs: 300.0,
            recovery_secs: 120.0,
            frequency_drop: 1.2,
        };
        let mut fatigue = Fatigue::default();
        for _ in 0..60_000 {
            fatigue.step(&params, 0.3, 0.0, 1e-3);
        }
        // dF/dt ≈ 0.3 (1 − F) / 300 − 0.7 F / 120: about 5.5 % after a minute.
        assert!(
            (0.045..0.065).contains(&fatigue.flexor),
            "{}",
            fatigue.flexor
        );
        assert_eq!(fatigue.extensor, 0.0);
        let rested = fatigue.rested(&params, 120.0);
        assert!((rested.flexor - fatigue.flexor / std::f64::consts::E).abs() < 1e-9);
        assert!(fatigue.spectral_compression(&params) > 0.02);
    }
}
