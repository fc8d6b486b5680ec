//! The paper's dataset, simulated: per user a first day of calibration sequences, a second day
//! of test sequences, and an online run that switches modality.
//!
//! Users, sessions and sequences each get their own seed, derived from the configuration's seed, so
//! user 3's recordings do not change when the number of users does.

use super::effects::Effects;
use super::fatigue::Fatigue;
use super::params::{DeviceParams, SessionParams, UserParams};
use super::protocol::Protocol;
use super::random::{derive_seed, tag};
use super::sequence::run_sequence;
use crate::recording::{Modality, Recording, Segment};

/// What to simulate. The default is the paper's dataset.
#[derive(Clone, Debug, PartialEq)]
pub struct SimConfig {
    /// Number of users. The paper: 5.
    pub n_users: usize,
    /// Calibration (first-day) sequences per modality and user. The paper: 3 (9 per user).
    pub n_sequences_per_modality: usize,
    /// Length of each calibration and second-day sequence, s. The paper: 60.
    pub sequence_secs: f64,
    /// Period of the exoskeleton's open-close cycle, s. The paper: 10.
    pub cycle_secs: f64,
    /// Second-day sequences per modality and user. The paper: 1 (3 per user).
    pub second_day_sequences_per_modality: usize,
    /// Length of the online run, s (0 for none). The paper: 180.
    pub online_secs: f64,
    /// How often the online run switches modality, s; it goes helping, passive, opposing and round
    /// again. The paper: 30.
    pub online_switch_secs: f64,
    /// Days between the first and the second day; the online run is on the second day. Default 7.
    pub days_between_sessions: u32,
    /// The seed every random draw derives from.
    pub seed: u64,
    /// Rest between two sequences of a day, s: the muscles recover meanwhile while sweat goes on
    /// building up. Default 60 (assumed).
    pub rest_secs: f64,
    /// The devices.
    pub devices: DeviceParams,
    /// Which realism effects are simulated (default all).
    pub effects: Effects,
}

impl Default for SimConfig {
    fn default() -> SimConfig {
        SimConfig {
            n_users: 5,
            n_sequences_per_modality: 3,
            sequence_secs: 60.0,
            cycle_secs: 10.0,
            second_day_sequences_per_modality: 1,
            online_secs: 180.0,
            online_switch_secs: 30.0,
            days_between_sessions: 7,
            seed: 0x4841_4e44_5343_4f50,
            rest_secs: 60.0,
            devices: DeviceParams::default(),
            effects: Effects::all(),
        }
    }
}

impl SimConfig {
    /// The parameters of user `user_idx` (counting from 0).
    pub fn user(&self, user_idx: usize) -> UserParams {
        UserParams::draw(derive_seed(self.seed, &[tag::USER, user_idx as u64]))
    }

    /// The session parameters of user `user_idx` on day `day_idx` (0 the first day): each later
    /// day refits the devices of the day before.
    pub fn session(&self, user_idx: usize, day_idx: usize) -> SessionParams {
        let protocol = Protocol {
            cycle_secs: self.cycle_secs,
            ..Protocol::default()
        };
        let day_seed =
            |day_idx: usize| derive_seed(self.seed, &[tag::DAY, user_idx as u64, day_idx as u64]);
        let mut session = SessionParams::draw(protocol, self.devices.clone(), day_seed(0));
        session.effects = self.effects;
        for later_idx in 1..=day_idx {
            session = session.draw_later(day_seed(later_idx));
        }
        session
    }
}

/// Which part of a user's data a sequence belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SessionKind {
    /// The first day: sequences to train on.
    Calibration,
    /// The second day: sequences to test on, with the armband put on again.
    SecondDay,
    /// The second day's online run, switching modality.
    Online,
}

impl SessionKind {
    fn seed_tag(self) -> u64 {
        match self {
            SessionKind::Calibration => 1,
            SessionKind::SecondDay => 2,
            SessionKind::Online => 3,
        }
    }
}

/// One simulated sequence with what it stands for in the dataset.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulatedSession {
    /// The user, counting from 0.
    pub user_idx: usize,
    /// Calibration, second day or online.
    pub kind: SessionKind,
    /// Position of the sequence within its day, in recording order, counting from 0. Days
    /// interleave the modalities: helping, passive, opposing, helping, …
    pub sequence_idx: usize,
    /// The modality of the whole sequence; `None` for the online run, which switches.
    pub modality: Option<Modality>,
    /// The recording.
    pub recording: Recording,
}

