//! Time-stamped sample streams, one per device, kept exactly as they arrived.
//!
//! Every timestamp in the domain is seconds on the recording's clock, an `f64`; every sample value
//! is an `f32`, which holds the armband's 16-bit envelope and the exoskeleton's readings exactly.

use crate::format::args;
use handscope_locale::{Localize, Message};
use std::fmt;

/// Seconds on the recording's clock (the host's clock at arrival, unless a format says otherwise).
pub type Timestamp = f64;

/// The devices a recording can hold a stream of. In messages (serde) by its [`StreamKind::name`].
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum StreamKind {
    /// The armband's 8 filtered, rectified EMG envelopes, on its unsigned 16-bit scale, at 50 Hz.
    Emg,
    /// The exoskeleton's motor position (rad) and current (A), at 20 Hz.
    Exo,
    /// The hand tracker's opening degree y_o (rad, 0 open to π/2 closed), at 90 Hz.
    Tracker,
}

impl StreamKind {
    /// Every kind, in the order files list them.
    pub const ALL: [StreamKind; 3] = [StreamKind::Emg, StreamKind::Exo, StreamKind::Tracker];

    /// The name of the stream in files and messages.
    pub fn name(self) -> &'static str {
        match self {
            StreamKind::Emg => "emg",
            StreamKind::Exo => "exo",
            StreamKind::Tracker => "tracker",
        }
    }

    /// The kind a file's stream name stands for.
    pub fn from_name(name: &str) -> Option<StreamKind> {
        StreamKind::ALL.into_iter().find(|kind| kind.name() == name)
    }

    /// The device's nominal sample rate, in Hz.
    pub fn nominal_rate_hz(self) -> f64 {
        match self {
            StreamKind::Emg => 50.0,
            StreamKind::Exo => 20.0,
            StreamKind::Tracker => 90.0,
        }
    }

    /// The channel names, in sample order.
    pub fn channels(self) -> &'static [&'static str] {
        match self {
            StreamKind::Emg => &EMG_CHANNELS,
            StreamKind::Exo => &["motor_position_rad", "motor_current_a"],
            StreamKind::Tracker => &["opening_rad"],
        }
    }

    /// Number of channels per sample.
    pub fn n_channels(self) -> usize {
        self.channels().len()
    }
}

impl fmt::Display for StreamKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Number of EMG pads on the armband.
pub const N_EMG_CHANNELS: usize = 8;

const EMG_CHANNELS: [&str; N_EMG_CHANNELS] = [
    "emg_1", "emg_2", "emg_3", "emg_4", "emg_5", "emg_6", "emg_7", "emg_8",
];

/// One device's samples: a timestamp each and a fixed number of channels, stored row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Stream {
    kind: StreamKind,
    times: Vec<Timestamp>,
    values: Vec<f32>,
}

/// Why a sample cannot join a stream.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SampleError {
    /// The sample has the wrong number of channels.
    ChannelCount {
        /// The stream.
        kind: StreamKind,
        /// Channels the stream has.
        expected: usize,
        /// Channels the sample has.
        found: usize,
    },
    /// The timestamp is earlier than the previous one.
    Backwards {
        /// The stream.
        kind: StreamKind,
        /// The previous sample's time.
        previous: Timestamp,
        /// The new sample's time.
        time: Timestamp,
    },
    /// The timestamp or a value is NaN or infinite.
    NotFinite {
        /// The stream.
        kind: StreamKind,
        /// The sample's time.
        time: Timestamp,
        /// `time` or the channel's name.
        field: &'static str,
    },
}

impl Localize for SampleError {
    fn message(&self) -> Message {
        match self {
            SampleError::ChannelCount {
                kind,
                expected,
                found,
            } => Message::with(
                "error-stream-channel-count",
                &[
                    ("kind", args::text(kind)),
                    ("expected", args::count(*expected)),
                    ("found", args::count(*found)),
                ],
            ),
            SampleError::Backwards {
                kind,
                previous,
                time,
            } => Message::with(
                "error-stream-backwards",
                &[
                    ("kind", args::text(kind)),
                    ("previous", args::float(*previous)),
                    ("time", args::float(*time)),
                ],
            ),
            SampleError::NotFinite { kind, time, field } => Message::with(
                "error-stream-not-finite",
                &[
                    ("kind", args::text(kind)),
                    ("time", args::float(*time)),
                    ("field", args::text(field)),
                ],
            ),
        }
    }
}

