//! The session simulator: synthetic recordings of the paper's protocol, since no public recordings
//! exist.
//!
//! A simulated user wears a light hand exoskeleton and an EMG armband, and a hand tracker records
//! the ground truth, as in the paper. The simulator integrates the physics at a fixed 1 kHz step
//! and samples each device at its own rate:
//!
//! - the exoskeleton's motor is position-controlled, with torque and speed limits, an encoder that
//!   quantises its angle and a current that follows the load (`motor`);
//! - soft tendons with slack couple it to two finger pairs, so the motor reaches its target even
//!   when the hand resists (`tendon`);
//! - the hand has its own dynamics and range of motion (`hand`), and the user moves it passively,
//!   helping or opposing (`behaviour`) through forearm muscles (`muscles`);
//! - the muscles are EMG sources mixed into the armband's 8 pads by the user's anatomy and the
//!   armband's placement, which changes between sessions (`armband`);
//! - the tracker reports the opening degree with noise and short losses (`tracker`);
//! - each device has its own clock (`clock`);
//! - on top of that base model, the effects that make real patients hard (stroke, fatigue,
//!   sweat, artefacts, the tracker's errors) can each be switched off ([`Effects`]).
//!
//! [`simulate_dataset`] makes the paper's dataset (5 users × 9 calibration sequences, a second
//! day and an online run per user); [`simulate_sequence`] makes one sequence. Everything is
//! deterministic for a seed. `docs/simulator.md` describes every parameter and its sources.
//!
//! ```
//! use handscope_domain::recording::{Modality, Segment};
//! use handscope_domain::sim::{SimConfig, simulate_sequence};
//! use handscope_domain::stream::StreamKind;
//!
//! // One 20 s sequence of the first user of the paper's dataset: helping, then opposing.
//! let config = SimConfig::default();
//! let plan = [
//!     Segment { start: 0.0, end: 10.0, modality: Modality::Helping },
//!     Segment { start: 10.0, end: 20.0, modality: Modality::Opposing },
//! ];
//! let recording = simulate_sequence(&config.user(0), &config.session(0, 0), &plan, 20.0, 7);
//! let exo = recording.stream(StreamKind::Exo).unwrap();
//! assert!((399..=400).contains(&exo.len()));
//! assert_eq!(recording.markers[0].label, "switch to opposing");
//! ```

mod armband;
mod behaviour;
mod clock;
mod dataset;
mod effects;
mod fatigue;
mod fingerprint;
mod hand;
mod impairment;
mod motor;
mod muscles;
mod params;
mod protocol;
mod random;
mod sequence;
mod tendon;
#[cfg(test)]
mod testing;
mod tracker;

pub use armband::{ArmbandParams, ArmbandPlacement, EmgAnatomy};
pub use behaviour::BehaviourParams;
pub use clock::ClockParams;
pub use dataset::{SessionKind, SimConfig, SimulatedSession, simulate_dataset};
pub use effects::{Effects, UnknownEffect};
pub use fatigue::{Fatigue, FatigueParams};
pub use fingerprint::{REFERENCE_FINGERPRINT, fingerprint, reference_sequence};
pub use hand::HandParams;
pub use impairment::ImpairmentParams;
pub use motor::MotorParams;
pub use muscles::MuscleParams;
pub use params::{DeviceParams, ExoFitting, ExoSampling, SessionParams, UserParams};
pub use protocol::Protocol;
pub use sequence::{PHYSICS_RATE_HZ, simulate_sequence};
pub use tendon::TendonParams;
pub use tracker::TrackerParams;