impl SimulatedSession {
    /// A file name stem for the sequence, e.g. `user1/day1-helping-1`, `user1/day2-opposing-1`,
    /// `user1/online`; users and repetitions count from 1.
    pub fn file_stem(&self) -> String {
        let user = self.user_idx + 1;
        let modality = self.modality.map_or("mixed", Modality::name);
        let repetition = self.sequence_idx / Modality::ALL.len() + 1;
        match self.kind {
            SessionKind::Calibration => format!("user{user}/day1-{modality}-{repetition}"),
            SessionKind::SecondDay => format!("user{user}/day2-{modality}-{repetition}"),
            SessionKind::Online => format!("user{user}/online"),
        }
    }
}

/// Simulates the dataset `config` describes: for each user in turn, the calibration sequences,
/// then the second-day sequences, then the online run, each in recording order.
pub fn simulate_dataset(config: &SimConfig) -> Vec<SimulatedSession> {
    let mut sessions = Vec::new();
    for user_idx in 0..config.n_users {
        let user = config.user(user_idx);
        let days = [
            (SessionKind::Calibration, config.n_sequences_per_modality, 0),
            (
                SessionKind::SecondDay,
                config.second_day_sequences_per_modality,
                1,
            ),
        ];
        for (kind, per_modality, day_idx) in days {
            // A day's sequences follow each other: the devices stay on (sweat builds up, the
            // armband and the glove shift a little) and the user tires and rests in between.
            let mut session = config.session(user_idx, day_idx);
            for sequence_idx in 0..per_modality * Modality::ALL.len() {
                let modality = Modality::ALL[sequence_idx % Modality::ALL.len()];
                let plan = [Segment {
                    start: 0.0,
                    end: config.sequence_secs,
                    modality,
                }];
                let day = Day {
                    user_idx,
                    kind,
                    sequence_idx,
                    session: &session,
                    user: &user,
                };
                let (simulated, fatigue) =
                    day.simulate(config, &plan, config.sequence_secs, Some(modality));
                sessions.push(simulated);
                session = day.next(config, fatigue);
            }
            if kind == SessionKind::SecondDay && config.online_secs > 0.0 {
                let plan = online_plan(config.online_secs, config.online_switch_secs);
                let day = Day {
                    user_idx,
                    kind: SessionKind::Online,
                    sequence_idx: 0,
                    session: &session,
                    user: &user,
                };
                sessions.push(day.simulate(config, &plan, config.online_secs, None).0);
            }
        }
    }
    sessions
}

/// Which sequence of which user's day is simulated.
struct Day<'a> {
    user_idx: usize,
    kind: SessionKind,
    sequence_idx: usize,
    session: &'a SessionParams,
    user: &'a UserParams,
}

impl Day<'_> {
    fn simulate(
        &self,
        config: &SimConfig,
        plan: &[Segment],
        secs: f64,
        modality: Option<Modality>,
    ) -> (SimulatedSession, Fatigue) {
        let seed = self.seed(config, tag::SEQUENCE);
        let (mut recording, fatigue) = run_sequence(self.user, self.session, plan, secs, seed);
        let day_idx = if self.kind == SessionKind::Calibration {
            0
        } else {
            1
        };
        let metadata = &mut recording.metadata;
        metadata.patient = format!("sim-user-{}", self.user_idx + 1);
        metadata.session = match self.kind {
            SessionKind::Online => "online".to_owned(),
            _ => format!("day{}-seq{:02}", day_idx + 1, self.sequence_idx + 1),
        };
        let day_number = FIRST_DAY
            + 2 * self.user_idx as i64
            + day_idx * i64::from(config.days_between_sessions);
        metadata.date = date(day_number);
        metadata.notes = format!(
            "{}: user {}, {}, seed {seed:#018x}",
            metadata.notes,
            self.user_idx + 1,
            modality.map_or_else(
                || "modality switching".to_owned(),
                |modality| modality.name().to_owned()
            ),
        );
        let simulated = SimulatedSession {
            user_idx: self.user_idx,
            kind: self.kind,
            sequence_idx: self.sequence_idx,
            modality,
            recording,
        };
        (simulated, fatigue)
    }

    /// The session of the day's next sequence, the user leaving this one with `fatigue`.
    fn next(&self, config: &SimConfig, fatigue: Fatigue) -> SessionParams {
        self.session.next_sequence(
            config.sequence_secs + config.rest_secs,
            config.rest_secs,
            fatigue,
            self.user,
            self.seed(config, tag::BETWEEN_SEQUENCES),
        )
    }

    /// This sequence's seed for the stream `stream_tag`.
    fn seed(&self, config: &SimConfig, stream_tag: u64) -> u64 {
        derive_seed(
            config.seed,
            &[
                stream_tag,
                self.user_idx as u64,
                self.kind.seed_tag(),
                self.sequence_idx as u64,
            ],
        )
    }
}

