//! The devices' bytes into streams: each notification or serial chunk decoded, stamped with
//! its arrival time and appended, with what could not be stored counted.

use crate::exo::{Line, LineFormat, LineSplitter, SequenceTracker, parse_line};
use crate::myo::{EmgMode, decode_filtered_emg, decode_raw_emg};
use crate::stream::{Stream, StreamKind, Timestamp};

/// How many arrivals the measured sample rate looks back over.
const RATE_WINDOW: usize = 50;

/// What a live device has delivered and what was refused, for the diagnostics strip.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Counts {
    /// Samples stored.
    pub samples: u64,
    /// Packets or lines that were not samples of the right shape (wrong length, did not parse).
    pub malformed: u64,
    /// Samples missing by the device's sequence numbers.
    pub dropped: u64,
    /// Samples refused because their time went back before the previous one.
    pub clock_back: u64,
    /// Recent arrival times, for the measured rate.
    arrivals: std::collections::VecDeque<Timestamp>,
}

impl Counts {
    /// Samples per second over the recent arrivals, once there are two.
    pub fn rate_hz(&self, samples_per_arrival: f64) -> Option<f64> {
        let (first, last) = (self.arrivals.front()?, self.arrivals.back()?);
        let span = last - first;
        (self.arrivals.len() > 1 && span > 0.0)
            .then(|| (self.arrivals.len() - 1) as f64 * samples_per_arrival / span)
    }

    fn arrived(&mut self, time: Timestamp) {
        if self.arrivals.len() == RATE_WINDOW {
            self.arrivals.pop_front();
        }
        self.arrivals.push_back(time);
    }
}

/// The armband's EMG notifications into the EMG stream.
#[derive(Clone, Debug)]
pub struct EmgIngest {
    mode: EmgMode,
    stream: Stream,
    counts: Counts,
}

impl EmgIngest {
    /// An empty stream for notifications in `mode`.
    pub fn new(mode: EmgMode) -> EmgIngest {
        EmgIngest {
            mode,
            stream: Stream::new(StreamKind::Emg),
            counts: Counts::default(),
        }
    }

    /// Takes one notification that arrived at `arrival` (seconds on the session clock) and
    /// returns how many samples it added. A raw packet's two samples are placed 1/200 s apart,
    /// the second at its arrival. A packet of the wrong length, or one whose time goes back, is
    /// counted and stores nothing.
    pub fn push(&mut self, arrival: Timestamp, bytes: &[u8]) -> usize {
        let samples: Vec<(Timestamp, [f32; 8])> = match self.mode {
            EmgMode::Filtered50Hz => match decode_filtered_emg(bytes) {
                Ok(values) => vec![(arrival, values)],
                Err(_) => return self.malformed(),
            },
            EmgMode::Raw200Hz => match decode_raw_emg(bytes) {
                Ok([first, second]) => {
                    vec![
                        (arrival - 1.0 / self.mode.rate_hz(), first),
                        (arrival, second),
                    ]
                }
                Err(_) => return self.malformed(),
            },
        };
        let mut added = 0;
        for (time, values) in samples {
            if self.stream.push(time, &values).is_ok() {
                added += 1;
            } else {
                self.counts.clock_back += 1;
            }
        }
        if added > 0 {
            self.counts.arrived(arrival);
        }
        self.counts.samples += added as u64;
        added
    }

    fn malformed(&mut self) -> usize {
        self.counts.malformed += 1;
        0
    }

    /// The samples stored so far (those not forgotten).
    pub fn stream(&self) -> &Stream {
        &self.stream
    }

    /// Forgets the samples before `time` (the counts keep counting them).
    pub fn forget_before(&mut self, time: Timestamp) {
        self.stream.forget_before(time);
    }

    /// The mode its notifications are read in.
    pub fn mode(&self) -> EmgMode {
        self.mode
    }

    /// What arrived and what was refused.
    pub fn counts(&self) -> &Counts {
        &self.counts
    }

    /// The measured EMG sample rate.
    pub fn rate_hz(&self) -> Option<f64> {
        let per_packet = match self.mode {
            EmgMode::Filtered50Hz => 1.0,
            EmgMode::Raw200Hz => 2.0,
        };
        self.counts.rate_hz(per_packet)
    }
}

/// The exoskeleton's serial bytes into the exoskeleton stream, through a [`LineFormat`].
#[derive(Debug)]
pub struct ExoIngest {
    format: LineFormat,
    splitter: LineSplitter,
    sequence: SequenceTracker,
    stream: Stream,
    counts: Counts,
}

