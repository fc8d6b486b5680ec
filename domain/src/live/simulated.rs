//! Simulated devices for a live session without hardware: a patient played in real time, either
//! by the session simulator (`crate::sim`) or by replaying a recording, and the simulated armband
//! and exoskeleton deliver its samples as the real devices' bytes (17-byte EMG packets, protocol
//! lines), so they go through the same ingests as real ones. The simulated patient cycles
//! helping, passive and opposing, 20 s each, one simulated minute after another, or does the
//! modality the therapist asks for ([`SimulatedPatient::follow`]); a replayed one plays its
//! recording again and again.

use crate::exo::sample_line;
use crate::myo::encode_filtered_emg;
use crate::recording::{Modality, Recording, Segment};
use crate::sim::{SimConfig, simulate_sequence};
use crate::stream::{StreamKind, Timestamp};

/// Seconds of each simulated block; the next is simulated when it ends.
const BLOCK_SECS: f64 = 60.0;
/// Seconds of each modality in a block.
const MODALITY_SECS: f64 = 20.0;

/// A simulated patient wearing both devices, on the session clock.
#[derive(Clone, Debug)]
pub struct SimulatedPatient {
    source: Source,
    block: Recording,
    /// The block's length: the next one starts this long after it.
    block_secs: f64,
    /// The block's start on its own clock (0 for a simulated one).
    block_start: Timestamp,
    /// The session time of the block's time 0.
    offset: Timestamp,
    emg_next: usize,
    exo_next: usize,
    tracker_next: usize,
    /// The exoskeleton's sequence number of its next line.
    exo_seq: u32,
    /// Which devices have asked for their samples: a block waits only for those to deliver it.
    emg_used: bool,
    exo_used: bool,
}

/// Where the blocks come from.
#[derive(Clone, Debug)]
enum Source {
    /// A freshly simulated minute each, with the next seed: the modality asked for, or the
    /// three in turn.
    Simulator {
        config: Box<SimConfig>,
        seed: u64,
        asked: Option<Modality>,
    },
    /// The same recording each time.
    Replay,
}

impl SimulatedPatient {
    /// A patient whose session starts at `start` on the session clock; `seed` makes it
    /// reproducible.
    pub fn new(start: Timestamp, seed: u64) -> SimulatedPatient {
        let config = SimConfig::default();
        let block = simulate_block(&config, seed, None);
        let source = Source::Simulator {
            config: Box::new(config),
            seed,
            asked: None,
        };
        SimulatedPatient::playing(source, block, 0.0, BLOCK_SECS, start)
    }

    /// A patient who plays `recording` from `start` on the session clock, again and again: its
    /// first sample at `start`, the next round one sample period after its last.
    pub fn replaying(recording: Recording, start: Timestamp) -> SimulatedPatient {
        let spans = || recording.streams.values().filter_map(|s| s.time_span());
        let first = spans()
            .map(|(first, _)| first)
            .reduce(f64::min)
            .unwrap_or(0.0);
        let last = spans()
            .map(|(_, last)| last)
            .reduce(f64::max)
            .unwrap_or(first);
        let period = 1.0 / StreamKind::Emg.nominal_rate_hz();
        let block_secs = (last - first + period).max(period);
        SimulatedPatient::playing(Source::Replay, recording, first, block_secs, start)
    }

    /// Plays `block` (which starts at `block_start` on its own clock and lasts `block_secs`)
    /// from `start` on the session clock, nothing delivered yet.
    fn playing(
        source: Source,
        block: Recording,
        block_start: Timestamp,
        block_secs: f64,
        start: Timestamp,
    ) -> SimulatedPatient {
        SimulatedPatient {
            source,
            block,
            block_secs,
            block_start,
            offset: start - block_start,
            emg_next: 0,
            exo_next: 0,
            tracker_next: 0,
            exo_seq: 0,
            emg_used: false,
            exo_used: false,
        }
    }

    /// The armband's packets due by `now`, each with its time on the session clock.
    pub fn emg_due(&mut self, now: Timestamp) -> Vec<(Timestamp, [u8; 17])> {
        self.emg_used = true;
        self.next_block_by(now);
        let mut due = Vec::new();
        if let Some(stream) = self.block.stream(StreamKind::Emg) {
            while let Some(&time) = stream.times().get(self.emg_next) {
                let time = self.offset + time;
                if time > now {
                    break;
                }
                if let Some(sample) = stream.sample(self.emg_next) {
                    let mut values = [0.0; 8];
                    values.copy_from_slice(sample);
                    due.push((time, encode_filtered_emg(&values)));
                }
                self.emg_next += 1;
            }
        }
        due
    }

