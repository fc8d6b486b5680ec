//! How a user performs each modality: the voluntary torque on the fingers and the neural drive
//! behind it.
//!
//! - **Passive**: no voluntary torque; the muscles stay at rest tone, and the hand follows the
//!   exoskeleton through the tendons' slack.
//! - **Helping**: the user knows the cycle and moves with it, a little ahead, over their own full
//!   range: they track an intended flexion that runs from just beyond their open limit to just
//!   beyond their fist, with a spring-damper of their own. Pressing into the ends takes effort,
//!   so flexor drive peaks in the fist and extensor drive at full opening.
//! - **Opposing**: the user co-contracts flexors and extensors and holds a posture; co-contraction
//!   makes the hand stiff (joint stiffness grows with the antagonists' summed torque), and the
//!   exoskeleton only moves it a little.
//!
//! The net torque is split between the muscle groups on top of the co-contraction: flexors
//! produce positive (flexing) torque, extensors negative, and a co-contraction level `c` adds
//! balanced drive, `c` of the extensors' maximum and the same torque from the flexors.
//! Each cycle the user's effort varies a little (see [`BehaviourParams::effort_variability`]).

use super::fatigue::Fatigue;
use super::hand::HandParams;
use super::muscles::{Drive, MuscleParams};
use super::random::{SimRng, normal, uniform};
use crate::recording::Modality;

/// How a user performs the three modalities.
#[derive(Clone, Debug, PartialEq)]
pub struct BehaviourParams {
    /// Delay between a modality cue (a segment's start) and the change in behaviour, s.
    /// Range 0.3–0.8 (a reaction time plus the decision).
    pub reaction_secs: f64,
    /// How far ahead of the exoskeleton's cycle a helping user moves, s. Range 0.0–0.4.
    pub helping_lead_secs: f64,
    /// Stiffness with which a helping user tracks their intended flexion, N·m/rad over both
    /// finger pairs. Range 1.0–2.0.
    pub helping_gain_nm_per_rad: f64,
    /// Damping of that tracking, N·m·s/rad. Range 0.02–0.05.
    pub helping_damping_nm_s_per_rad: f64,
    /// How far beyond their open limit and their fist a helping user aims, rad. Range 0.10–0.20.
    pub helping_overshoot_rad: f64,
    /// Co-contraction while helping, fraction of the extensors' maximum. Range 0.02–0.06.
    pub helping_cocontraction: f64,
    /// Co-contraction while opposing, fraction of the extensors' maximum. Range 0.25–0.45.
    pub opposing_cocontraction: f64,
    /// Joint stiffness per N·m of summed antagonist torque, 1/rad. Range 0.8–1.4.
    pub cocontraction_stiffness_per_rad: f64,
    /// The mean flexion an opposing user holds, rad. Range 0.20–0.45 (near open: they resist
    /// the closing the exoskeleton starts).
    pub opposing_hold_rad: f64,
    /// Damping of the opposing user's hand, N·m·s/rad. Range 0.02–0.05.
    pub opposing_damping_nm_s_per_rad: f64,
    /// Cycle-to-cycle variation of effort (co-contraction, overshoot) as a coefficient of
    /// variation; the held posture varies by this times 0.3 rad. Range 0.05–0.15.
    pub effort_variability: f64,
    /// How strongly this user helps: scales the tracking gain, overshoot and co-contraction of
    /// helping. Range 0.35–1.0.
    pub helping_effort: f64,
    /// How strongly this user opposes: scales the co-contraction of opposing. Range 0.45–1.0.
    pub opposing_effort: f64,
    /// Probability that in a cycle the user does not do what was asked: relaxes while asked to
    /// help or oppose, or helps at a third of their effort while asked to stay passive.
    /// Range 0.05–0.25.
    pub astray_probability: f64,
    /// How much a helping user's timing varies from cycle to cycle: each cycle they anticipate
    /// the exoskeleton by their lead plus a normal error of this standard deviation, s.
    /// Range 0.15–0.40 (1.5–4 % of the 10 s cycle).
    pub timing_variability_secs: f64,
}

