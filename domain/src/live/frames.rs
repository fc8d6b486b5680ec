//! Frames built live, as samples arrive, by `sync`'s causal rule: the frame at time `t` is built
//! once the session clock has passed `t`, from each input's latest sample at or before `t`
//! ([`held_sample`]), at the times [`FrameClock`] settles (a paced frame at the arrival of the
//! pacing stream's sample, so it is built at that arrival). Every sample is stamped with its
//! arrival time on the same clock, so by `t` every sample a frame at `t` can hold has arrived.
//! `synchronise` over the recorded streams builds the same frames, value for value: what was
//! estimated live is what a replay estimates.
//!
//! The frame clock starts at the latest first sample of the streams the model needs, and is
//! paced by one of them, as `synchronise` starts at the latest first sample of the recording's
//! inputs and is paced by one of those; the two agree when the recording holds the streams the
//! model needs (docs/design.md, Streams).

use std::collections::BTreeMap;

use crate::stream::{Stream, StreamKind, Timestamp};
use crate::sync::{FrameClock, SyncConfig, held_sample, pacing_stream};

/// The input streams of a live frame, in the order their channels are laid out in a row: the
/// EMG's 8 channels, then the exoskeleton's 2.
pub const LIVE_INPUTS: [StreamKind; 2] = [StreamKind::Emg, StreamKind::Exo];

/// Frames built by one [`FrameBuilder::advance`]: consecutive frames from `first_idx`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LiveFrames {
    /// Index of the first frame on the frame clock.
    pub first_idx: usize,
    /// Each frame's time.
    pub times: Vec<Timestamp>,
    /// [`FrameBuilder::WIDTH`] values per frame, the channels of [`LIVE_INPUTS`] in order; NaN
    /// for a stream with no sample to hold.
    pub values: Vec<f32>,
    /// Each frame's newest input, when it is new: the arrival time of the latest sample at or
    /// before the frame's time over its streams, if it arrived after the previous frame's time
    /// (`None` for a frame that holds no sample the previous one did not: a device lost). From
    /// it the page measures the delay from a sample's arrival to its estimate drawn.
    pub newest_inputs: Vec<Option<Timestamp>>,
}

impl LiveFrames {
    /// Number of frames.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }
}

/// Builds frames on one clock as a live session's streams grow.
#[derive(Clone, Debug)]
pub struct FrameBuilder {
    config: SyncConfig,
    needed: Vec<StreamKind>,
    pacing: Option<StreamKind>,
    clock: Option<FrameClock>,
}

impl FrameBuilder {
    /// Values per frame: every channel of [`LIVE_INPUTS`].
    pub const WIDTH: usize = 10;

    /// A builder at `config`'s rate (the model's) whose clock starts once every stream in
    /// `needed` has a sample.
    pub fn new(config: SyncConfig, needed: Vec<StreamKind>) -> FrameBuilder {
        let inputs: Vec<StreamKind> = LIVE_INPUTS
            .into_iter()
            .filter(|kind| needed.contains(kind))
            .collect();
        FrameBuilder {
            pacing: pacing_stream(&inputs, config.rate_hz),
            config,
            needed,
            clock: None,
        }
    }

    /// The frame clock's start, once it has started.
    pub fn start(&self) -> Option<Timestamp> {
        self.clock.as_ref().map(FrameClock::start)
    }

    /// Frames per second.
    pub fn rate_hz(&self) -> f64 {
        self.config.rate_hz
    }

