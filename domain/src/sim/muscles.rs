//! The forearm muscles that move the fingers, as sources of surface EMG.
//!
//! Four sources: the finger extensor (extensor digitorum), the wrist extensors (which stabilise the
//! wrist whenever the fingers work), and the superficial and deep finger flexors. The user's
//! behaviour sets a neural drive for the flexors and one for the extensors (see `behaviour`); each
//! source's activation follows its drive through first-order activation dynamics, faster rising
//! than falling. The EMG amplitude of a source is proportional to its activation, a quasi-linear
//! relation that holds for the forearm's finger muscles at moderate effort.

use super::fatigue::{Fatigue, FatigueParams};
use super::random::{SimRng, uniform};

/// Number of EMG sources.
pub(crate) const N_SOURCES: usize = 4;
/// Index of the finger extensor (extensor digitorum).
pub(crate) const FINGER_EXTENSOR: usize = 0;
/// Index of the wrist extensors.
pub(crate) const WRIST_EXTENSOR: usize = 1;
/// Index of the superficial finger flexor (flexor digitorum superficialis).
pub(crate) const SUPERFICIAL_FLEXOR: usize = 2;
/// Index of the deep finger flexor (flexor digitorum profundus).
pub(crate) const DEEP_FLEXOR: usize = 3;

/// A user's muscle strength and activation dynamics.
#[derive(Clone, Debug, PartialEq)]
pub struct MuscleParams {
    /// Largest voluntary flexion torque on both finger pairs together, N·m (in the pairs' mean
    /// flexion). Range 1.0–2.0.
    pub flexor_strength_nm: f64,
    /// Largest voluntary extension torque on both pairs together, N·m. Range 0.4–0.8: the finger
    /// extensors are weaker than the flexors.
    pub extensor_strength_nm: f64,
    /// Activation of every muscle at rest (tone), fraction of maximum. Range 0.01–0.03.
    pub rest_activation: f64,
    /// Time constant of a rising activation, s. Range 0.010–0.020.
    pub activation_secs: f64,
    /// Time constant of a falling activation, s. Range 0.030–0.060.
    pub deactivation_secs: f64,
    /// Drive of the wrist extensors per unit of finger-muscle drive above rest. Range 0.2–0.5.
    pub wrist_coactivation: f64,
    /// Drive of the deep flexor relative to the superficial one. Range 0.7–1.1.
    pub deep_flexor_ratio: f64,
    /// How fast the muscles tire and recover (see `fatigue`).
    pub fatigue: FatigueParams,
}

impl MuscleParams {
    /// Muscles drawn from the documented ranges.
    pub(crate) fn draw(rng: &mut SimRng) -> MuscleParams {
        MuscleParams {
            flexor_strength_nm: uniform(rng, (1.0, 2.0)),
            extensor_strength_nm: uniform(rng, (0.4, 0.8)),
            rest_activation: uniform(rng, (0.01, 0.03)),
            activation_secs: uniform(rng, (0.010, 0.020)),
            deactivation_secs: uniform(rng, (0.030, 0.060)),
            wrist_coactivation: uniform(rng, (0.2, 0.5)),
            deep_flexor_ratio: uniform(rng, (0.7, 1.1)),
            fatigue: FatigueParams::draw(rng),
        }
    }

    /// These muscles with both groups' strength scaled by `factor` (weakness).
    pub(crate) fn weakened(&self, factor: f64) -> MuscleParams {
        MuscleParams {
            flexor_strength_nm: self.flexor_strength_nm * factor,
            extensor_strength_nm: self.extensor_strength_nm * factor,
            ..self.clone()
        }
    }

    /// What these muscles can give when tired by `fatigue`: each group `1 − F` of its strength.
    pub(crate) fn fatigued(&self, fatigue: Fatigue) -> MuscleParams {
        MuscleParams {
            flexor_strength_nm: self.flexor_strength_nm * (1.0 - fatigue.flexor),
            extensor_strength_nm: self.extensor_strength_nm * (1.0 - fatigue.extensor),
            ..self.clone()
        }
    }
}

/// The neural drive to the finger flexors and extensors, fractions of maximum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Drive {
    pub(crate) flexor: f64,
    pub(crate) extensor: f64,
}

/// The sources' activations, fractions of maximum.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Muscles {
    pub(crate) activation: [f64; N_SOURCES],
}

impl Muscles {
    /// Muscles at rest.
    pub(crate) fn at_rest(params: &MuscleParams) -> Muscles {
        let rest = params.rest_activation;
        Muscles {
            activation: source_drive(
                params,
                Drive {
                    flexor: rest,
                    extensor: rest,
                },
            ),
        }
    }

    /// One step of `dt_secs` of activation dynamics towards `drive`.
    pub(crate) fn step(&mut self, params: &MuscleParams, drive: Drive, dt_secs: f64) {
        let targets = source_drive(params, drive);
        let rise = dt_secs / (params.activation_secs + dt_secs);
        let fall = dt_secs / (params.deactivation_secs + dt_secs);
        for (source_idx, &target) in targets.iter().enumerate() {
            let activation = self.activation[source_idx];
            let rate = if target > activation { rise } else { fall };
            self.activation[source_idx] = activation + (target - activation) * rate;
        }
    }
}

/// Each source's drive for a flexor and extensor drive.
fn source_drive(params: &MuscleParams, drive: Drive) -> [f64; N_SOURCES] {
    let rest = params.rest_activation;
    let effort = (drive.flexor - rest).max(0.0) + (drive.extensor - rest).max(0.0);
    let mut sources = [0.0; N_SOURCES];
    sources[FINGER_EXTENSOR] = drive.extensor;
    sources[WRIST_EXTENSOR] = (rest + params.wrist_coactivation * effort).min(1.0);
    sources[SUPERFICIAL_FLEXOR] = drive.flexor;
    sources[DEEP_FLEXOR] =
        (rest + params.deep_flexor_ratio * (drive.flexor - rest)).clamp(0.0, 1.0);
    sources
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::random::rng;

    #[test]
    fn activations_follow_the_drive_faster_up_than_down() {
        let params = MuscleParams::draw(&mut rng(5));
        let mut muscles = Muscles::at_rest(&params);
        let rest = muscles.activation;
        let strong = Drive {
            flexor: 0.5,
            extensor: 0.3,
        };
        let time_to = |muscles: &mut Muscles, drive: Drive, source: usize, level: f64| {
            let mut steps = 0;
            while (muscles.activation[source] - level).abs() > 0.05 * (0.5 - rest[source])
                && steps < 10_000
            {
                muscles.step(&params, drive, 1e-3);
                steps += 1;
            }
            steps
        };
        let up = time_to(&mut muscles, strong, SUPERFICIAL_FLEXOR, 0.5);
        assert!((muscles.activation[FINGER_EXTENSOR] - 0.3).abs() < 0.02);
        // Co-contraction drives the wrist extensors too.
        assert!(muscles.activation[WRIST_EXTENSOR] > rest[WRIST_EXTENSOR] + 0.1);
        let relaxed = Drive {
            flexor: params.rest_activation,
            extensor: params.rest_activation,
        };
        let down = time_to(
            &mut muscles,
            relaxed,
            SUPERFICIAL_FLEXOR,
            rest[SUPERFICIAL_FLEXOR],
        );
        // Three time constants each way.
        assert!(
            (up as f64 - 3e3 * params.activation_secs).abs() < 5.0,
            "up {up} ms"
        );
        assert!(
            (down as f64 - 3e3 * params.deactivation_secs).abs() < 8.0,
            "down {down} ms"
        );
    }
}
