//! The exoskeleton's live state: its port, the baud rate and column mapping (both kept on this
//! machine between visits), the motor stream and the commands sent.
//!
//! A port that stops delivering (unplugged, a read error) is opened again by itself, a few
//! times with growing pauses; then the page asks for it to be connected again. The stream goes
//! on across both, the time away marked as a gap.

use std::cell::RefCell;
use std::rc::Rc;

use handscope_domain::exo::{Command, LineFormat};
use handscope_domain::live::{ExoIngest, GapLog, SimulatedPatient};
use handscope_domain::stream::{Stream, StreamKind};
use leptos::prelude::*;
use leptos::task::spawn_local;

use handscope_locale::{Arg, Localize as _};

use super::{Connection, DeviceError, LostReason, StreamSnapshot, reconnect};
use crate::adapters::clock::now_secs;
use crate::adapters::serial::{self, ChosenPort, ExoPort, PortHandlers};
use crate::adapters::settings;
use crate::i18n::Language;

/// The baud rates offered; the exoskeleton's firmware runs at 115,200 (docs/exoskeleton.md).
pub const BAUD_RATES: [u32; 6] = [9_600, 38_400, 57_600, 115_200, 230_400, 921_600];
const DEFAULT_BAUD: u32 = 115_200;
const BAUD_KEY: &str = "handscope.exo.baud";
const FORMAT_KEY: &str = "handscope.exo.line-format";

/// Handles to the exoskeleton's state.
#[derive(Clone, Copy)]
pub struct ExoLive {
    /// The port's connection.
    pub connection: RwSignal<Connection>,
    /// The baud rate the port is opened at.
    pub baud: RwSignal<u32>,
    /// How the device's lines are read.
    pub format: RwSignal<LineFormat>,
    /// The motor stream's counts, refreshed by [`ExoLive::refresh`].
    pub snapshot: RwSignal<StreamSnapshot>,
    /// The last command sent, or why it could not be.
    pub command_note: RwSignal<Option<String>>,
    ingest: StoredValue<Rc<RefCell<ExoIngest>>, LocalStorage>,
    port: StoredValue<Option<Rc<ExoPort>>, LocalStorage>,
    /// The port last opened, to open it again once it is lost.
    chosen: StoredValue<Option<ChosenPort>, LocalStorage>,
    simulated: StoredValue<Option<Rc<RefCell<SimulatedPatient>>>, LocalStorage>,
    gaps: StoredValue<Rc<RefCell<GapLog>>, LocalStorage>,
    /// Counts the user's connects and disconnects: a reconnection started before one stops.
    generation: StoredValue<u64>,
    /// The page's language, for the names and notes made here.
    language: Language,
}

impl ExoLive {
    /// Not connected, with the baud rate and mapping saved on this machine (or the defaults);
    /// its losses and returns go to `gaps`; names and notes are made in `language`.
    pub fn new(gaps: Rc<RefCell<GapLog>>, language: Language) -> ExoLive {
        let baud = settings::load(BAUD_KEY)
            .and_then(|text| text.parse().ok())
            .unwrap_or(DEFAULT_BAUD);
        let format: LineFormat = settings::load(FORMAT_KEY)
            .and_then(|text| serde_json::from_str(&text).ok())
            .unwrap_or_default();
        ExoLive {
            connection: RwSignal::new(Connection::Idle),
            baud: RwSignal::new(baud),
            snapshot: RwSignal::new(StreamSnapshot::default()),
            command_note: RwSignal::new(None),
            ingest: StoredValue::new_local(Rc::new(RefCell::new(ExoIngest::new(format.clone())))),
            format: RwSignal::new(format),
            port: StoredValue::new_local(None),
            chosen: StoredValue::new_local(None),
            simulated: StoredValue::new_local(None),
            gaps: StoredValue::new_local(gaps),
            generation: StoredValue::new(0),
            language,
        }
    }

    /// Whether the browser can open a serial port at all.
    pub fn supported(self) -> bool {
        serial::supported()
    }

    /// Sets the baud rate for the next connection and keeps it on this machine.
    pub fn set_baud(self, baud: u32) {
        self.baud.set(baud);
        settings::save(BAUD_KEY, &baud.to_string());
    }

    /// Reads lines with `format` from now on (also on the open port) and keeps it on this
    /// machine.
    pub fn set_format(self, format: LineFormat) {
        if let Ok(json) = serde_json::to_string(&format) {
            settings::save(FORMAT_KEY, &json);
        }
        self.ingest
            .get_value()
            .borrow_mut()
            .set_format(format.clone());
        self.format.set(format);
    }

