//! A simulated user and a simulated session: what differs between people and between days, drawn
//! from the documented ranges by a seed, and the devices, which are the same for everyone.

use super::armband::{ArmbandParams, ArmbandPlacement, EmgAnatomy};
use super::behaviour::BehaviourParams;
use super::clock::ClockParams;
use super::effects::Effects;
use super::fatigue::Fatigue;
use super::hand::HandParams;
use super::impairment::ImpairmentParams;
use super::motor::MotorParams;
use super::muscles::MuscleParams;
use super::protocol::Protocol;
use super::random::{SimRng, normal, sub_rng, tag, uniform};
use super::tendon::{Slack, TendonParams};
use super::tracker::TrackerParams;
use crate::recording::Hand;

/// One simulated person: their hand, muscles, behaviour and forearm anatomy.
#[derive(Clone, Debug, PartialEq)]
pub struct UserParams {
    /// The hand that wears the exoskeleton (the paper's users wore it on the left).
    pub hand: Hand,
    /// The hand's mechanics and range of motion.
    pub anatomy: HandParams,
    /// Muscle strength and activation dynamics.
    pub muscles: MuscleParams,
    /// How the user performs each modality.
    pub behaviour: BehaviourParams,
    /// Where the forearm muscles lie under the armband and how strongly each shows.
    pub emg: EmgAnatomy,
    /// What a stroke did to the hand's motor control.
    pub impairment: ImpairmentParams,
}

impl UserParams {
    /// A user drawn from the documented ranges; the same seed gives the same user.
    pub fn draw(seed: u64) -> UserParams {
        UserParams {
            hand: Hand::Left,
            anatomy: HandParams::draw(&mut sub_rng(seed, &[1])),
            muscles: MuscleParams::draw(&mut sub_rng(seed, &[2])),
            behaviour: BehaviourParams::draw(&mut sub_rng(seed, &[3])),
            emg: EmgAnatomy::draw(&mut sub_rng(seed, &[4])),
            impairment: ImpairmentParams::draw(&mut sub_rng(seed, &[5])),
        }
    }

    /// This user as `effects` simulate them: the range of motion reduced, the muscles weakened,
    /// the effort habits applied and the EMG seen through the user's fat layer, each if its effect
    /// is on. (Spasticity, tremor and co-activation act during the simulation.)
    pub(crate) fn as_simulated(&self, effects: &Effects) -> UserParams {
        let mut user = self.clone();
        if effects.range_of_motion {
            user.anatomy = user.anatomy.with_reduced_range();
        }
        if effects.weakness {
            user.muscles = user.muscles.weakened(user.impairment.strength_factor);
        }
        if effects.effort_habits {
            user.behaviour = user.behaviour.with_effort_habits();
        }
        if effects.fat_layer {
            user.emg = user.emg.under_fat();
        }
        user
    }
}

/// The devices, the same in every session.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct DeviceParams {
    /// The exoskeleton's motor, controller and sensors.
    pub motor: MotorParams,
    /// The exoskeleton's tendons.
    pub tendon: TendonParams,
    /// The exoskeleton's clock and serial link (it streams at 20 Hz).
    pub exo_sampling: ExoSampling,
    /// The EMG armband.
    pub armband: ArmbandParams,
    /// The hand tracker.
    pub tracker: TrackerParams,
}

/// The exoskeleton's sample rate and clock.
#[derive(Clone, Debug, PartialEq)]
pub struct ExoSampling {
    /// Rate at which the exoskeleton streams position and current, Hz. The paper's device: 20.
    pub rate_hz: f64,
    /// Its clock and serial link.
    pub clock: ClockParams,
}

impl Default for ExoSampling {
    fn default() -> ExoSampling {
        ExoSampling {
            rate_hz: 20.0,
            clock: ClockParams {
                drift_ppm: 30.0,
                jitter_secs: 0.001,
            },
        }
    }
}