impl ExoIngest {
    /// An empty stream read with `format`.
    pub fn new(format: LineFormat) -> ExoIngest {
        ExoIngest {
            format,
            splitter: LineSplitter::default(),
            sequence: SequenceTracker::default(),
            stream: Stream::new(StreamKind::Exo),
            counts: Counts::default(),
        }
    }

    /// Reads the lines still to come with `format` (a therapist corrected the mapping).
    pub fn set_format(&mut self, format: LineFormat) {
        self.format = format;
    }

    /// Takes the bytes of one read from the port, which arrived at `arrival`, and returns how many
    /// samples they completed. Every complete sample line is stamped with `arrival`; lines that
    /// do not parse are counted, gaps in the sequence numbers are counted as dropped.
    pub fn push(&mut self, arrival: Timestamp, bytes: &[u8]) -> usize {
        let mut added = 0;
        for line in self.splitter.push(bytes) {
            let sample = match line.map(|line| parse_line(&line, &self.format)) {
                Ok(Ok(Line::Sample(sample))) => sample,
                Ok(Ok(Line::Other)) => continue,
                Ok(Err(_)) | Err(_) => {
                    self.counts.malformed += 1;
                    continue;
                }
            };
            if let Some(seq) = sample.seq {
                self.counts.dropped += self.sequence.next(seq);
            }
            if self
                .stream
                .push(arrival, &[sample.position_rad, sample.current_a])
                .is_ok()
            {
                self.counts.arrived(arrival);
                added += 1;
            } else {
                self.counts.clock_back += 1;
            }
        }
        self.counts.samples += added as u64;
        added
    }

    /// The samples stored so far (those not forgotten).
    pub fn stream(&self) -> &Stream {
        &self.stream
    }

    /// Forgets the samples before `time` (the counts keep counting them).
    pub fn forget_before(&mut self, time: Timestamp) {
        self.stream.forget_before(time);
    }

    /// What arrived and what was refused.
    pub fn counts(&self) -> &Counts {
        &self.counts
    }

    /// The measured line rate.
    pub fn rate_hz(&self) -> Option<f64> {
        self.counts.rate_hz(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn packet(value: u16) -> Vec<u8> {
        let mut bytes: Vec<u8> = (0..8).flat_map(|ch| (value + ch).to_le_bytes()).collect();
        bytes.push(0);
        bytes
    }

    #[test]
    fn emg_packets_become_samples_and_bad_ones_are_counted() {
        let mut emg = EmgIngest::new(EmgMode::Filtered50Hz);
        for idx in 0..100u16 {
            assert_eq!(emg.push(f64::from(idx) * 0.02, &packet(idx)), 1);
        }
        assert_eq!(emg.push(2.5, &[0; 16]), 0);
        assert_eq!(emg.push(1.0, &packet(7)), 0);
        let stream = emg.stream();
        assert_eq!(stream.len(), 100);
        assert_eq!(stream.sample(99).unwrap()[..3], [99.0, 100.0, 101.0]);
        assert_eq!(
            (
                emg.counts().samples,
                emg.counts().malformed,
                emg.counts().clock_back
            ),
            (100, 1, 1)
        );
        let rate = emg.rate_hz().unwrap();
        assert!((rate - 50.0).abs() < 1e-6, "{rate}");
    }

    #[test]
    fn raw_packets_hold_two_samples() {
        let mut emg = EmgIngest::new(EmgMode::Raw200Hz);
        assert_eq!(emg.push(1.0, &[1; 16]), 2);
        assert_eq!(emg.stream().times(), [0.995, 1.0]);
        assert_eq!(emg.push(1.01, &packet(1)), 0);
        assert_eq!(emg.counts().malformed, 1);
    }

    #[test]
    fn serial_lines_become_samples_with_drops_and_garbage_counted() {
        let mut exo = ExoIngest::new(LineFormat::default());
        assert_eq!(exo.push(0.0, b"T,1,0,0.1,0.2\nT,2,5"), 1);
        assert_eq!(exo.push(0.05, b"0,0.2,0.3\nA,start\nT,5,200,0.3,0.1\n"), 2);
        assert_eq!(exo.push(0.1, b"T,6,250,zero,0.1\n\xff\n"), 0);
        assert_eq!(exo.stream().len(), 3);
        assert_eq!(exo.stream().sample(2).unwrap(), [0.3, 0.1]);
        let counts = exo.counts();
        assert_eq!(
            (counts.samples, counts.dropped, counts.malformed),
            (3, 2, 2)
        );
    }
}
