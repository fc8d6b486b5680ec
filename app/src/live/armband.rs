//! The armband's live state: its connection, the EMG mode, the battery and the EMG stream.

use std::cell::RefCell;
use std::rc::Rc;

use handscope_domain::live::{EmgIngest, SimulatedPatient};
use handscope_domain::myo::{self, EmgMode};
use handscope_domain::stream::Stream;
use leptos::prelude::*;
use leptos::task::spawn_local;

use super::{Connection, StreamSnapshot};
use crate::adapters::bluetooth::{self, Armband, ArmbandHandlers};
use crate::state::now_secs;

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
}

impl ArmbandLive {
    /// Not connected.
    pub fn new() -> ArmbandLive {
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
        }
    }

    /// Whether the browser can connect an armband at all.
    pub fn supported(self) -> bool {
        bluetooth::supported()
    }

    /// Opens the chooser and connects the armband; its EMG is recorded from then on (a new
    /// connection starts a new stream). Call from a click.
    pub fn connect(self) {
        let mode = self.mode.get_untracked();
        self.armband.set_value(None);
        self.simulated.set_value(None);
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
                connection.try_set(Connection::Lost(None));
            }),
        };
        spawn_local(async move {
            match bluetooth::connect(mode, handlers).await {
                Ok((armband, info)) => {
                    self.armband.set_value(Some(armband));
                    self.battery.set(info.battery);
                    self.connection.set(Connection::Connected {
                        name: info.name,
                        firmware: info.firmware.map(|firmware| firmware.to_string()),
                    });
                }
                Err(error) => self.connection.set(Connection::Failed(error.to_string())),
            }
        });
    }

    /// Connects the simulated armband worn by `patient`: its packets go through the same
    /// ingest as a real armband's (in the 50 Hz filtered mode).
    pub fn connect_simulated(self, patient: Rc<RefCell<SimulatedPatient>>) {
        self.armband.set_value(None);
        self.ingest
            .set_value(Rc::new(RefCell::new(EmgIngest::new(EmgMode::Filtered50Hz))));
        self.simulated.set_value(Some(patient));
        self.battery.set(None);
        self.connection.set(Connection::Connected {
            name: "simulated armband".to_owned(),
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