    /// The frames whose time is at most `now` and that were not built before, from `streams`
    /// (each live input stream as received so far).
    pub fn advance(
        &mut self,
        now: Timestamp,
        streams: &BTreeMap<StreamKind, &Stream>,
    ) -> LiveFrames {
        let mut frames = LiveFrames {
            first_idx: self.clock.as_ref().map_or(0, FrameClock::settled),
            ..LiveFrames::default()
        };
        let clock = match self.clock {
            Some(ref mut clock) => clock,
            None => {
                let Some(start) = self.clock_start(streams) else {
                    return frames;
                };
                let clock = FrameClock::new(start, self.config.rate_hz, self.pacing.is_some());
                self.clock.insert(clock)
            }
        };
        let arrivals = self
            .pacing
            .and_then(|kind| streams.get(&kind))
            .map_or(&[][..], |stream| stream.times());
        let max_gaps = LIVE_INPUTS.map(|kind| {
            let max_gap = self.config.max_gap_secs.get(&kind).copied();
            (kind, max_gap.unwrap_or(f64::INFINITY))
        });
        loop {
            let previous = clock.previous();
            let Some(time) = clock.next(arrivals, now) else {
                break;
            };
            frames.times.push(time);
            let newest = newest_input(streams, time)
                .filter(|&arrival| previous.is_none_or(|previous| arrival > previous));
            frames.newest_inputs.push(newest);
            for (kind, max_gap) in max_gaps {
                match streams
                    .get(&kind)
                    .and_then(|stream| held_sample(stream, time, max_gap))
                {
                    Some(sample) => frames.values.extend_from_slice(sample),
                    None => frames
                        .values
                        .extend(std::iter::repeat_n(f32::NAN, kind.n_channels())),
                }
            }
        }
        frames
    }

    /// The latest first sample of the needed streams, once each has one.
    fn clock_start(&self, streams: &BTreeMap<StreamKind, &Stream>) -> Option<Timestamp> {
        if self.needed.is_empty() {
            return None;
        }
        self.needed
            .iter()
            .map(|kind| streams.get(kind)?.times().first().copied())
            .try_fold(f64::NEG_INFINITY, |latest, first| Some(latest.max(first?)))
    }
}

