//! The effects that make simulated patients as hard to read as real ones, each of which can be
//! switched off on its own (for an ablation, or to test the physics underneath).
//!
//! Every effect's parameters are drawn whether it is on or not, from random streams of their
//! own, so switching one off changes nothing else: the same user, the same armband placement,
//! the same noise, only without that effect. `docs/simulator.md` (Effects) gives each one's
//! parameters, ranges and sources, and which evaluation figure it moves.

use std::fmt;

/// Which of the realism effects are on. [`Effects::default`] has them all on; [`Effects::none`]
/// leaves the base physics (motor, tendons, hand, muscles, armband, tracker with white noise and
/// losses).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Effects {
    /// Between users: velocity-dependent stretch reflex of the finger flexors (stroke).
    pub spasticity: bool,
    /// Between users: an involuntary 4–8 Hz oscillation of the finger muscles' drive.
    pub tremor: bool,
    /// Between users: weakness and flexor co-activation when extending (stroke).
    pub weakness: bool,
    /// Between users: how strongly each person helps and opposes.
    pub effort_habits: bool,
    /// Between users: a flexion contracture and an incomplete fist (reduced range of motion).
    pub range_of_motion: bool,
    /// Within a session: cycles in which the user does not do what was asked (relaxes while
    /// asked to help or oppose, helps a little while asked to stay passive).
    pub inconsistency: bool,
    /// Within a session: a helping user's timing varying from cycle to cycle.
    pub timing: bool,
    /// Between users: subcutaneous fat, which attenuates and spreads each muscle's field.
    pub fat_layer: bool,
    /// Within a session: muscle fatigue (more drive for the same torque, a slower EMG).
    pub fatigue: bool,
    /// Within a session: sweat under the dry electrodes, whose contact gain rises.
    pub sweat: bool,
    /// Within a session: the armband sliding a little between sequences.
    pub band_sliding: bool,
    /// Within a session: artefacts from the muscles and skin moving under the pads.
    pub motion_artefacts: bool,
    /// Within a session: cable and contact spikes that saturate a pad for tens of milliseconds.
    pub contact_spikes: bool,
    /// Within a session: a pad losing skin contact for a second or two.
    pub lift_off: bool,
    /// Within a session: mains interference picked up by the electrodes.
    pub mains_hum: bool,
    /// The exoskeleton: backlash in the gearbox between encoder and spool.
    pub backlash: bool,
    /// The exoskeleton: play between the glove and the fingers inside it.
    pub glove_play: bool,
    /// The exoskeleton: the fitting (tendon slack, the glove's position) drifting between sequences.
    pub fitting_drift: bool,
    /// The tracker: flexion underestimated and noisier as the fingers hide each other.
    pub occlusion: bool,
    /// The tracker: the hand model's fit wandering about the true pose by a Quest-like amount.
    pub tracker_jitter: bool,
    /// The tracker: poses from 30 Hz camera frames, reported 45 ms late.
    pub tracker_latency: bool,
}

impl Effects {
    /// Every effect on (the default).
    pub fn all() -> Effects {
        let mut effects = Effects::none();
        for (_, on) in effects.switches_mut() {
            *on = true;
        }
        effects
    }

    /// Every effect off: the base physics only.
    pub fn none() -> Effects {
        Effects {
            spasticity: false,
            tremor: false,
            weakness: false,
            effort_habits: false,
            range_of_motion: false,
            inconsistency: false,
            timing: false,
            fat_layer: false,
            fatigue: false,
            sweat: false,
            band_sliding: false,
            motion_artefacts: false,
            contact_spikes: false,
            lift_off: false,
            mains_hum: false,
            backlash: false,
            glove_play: false,
            fitting_drift: false,
            occlusion: false,
            tracker_jitter: false,
            tracker_latency: false,
        }
    }

    /// Every effect's name, as the CLI's `--without` takes it, in the order of the fields.
    pub fn names() -> [&'static str; 21] {
        Effects::none().switches_mut().map(|(name, _)| name)
    }

    /// Each effect's name with its switch, in the order of the fields: the one list of them.
    fn switches_mut(&mut self) -> [(&'static str, &mut bool); 21] {
        [
            ("spasticity", &mut self.spasticity),
            ("tremor", &mut self.tremor),
            ("weakness", &mut self.weakness),
            ("effort_habits", &mut self.effort_habits),
            ("range_of_motion", &mut self.range_of_motion),
            ("inconsistency", &mut self.inconsistency),
            ("timing", &mut self.timing),
            ("fat_layer", &mut self.fat_layer),
            ("fatigue", &mut self.fatigue),
            ("sweat", &mut self.sweat),
            ("band_sliding", &mut self.band_sliding),
            ("motion_artefacts", &mut self.motion_artefacts),
            ("contact_spikes", &mut self.contact_spikes),
            ("lift_off", &mut self.lift_off),
            ("mains_hum", &mut self.mains_hum),
            ("backlash", &mut self.backlash),
            ("glove_play", &mut self.glove_play),
            ("fitting_drift", &mut self.fitting_drift),
            ("occlusion", &mut self.occlusion),
            ("tracker_jitter", &mut self.tracker_jitter),
            ("tracker_latency", &mut self.tracker_latency),
        ]
    }

    /// The switch called `name` (one of [`Effects::names`]).
    pub fn switch_mut(&mut self, name: &str) -> Result<&mut bool, UnknownEffect> {
        self.switches_mut()
            .into_iter()
            .find_map(|(known, on)| (known == name).then_some(on))
            .ok_or_else(|| UnknownEffect(name.to_owned()))
    }

    /// These effects with the one called `name` switched off.
    pub fn without(mut self, name: &str) -> Result<Effects, UnknownEffect> {
        *self.switch_mut(name)? = false;
        Ok(self)
    }
}

impl Default for Effects {
    fn default() -> Effects {
        Effects::all()
    }
}

/// A name that is not one of [`Effects::names`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownEffect(pub String);

impl fmt::Display for UnknownEffect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{:?} is not a simulator effect; the effects are {}",
            self.0,
            Effects::names().join(", ")
        )
    }
}

impl std::error::Error for UnknownEffect {}

#[cfg(test)]
mod tests;
