//! One sequence: the physics at a fixed 1 kHz step, and each device sampling it at its own rate.
//!
//! Every step the user's behaviour (for the modality the plan gives, after their reaction time)
//! sets the muscles' torque and drive; the tendons' stretch gives their force on the fingers and on
//! the spool; then hand and motor move. After each step every device whose next sample is due
//! takes it: the exoskeleton its encoder angle and current, the armband an ADC sample (and every
//! fourth one a 50 Hz envelope packet), the tracker a frame of the opening.
//!
//! The session's [`Effects`](super::Effects) decide what is simulated on top of that: the user's
//! parameters as their impairments and habits change them (`UserParams::as_simulated`), cycles
//! not done as asked or not on time, fatigue, the involuntary drive of spasticity, tremor and
//! co-activation, the gearbox's backlash, the glove's play, and in the armband and the tracker
//! their own effects.

use super::armband::{Armband, Surroundings};
use super::behaviour::{self, Effort, Situation};
use super::clock::Clock;
use super::fatigue::Fatigue;
use super::hand::{self, FingerPair};
use super::impairment;
use super::motor::{self, Motor, Spool};
use super::muscles::{self as muscle, Muscles};
use super::params::{SessionParams, UserParams};
use super::random::{SimRng, chance, normal, sub_rng, tag};
use super::tendon::tension_n;
use super::tracker::{PoseHistory, Tracker};
use crate::recording::{Device, Marker, Metadata, Modality, Recording, Segment};
use crate::stream::{Stream, StreamKind};

/// Rate of the simulator's fixed physics step, Hz.
pub const PHYSICS_RATE_HZ: f64 = 1000.0;

/// Simulates `secs` seconds of `user` in `session` following `plan`, from `seed`.
///
/// `plan` lists the modality segments in time order; the user switches behaviour after their
/// reaction time at each segment's start, and behaves passively where no segment covers the
/// time. The recording holds the three streams with timestamps in seconds from the start, the
/// plan as its segments, a marker at every change of modality, and the devices in its metadata;
/// patient, session and date are left for the caller to fill in. The same arguments always give
/// the same recording.
pub fn simulate_sequence(
    user: &UserParams,
    session: &SessionParams,
    plan: &[Segment],
    secs: f64,
    seed: u64,
) -> Recording {
    run_sequence(user, session, plan, secs, seed).0
}

/// [`simulate_sequence`], also returning the muscles' fatigue at the end.
pub(crate) fn run_sequence(
    user: &UserParams,
    session: &SessionParams,
    plan: &[Segment],
    secs: f64,
    seed: u64,
) -> (Recording, Fatigue) {
    let user = user.as_simulated(&session.effects);
    let mut world = World::new(&user, session, seed, secs);
    let n_steps = (secs.max(0.0) * PHYSICS_RATE_HZ).ceil() as u64;
    let dt = 1.0 / PHYSICS_RATE_HZ;
    let mut cursor = PlanCursor::default();
    for step_idx in 0..n_steps {
        let time = step_idx as f64 * dt;
        let modality = cursor.modality_at(plan, time - user.behaviour.reaction_secs);
        world.step(time, dt, modality);
        world.sample_devices(((step_idx + 1) as f64 * dt).min(secs), secs);
    }
    let fatigue = world.fatigue;
    (world.into_recording(plan), fatigue)
}

/// Samples the streams will hold, plus a margin for clock drift.
fn capacity(rate_hz: f64, secs: f64) -> usize {
    (rate_hz * secs.max(0.0) * 1.01) as usize + 4
}

/// The state of everything during a sequence.
struct World<'a> {
    user: &'a UserParams,
    session: &'a SessionParams,
    motor: Motor,
    spool: Spool,
    load_nm: f64,
    pairs: [FingerPair; 2],
    muscles: Muscles,
    fatigue: Fatigue,
    cycle_idx: i64,
    effort: Effort,
    astray: bool,
    astray_rng: SimRng,
    timing_error_secs: f64,
    timing_rng: SimRng,
    behaviour_rng: SimRng,
    exo_clock: Clock,
    exo_rng: SimRng,
    armband: Armband,
    tracker: Tracker,
    poses: PoseHistory,
    emg: Stream,
    exo: Stream,
    opening: Stream,
}