/// The time of the latest sample at or before `time` over `streams`.
fn newest_input(streams: &BTreeMap<StreamKind, &Stream>, time: Timestamp) -> Option<Timestamp> {
    streams
        .values()
        .filter_map(|stream| {
            let times = stream.times();
            let idx = times.partition_point(|&t| t <= time).checked_sub(1)?;
            Some(times[idx])
        })
        .reduce(f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recording::{Modality, Recording, Segment};
    use crate::sim::{SimConfig, simulate_sequence};
    use crate::sync::synchronise;

    /// A simulated session's EMG and exoskeleton, with the exoskeleton starting late and a
    /// stretch of EMG lost.
    fn recording() -> Recording {
        let config = SimConfig::default();
        let plan = [Segment {
            start: 0.0,
            end: 12.0,
            modality: Modality::Helping,
        }];
        let mut recording =
            simulate_sequence(&config.user(1), &config.session(1, 0), &plan, 12.0, 5);
        recording.streams.remove(&StreamKind::Tracker);
        let keep = |kind: StreamKind, keep: &dyn Fn(f64) -> bool, recording: &mut Recording| {
            let old = recording.streams.remove(&kind).unwrap();
            let mut new = Stream::new(kind);
            for (idx, &time) in old.times().iter().enumerate() {
                if keep(time) {
                    new.push(time, old.sample(idx).unwrap()).unwrap();
                }
            }
            recording.streams.insert(kind, new);
        };
        keep(StreamKind::Exo, &|t| t > 0.73, &mut recording);
        keep(
            StreamKind::Emg,
            &|t| !(5.0..5.6).contains(&t),
            &mut recording,
        );
        recording
    }

    #[test]
    fn frames_built_as_samples_arrive_equal_the_replayed_frames() {
        let recording = recording();
        let config = SyncConfig {
            rate_hz: 50.0,
            ..SyncConfig::default()
        };
        let replayed = synchronise(&recording, &config).unwrap();

        // Deliver every sample in arrival order, advancing the builder after each arrival and
        // at irregular moments in between.
        let mut arrivals: Vec<(Timestamp, StreamKind, usize)> = LIVE_INPUTS
            .iter()
            .flat_map(|&kind| {
                let stream = recording.stream(kind).unwrap();
                (0..stream.len()).map(move |idx| (stream.times()[idx], kind, idx))
            })
            .collect();
        arrivals.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut live: BTreeMap<StreamKind, Stream> =
            LIVE_INPUTS.iter().map(|&k| (k, Stream::new(k))).collect();
        let mut builder = FrameBuilder::new(config, LIVE_INPUTS.to_vec());
        let mut built = LiveFrames::default();
        for (step, &(time, kind, idx)) in arrivals.iter().enumerate() {
            let sample = recording.stream(kind).unwrap().sample(idx).unwrap();
            live.get_mut(&kind).unwrap().push(time, sample).unwrap();
            // Any moment before the next arrival: by then nothing else has arrived.
            let next = arrivals.get(step + 1).map_or(time, |a| a.0);
            let now = time + (next - time) * (step % 7) as f64 / 7.0;
            let streams = live.iter().map(|(&k, s)| (k, s)).collect();
            let frames = builder.advance(now, &streams);
            assert_eq!(frames.first_idx, built.len(), "frames follow on");
            built.times.extend(frames.times);
            built.values.extend(frames.values);
        }

        assert_eq!(builder.start(), Some(replayed.start));
        assert!(built.len() >= replayed.n_frames, "{} frames", built.len());
        let emg = replayed.stream(StreamKind::Emg).unwrap();
        let exo = replayed.stream(StreamKind::Exo).unwrap();
        let mut gaps = 0;
        for frame_idx in 0..replayed.n_frames {
            assert_eq!(built.times[frame_idx], replayed.time(frame_idx));
            let row = &built.values[frame_idx * 10..(frame_idx + 1) * 10];
            let expected: Vec<f32> = emg[frame_idx * 8..(frame_idx + 1) * 8]
                .iter()
                .chain(&exo[frame_idx * 2..(frame_idx + 1) * 2])
                .copied()
                .collect();
            gaps += usize::from(row[0].is_nan());
            assert_eq!(
                row.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                expected.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                "frame {frame_idx}"
            );
        }
        assert!(gaps > 20, "the lost EMG leaves frames without EMG: {gaps}");
    }

    #[test]
    fn the_clock_waits_for_every_needed_stream() {
        let mut emg = Stream::new(StreamKind::Emg);
        emg.push(1.0, &[0.25; 8]).unwrap();
        emg.push(1.48, &[0.5; 8]).unwrap();
        let mut builder = FrameBuilder::new(SyncConfig::default(), LIVE_INPUTS.to_vec());
        let only_emg = [(StreamKind::Emg, &emg)].into();
        assert!(builder.advance(3.0, &only_emg).is_empty());
        let mut exo = Stream::new(StreamKind::Exo);
        exo.push(1.5, &[0.1, 0.2]).unwrap();
        let both = [(StreamKind::Emg, &emg), (StreamKind::Exo, &exo)].into();
        let frames = builder.advance(1.55, &both);
        assert_eq!(frames.times, [1.5, 1.52, 1.54]);
        assert_eq!(
            frames.newest_inputs,
            [Some(1.5), None, None],
            "the exoskeleton's sample is the newest, and new only to the first frame"
        );
        assert_eq!(
            frames.values[..10],
            [0.5; 8]
                .iter()
                .chain(&[0.1, 0.2])
                .copied()
                .collect::<Vec<_>>()[..]
        );
        // Paced by the EMG, which stopped: a frame is settled half a period after its time, the
        // one at 1.6 s by 1.61 s.
        let frames = builder.advance(1.62, &both);
        assert_eq!((frames.first_idx, frames.len()), (3, 3));
        assert_eq!(
            frames.values[0], 0.5,
            "1.56 s holds the EMG sample of 1.48 s"
        );
        assert!(frames.values[20].is_nan(), "at 1.6 s it is too old");
    }
}
