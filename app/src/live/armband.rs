//! The armband's live state: its connection, the EMG mode, the battery and the EMG stream.
//!
//! A lost connection is tried again by itself, a few times with growing pauses, setting the
//! mode again; if the armband does not answer, the page asks for it to be connected again. The
//! stream goes on across both: the time it was away is a gap, marked in the recording and on
//! the chart.

use std::cell::RefCell;
use std::rc::Rc;

use handscope_domain::live::{EmgIngest, GapLog, SimulatedPatient};
use handscope_domain::myo::{self, EmgMode};
use handscope_domain::stream::{Stream, StreamKind};
use leptos::prelude::*;
use leptos::task::spawn_local;

use super::{Connection, DeviceError, LostReason, StreamSnapshot, reconnect};
use crate::adapters::bluetooth::{self, Armband, ArmbandHandlers, ArmbandInfo};
use crate::adapters::clock::now_secs;
use crate::i18n::Language;

/// Handles to the armband's state.
#[derive(Clone, Copy)]
pub struct ArmbandLive {
    /// The connection.
    pub connection: RwSignal<Connection>,
    /// The EMG mode asked for at the next connection.
    pub mode: RwSignal<EmgMode>,
    /// The battery level, in percent.
    pub battery: RwSignal<Option<u8>>,
    /// The EMG counts, refreshed by [`ArmbandLive::refresh`].
    pub snapshot: RwSignal<StreamSnapshot>,
    ingest: StoredValue<Rc<RefCell<EmgIngest>>, LocalStorage>,
    armband: StoredValue<Option<Armband>, LocalStorage>,
    simulated: StoredValue<Option<Rc<RefCell<SimulatedPatient>>>, LocalStorage>,
    gaps: StoredValue<Rc<RefCell<GapLog>>, LocalStorage>,
    /// Counts the user's connects and disconnects: a reconnection loop started before one
    /// stops.
    generation: StoredValue<u64>,
    /// The page's language, for the names given here.
    language: Language,
}

impl ArmbandLive {
    /// Not connected; its losses and returns go to `gaps`; names are given in `language`.
    pub fn new(gaps: Rc<RefCell<GapLog>>, language: Language) -> ArmbandLive {
        ArmbandLive {
            connection: RwSignal::new(Connection::Idle),
            mode: RwSignal::new(EmgMode::Filtered50Hz),
            battery: RwSignal::new(None),
            snapshot: RwSignal::new(StreamSnapshot::default()),
            ingest: StoredValue::new_local(Rc::new(RefCell::new(EmgIngest::new(
                EmgMode::Filtered50Hz,
            )))),
            armband: StoredValue::new_local(None),
            simulated: StoredValue::new_local(None),
            gaps: StoredValue::new_local(gaps),
            generation: StoredValue::new(0),
            language,
        }
    }

    /// Whether the browser can connect an armband at all.
    pub fn supported(self) -> bool {
        bluetooth::supported()
    }

    /// Opens the chooser and connects the armband; its EMG is recorded from then on. After a
    /// lost connection in the same mode the stream goes on (the time away is a gap); otherwise
    /// a new stream starts. Call from a click.
    pub fn connect(self) {
        let mode = self.mode.get_untracked();
        let generation = self.new_generation();
        self.armband.set_value(None);
        let was_simulated = self
            .simulated
            .try_update_value(Option::take)
            .flatten()
            .is_some();
        let ingest = self.ingest.get_value();
        let ingest = if was_simulated || ingest.borrow().mode() != mode {
            let fresh = Rc::new(RefCell::new(EmgIngest::new(mode)));
            self.ingest.set_value(Rc::clone(&fresh));
            fresh
        } else {
            ingest
        };
        self.connection.set(Connection::Connecting);
        let battery = self.battery;
        let handlers = ArmbandHandlers {
            on_emg: Rc::new(move |bytes| {
                ingest.borrow_mut().push(now_secs(), &bytes);
            }),
            on_battery: Rc::new(move |bytes| {
                if let Ok(level) = myo::decode_battery(&bytes) {
                    battery.try_set(Some(level));
                }
            }),
            on_disconnect: Rc::new(move || self.lost()),
        };
        spawn_local(async move {
            let connected = bluetooth::connect(mode, handlers).await;
            if self.generation.get_value() != generation {
                return;
            }
            match connected {
                Ok((armband, info)) => {
                    self.armband.set_value(Some(armband));
                    self.connected(info);
                }
                Err(error) => self
                    .connection
                    .set(Connection::Failed(DeviceError::Armband(error))),
            }
        });
    }