impl BehaviourParams {
    /// Behaviour drawn from the documented ranges.
    pub(crate) fn draw(rng: &mut SimRng) -> BehaviourParams {
        BehaviourParams {
            reaction_secs: uniform(rng, (0.3, 0.8)),
            helping_lead_secs: uniform(rng, (0.0, 0.4)),
            helping_gain_nm_per_rad: uniform(rng, (1.0, 2.0)),
            helping_damping_nm_s_per_rad: uniform(rng, (0.02, 0.05)),
            helping_overshoot_rad: uniform(rng, (0.10, 0.20)),
            helping_cocontraction: uniform(rng, (0.02, 0.06)),
            opposing_cocontraction: uniform(rng, (0.25, 0.45)),
            cocontraction_stiffness_per_rad: uniform(rng, (0.8, 1.4)),
            opposing_hold_rad: uniform(rng, (0.20, 0.45)),
            opposing_damping_nm_s_per_rad: uniform(rng, (0.02, 0.05)),
            effort_variability: uniform(rng, (0.05, 0.15)),
            helping_effort: uniform(rng, (0.35, 1.0)),
            opposing_effort: uniform(rng, (0.45, 1.0)),
            astray_probability: uniform(rng, (0.05, 0.25)),
            timing_variability_secs: uniform(rng, (0.15, 0.40)),
        }
    }

    /// This behaviour as a user tired by `fatigue` performs it: the same co-contraction torque
    /// from weaker extensors takes `1 / (1 − F)` of the drive.
    pub(crate) fn compensating(&self, fatigue: Fatigue) -> BehaviourParams {
        let boost = 1.0 / (1.0 - fatigue.extensor).max(0.05);
        BehaviourParams {
            helping_cocontraction: self.helping_cocontraction * boost,
            opposing_cocontraction: self.opposing_cocontraction * boost,
            ..self.clone()
        }
    }

    /// This behaviour performed with the user's own effort habits.
    pub(crate) fn with_effort_habits(&self) -> BehaviourParams {
        BehaviourParams {
            helping_gain_nm_per_rad: self.helping_gain_nm_per_rad * self.helping_effort,
            helping_overshoot_rad: self.helping_overshoot_rad * self.helping_effort,
            helping_cocontraction: self.helping_cocontraction * self.helping_effort,
            opposing_cocontraction: self.opposing_cocontraction * self.opposing_effort,
            ..self.clone()
        }
    }
}

/// How far a helping user's timing in one cycle errs from their usual lead, s: normal with the
/// user's `timing_variability_secs`, within two standard deviations.
pub(crate) fn draw_timing_error(params: &BehaviourParams, rng: &mut SimRng) -> f64 {
    let sigma = params.timing_variability_secs;
    (sigma * normal(rng)).clamp(-2.0 * sigma, 2.0 * sigma)
}

/// One cycle's effort: a scale on co-contraction and overshoot, and a shift of the held posture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Effort {
    pub(crate) scale: f64,
    pub(crate) hold_shift_rad: f64,
}

impl Effort {
    /// The effort of a new cycle.
    pub(crate) fn draw(params: &BehaviourParams, rng: &mut SimRng) -> Effort {
        let variability = params.effort_variability;
        Effort {
            scale: (1.0 + variability * normal(rng)).clamp(0.6, 1.4),
            hold_shift_rad: (0.3 * variability * normal(rng)).clamp(-0.1, 0.1),
        }
    }
}

/// What the user does at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Command {
    /// Voluntary torque on both finger pairs together, N·m (positive flexes).
    pub(crate) torque_nm: f64,
    /// The neural drive behind it.
    pub(crate) drive: Drive,
}

impl Command {
    /// This command done with `effort` of its torque and of its drive above `rest`.
    pub(crate) fn scaled(self, effort: f64, rest: f64) -> Command {
        let scale = |drive: f64| rest + (drive - rest) * effort;
        Command {
            torque_nm: self.torque_nm * effort,
            drive: Drive {
                flexor: scale(self.drive.flexor),
                extensor: scale(self.drive.extensor),
            },
        }
    }
}

/// Effort of a passive user who helps along despite themselves, relative to their helping.
const ASTRAY_HELP: f64 = 0.33;

/// What the user does in a cycle in which they stray from `asked`: relax, or, asked to stay
/// passive, help a little; the command for the modality done is then scaled by the returned
/// effort.
pub(crate) fn astray(asked: Modality) -> (Modality, f64) {
    match asked {
        Modality::Passive => (Modality::Helping, ASTRAY_HELP),
        Modality::Helping | Modality::Opposing => (Modality::Passive, 1.0),
    }
}

/// Everything the user's control acts on at one instant.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Situation {
    /// The modality the user performs.
    pub(crate) modality: Modality,
    /// The cycle's closure the user aims at (0 open, 1 closed) and its rate, 1/s, at the user's
    /// lead.
    pub(crate) closure: (f64, f64),
    /// The hand's mean flexion, rad, and its rate, rad/s.
    pub(crate) flexion: (f64, f64),
    /// This cycle's effort.
    pub(crate) effort: Effort,
}