impl<'a> World<'a> {
    fn new(user: &'a UserParams, session: &'a SessionParams, seed: u64, secs: f64) -> World<'a> {
        let devices = &session.devices;
        let protocol = &session.protocol;
        let start_angle = protocol.open_target_rad;
        let stretch_free_flexion = devices.tendon.spool_radius_m
            * (start_angle - session.exo.neutral_offset_rad)
            / user.anatomy.moment_arm_m;
        let pair = FingerPair {
            flexion_rad: stretch_free_flexion,
            speed_rad_s: 0.0,
        };
        let mut behaviour_rng = sub_rng(seed, &[tag::BEHAVIOUR]);
        let mut timing_rng = sub_rng(seed, &[tag::BEHAVIOUR, 2]);
        let mut exo_rng = sub_rng(seed, &[tag::EXO]);
        let exo_clock = Clock::new(
            &devices.exo_sampling.clock,
            devices.exo_sampling.rate_hz,
            &mut exo_rng,
        );
        let packet_rate_hz =
            devices.armband.adc_rate_hz / f64::from(devices.armband.samples_per_packet.max(1));
        World {
            user,
            session,
            motor: Motor::new(&devices.motor, start_angle),
            spool: Spool::new(start_angle),
            load_nm: 0.0,
            pairs: [pair; 2],
            muscles: Muscles::at_rest(&user.muscles),
            fatigue: session.fatigue,
            cycle_idx: 0,
            effort: Effort::draw(&user.behaviour, &mut behaviour_rng),
            astray: false,
            astray_rng: sub_rng(seed, &[tag::BEHAVIOUR, 1]),
            timing_error_secs: behaviour::draw_timing_error(&user.behaviour, &mut timing_rng),
            timing_rng,
            behaviour_rng,
            exo_clock,
            exo_rng,
            armband: Armband::new(
                &devices.armband,
                &user.emg,
                &session.armband,
                session.effects,
                sub_rng(seed, &[tag::ARMBAND]),
            ),
            poses: PoseHistory::default(),
            tracker: Tracker::new(
                &devices.tracker,
                session.effects,
                sub_rng(seed, &[tag::TRACKER]),
            ),
            emg: Stream::with_capacity(StreamKind::Emg, capacity(packet_rate_hz, secs)),
            exo: Stream::with_capacity(
                StreamKind::Exo,
                capacity(devices.exo_sampling.rate_hz, secs),
            ),
            opening: Stream::with_capacity(
                StreamKind::Tracker,
                capacity(devices.tracker.rate_hz, secs),
            ),
        }
    }

    /// One physics step of `dt` from `time` with the user performing `modality`.
    fn step(&mut self, time: f64, dt: f64, modality: Modality) {
        let user = self.user;
        let session = self.session;
        let protocol = &session.protocol;
        let cycle_idx = (time / protocol.cycle_secs.max(1e-3)).floor() as i64;
        if cycle_idx != self.cycle_idx {
            self.cycle_idx = cycle_idx;
            self.effort = Effort::draw(&user.behaviour, &mut self.behaviour_rng);
            self.astray = chance(&mut self.astray_rng, user.behaviour.astray_probability);
            self.timing_error_secs =
                behaviour::draw_timing_error(&user.behaviour, &mut self.timing_rng);
        }
        let effects = &session.effects;
        let lead_secs = user.behaviour.helping_lead_secs
            + if effects.timing {
                self.timing_error_secs
            } else {
                0.0
            };
        let (modality, effort) = if effects.inconsistency && self.astray {
            behaviour::astray(modality)
        } else {
            (modality, 1.0)
        };
        let [first, second] = &self.pairs;
        let situation = Situation {
            modality,
            closure: protocol.closure(time + lead_secs),
            flexion: (
                (first.flexion_rad + second.flexion_rad) / 2.0,
                (first.speed_rad_s + second.speed_rad_s) / 2.0,
            ),
            effort: self.effort,
        };
        // A tired user keeps the torque they mean (more drive from weaker muscles), the
        // co-contraction included.
        let tired = effects.fatigue.then(|| {
            (
                user.muscles.fatigued(self.fatigue),
                user.behaviour.compensating(self.fatigue),
            )
        });
        let (muscles, behaviour) = tired
            .as_ref()
            .map_or((&user.muscles, &user.behaviour), |(m, b)| (m, b));
        let command = behaviour::command(behaviour, muscles, &user.anatomy, &situation)
            .scaled(effort, muscles.rest_activation);
        let command = impairment::add_involuntary(
            command,
            &user.impairment,
            effects,
            muscles,
            situation.flexion.1,
            time,
        );
        self.muscles.step(&user.muscles, command.drive, dt);
        if effects.fatigue {
            let activation = &self.muscles.activation;
            self.fatigue.step(
                &user.muscles.fatigue,
                activation[muscle::SUPERFICIAL_FLEXOR],
                activation[muscle::FINGER_EXTENSOR],
                dt,
            );
        }

        let tendon = &session.devices.tendon;
        let spool = tendon.spool_radius_m;
        let arm = user.anatomy.moment_arm_m;
        let play = if effects.backlash {
            session.devices.motor.backlash_rad
        } else {
            0.0
        };
        self.spool
            .follow(self.motor.angle_rad(), play, self.load_nm);
        let spool_travel = spool * (self.spool.angle_rad() - session.exo.neutral_offset_rad);
        let spool_speed = spool * self.motor.speed_rad_s();
        let mut load_nm = 0.0;
        for pair_idx in 0..self.pairs.len() {
            let pair = &mut self.pairs[pair_idx];
            let stretch = spool_travel - arm * pair.flexion_rad;
            let stretch_rate = spool_speed - arm * pair.speed_rad_s;
            let tension = tension_n(
                tendon,
                session.exo.slack(pair_idx, effects.glove_play),
                stretch,
                stretch_rate,
            );
            load_nm += spool * tension;
            let torque = user.anatomy.share(pair_idx) * command.torque_nm + arm * tension;
            pair.step(&user.anatomy, torque, dt);
        }
        self.load_nm = load_nm;
        let target = protocol.motor_target(time);
        self.motor.step(&session.devices.motor, target, load_nm, dt);
    }

    /// Lets every device take the samples due by `now`, none at or after `end`.
    fn sample_devices(&mut self, now: f64, end: f64) {
        let devices = &self.session.devices;
        while self.exo_clock.next_instant() <= now && self.exo_clock.next_instant() < end {
            let instant = self.exo_clock.next_instant();
            self.exo_clock.advance();
            let motor = &devices.motor;
            let position = self.motor.encoder_rad(motor);
            let current = motor::read_current(
                motor,
                self.motor.current_a(),
                self.session.exo.current_offset_a,
                normal(&mut self.exo_rng),
            );
            let time = self.exo_clock.stamp(instant, &mut self.exo_rng);
            push(&mut self.exo, time, end, &[position as f32, current as f32]);
        }
        let [first, second] = &self.pairs;
        let around = Surroundings {
            worn_secs: self.session.worn_secs + now,
            finger_speed_rad_s: (first.speed_rad_s + second.speed_rad_s) / 2.0,
            spectral_compression: self
                .fatigue
                .spectral_compression(&self.user.muscles.fatigue),
        };
        while self.armband.next_instant() <= now && self.armband.next_instant() < end {
            if let Some((time, values)) =
                self.armband
                    .sample(&devices.armband, &self.muscles.activation, around)
            {
                push(&mut self.emg, time, end, &values);
            }
        }
        // Only a late tracker needs the poses of every step; a prompt one reads the hand when due.
        let late = self.session.effects.tracker_latency;
        if late {
            let opening = hand::opening_rad(&self.user.anatomy, &self.pairs);
            self.poses.push(now, opening);
        }
        while self.tracker.next_instant() <= now && self.tracker.next_instant() < end {
            let opening = if late {
                self.poses
                    .at(self.tracker.next_pose_instant(&devices.tracker))
            } else {
                hand::opening_rad(&self.user.anatomy, &self.pairs)
            };
            if let Some((time, value)) = self.tracker.sample(&devices.tracker, opening) {
                push(&mut self.opening, time, end, &[value]);
            }
        }
    }

    fn into_recording(self, plan: &[Segment]) -> Recording {
        let mut metadata = Metadata {
            hand: Some(self.user.hand),
            notes: "simulated by handscope-domain's session simulator".to_owned(),
            ..Metadata::default()
        };
        for (kind, name, firmware) in [
            (StreamKind::Emg, "Myo armband (simulated)", "1.5.1970"),
            (
                StreamKind::Exo,
                "Emovo Care hand exoskeleton (simulated)",
                "sim-1.0",
            ),
            (
                StreamKind::Tracker,
                "Meta Quest 3 hand tracking (simulated)",
                "sim-1.0",
            ),
        ] {
            let device = Device {
                name: name.to_owned(),
                firmware: firmware.to_owned(),
            };
            metadata.devices.insert(kind, device);
        }
        let markers = plan
            .windows(2)
            .filter(|pair| pair[0].modality != pair[1].modality)
            .map(|pair| Marker {
                time: pair[1].start,
                label: format!("switch to {}", pair[1].modality),
            })
            .collect();
        Recording {
            metadata,
            streams: [self.emg, self.exo, self.opening]
                .into_iter()
                .map(|stream| (stream.kind(), stream))
                .collect(),
            segments: plan.to_vec(),
            markers,
        }
    }
}

/// Appends a sample the simulator made, its timestamp kept inside the sequence (which ends at
/// `end`) even when the jitter would push it out; it is finite and in time order by construction.
fn push(stream: &mut Stream, time: f64, end: f64, values: &[f32]) {
    stream
        .push(time.min(end - 1e-6).max(0.0), values)
        .expect("the simulator makes finite samples in time order");
}

/// Finds the segment of a time that only moves forward, in constant time per step.
#[derive(Default)]
struct PlanCursor {
    segment_idx: usize,
}

impl PlanCursor {
    /// The modality at `time`: the first segment's before it, passive in gaps and after the end.
    fn modality_at(&mut self, plan: &[Segment], time: f64) -> Modality {
        let Some(first) = plan.first() else {
            return Modality::Passive;
        };
        if time < first.start {
            return first.modality;
        }
        while let Some(segment) = plan.get(self.segment_idx) {
            if time < segment.end {
                return if time >= segment.start {
                    segment.modality
                } else {
                    Modality::Passive
                };
            }
            self.segment_idx += 1;
        }
        Modality::Passive
    }
}

#[cfg(test)]
mod tests;
