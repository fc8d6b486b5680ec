//! What a stroke does to a hand's motor control, per user: weakness, flexor co-activation when
//! extending, a velocity-dependent stretch reflex of the finger flexors (spasticity) and tremor.
//!
//! Weakness scales both muscle groups' strength. The other three add involuntary drive on top of
//! what the user means to do (see `behaviour`): the reflex adds flexor drive while the flexors are
//! stretched (the fingers opening) faster than a threshold, in proportion to the excess speed, the
//! defining property of spasticity (Lance, 1980); when the user extends, a share of the extensor
//! drive spills over to the flexors, the abnormal co-activation that limits finger extension after
//! stroke (Kamper and Rymer, 2001); tremor alternates flexor and extensor drive at a few hertz.

use std::f64::consts::TAU;

use super::behaviour::Command;
use super::effects::Effects;
use super::muscles::{Drive, MuscleParams};
use super::random::{SimRng, uniform};

/// A user's motor impairment. Every value is drawn for every user; [`super::Effects`] decides
/// which act.
#[derive(Clone, Debug, PartialEq)]
pub struct ImpairmentParams {
    /// Both muscle groups' strength relative to the drawn strengths (weakness). Range 0.45–1.0.
    pub strength_factor: f64,
    /// Flexor drive per unit of voluntary extensor drive above rest (co-activation when
    /// extending). Range 0.0–0.35.
    pub extension_coactivation: f64,
    /// Reflex flexor drive per rad/s of opening speed above the threshold. Range 0.0–0.4 s/rad.
    pub spasticity_drive_s_per_rad: f64,
    /// Opening speed of the fingers above which the stretch reflex fires, rad/s. Range 0.2–0.8.
    pub spasticity_threshold_rad_s: f64,
    /// Peak tremor drive, fraction of maximum, alternating between flexors and extensors.
    /// Range 0.0–0.03.
    pub tremor_drive: f64,
    /// Tremor frequency, Hz. Range 4–8.
    pub tremor_hz: f64,
}

impl ImpairmentParams {
    /// An impairment drawn from the documented ranges.
    pub(crate) fn draw(rng: &mut SimRng) -> ImpairmentParams {
        ImpairmentParams {
            strength_factor: uniform(rng, (0.45, 1.0)),
            extension_coactivation: uniform(rng, (0.0, 0.35)),
            spasticity_drive_s_per_rad: uniform(rng, (0.0, 0.4)),
            spasticity_threshold_rad_s: uniform(rng, (0.2, 0.8)),
            tremor_drive: uniform(rng, (0.0, 0.03)),
            tremor_hz: uniform(rng, (4.0, 8.0)),
        }
    }

    /// The stretch reflex's flexor drive at a mean flexion speed of `speed_rad_s` (negative while
    /// the fingers open, which stretches the flexors).
    pub(crate) fn reflex_drive(&self, speed_rad_s: f64) -> f64 {
        let excess = (-speed_rad_s - self.spasticity_threshold_rad_s).max(0.0);
        (self.spasticity_drive_s_per_rad * excess).min(0.5)
    }

    /// The tremor's drive at `time_secs`: flexors on one half-period, extensors on the other.
    pub(crate) fn tremor(&self, time_secs: f64) -> Drive {
        let wave = self.tremor_drive * (TAU * self.tremor_hz * time_secs).sin();
        Drive {
            flexor: wave.max(0.0),
            extensor: (-wave).max(0.0),
        }
    }
}

/// `command` with the involuntary drive of the impairments `effects` switch on: flexor
/// co-activation when extending, the stretch reflex at a mean flexion speed of `speed_rad_s`, and
/// tremor at `time_secs`; the torque follows the added drive through `muscles`' strengths.
pub(crate) fn add_involuntary(
    command: Command,
    params: &ImpairmentParams,
    effects: &Effects,
    muscles: &MuscleParams,
    speed_rad_s: f64,
    time_secs: f64,
) -> Command {
    let Drive { flexor, extensor } = command.drive;
    let rest = muscles.rest_activation;
    let mut extra_flexor = 0.0;
    let mut extra_extensor = 0.0;
    if effects.weakness {
        extra_flexor += params.extension_coactivation * (extensor - rest).max(0.0);
    }
    if effects.spasticity {
        extra_flexor += params.reflex_drive(speed_rad_s);
    }
    if effects.tremor {
        let tremor = params.tremor(time_secs);
        extra_flexor += tremor.flexor;
        extra_extensor += tremor.extensor;
    }
    let extra_flexor = extra_flexor.min(1.0 - flexor).max(0.0);
    let extra_extensor = extra_extensor.min(1.0 - extensor).max(0.0);
    Command {
        torque_nm: command.torque_nm + extra_flexor * muscles.flexor_strength_nm
            - extra_extensor * muscles.extensor_strength_nm,
        drive: Drive {
            flexor: flexor + extra_flexor,
            extensor: extensor + extra_extensor,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::random::rng;

    #[test]
    fn the_reflex_grows_with_opening_speed_above_its_threshold() {
        let params = ImpairmentParams {
            spasticity_drive_s_per_rad: 0.3,
            spasticity_threshold_rad_s: 0.5,
            ..ImpairmentParams::draw(&mut rng(1))
        };
        assert_eq!(
            params.reflex_drive(2.0),
            0.0,
            "closing never stretches the flexors"
        );
        assert_eq!(params.reflex_drive(-0.4), 0.0, "below the threshold");
        assert!((params.reflex_drive(-1.5) - 0.3).abs() < 1e-12);
        let tremor = ImpairmentParams {
            tremor_drive: 0.02,
            tremor_hz: 5.0,
            ..params
        };
        let peak = tremor.tremor(0.05);
        assert!((peak.flexor - 0.02).abs() < 1e-12 && peak.extensor == 0.0);
        let trough = tremor.tremor(0.15);
        assert!((trough.extensor - 0.02).abs() < 1e-12 && trough.flexor == 0.0);
    }
}