handscope_locale::english_display!(SampleError);

impl Stream {
    /// An empty stream of `kind`.
    pub fn new(kind: StreamKind) -> Stream {
        Stream {
            kind,
            times: Vec::new(),
            values: Vec::new(),
        }
    }

    /// An empty stream with room for `n_samples`.
    pub fn with_capacity(kind: StreamKind, n_samples: usize) -> Stream {
        Stream {
            kind,
            times: Vec::with_capacity(n_samples),
            values: Vec::with_capacity(n_samples * kind.n_channels()),
        }
    }

    /// Appends one sample; errors (and keeps the stream as it was) on a wrong channel count, a
    /// timestamp before the previous one, or a NaN or infinite number.
    pub fn push(&mut self, time: Timestamp, values: &[f32]) -> Result<(), SampleError> {
        check_sample(self.kind, self.times.last().copied(), time, values)?;
        self.times.push(time);
        self.values.extend_from_slice(values);
        Ok(())
    }

    /// Forgets the samples before `time`: a live stream keeps only its recent past, the
    /// recording keeps the rest.
    pub fn forget_before(&mut self, time: Timestamp) {
        let n_samples = self.times.partition_point(|&t| t < time);
        self.times.drain(..n_samples);
        self.values.drain(..n_samples * self.kind.n_channels());
    }

    /// Releases the room that growing by `push` left over; readers call it when a stream is complete.
    pub fn shrink_to_fit(&mut self) {
        self.times.shrink_to_fit();
        self.values.shrink_to_fit();
    }

    /// The device this stream comes from.
    pub fn kind(&self) -> StreamKind {
        self.kind
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether the stream has no samples.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Sample timestamps, never decreasing.
    pub fn times(&self) -> &[Timestamp] {
        &self.times
    }

    /// All values, row-major: sample `i` is `values()[i * n_channels..(i + 1) * n_channels]`.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// The channels of sample `sample_idx`.
    pub fn sample(&self, sample_idx: usize) -> Option<&[f32]> {
        let n = self.kind.n_channels();
        self.values.get(sample_idx * n..(sample_idx + 1) * n)
    }

    /// One channel's values, as an iterator over the samples.
    pub fn channel(&self, channel_idx: usize) -> impl Iterator<Item = f32> + '_ {
        self.values
            .iter()
            .skip(channel_idx)
            .step_by(self.kind.n_channels())
            .copied()
    }

    /// A copy of the samples whose times fall in `window` (found by binary search: the cost is
    /// the window's, not the stream's), for drawing the last seconds of a growing stream.
    pub fn window(&self, window: &std::ops::Range<Timestamp>) -> Stream {
        let from = self.times.partition_point(|&time| time < window.start);
        let to = self.times.partition_point(|&time| time < window.end);
        let n = self.kind.n_channels();
        Stream {
            kind: self.kind,
            times: self.times[from..to].to_vec(),
            values: self.values[from * n..to * n].to_vec(),
        }
    }

    /// Time of the first and last sample, if any.
    pub fn time_span(&self) -> Option<(Timestamp, Timestamp)> {
        Some((*self.times.first()?, *self.times.last()?))
    }

    /// Samples per second while the stream flows: intervals longer than half a second (a device
    /// lost, a pause) are left out, and samples stamped with one time (a packet of two) count
    /// each. `None` with fewer than two samples or no time between them.
    pub fn rate_hz(&self) -> Option<f64> {
        const GAP_SECS: f64 = 0.5;
        // Arrivals (distinct times) per second while flowing, times samples per arrival.
        let (mut n_steps, mut secs, mut n_arrivals) = (0_usize, 0.0, 1_usize);
        for pair in self.times.windows(2) {
            let interval = pair[1] - pair[0];
            if interval > 0.0 {
                n_arrivals += 1;
                if interval <= GAP_SECS {
                    n_steps += 1;
                    secs += interval;
                }
            }
        }
        let per_arrival = self.times.len() as f64 / n_arrivals as f64;
        (secs > 0.0).then(|| n_steps as f64 / secs * per_arrival)
    }