    /// Opens the port chooser and the chosen port; its lines are recorded from then on. After a
    /// lost port the stream goes on (the time away is a gap); after the simulated exoskeleton a
    /// new stream starts. Call from a click.
    pub fn connect(self) {
        let generation = self.new_generation();
        self.port.set_value(None);
        self.chosen.set_value(None);
        if self
            .simulated
            .try_update_value(Option::take)
            .flatten()
            .is_some()
        {
            self.ingest.set_value(Rc::new(RefCell::new(ExoIngest::new(
                self.format.get_untracked(),
            ))));
        }
        let ingest = self.ingest.get_value();
        self.connection.set(Connection::Connecting);
        let handlers = PortHandlers {
            on_bytes: Rc::new(move |bytes| {
                ingest.borrow_mut().push(now_secs(), &bytes);
            }),
            on_end: Rc::new(move |reason| self.lost(reason)),
        };
        let baud = self.baud.get_untracked();
        spawn_local(async move {
            let opened = serial::connect(baud, handlers).await;
            if self.generation.get_value() != generation {
                return;
            }
            match opened {
                Ok(port) => self.opened(port),
                Err(error) => self
                    .connection
                    .set(Connection::Failed(DeviceError::Exo(error))),
            }
        });
    }

    /// Starts a new generation of connections, ending the reconnection of the last one.
    fn new_generation(self) -> u64 {
        self.generation.update_value(|generation| *generation += 1);
        self.generation.get_value()
    }

    /// The port is open (again): a gap it left is closed.
    fn opened(self, port: ExoPort) {
        self.gaps
            .get_value()
            .borrow_mut()
            .back(StreamKind::Exo, now_secs());
        self.connection.set(Connection::Connected {
            name: port.description(self.language.now()),
            firmware: None,
        });
        self.chosen.set_value(Some(port.chosen()));
        self.port.set_value(Some(Rc::new(port)));
    }

    /// The port stopped delivering, for `reason`: a gap opens, the port is closed and opened
    /// again after each of [`reconnect::PAUSES`]; if it never opens, the user is asked.
    fn lost(self, reason: Option<String>) {
        self.gaps
            .get_value()
            .borrow_mut()
            .lost(StreamKind::Exo, now_secs());
        self.port.set_value(None);
        let Some(chosen) = self.chosen.get_value() else {
            self.connection.set(Connection::Lost(
                reason.map_or(LostReason::Unexplained, LostReason::Browser),
            ));
            return;
        };
        let generation = self.generation.get_value();
        let current = move || self.generation.get_value() == generation;
        spawn_local(async move {
            let attempt = || async { chosen.open().await.ok() };
            match reconnect::reconnect(self.connection, current, attempt).await {
                Some(port) => self.opened(port),
                None if current() => self
                    .connection
                    .set(Connection::Lost(LostReason::PortGone(reason))),
                None => {}
            }
        });
    }

    /// Connects the simulated exoskeleton worn by `patient`: its lines go through the same
    /// ingest as a real port's, read with Handscope's own protocol.
    pub fn connect_simulated(self, patient: Rc<RefCell<SimulatedPatient>>) {
        self.new_generation();
        self.port.set_value(None);
        self.chosen.set_value(None);
        self.ingest
            .set_value(Rc::new(RefCell::new(ExoIngest::new(LineFormat::default()))));
        self.simulated.set_value(Some(patient));
        self.connection.set(Connection::Connected {
            name: self.language.now().t("live-exo-simulated"),
            firmware: None,
        });
    }

    /// Whether the simulated device is the one connected.
    pub(super) fn is_simulated(self) -> bool {
        self.simulated.with_value(Option::is_some)
    }

    /// Takes the simulated exoskeleton's lines due by `now`, if it is the one connected.
    pub(super) fn pump_simulated(self, now: f64) {
        let Some(patient) = self.simulated.get_value() else {
            return;
        };
        let ingest = self.ingest.get_value();
        let mut ingest = ingest.borrow_mut();
        for (time, line) in patient.borrow_mut().exo_due(now) {
            ingest.push(time, &line);
        }
    }

    /// Closes the port, keeping what it recorded.
    pub fn disconnect(self) {
        self.new_generation();
        self.port.set_value(None);
        self.chosen.set_value(None);
        self.simulated.set_value(None);
        self.connection.set(Connection::Idle);
    }

    /// Sends `command` to the device; the note under the buttons says it was sent, or why not.
    pub fn send(self, command: Command) {
        let locale = self.language.now();
        let Some(port) = self.port.get_value() else {
            let note = if self.simulated.with_value(Option::is_some) {
                "live-exo-note-simulated"
            } else {
                "live-exo-note-connect-first"
            };
            self.command_note.set(Some(locale.t(note)));
            return;
        };
        let note = self.command_note;
        spawn_local(async move {
            note.set(Some(match port.send(command.bytes()).await {
                Ok(()) => locale.t_args(
                    "live-exo-note-sent",
                    &[("command", Arg::from(command.describe(locale)))],
                ),
                Err(error) => error.localize(locale),
            }));
        });
    }

    /// The stream as it grows, for the live frames.
    pub(super) fn ingest(self) -> Rc<RefCell<ExoIngest>> {
        self.ingest.get_value()
    }

    /// Takes a fresh snapshot of the counts for the strip.
    pub fn refresh(self) {
        let ingest = self.ingest.get_value();
        let ingest = ingest.borrow();
        self.snapshot.set(StreamSnapshot::of(
            ingest.counts(),
            ingest.stream(),
            ingest.rate_hz(),
        ));
    }

    /// A copy of the motor stream recorded since the last connection.
    pub fn stream(self) -> Stream {
        self.ingest.get_value().borrow().stream().clone()
    }
}