    /// The exoskeleton's lines due by `now`, each with its time on the session clock.
    pub fn exo_due(&mut self, now: Timestamp) -> Vec<(Timestamp, Vec<u8>)> {
        self.exo_used = true;
        self.next_block_by(now);
        let mut due = Vec::new();
        if let Some(stream) = self.block.stream(StreamKind::Exo) {
            while let Some(&time) = stream.times().get(self.exo_next) {
                let session_time = self.offset + time;
                if session_time > now {
                    break;
                }
                if let Some(&[position, current]) = stream.sample(self.exo_next) {
                    let device_ms = (session_time * 1e3).round() as u32;
                    let line = sample_line(self.exo_seq, device_ms, position, current);
                    due.push((session_time, line.into_bytes()));
                    self.exo_seq = self.exo_seq.wrapping_add(1);
                }
                self.exo_next += 1;
            }
        }
        due
    }

    /// The hand tracker's ground truth due by `now`: each sample's time on the session clock,
    /// the opening y_o and the compliance y_c of the modality being played.
    pub fn truth_due(&mut self, now: Timestamp) -> Vec<(Timestamp, f32, f32)> {
        self.next_block_by(now);
        let mut due = Vec::new();
        if let Some(stream) = self.block.stream(StreamKind::Tracker) {
            while let Some(&time) = stream.times().get(self.tracker_next) {
                let session_time = self.offset + time;
                if session_time > now {
                    break;
                }
                if let (Some(&[opening]), Some(modality)) = (
                    stream.sample(self.tracker_next),
                    self.block.modality_at(time),
                ) {
                    due.push((session_time, opening, modality.compliance() as f32));
                }
                self.tracker_next += 1;
            }
        }
        due
    }

    /// From `now` on, the simulated patient does `modality` (helping, relaxing, resisting) as the
    /// therapist asks, or with `None` the three in turn again: a fresh block starts at `now`. A
    /// replayed recording plays on as recorded.
    pub fn follow(&mut self, modality: Option<Modality>, now: Timestamp) {
        let Source::Simulator {
            config,
            seed,
            asked,
        } = &mut self.source
        else {
            return;
        };
        *asked = modality;
        *seed += 1;
        self.block = simulate_block(config, *seed, modality);
        // The new block's first samples come one sample period after `now`, after every one
        // delivered so far.
        self.offset = now + 1.0 / StreamKind::Emg.nominal_rate_hz();
        self.emg_next = 0;
        self.exo_next = 0;
        self.tracker_next = 0;
    }

    /// The modality the patient is playing at `time`.
    pub fn modality_at(&self, time: Timestamp) -> Option<Modality> {
        self.block.modality_at(time - self.offset)
    }

    /// Moves on to the next block once `now` is past the current one and each device in use
    /// has delivered all of it (a device alone, the other never asked, does not wait for it).
    fn next_block_by(&mut self, now: Timestamp) {
        let delivered = |kind: StreamKind, next: usize| {
            self.block
                .stream(kind)
                .is_none_or(|stream| next >= stream.len())
        };
        if now < self.offset + self.block_start + self.block_secs
            || (self.emg_used && !delivered(StreamKind::Emg, self.emg_next))
            || (self.exo_used && !delivered(StreamKind::Exo, self.exo_next))
        {
            return;
        }
        if let Source::Simulator {
            config,
            seed,
            asked,
        } = &mut self.source
        {
            *seed += 1;
            self.block = simulate_block(config, *seed, *asked);
        }
        self.offset += self.block_secs;
        self.emg_next = 0;
        self.exo_next = 0;
        self.tracker_next = 0;
    }
}