    /// Bytes the samples occupy in memory (timestamps and values).
    pub fn sample_bytes(&self) -> usize {
        self.times.len() * size_of::<Timestamp>() + self.values.len() * size_of::<f32>()
    }
}

/// Checks one sample of `kind` that follows a sample at `previous`: the channel count, a time no
/// earlier than `previous`, and finite numbers.
pub fn check_sample(
    kind: StreamKind,
    previous: Option<Timestamp>,
    time: Timestamp,
    values: &[f32],
) -> Result<(), SampleError> {
    if values.len() != kind.n_channels() {
        return Err(SampleError::ChannelCount {
            kind,
            expected: kind.n_channels(),
            found: values.len(),
        });
    }
    if !time.is_finite() {
        return Err(SampleError::NotFinite {
            kind,
            time,
            field: "time",
        });
    }
    if let Some(channel) = values.iter().position(|value| !value.is_finite()) {
        return Err(SampleError::NotFinite {
            kind,
            time,
            field: kind.channels()[channel],
        });
    }
    if let Some(previous) = previous
        && time < previous
    {
        return Err(SampleError::Backwards {
            kind,
            previous,
            time,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rate_leaves_out_gaps_and_counts_packets_of_two() {
        let mut emg = Stream::new(StreamKind::Emg);
        // Packets of two samples every 40 ms for 2 s, a 3 s gap, then 1 s more.
        for packet in (0..50).chain(125..150) {
            let t = f64::from(packet) * 0.04;
            emg.push(t, &[1.0; 8]).unwrap();
            emg.push(t, &[1.0; 8]).unwrap();
        }
        let rate = emg.rate_hz().unwrap();
        assert!((rate - 50.0).abs() < 0.5, "{rate}");
        assert_eq!(Stream::new(StreamKind::Exo).rate_hz(), None);
    }

    #[test]
    fn push_refuses_bad_samples_and_keeps_the_good_ones() {
        let mut exo = Stream::new(StreamKind::Exo);
        exo.push(0.0, &[0.1, 0.2]).unwrap();
        assert_eq!(
            exo.push(0.05, &[0.1]).unwrap_err().to_string(),
            "exo sample has 1 channels, expected 2"
        );
        assert_eq!(
            exo.push(-1.0, &[0.1, 0.2]).unwrap_err().to_string(),
            "exo timestamp -1 s goes back before the previous 0 s"
        );
        assert_eq!(
            exo.push(0.1, &[0.1, f32::NAN]).unwrap_err().to_string(),
            "exo sample at 0.1 s has a non-finite motor_current_a"
        );
        exo.push(0.1, &[0.3, 0.4]).unwrap();
        assert_eq!(exo.times(), [0.0, 0.1]);
        assert_eq!(exo.channel(1).collect::<Vec<_>>(), [0.2, 0.4]);
        assert_eq!(exo.sample(1), Some(&[0.3, 0.4][..]));
    }

    #[test]
    fn a_window_copies_the_samples_in_it() {
        let mut exo = Stream::new(StreamKind::Exo);
        for idx in 0..10 {
            exo.push(f64::from(idx) * 0.5, &[idx as f32, -(idx as f32)])
                .unwrap();
        }
        let window = exo.window(&(1.0..2.5));
        assert_eq!(window.times(), [1.0, 1.5, 2.0]);
        assert_eq!(window.values(), [2.0, -2.0, 3.0, -3.0, 4.0, -4.0]);
        assert!(exo.window(&(10.0..11.0)).is_empty());
        // Forgetting keeps the samples from the time on, channel for channel.
        exo.forget_before(3.2);
        assert_eq!(exo.times(), [3.5, 4.0, 4.5]);
        assert_eq!(exo.values(), [7.0, -7.0, 8.0, -8.0, 9.0, -9.0]);
        exo.push(5.0, &[10.0, -10.0]).unwrap();
        assert!(
            exo.push(4.0, &[0.0, 0.0]).is_err(),
            "time still may not go back"
        );
    }
}