/// How the exoskeleton sits on the hand in one session.
#[derive(Clone, Debug, PartialEq)]
pub struct ExoFitting {
    /// Each tendon's play before it starts closing the fingers (index–middle, ring–little), m.
    /// Range 0.001–0.0035, drawn anew at every fitting.
    pub slack_close_m: [f64; 2],
    /// Each tendon's play before it starts opening the fingers, m. Range 0.001–0.0035.
    pub slack_open_m: [f64; 2],
    /// Motor angle at which the tendons sit mid-play with the fingers straight (mean flexion 0),
    /// rad. Range −0.15–0.15.
    pub neutral_offset_rad: f64,
    /// Offset of the current reading, A (the sensor's zero drifts with temperature).
    /// Range −0.01–0.01.
    pub current_offset_a: f64,
    /// Play between each tendon's attachment on the glove and the fingers inside it (the soft
    /// glove's fabric and straps wrinkle and slide on the skin before they move the finger), on
    /// either side, m. Range 0.001–0.0035, drawn anew at every fitting; it adds to the tendon's own
    /// slack where the `glove_play` effect is on.
    pub glove_play_m: [f64; 2],
}

impl ExoFitting {
    /// A fitting drawn from the documented ranges.
    fn draw(rng: &mut SimRng) -> ExoFitting {
        const SLACK_M: (f64, f64) = (0.001, 0.0035);
        const GLOVE_PLAY_M: (f64, f64) = (0.001, 0.0035);
        ExoFitting {
            slack_close_m: [uniform(rng, SLACK_M), uniform(rng, SLACK_M)],
            slack_open_m: [uniform(rng, SLACK_M), uniform(rng, SLACK_M)],
            neutral_offset_rad: uniform(rng, (-0.15, 0.15)),
            current_offset_a: uniform(rng, (-0.01, 0.01)),
            glove_play_m: [uniform(rng, GLOVE_PLAY_M), uniform(rng, GLOVE_PLAY_M)],
        }
    }

    /// The fitting after the glove has shifted a little on the fingers between two sequences:
    /// each slack changes by a normal σ 0.3 mm (kept within 0.5–5 mm), the neutral angle by σ
    /// 0.03 rad.
    fn drifted(&self, rng: &mut SimRng) -> ExoFitting {
        let mut drift_slack = |slack: f64| (slack + 0.0003 * normal(rng)).clamp(0.0005, 0.005);
        ExoFitting {
            slack_close_m: self.slack_close_m.map(&mut drift_slack),
            slack_open_m: self.slack_open_m.map(&mut drift_slack),
            neutral_offset_rad: self.neutral_offset_rad + 0.03 * normal(rng),
            current_offset_a: self.current_offset_a,
            glove_play_m: self.glove_play_m,
        }
    }

    /// The play of tendon `pair_idx`: its own slack, and the glove's play on either side where
    /// `glove_play` is on.
    pub(crate) fn slack(&self, pair_idx: usize, glove_play: bool) -> Slack {
        let glove = if glove_play {
            self.glove_play_m[pair_idx]
        } else {
            0.0
        };
        Slack {
            close_m: self.slack_close_m[pair_idx] + glove,
            open_m: self.slack_open_m[pair_idx] + glove,
        }
    }
}

/// One session (one day's fitting of the devices on one user): protocol, devices, how the
/// exoskeleton and the armband sit.
#[derive(Clone, Debug, PartialEq)]
pub struct SessionParams {
    /// The exoskeleton's open-close cycle.
    pub protocol: Protocol,
    /// The devices.
    pub devices: DeviceParams,
    /// How the exoskeleton sits on the hand.
    pub exo: ExoFitting,
    /// How the armband sits on the forearm.
    pub armband: ArmbandPlacement,
    /// Which realism effects are simulated.
    pub effects: Effects,
    /// How long the devices have been worn when the sequence starts, s (sweat builds up).
    pub worn_secs: f64,
    /// The muscles' fatigue when the sequence starts.
    pub fatigue: Fatigue,
}

