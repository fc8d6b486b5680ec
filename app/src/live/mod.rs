//! The live session's state: each device's connection and the samples it has streamed, kept at
//! the root so that a connection outlives a visit to another page.
//!
//! Samples go into the domain's ingests (`domain::live`), never through signals; the diagnostics
//! strips read a snapshot of their counts a few times a second.

mod armband;
mod exoskeleton;

use handscope_domain::format::native::write_recording;
use handscope_domain::live::Counts;
use handscope_domain::recording::{Device, Recording};
use handscope_domain::stream::{Stream, StreamKind};
use leptos::prelude::*;

use crate::adapters::files;

pub use armband::ArmbandLive;
pub use exoskeleton::{BAUD_RATES, ExoLive};

/// Where a device's connection stands.
#[derive(Clone, Debug, PartialEq)]
pub enum Connection {
    /// Not connected.
    Idle,
    /// The chooser is open, or the device is being set up.
    Connecting,
    /// Streaming.
    Connected {
        /// The device's name.
        name: String,
        /// Its firmware, when it could be read.
        firmware: Option<String>,
    },
    /// The connection was lost; what was recorded is kept. The browser's reason, if it gave one.
    Lost(Option<String>),
    /// The connection could not be made; the message says why.
    Failed(String),
}

impl Connection {
    /// The state in a word, for the strip's `data-state`.
    pub fn word(&self) -> &'static str {
        match self {
            Connection::Idle => "idle",
            Connection::Connecting => "connecting",
            Connection::Connected { .. } => "connected",
            Connection::Lost(_) => "lost",
            Connection::Failed(_) => "failed",
        }
    }

    /// The state as the strip says it.
    pub fn text(&self) -> String {
        match self {
            Connection::Idle => "not connected".to_owned(),
            Connection::Connecting => "connecting…".to_owned(),
            Connection::Connected { name, firmware } => match firmware {
                Some(firmware) => format!("{name}, firmware {firmware}"),
                None => name.clone(),
            },
            Connection::Lost(None) => "connection lost: the samples so far are kept".to_owned(),
            Connection::Lost(Some(reason)) => {
                format!("connection lost ({reason}): the samples so far are kept")
            }
            Connection::Failed(message) => message.clone(),
        }
    }

    /// The device, for a recording's metadata, while connected.
    fn device(&self) -> Option<Device> {
        match self {
            Connection::Connected { name, firmware } => Some(Device {
                name: name.clone(),
                firmware: firmware.clone().unwrap_or_default(),
            }),
            _ => None,
        }
    }
}

/// A snapshot of one stream's counts for its diagnostics strip.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StreamSnapshot {
    /// Samples stored.
    pub samples: u64,
    /// Packets or lines that were not samples (wrong length, did not parse).
    pub malformed: u64,
    /// Samples missing by the device's sequence numbers.
    pub dropped: u64,
    /// Samples refused because their time went back.
    pub clock_back: u64,
    /// The measured rate.
    pub rate_hz: Option<f64>,
    /// The last sample's channels.
    pub last: Option<Vec<f32>>,
}

impl StreamSnapshot {
    fn of(counts: &Counts, stream: &Stream, rate_hz: Option<f64>) -> StreamSnapshot {
        StreamSnapshot {
            samples: counts.samples,
            malformed: counts.malformed,
            dropped: counts.dropped,
            clock_back: counts.clock_back,
            rate_hz,
            last: stream
                .len()
                .checked_sub(1)
                .and_then(|last| stream.sample(last))
                .map(<[f32]>::to_vec),
        }
    }

    /// The measured rate as the strip says it.
    pub fn rate_text(&self) -> String {
        self.rate_hz
            .map_or("—".to_owned(), |rate| format!("{rate:.0} Hz"))
    }

    /// The last sample's values, separated by spaces (for the strip's `data-last`).
    pub fn last_text(&self) -> String {
        self.last.as_ref().map_or(String::new(), |values| {
            values
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        })
    }
}

/// Handles to the live session, provided once at the root.
#[derive(Clone, Copy)]
pub struct LiveState {
    /// The armband, by Web Bluetooth.
    pub armband: ArmbandLive,
    /// The exoskeleton, by Web Serial.
    pub exo: ExoLive,
    /// Why the last export failed, if it did.
    pub export_error: RwSignal<Option<String>>,
}

impl LiveState {
    /// Nothing connected yet.
    pub fn new() -> LiveState {
        LiveState {
            armband: ArmbandLive::new(),
            exo: ExoLive::new(),
            export_error: RwSignal::new(None),
        }
    }

    /// Takes fresh snapshots of every device's counts.
    pub fn refresh(self) {
        self.armband.refresh();
        self.exo.refresh();
    }

    /// Offers what was recorded from every device as one `.hsrec` download.
    pub fn export(self) {
        let mut recording = Recording::default();
        recording.metadata.notes = "recorded live in Handscope".to_owned();
        for (kind, connection, stream) in [
            (
                StreamKind::Emg,
                self.armband.connection.get_untracked(),
                self.armband.stream(),
            ),
            (
                StreamKind::Exo,
                self.exo.connection.get_untracked(),
                self.exo.stream(),
            ),
        ] {
            if let Some(device) = connection.device() {
                recording.metadata.devices.insert(kind, device);
            }
            if !stream.is_empty() {
                recording.streams.insert(kind, stream);
            }
        }
        match write_recording(&recording, Vec::new()) {
            Ok(bytes) => {
                self.export_error.set(None);
                files::download_bytes("live-session.hsrec", &bytes);
            }
            Err(error) => self
                .export_error
                .set(Some(format!("the recording could not be written: {error}"))),
        }
    }
}