/// The user's command in `situation`.
pub(crate) fn command(
    behaviour: &BehaviourParams,
    muscles: &MuscleParams,
    hand: &HandParams,
    situation: &Situation,
) -> Command {
    let (flexion, speed) = situation.flexion;
    let effort = situation.effort;
    match situation.modality {
        Modality::Passive => split(muscles, 0.0, 0.0),
        Modality::Helping => {
            let overshoot = behaviour.helping_overshoot_rad * effort.scale;
            let low = hand.open_limit_rad - overshoot;
            let span = hand.closed_limit_rad + overshoot - low;
            let (closure, rate) = situation.closure;
            let torque = behaviour.helping_gain_nm_per_rad * (low + span * closure - flexion)
                + behaviour.helping_damping_nm_s_per_rad * (span * rate - speed);
            split(
                muscles,
                torque,
                behaviour.helping_cocontraction * effort.scale,
            )
        }
        Modality::Opposing => {
            let cocontraction = behaviour.opposing_cocontraction * effort.scale;
            let antagonist_torque = 2.0 * cocontraction * muscles.extensor_strength_nm;
            let stiffness = behaviour.cocontraction_stiffness_per_rad * antagonist_torque;
            let hold = behaviour.opposing_hold_rad + effort.hold_shift_rad;
            let torque =
                stiffness * (hold - flexion) - behaviour.opposing_damping_nm_s_per_rad * speed;
            split(muscles, torque, cocontraction)
        }
    }
}

/// The command for a net `torque_nm` on top of `cocontraction`, limited to what the muscles give.
fn split(muscles: &MuscleParams, torque_nm: f64, cocontraction: f64) -> Command {
    let rest = muscles.rest_activation;
    let flexor_strength = muscles.flexor_strength_nm.max(1e-6);
    let extensor_strength = muscles.extensor_strength_nm.max(1e-6);
    let extensor_base = (rest + cocontraction).min(1.0);
    let flexor_base = (rest + cocontraction * extensor_strength / flexor_strength).min(1.0);
    let torque_nm = torque_nm.clamp(
        -(1.0 - extensor_base) * extensor_strength,
        (1.0 - flexor_base) * flexor_strength,
    );
    Command {
        torque_nm,
        drive: Drive {
            flexor: flexor_base + torque_nm.max(0.0) / flexor_strength,
            extensor: extensor_base + (-torque_nm).max(0.0) / extensor_strength,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::random::rng;

    fn check(modality: Modality, closure: f64, flexion: f64) -> Command {
        let mut rng = rng(9);
        let hand = HandParams::draw(&mut rng);
        let muscles = MuscleParams {
            flexor_strength_nm: 1.5,
            extensor_strength_nm: 0.6,
            rest_activation: 0.02,
            ..MuscleParams::draw(&mut rng)
        };
        let behaviour = BehaviourParams {
            opposing_cocontraction: 0.3,
            opposing_hold_rad: 0.3,
            ..BehaviourParams::draw(&mut rng)
        };
        let situation = Situation {
            modality,
            closure: (closure, 0.0),
            flexion: (flexion, 0.0),
            effort: Effort {
                scale: 1.0,
                hold_shift_rad: 0.0,
            },
        };
        command(&behaviour, &muscles, &hand, &situation)
    }

    #[test]
    fn passive_rests_helping_follows_the_cycle_opposing_cocontracts() {
        let passive = check(Modality::Passive, 1.0, 1.0);
        assert_eq!(passive.torque_nm, 0.0);
        assert_eq!((passive.drive.flexor, passive.drive.extensor), (0.02, 0.02));
        let closing = check(Modality::Helping, 1.0, 0.8);
        assert!(
            closing.torque_nm > 0.3 && closing.drive.flexor > 0.2,
            "{closing:?}"
        );
        assert!(closing.drive.extensor < 0.1, "{closing:?}");
        let opening = check(Modality::Helping, 0.0, 0.8);
        assert!(
            opening.torque_nm < -0.3 && opening.drive.extensor > 0.5,
            "{opening:?}"
        );
        // Held where the user wants it: balanced co-contraction, no net torque.
        let held = check(Modality::Opposing, 1.0, 0.3);
        assert!(held.torque_nm.abs() < 1e-12);
        assert!((held.drive.extensor - 0.32).abs() < 1e-12);
        assert!((held.drive.flexor - (0.02 + 0.3 * 0.6 / 1.5)).abs() < 1e-12);
        // Pulled closed by 0.2 rad: the extensors resist.
        let pulled = check(Modality::Opposing, 1.0, 0.5);
        let stiffness = pulled.torque_nm / -0.2;
        assert!(
            stiffness > 0.8 * 0.36 - 1e-9 && stiffness < 1.4 * 0.36 + 1e-9,
            "{stiffness}"
        );
        assert!(pulled.drive.extensor > held.drive.extensor);
    }
}