/// Segments of `secs` switching modality every `switch_secs`: helping, passive, opposing, ….
fn online_plan(secs: f64, switch_secs: f64) -> Vec<Segment> {
    let switch_secs = if switch_secs > 0.0 { switch_secs } else { secs };
    let n_segments = (secs / switch_secs).ceil() as usize;
    (0..n_segments)
        .map(|segment_idx| Segment {
            start: segment_idx as f64 * switch_secs,
            end: ((segment_idx + 1) as f64 * switch_secs).min(secs),
            modality: Modality::ALL[segment_idx % Modality::ALL.len()],
        })
        .collect()
}

/// The first user's first day, in days since 1970-01-01 (2025-03-03); each user starts two days
/// after the previous one.
const FIRST_DAY: i64 = 20_150;

/// `YYYY-MM-DD` of `days` since 1970-01-01 (the proleptic Gregorian calendar).
fn date(days: i64) -> String {
    // Howard Hinnant's civil_from_days.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let day_of_era = z.rem_euclid(146_097);
    let year_of_era =
        (day_of_era - day_of_era / 1_460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let month_index = (5 * day_of_year + 2) / 153;
    let day = day_of_year - (153 * month_index + 2) / 5 + 1;
    let month = if month_index < 10 {
        month_index + 3
    } else {
        month_index - 9
    };
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{REFERENCE_FINGERPRINT, fingerprint, reference_sequence};
    use crate::stream::StreamKind;

    /// Natively; `app/tests/web.rs` checks the same in wasm32.
    #[test]
    fn the_reference_sequence_has_its_fingerprint() {
        let found = fingerprint(&reference_sequence());
        assert_eq!(found, REFERENCE_FINGERPRINT, "now {found:#018x}");
    }

    #[test]
    #[expect(
        clippy::disallowed_methods,
        reason = "the test measures the simulator's speed; tests may read the clock"
    )]
    fn the_default_dataset_is_the_papers_and_quick_to_simulate() {
        let started = std::time::Instant::now();
        let sessions = simulate_dataset(&SimConfig::default());
        let elapsed = started.elapsed().as_secs_f64();
        let total_secs: f64 = sessions
            .iter()
            .map(|s| s.recording.segments.last().unwrap().end)
            .sum();
        eprintln!(
            "simulated the default dataset ({:.0} min of sessions) in {elapsed:.2} s",
            total_secs / 60.0
        );
        assert_eq!(total_secs, 5.0 * (9.0 * 60.0 + 3.0 * 60.0 + 180.0));
        // A generous bound: a debug build takes a few seconds; this catches a pathological slowdown.
        assert!(elapsed < 60.0, "{elapsed} s");

        assert_eq!(sessions.len(), 5 * (9 + 3 + 1));
        let stems: Vec<String> = sessions
            .iter()
            .filter(|s| s.user_idx == 0)
            .map(SimulatedSession::file_stem)
            .collect();
        let modalities = ["helping", "passive", "opposing"];
        let mut expected: Vec<String> = (1..=3)
            .flat_map(|repetition| modalities.map(|m| format!("user1/day1-{m}-{repetition}")))
            .collect();
        expected.extend(modalities.map(|m| format!("user1/day2-{m}-1")));
        expected.push("user1/online".to_owned());
        assert_eq!(stems, expected);
        assert!(
            sessions
                .iter()
                .enumerate()
                .all(|(i, s)| s.user_idx == i / 13)
        );

        let third = &sessions[2];
        assert_eq!(
            (third.kind, third.sequence_idx, third.modality),
            (SessionKind::Calibration, 2, Some(Modality::Opposing))
        );
        let metadata = &third.recording.metadata;
        assert_eq!(
            (metadata.patient.as_str(), metadata.session.as_str()),
            ("sim-user-1", "day1-seq03")
        );
        assert_eq!(metadata.date, "2025-03-03");
        assert_eq!(metadata.hand, Some(crate::recording::Hand::Left));
        assert_eq!(metadata.devices.len(), 3);
        assert!(
            metadata
                .devices
                .values()
                .all(|device| !device.name.is_empty() && !device.firmware.is_empty())
        );
        assert_eq!(
            third.recording.segments,
            [Segment {
                start: 0.0,
                end: 60.0,
                modality: Modality::Opposing
            }]
        );
        assert!(third.recording.markers.is_empty());

        let second_day = &sessions[13 + 10];
        assert_eq!(second_day.recording.metadata.session, "day2-seq02");
        assert_eq!(second_day.recording.metadata.date, "2025-03-12");
        let online = &sessions[25];
        assert_eq!((online.kind, online.modality), (SessionKind::Online, None));
        assert_eq!(online.recording.metadata.session, "online");
        assert_eq!(online.recording.metadata.date, "2025-03-12");
        let segments: Vec<(f64, Modality)> = online
            .recording
            .segments
            .iter()
            .map(|s| (s.start, s.modality))
            .collect();
        let cycle = Modality::ALL;
        assert_eq!(
            segments,
            (0..6)
                .map(|i| (30.0 * i as f64, cycle[i % 3]))
                .collect::<Vec<_>>()
        );
        let markers: Vec<f64> = online.recording.markers.iter().map(|m| m.time).collect();
        assert_eq!(markers, [30.0, 60.0, 90.0, 120.0, 150.0]);
        assert_eq!(online.recording.markers[2].label, "switch to helping");
        let (start, end) = online
            .recording
            .stream(StreamKind::Tracker)
            .unwrap()
            .time_span()
            .unwrap();
        assert!(start < 0.02 && end > 179.9 && end < 180.0, "{start} {end}");
    }

    fn tiny(seed: u64, n_users: usize) -> SimConfig {
        SimConfig {
            n_users,
            n_sequences_per_modality: 1,
            sequence_secs: 12.0,
            online_secs: 0.0,
            seed,
            ..SimConfig::default()
        }
    }

    #[test]
    fn the_same_seed_gives_the_same_recordings_and_another_seed_others() {
        let first = simulate_dataset(&tiny(1, 2));
        assert_eq!(first, simulate_dataset(&tiny(1, 2)));
        let other = simulate_dataset(&tiny(2, 2));
        assert_eq!(first.len(), other.len());
        for (a, b) in first.iter().zip(&other) {
            assert_eq!(a.file_stem(), b.file_stem());
            for kind in StreamKind::ALL {
                assert_ne!(
                    a.recording.stream(kind),
                    b.recording.stream(kind),
                    "{} {kind}",
                    a.file_stem()
                );
            }
        }
        // A user's recordings do not depend on how many users there are.
        assert_eq!(simulate_dataset(&tiny(1, 1))[..], first[..6]);
        // Nor on other sequences: every sequence has its own seed.
        let emg = |s: &SimulatedSession| s.recording.stream(StreamKind::Emg).cloned();
        assert_ne!(emg(&first[0]), emg(&first[3]));
    }

    #[test]
    fn dates_count_days_in_the_gregorian_calendar() {
        assert_eq!(date(0), "1970-01-01");
        assert_eq!(date(FIRST_DAY), "2025-03-03");
        assert_eq!(date(19_782), "2024-02-29");
        assert_eq!(date(19_783), "2024-03-01");
        assert_eq!(date(-1), "1969-12-31");
    }

    #[test]
    fn online_plans_cover_the_run() {
        let plan = online_plan(100.0, 30.0);
        let covered: Vec<(f64, f64, Modality)> =
            plan.iter().map(|s| (s.start, s.end, s.modality)).collect();
        assert_eq!(
            covered,
            [
                (0.0, 30.0, Modality::Helping),
                (30.0, 60.0, Modality::Passive),
                (60.0, 90.0, Modality::Opposing),
                (90.0, 100.0, Modality::Helping),
            ]
        );
        assert_eq!(online_plan(50.0, 0.0).len(), 1);
    }
}
