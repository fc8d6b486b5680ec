//! The XDF importer: LabRecorder's files, which hold any LSL streams, become a
//! [`Recording`](crate::recording::Recording).
//!
//! Two choices shape this module.
//!
//! **Which stream is which.** An XDF file names its streams freely, so an [`XdfMapping`] says
//! which of them become the EMG, exoskeleton and tracker streams and the markers, and which of
//! their channels to take. [`describe_xdf`] lists the file's streams so that a user can choose;
//! streams no rule matches are skipped with a warning.
//!
//! **Which clock.** Every sample gets LSL's synchronised time: its own timestamp plus the clock
//! offset LabRecorder measured for its stream, interpolated linearly between two measurements (the
//! first offset before the first measurement, the last after the last). Samples without their own
//! timestamp get the previous one plus a sample period at the nominal rate, as the `xdf` crate
//! computes them. A clock reset, where a measurement's collection time is earlier than the one
//! before, starts a new clock epoch; a sample takes its offset from the epoch whose collection
//! times lie nearest its own timestamp, which is on the same (sending) clock. The `xdf` crate 0.1.2
//! refuses files with such resets, so we take the clock offset chunks out before it parses the
//! file and apply them here. Each stream's samples end up in synchronised time order.
//!
//! Marker strings `modality:helping`, `modality:passive` and `modality:opposing` start modality
//! segments and `modality:none` ends one; they become [`Segment`](crate::recording::Segment)s,
//! not [`Marker`](crate::recording::Marker)s. A segment lasts until the next modality marker or
//! else until the recording's last timestamp.
//!
//! [`write_xdf`] writes a recording the other way, as LabRecorder would have recorded it, so that
//! pyxdf and other XDF tools can read it and [`read_xdf`] reads the same recording back.

mod clock;
mod mapping;
mod read;
#[cfg(test)]
mod tests;
mod write;

pub use mapping::{XdfMapping, XdfRule, XdfSelector, XdfTarget};
pub use read::{describe_xdf, read_xdf};
pub use write::write_xdf;

use crate::format::args;
use crate::stream::{StreamKind, Timestamp};
use handscope_locale::{Localize, Message};

/// What a marker label starts with when it sets the modality, e.g. `modality:passive`.
pub const MODALITY_PREFIX: &str = "modality:";

/// The modality marker that ends a segment without starting another: `modality:none`.
pub const MODALITY_NONE: &str = "none";
/// What an XDF file says about one of its streams, for choosing a mapping.
#[derive(Clone, Debug, PartialEq)]
pub struct XdfStreamInfo {
    /// The stream's id in the file.
    pub id: u32,
    /// The header's `name`, if any.
    pub name: Option<String>,
    /// The header's `type`, if any.
    pub stream_type: Option<String>,
    /// The header's `channel_count`.
    pub n_channels: usize,
    /// The channel labels from the header's `desc/channels`, empty if it has none.
    pub channel_labels: Vec<String>,
    /// The header's `channel_format`: `int8`, `int16`, `int32`, `int64`, `float32`, `double64` or
    /// `string`.
    pub format: &'static str,
    /// The header's `nominal_srate`; `None` for irregular streams (0 in the file).
    pub nominal_rate_hz: Option<f64>,
    /// Number of samples in the file.
    pub n_samples: usize,
    /// Synchronised time of the first and last sample (as [`read_xdf`] uses them), if any.
    pub time_span: Option<(Timestamp, Timestamp)>,
}

impl XdfStreamInfo {
    /// The stream's name for messages: its name, or `#` and its id when it has none.
    pub fn label(&self) -> String {
        self.name.clone().unwrap_or_else(|| format!("#{}", self.id))
    }
}

/// Why an XDF import failed as a whole.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum XdfError {
    /// The input does not start with XDF's magic bytes.
    NotXdf,
    /// The `xdf` crate cannot parse the file.
    Parse {
        /// What the `xdf` crate reported.
        reason: String,
    },
    /// A mapped stream has another number of channels than its target.
    ChannelCount {
        /// The stream's label.
        stream: String,
        /// Channels the stream has.
        found: usize,
        /// Channels the target has.
        expected: usize,
        /// What the mapping makes of the stream.
        target: XdfTarget,
    },
    /// A rule lists another number of channels than its target has.
    RuleChannelCount {
        /// The stream's label.
        stream: String,
        /// Channels the rule lists.
        found: usize,
        /// Channels the target has.
        expected: usize,
        /// What the mapping makes of the stream.
        target: XdfTarget,
    },
    /// A rule takes a channel the stream does not have.
    ChannelIndex {
        /// The stream's label.
        stream: String,
        /// The channel the rule takes.
        channel: usize,
        /// Channels the stream has.
        n_channels: usize,
    },
    /// A stream of strings is mapped onto a stream of numbers.
    NotNumeric {
        /// The stream's label.
        stream: String,
        /// The target stream.
        kind: StreamKind,
    },
    /// Two streams with samples map onto the same stream.
    Ambiguous {
        /// The stream's kind.
        kind: StreamKind,
        /// The first XDF stream's label.
        first: String,
        /// The second XDF stream's label.
        second: String,
    },
    /// No rule of the mapping matches any stream.
    NothingMapped {
        /// Streams in the file.
        n_streams: usize,
    },
}

impl Localize for XdfError {
    fn message(&self) -> Message {
        match self {
            XdfError::NotXdf => Message::new("error-xdf-not-xdf"),
            XdfError::Parse { reason } => {
                Message::with("error-xdf-parse", &[("reason", args::text(reason))])
            }
            XdfError::ChannelCount {
                stream,
                found,
                expected,
                target,
            } => Message::with(
                "error-xdf-channel-count",
                &[
                    ("stream", args::debug(stream)),
                    ("found", args::count(*found)),
                    ("expected", args::count(*expected)),
                    ("target", args::text(target)),
                ],
            ),
            XdfError::RuleChannelCount {
                stream,
                found,
                expected,
                target,
            } => Message::with(
                "error-xdf-rule-channel-count",
                &[
                    ("stream", args::debug(stream)),
                    ("found", args::count(*found)),
                    ("expected", args::count(*expected)),
                    ("target", args::text(target)),
                ],
            ),
            XdfError::ChannelIndex {
                stream,
                channel,
                n_channels,
            } => Message::with(
                "error-xdf-channel-index",
                &[
                    ("stream", args::debug(stream)),
                    ("channel", args::count(*channel)),
                    ("n_channels", args::count(*n_channels)),
                ],
            ),
            XdfError::NotNumeric { stream, kind } => Message::with(
                "error-xdf-not-numeric",
                &[("stream", args::debug(stream)), ("kind", args::text(kind))],
            ),
            XdfError::Ambiguous {
                kind,
                first,
                second,
            } => Message::with(
                "error-xdf-ambiguous",
                &[
                    ("kind", args::text(kind)),
                    ("first", args::debug(first)),
                    ("second", args::debug(second)),
                ],
            ),
            XdfError::NothingMapped { n_streams } => Message::with(
                "error-xdf-nothing-mapped",
                &[("n_streams", args::count(*n_streams))],
            ),
        }
    }
}

handscope_locale::english_display!(XdfError);
