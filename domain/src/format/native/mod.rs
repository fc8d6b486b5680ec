//! The project's recording format (`.hsrec`), specified in `docs/recording-format.md`.
//!
//! Every stream is kept exactly as it arrived: `f64` timestamps and `f32` values, no resampling.
//! The file is a header followed by checksummed chunks, so a recorder appends a chunk of samples
//! at least every second and a crash loses at most the chunk being written; the reader keeps
//! everything before a torn chunk and says what it dropped.

use crate::format::args;
use handscope_locale::{Locale, Localize, Message};
use std::io;

use serde::{Deserialize, Serialize};

use crate::recording::{Device, Hand, Metadata, Modality};
use crate::stream::{SampleError, StreamKind};

mod read;
mod write;

pub use read::{NO_END, read_recording};
pub use write::{RecordingWriter, end_chunk, write_recording};

/// The first 8 bytes of every file; the CR LF and Ctrl-Z catch text-mode mangling, as PNG's do.
pub const MAGIC: [u8; 8] = *b"HSREC\r\n\x1a";
/// The format version this code writes and reads.
pub const VERSION: u16 = 1;
/// A chunk larger than this is refused as corrupt: writers emit chunks of about a second.
pub const MAX_CHUNK_BYTES: u32 = 64 << 20;
/// How often a [`RecordingWriter`] writes buffered samples, in seconds of sample time.
pub const FLUSH_INTERVAL_SECS: f64 = 1.0;

const HEADER_BYTES: usize = 16;
const TAG_METADATA: u8 = 1;
const TAG_SAMPLES: u8 = 2;
const TAG_MODALITY: u8 = 3;
const TAG_MARKER: u8 = 4;
const TAG_END: u8 = 5;
const NO_MODALITY: u8 = 255;

/// Limits that keep a corrupt or hostile file from exhausting memory.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// The most samples, over all streams, a file may hold.
    pub max_samples: usize,
}

impl Default for Limits {
    /// 50 million samples: about 70 hours of a full session, 1.2 GB in memory.
    fn default() -> Limits {
        Limits {
            max_samples: 50_000_000,
        }
    }
}

/// Why a file cannot be read as a recording.
#[derive(Debug, thiserror::Error)]
pub enum NativeError {
    /// The file does not start with the format's magic bytes.
    #[error("{}", self.localize(Locale::En))]
    NotARecording {
        /// The bytes found.
        found: Vec<u8>,
    },
    /// The file is of a version this code does not read.
    #[error("{}", self.localize(Locale::En))]
    Version {
        /// The version found.
        found: u16,
    },
    /// A chunk is malformed or fails its checksum, with more data after it.
    #[error("{}", self.localize(Locale::En))]
    Corrupt {
        /// Offset of the chunk.
        offset: u64,
        /// What is wrong.
        problem: Message,
    },
    /// The file holds more samples than [`Limits::max_samples`].
    #[error("{}", self.localize(Locale::En))]
    TooLarge {
        /// Offset where the limit was passed.
        offset: u64,
        /// The limit.
        max_samples: usize,
    },
    /// Reading failed.
    #[error(transparent)]
    Io(#[from] io::Error),
}

impl Localize for NativeError {
    fn message(&self) -> Message {
        match self {
            NativeError::NotARecording { found } => Message::with(
                "error-native-not-a-recording",
                &[
                    ("found", args::text(format!("{found:02x?}"))),
                    ("expected", args::text(format!("{MAGIC:02x?}"))),
                ],
            ),
            NativeError::Version { found } => Message::with(
                "error-native-version",
                &[
                    ("found", args::int(*found)),
                    ("version", args::int(VERSION)),
                ],
            ),
            NativeError::Corrupt { offset, problem } => Message::with(
                "error-native-corrupt",
                &[
                    ("offset", args::int(*offset)),
                    ("problem", args::message(problem)),
                ],
            ),
            NativeError::TooLarge {
                offset,
                max_samples,
            } => Message::with(
                "error-native-too-large",
                &[
                    ("offset", args::int(*offset)),
                    ("max_samples", args::count(*max_samples)),
                ],
            ),
            NativeError::Io(error) => Message::plain(error),
        }
    }
}

/// Why a sample could not be recorded.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// The sample itself is wrong; nothing was written.
    #[error(transparent)]
    Sample(#[from] SampleError),
    /// Writing failed.
    #[error(transparent)]
    Io(#[from] io::Error),
}

impl Localize for WriteError {
    fn message(&self) -> Message {
        match self {
            WriteError::Sample(error) => error.message(),
            WriteError::Io(error) => Message::plain(error),
        }
    }
}

fn stream_index(kind: StreamKind) -> usize {
    match kind {
        StreamKind::Emg => 0,
        StreamKind::Exo => 1,
        StreamKind::Tracker => 2,
    }
}

fn modality_code(modality: Modality) -> u8 {
    match modality {
        Modality::Helping => 0,
        Modality::Passive => 1,
        Modality::Opposing => 2,
    }
}

fn modality_from_code(code: u8) -> Option<Modality> {
    Modality::ALL.get(usize::from(code)).copied()
}

/// The metadata chunk's JSON, field for field.
#[derive(Serialize, Deserialize, Default)]
#[serde(default)]
struct MetadataJson {
    patient: String,
    session: String,
    date: String,
    hand: Option<String>,
    devices: std::collections::BTreeMap<String, DeviceJson>,
    notes: String,
}

#[derive(Serialize, Deserialize, Default)]
#[serde(default)]
struct DeviceJson {
    name: String,
    firmware: String,
}

fn metadata_json(metadata: &Metadata) -> Vec<u8> {
    let json = MetadataJson {
        patient: metadata.patient.clone(),
        session: metadata.session.clone(),
        date: metadata.date.clone(),
        hand: metadata.hand.map(|hand| hand.name().to_owned()),
        devices: metadata
            .devices
            .iter()
            .map(|(kind, device)| {
                (
                    kind.name().to_owned(),
                    DeviceJson {
                        name: device.name.clone(),
                        firmware: device.firmware.clone(),
                    },
                )
            })
            .collect(),
        notes: metadata.notes.clone(),
    };
    serde_json::to_vec(&json).unwrap_or_default()
}

impl MetadataJson {
    fn into_metadata(self) -> Metadata {
        Metadata {
            patient: self.patient,
            session: self.session,
            date: self.date,
            hand: self.hand.as_deref().and_then(Hand::from_name),
            devices: self
                .devices
                .into_iter()
                .filter_map(|(name, device)| {
                    let kind = StreamKind::from_name(&name)?;
                    Some((
                        kind,
                        Device {
                            name: device.name,
                            firmware: device.firmware,
                        },
                    ))
                })
                .collect(),
            notes: self.notes,
        }
    }
}

#[cfg(test)]
mod tests;