/// One minute of the first simulated user: `asked` throughout, or helping, passive, opposing.
fn simulate_block(config: &SimConfig, seed: u64, asked: Option<Modality>) -> Recording {
    let plan = match asked {
        Some(modality) => vec![Segment {
            start: 0.0,
            end: BLOCK_SECS,
            modality,
        }],
        None => [Modality::Helping, Modality::Passive, Modality::Opposing]
            .iter()
            .enumerate()
            .map(|(idx, &modality)| Segment {
                start: idx as f64 * MODALITY_SECS,
                end: (idx + 1) as f64 * MODALITY_SECS,
                modality,
            })
            .collect::<Vec<_>>(),
    };
    simulate_sequence(
        &config.user(0),
        &config.session(0, 0),
        &plan,
        BLOCK_SECS,
        seed,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exo::LineFormat;
    use crate::live::{EmgIngest, ExoIngest};
    use crate::myo::EmgMode;

    #[test]
    fn the_simulated_patient_does_what_the_therapist_asks_and_its_streams_go_on() {
        let mut patient = SimulatedPatient::new(0.0, 9);
        let mut emg = EmgIngest::new(EmgMode::Filtered50Hz);
        let mut truth = Vec::new();
        for step in 1..=1_500 {
            let now = f64::from(step) * 0.02;
            if step == 500 {
                patient.follow(Some(Modality::Opposing), now);
            }
            for (time, packet) in patient.emg_due(now) {
                emg.push(time, &packet);
            }
            truth.extend(patient.truth_due(now));
        }
        // Asked at 10 s: opposing from then on (compliance −1), the three in turn before.
        assert_eq!(patient.modality_at(25.0), Some(Modality::Opposing));
        assert!(truth.iter().filter(|t| t.0 > 10.1).all(|t| t.2 == -1.0));
        assert!(truth.iter().any(|t| t.0 < 10.0 && t.2 == 1.0));
        // Nothing refused: the stream went on across the change.
        assert_eq!((emg.counts().clock_back, emg.counts().malformed), (0, 0));
        let times = emg.stream().times();
        let longest = times.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        assert!(longest < 1.5, "a gap of {longest} s in the EMG");
    }

    #[test]
    fn the_simulated_devices_deliver_bytes_the_ingests_read_at_the_devices_rates() {
        let mut patient = SimulatedPatient::new(100.0, 4);
        let mut emg = EmgIngest::new(EmgMode::Filtered50Hz);
        let mut exo = ExoIngest::new(LineFormat::default());
        // 130 s in steps of 20 ms, across two block boundaries.
        for step in 1..=6_500 {
            let now = 100.0 + f64::from(step) * 0.02;
            for (time, packet) in patient.emg_due(now) {
                assert!(time <= now);
                emg.push(time, &packet);
            }
            for (time, line) in patient.exo_due(now) {
                exo.push(time, &line);
            }
        }
        let (emg_counts, exo_counts) = (emg.counts(), exo.counts());
        assert_eq!((emg_counts.malformed, exo_counts.malformed), (0, 0));
        assert_eq!(
            exo_counts.dropped, 0,
            "sequence numbers run on across blocks"
        );
        let (emg_rate, exo_rate) = (emg.rate_hz().unwrap(), exo.rate_hz().unwrap());
        assert!((emg_rate - 50.0).abs() < 2.0, "{emg_rate}");
        assert!((exo_rate - 20.0).abs() < 1.0, "{exo_rate}");
        assert!(
            (6_300..=6_600).contains(&emg_counts.samples),
            "{}",
            emg_counts.samples
        );
        // The third block began at 220 s: 25 s into it, the second modality.
        assert_eq!(patient.modality_at(245.0), Some(Modality::Passive));
        let truth = patient.truth_due(300.0);
        assert!(
            truth.len() > 1_000,
            "the tracker's 90 Hz since the third block began"
        );
        assert!(
            truth
                .iter()
                .all(|&(t, y_o, _)| t <= 300.0 && (-0.2..1.8).contains(&y_o))
        );
        assert_eq!(
            truth.last().unwrap().2,
            -1.0,
            "opposing at the end of the block"
        );
    }

    #[test]
    fn a_replayed_recording_is_played_again_and_again_sample_for_sample() {
        let mut recording = simulate_block(&SimConfig::default(), 9, None);
        // Shift it to start at 5 s, as a recording on another clock does.
        for stream in recording.streams.values_mut() {
            let mut shifted = crate::stream::Stream::new(stream.kind());
            for (idx, &time) in stream.times().iter().enumerate() {
                shifted
                    .push(time + 5.0, stream.sample(idx).unwrap())
                    .unwrap();
            }
            *stream = shifted;
        }
        for segment in &mut recording.segments {
            segment.start += 5.0;
            segment.end += 5.0;
        }
        let emg_len = recording.stream(StreamKind::Emg).unwrap().len();
        let first_value = recording
            .stream(StreamKind::Emg)
            .unwrap()
            .sample(0)
            .unwrap()[0];
        let mut patient = SimulatedPatient::replaying(recording, 100.0);
        let mut emg = EmgIngest::new(EmgMode::Filtered50Hz);
        let mut truth = Vec::new();
        let mut step = 0;
        // Two rounds and a bit, in 20 ms steps.
        while f64::from(step) * 0.02 < 125.0 {
            step += 1;
            let now = 100.0 + f64::from(step) * 0.02;
            for (time, packet) in patient.emg_due(now) {
                emg.push(time, &packet);
            }
            truth.extend(patient.truth_due(now));
        }
        let times = emg.stream().times();
        assert!((times[0] - 100.0).abs() < 0.03, "starts at {}", times[0]);
        assert_eq!(emg.counts().clock_back, 0);
        assert!(
            emg.stream().len() > 2 * emg_len,
            "{} samples",
            emg.stream().len()
        );
        // The second round starts with the recording's first sample again.
        assert_eq!(
            emg.stream().sample(emg_len).unwrap()[0],
            first_value.round()
        );
        assert!(truth.iter().any(|&(_, _, y_c)| y_c == -1.0));
    }
}
