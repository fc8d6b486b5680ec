//! The live session's state: the armband's connection and the EMG it has streamed, kept at the
//! root so that a connection outlives a visit to another page.
//!
//! Samples go into the domain's [`EmgIngest`], never through signals; the diagnostics strip reads
//! a snapshot of its counts a few times a second.

use std::cell::RefCell;
use std::rc::Rc;

use handscope_domain::format::native::write_recording;
use handscope_domain::live::EmgIngest;
use handscope_domain::myo::{self, EmgMode, Firmware};
use handscope_domain::recording::{Device, Recording};
use handscope_domain::stream::StreamKind;
use leptos::prelude::*;
use leptos::task::spawn_local;

use crate::adapters::bluetooth::{self, Armband, ArmbandHandlers};
use crate::adapters::files;
use crate::state::now_secs;

/// Where the armband's connection stands.
#[derive(Clone, Debug, PartialEq)]
pub enum Connection {
    /// Not connected.
    Idle,
    /// The chooser is open, or the armband is being set up.
    Connecting,
    /// Streaming.
    Connected {
        /// The device's name.
        name: String,
        /// Its firmware, when it could be read.
        firmware: Option<Firmware>,
    },
    /// The connection was lost; what was recorded is kept.
    Lost,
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
            Connection::Lost => "lost",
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
            Connection::Lost => "connection lost: the samples so far are kept".to_owned(),
            Connection::Failed(message) => message.clone(),
        }
    }
}

/// A snapshot of the EMG stream's counts for the diagnostics strip.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EmgSnapshot {
    /// Samples stored.
    pub samples: u64,
    /// Packets of the wrong length.
    pub malformed: u64,
    /// Packets whose time went back.
    pub clock_back: u64,
    /// The measured rate.
    pub rate_hz: Option<f64>,
    /// The last sample's eight channels.
    pub last: Option<Vec<f32>>,
}

/// Handles to the live session, provided once at the root.
#[derive(Clone, Copy)]
pub struct LiveState {
    /// The armband's connection.
    pub connection: RwSignal<Connection>,
    /// The EMG mode asked for at the next connection.
    pub mode: RwSignal<EmgMode>,
    /// The battery level, in percent.
    pub battery: RwSignal<Option<u8>>,
    /// The EMG counts, refreshed by [`LiveState::refresh`].
    pub emg: RwSignal<EmgSnapshot>,
    ingest: StoredValue<Rc<RefCell<EmgIngest>>, LocalStorage>,
    armband: StoredValue<Option<Armband>, LocalStorage>,
}

impl LiveState {
    /// Nothing connected yet.
    pub fn new() -> LiveState {
        LiveState {
            connection: RwSignal::new(Connection::Idle),
            mode: RwSignal::new(EmgMode::Filtered50Hz),
            battery: RwSignal::new(None),
            emg: RwSignal::new(EmgSnapshot::default()),
            ingest: StoredValue::new_local(Rc::new(RefCell::new(EmgIngest::new(
                EmgMode::Filtered50Hz,
            )))),
            armband: StoredValue::new_local(None),
        }
    }

    /// Whether the browser can connect an armband at all.
    pub fn bluetooth_supported(self) -> bool {
        bluetooth::supported()
    }

    /// Opens the chooser and connects the armband; its EMG is recorded from then on (a new
    /// connection starts a new stream). Call from a click.
    pub fn connect_armband(self) {
        let mode = self.mode.get_untracked();
        self.armband.set_value(None);
        let ingest = Rc::new(RefCell::new(EmgIngest::new(mode)));
        self.ingest.set_value(Rc::clone(&ingest));
        self.connection.set(Connection::Connecting);
        let battery = self.battery;
        let connection = self.connection;
        let handlers = ArmbandHandlers {
            on_emg: Box::new(move |bytes| {
                ingest.borrow_mut().push(now_secs(), &bytes);
            }),
            on_battery: Box::new(move |bytes| {
                if let Ok(level) = myo::decode_battery(&bytes) {
                    battery.try_set(Some(level));
                }
            }),
            on_disconnect: Box::new(move || {
                connection.try_set(Connection::Lost);
            }),
        };
        spawn_local(async move {
            match bluetooth::connect(mode, handlers).await {
                Ok((armband, info)) => {
                    self.armband.set_value(Some(armband));
                    self.battery.set(info.battery);
                    self.connection.set(Connection::Connected {
                        name: info.name,
                        firmware: info.firmware,
                    });
                }
                Err(error) => self.connection.set(Connection::Failed(error.to_string())),
            }
        });
    }

    /// Disconnects the armband, keeping what it recorded.
    pub fn disconnect_armband(self) {
        self.armband.set_value(None);
        self.connection.set(Connection::Idle);
    }

    /// Takes a fresh snapshot of the counts for the strip.
    pub fn refresh(self) {
        let ingest = self.ingest.get_value();
        let ingest = ingest.borrow();
        let counts = ingest.counts();
        let stream = ingest.stream();
        let snapshot = EmgSnapshot {
            samples: counts.samples,
            malformed: counts.malformed,
            clock_back: counts.clock_back,
            rate_hz: ingest.rate_hz(),
            last: stream
                .len()
                .checked_sub(1)
                .and_then(|last| stream.sample(last))
                .map(<[f32]>::to_vec),
        };
        self.emg.set(snapshot);
    }

    /// Offers what was recorded as a `.hsrec` download.
    pub fn export(self) {
        let ingest = self.ingest.get_value();
        let mut recording = Recording::default();
        recording.metadata.notes = "recorded live in Handscope".to_owned();
        if let Connection::Connected { name, firmware } = self.connection.get_untracked() {
            recording.metadata.devices.insert(
                StreamKind::Emg,
                Device {
                    name,
                    firmware: firmware.map(|f| f.to_string()).unwrap_or_default(),
                },
            );
        }
        recording
            .streams
            .insert(StreamKind::Emg, ingest.borrow().stream().clone());
        match write_recording(&recording, Vec::new()) {
            Ok(bytes) => files::download_bytes("live-session.hsrec", &bytes),
            Err(error) => self.connection.set(Connection::Failed(format!(
                "the recording could not be written: {error}"
            ))),
        }
    }
}