impl SessionParams {
    /// A first session with `protocol` and `devices`, the fittings drawn from `seed`, every
    /// effect on, the devices just put on and the user rested.
    pub fn draw(protocol: Protocol, devices: DeviceParams, seed: u64) -> SessionParams {
        SessionParams {
            protocol,
            devices,
            exo: ExoFitting::draw(&mut sub_rng(seed, &[tag::EXO])),
            armband: ArmbandPlacement::draw_first(&mut sub_rng(seed, &[tag::ARMBAND])),
            effects: Effects::all(),
            worn_secs: 0.0,
            fatigue: Fatigue::default(),
        }
    }

    /// The session's next sequence, `since_secs` after this one started, the user leaving this
    /// one with `fatigue` and resting `rest_secs` in between: the armband slid and the fitting
    /// drifted a little (if those effects are on), drawn from `seed`.
    pub fn next_sequence(
        &self,
        since_secs: f64,
        rest_secs: f64,
        fatigue: Fatigue,
        user: &UserParams,
        seed: u64,
    ) -> SessionParams {
        let mut next = self.clone();
        next.worn_secs += since_secs;
        next.fatigue = fatigue.rested(&user.muscles.fatigue, rest_secs);
        if self.effects.fitting_drift {
            next.exo = self.exo.drifted(&mut sub_rng(seed, &[tag::EXO]));
        }
        if self.effects.band_sliding {
            next.armband = self.armband.slid(&mut sub_rng(seed, &[tag::ARMBAND]));
        }
        next
    }

    /// A later session of the same user: the same protocol and devices, the exoskeleton fitted
    /// anew, the armband put on again (rotated and with new contact gains, see
    /// [`ArmbandPlacement`]).
    pub fn draw_later(&self, seed: u64) -> SessionParams {
        SessionParams {
            protocol: self.protocol.clone(),
            devices: self.devices.clone(),
            exo: ExoFitting::draw(&mut sub_rng(seed, &[tag::EXO])),
            armband: self.armband.draw_later(&mut sub_rng(seed, &[tag::ARMBAND])),
            effects: self.effects,
            worn_secs: 0.0,
            fatigue: Fatigue::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn users_are_reproducible_and_differ() {
        assert_eq!(UserParams::draw(1), UserParams::draw(1));
        let users: Vec<UserParams> = (0..5).map(UserParams::draw).collect();
        for (a, b) in users.iter().zip(&users[1..]) {
            assert_ne!(a.anatomy.moment_arm_m, b.anatomy.moment_arm_m);
            assert_ne!(a.emg.source_angle_rad, b.emg.source_angle_rad);
        }
        for user in &users {
            let hand = &user.anatomy;
            assert!((0.018..0.026).contains(&hand.moment_arm_m));
            assert!(
                hand.closed_limit_rad > 1.15 && hand.closed_limit_rad < 1.57,
                "{}",
                hand.closed_limit_rad
            );
            assert!(
                hand.open_limit_rad < hand.rest_posture_rad
                    && hand.rest_posture_rad < hand.closed_limit_rad
            );
            assert!(user.muscles.extensor_strength_nm < user.muscles.flexor_strength_nm);
        }
    }

    #[test]
    fn a_later_session_keeps_the_devices_and_moves_the_armband() {
        let first = SessionParams::draw(Protocol::default(), DeviceParams::default(), 3);
        assert_eq!(
            first,
            SessionParams::draw(Protocol::default(), DeviceParams::default(), 3)
        );
        let later = first.draw_later(4);
        assert_eq!(later.devices, first.devices);
        assert_eq!(later.protocol, first.protocol);
        assert_ne!(later.exo, first.exo);
        let turn = (later.armband.rotation_rad - first.armband.rotation_rad).abs();
        assert!((0.12..0.40).contains(&turn));
        assert!(
            later
                .armband
                .pad_gain
                .iter()
                .zip(first.armband.pad_gain)
                .all(|(a, b)| a != &b)
        );
    }
}