    /// Starts a new generation of connections, ending the reconnection of the last one.
    fn new_generation(self) -> u64 {
        self.generation.update_value(|generation| *generation += 1);
        self.generation.get_value()
    }

    /// The armband is connected and set up (again): a gap it left is closed.
    fn connected(self, info: ArmbandInfo) {
        self.battery.set(info.battery);
        self.gaps
            .get_value()
            .borrow_mut()
            .back(StreamKind::Emg, now_secs());
        let name = info
            .name
            .unwrap_or_else(|| self.language.now().t("live-armband-unnamed"));
        self.connection.set(Connection::Connected {
            name,
            firmware: info
                .firmware
                .map(|firmware| firmware.text(self.language.now())),
        });
    }

    /// The connection was lost: a gap opens, and the armband is tried again after each of
    /// [`reconnect::PAUSES`]; if it never answers, the user is asked to connect it again.
    fn lost(self) {
        if matches!(
            self.connection.get_untracked(),
            Connection::Reconnecting { .. } | Connection::Idle
        ) {
            return;
        }
        self.gaps
            .get_value()
            .borrow_mut()
            .lost(StreamKind::Emg, now_secs());
        let generation = self.generation.get_value();
        let current = move || self.generation.get_value() == generation;
        spawn_local(async move {
            let attempt = move || async move {
                let mut armband = self.armband.try_update_value(Option::take).flatten()?;
                let reconnected = armband.reconnect().await;
                // Kept for the next attempt, unless the user has moved on (then dropped).
                if current() {
                    self.armband.set_value(Some(armband));
                }
                reconnected.ok()
            };
            match reconnect::reconnect(self.connection, current, attempt).await {
                Some(info) => self.connected(info),
                None if current() => self
                    .connection
                    .set(Connection::Lost(LostReason::ArmbandSilent)),
                None => {}
            }
        });
    }

    /// Connects the simulated armband worn by `patient`: its packets go through the same
    /// ingest as a real armband's (in the 50 Hz filtered mode).
    pub fn connect_simulated(self, patient: Rc<RefCell<SimulatedPatient>>) {
        self.new_generation();
        self.armband.set_value(None);
        self.ingest
            .set_value(Rc::new(RefCell::new(EmgIngest::new(EmgMode::Filtered50Hz))));
        self.simulated.set_value(Some(patient));
        self.battery.set(None);
        self.connection.set(Connection::Connected {
            name: self.language.now().t("live-armband-simulated"),
            firmware: None,
        });
    }

    /// Whether the simulated device is the one connected.
    pub(super) fn is_simulated(self) -> bool {
        self.simulated.with_value(Option::is_some)
    }

    /// Takes the simulated armband's packets due by `now`, if it is the one connected.
    pub(super) fn pump_simulated(self, now: f64) {
        let Some(patient) = self.simulated.get_value() else {
            return;
        };
        let ingest = self.ingest.get_value();
        let mut ingest = ingest.borrow_mut();
        for (time, packet) in patient.borrow_mut().emg_due(now) {
            ingest.push(time, &packet);
        }
    }

    /// Disconnects the armband, keeping what it recorded.
    pub fn disconnect(self) {
        self.new_generation();
        self.armband.set_value(None);
        self.simulated.set_value(None);
        self.connection.set(Connection::Idle);
    }

    /// The stream as it grows, for the live frames.
    pub(super) fn ingest(self) -> Rc<RefCell<EmgIngest>> {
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

    /// A copy of the EMG recorded since the last connection.
    pub fn stream(self) -> Stream {
        self.ingest.get_value().borrow().stream().clone()
    }
}
