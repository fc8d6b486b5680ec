//! The live session's state: each device's connection and the samples it has streamed, kept at
//! the root so that a connection outlives a visit to another page.
//!
//! Samples go into the domain's ingests (`domain::live`), never through signals; the diagnostics
//! strips read a snapshot of their counts a few times a second.

mod armband;
mod estimator;
mod exoskeleton;
mod protocol;
mod reconnect;
mod recorder;

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::rc::Rc;
use std::time::Duration;

use handscope_domain::format::native::{Limits, read_recording, write_recording};
use handscope_domain::live::{Counts, GapLog, LIVE_MEMORY_SECS, SimulatedPatient};
use handscope_domain::recording::{Device, Metadata, Modality, Recording};
use handscope_domain::stream::{Stream, StreamKind};
use handscope_locale::{Arg, Locale, Localize, Message, decimal};
use leptos::prelude::*;
use leptos::task::spawn_local;

use crate::adapters::bluetooth::BluetoothError;
use crate::adapters::clock::now_secs;
use crate::adapters::files;
use crate::adapters::serial::SerialError;
use crate::i18n::{Language, language};
use crate::route;
use crate::state::AppState;

pub use armband::ArmbandLive;
pub use estimator::{Estimator, RunState};
pub use exoskeleton::{BAUD_RATES, ExoLive};
pub use protocol::ProtocolLive;
pub use recorder::RecorderLive;

/// How often the simulated devices deliver and due frames are built and sent to the model: a
/// quarter of a 50 Hz frame, so a frame waits at most 5 ms past its time (and a batch that was
/// in flight no longer than that) before it goes to the model.
const TICK: Duration = Duration::from_millis(5);
/// How often the old past is forgotten, s: each time costs a copy of what is kept.
const FORGET_EVERY: f64 = 10.0;
/// The simulated patient's seed: every visit simulates the same session.
const SIMULATION_SEED: u64 = 2024;
/// The demo recording the landing page plays, with its ground truth, through the demo model.
const DEMO_RECORDING: &str = "assets/demo/online.hsrec";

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
    /// The connection was lost and is being tried again: attempt `attempt` of `of`.
    Reconnecting {
        /// The attempt under way, from 1.
        attempt: usize,
        /// How many are made before the user is asked.
        of: usize,
    },
    /// The connection was lost; what was recorded is kept.
    Lost(LostReason),
    /// The connection could not be made, for this reason.
    Failed(DeviceError),
}

/// Why a device's connection was lost, as its strip says it.
#[derive(Clone, Debug, PartialEq)]
pub enum LostReason {
    /// The browser gave no reason.
    Unexplained,
    /// The browser's reason.
    Browser(String),
    /// The armband did not answer the attempts to connect it again.
    ArmbandSilent,
    /// The port did not come back after the browser's reason (if it gave one).
    PortGone(Option<String>),
}

impl LostReason {
    /// The reason in `locale`, if there is one to give.
    fn text(&self, locale: Locale) -> Option<String> {
        match self {
            LostReason::Unexplained => None,
            LostReason::Browser(reason) => Some(reason.clone()),
            LostReason::ArmbandSilent => Some(locale.t("live-lost-armband-silent")),
            LostReason::PortGone(None) => Some(locale.t("live-lost-port-gone")),
            LostReason::PortGone(Some(reason)) => Some(locale.t_args(
                "live-lost-port-gone-after",
                &[("reason", Arg::from(reason.as_str()))],
            )),
        }
    }
}

/// Why a device could not be connected.
#[derive(Clone, Debug, PartialEq)]
pub enum DeviceError {
    /// The armband, by Web Bluetooth.
    Armband(BluetoothError),
    /// The exoskeleton's port, by Web Serial.
    Exo(SerialError),
}

impl Localize for DeviceError {
    fn message(&self) -> Message {
        match self {
            DeviceError::Armband(error) => error.message(),
            DeviceError::Exo(error) => error.message(),
        }
    }
}

impl Connection {
    /// The state in a word, for the strip's `data-state`.
    pub fn word(&self) -> &'static str {
        match self {
            Connection::Idle => "idle",
            Connection::Connecting => "connecting",
            Connection::Connected { .. } => "connected",
            Connection::Reconnecting { .. } => "reconnecting",
            Connection::Lost(_) => "lost",
            Connection::Failed(_) => "failed",
        }
    }

    /// The state as the strip says it, in `locale`.
    pub fn text(&self, locale: Locale) -> String {
        match self {
            Connection::Idle => locale.t("live-connection-idle"),
            Connection::Connecting => locale.t("live-connection-connecting"),
            Connection::Connected { name, firmware } => match firmware {
                Some(firmware) => locale.t_args(
                    "live-connection-firmware",
                    &[
                        ("name", Arg::from(name.as_str())),
                        ("firmware", Arg::from(firmware.as_str())),
                    ],
                ),
                None => name.clone(),
            },
            Connection::Reconnecting { attempt, of } => locale.t_args(
                "live-connection-reconnecting",
                &[("attempt", (*attempt).into()), ("of", (*of).into())],
            ),
            Connection::Lost(reason) => match reason.text(locale) {
                Some(reason) => locale.t_args(
                    "live-connection-lost-because",
                    &[("reason", Arg::from(reason))],
                ),
                None => locale.t("live-connection-lost"),
            },
            Connection::Failed(error) => error.localize(locale),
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

    /// The measured rate as the strip says it, in `locale`.
    pub fn rate_text(&self, locale: Locale) -> String {
        self.rate_hz.map_or("—".to_owned(), |rate| {
            locale.t_args("live-rate-hz", &[("rate", decimal(rate, 0))])
        })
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
    /// The live run of the model in use.
    pub estimator: Estimator,
    /// The recording being made.
    pub recorder: RecorderLive,
    /// Why the last export failed, if it did.
    pub export_error: RwSignal<Option<String>>,
    /// Why the demo or another recording could not be replayed, if it could not.
    pub demo_problem: RwSignal<Option<String>>,
    patient: StoredValue<Option<Rc<RefCell<SimulatedPatient>>>, LocalStorage>,
    gaps: StoredValue<Rc<RefCell<GapLog>>, LocalStorage>,
    /// When the streams and estimates last forgot their old past, on the session clock.
    forgotten_at: StoredValue<f64>,
    /// The simulated patient's hand tracker, while both devices are simulated.
    truth: StoredValue<Rc<RefCell<Stream>>, LocalStorage>,
    /// The guided calibration, when one is under way.
    pub protocol: ProtocolLive,
    /// The page's language, for the messages made here.
    language: Language,
}

impl LiveState {
    /// Nothing connected yet. The live run follows `app`'s model: each model that loads starts
    /// a fresh run, which estimates the frames as they come due while the app is open.
    pub fn new(app: AppState) -> LiveState {
        let gaps = Rc::new(RefCell::new(GapLog::default()));
        let language = language();
        let live = LiveState {
            armband: ArmbandLive::new(Rc::clone(&gaps), language),
            exo: ExoLive::new(Rc::clone(&gaps), language),
            estimator: Estimator::new(),
            recorder: RecorderLive::new(language),
            export_error: RwSignal::new(None),
            demo_problem: RwSignal::new(None),
            patient: StoredValue::new_local(None),
            gaps: StoredValue::new_local(gaps),
            forgotten_at: StoredValue::new(0.0),
            truth: StoredValue::new_local(Rc::new(RefCell::new(Stream::new(StreamKind::Tracker)))),
            protocol: ProtocolLive::new(),
            language,
        };
        Effect::new(move |_| {
            if app.model.with(Option::is_some)
                && let Some(worker) = app.worker()
            {
                live.estimator.restart(&worker);
            }
        });
        // A device connected while recording: the recording names it from then on.
        Effect::new(move |_| {
            let connected = [live.armband.connection, live.exo.connection]
                .map(|connection| connection.with(|c| c.device().is_some()));
            if connected.contains(&true) {
                live.recorder.set_devices(live.devices());
            }
        });
        // A newcomer opening the app's address, with nothing stored, sees the real pipeline at
        // work: the demo recording played through the demo model.
        let landing = route::is_bare_address();
        Effect::new(move |played: Option<bool>| {
            if played == Some(true) || !app.restored.get() {
                return played.unwrap_or(false);
            }
            let nothing_here = app.model.with_untracked(Option::is_none)
                && app.entries.with_untracked(Vec::is_empty)
                && live
                    .armband
                    .connection
                    .with_untracked(|c| *c == Connection::Idle)
                && live
                    .exo
                    .connection
                    .with_untracked(|c| *c == Connection::Idle);
            if landing && nothing_here {
                live.play_demo(app);
            }
            true
        });
        if let Ok(handle) = set_interval_with_handle(move || live.tick(app), TICK) {
            on_cleanup(move || handle.clear());
        }
        live
    }

    /// The simulated patient both simulated devices are worn by, made at the first use.
    pub fn simulated_patient(self) -> Rc<RefCell<SimulatedPatient>> {
        if let Some(patient) = self.patient.get_value() {
            return patient;
        }
        let patient = Rc::new(RefCell::new(SimulatedPatient::new(
            now_secs(),
            SIMULATION_SEED,
        )));
        self.patient.set_value(Some(Rc::clone(&patient)));
        patient
    }

    /// Plays the demo recording through the demo model: both simulated devices replay its
    /// EMG and motor samples as the devices' bytes, in real time and again and again, and its
    /// hand tracker is the ground truth drawn.
    pub fn play_demo(self, app: AppState) {
        app.use_demo_model();
        spawn_local(async move {
            let bytes = match files::fetch_bundled(DEMO_RECORDING).await {
                Ok(bytes) => bytes,
                Err(error) => {
                    return self
                        .demo_problem
                        .set(Some(error.localize(self.language.now())));
                }
            };
            match read_recording(bytes.as_slice(), &Limits::default()) {
                Ok(imported) => self.replay(imported.recording),
                Err(error) => self.demo_problem.set(Some(format!(
                    "{DEMO_RECORDING}: {}",
                    error.localize(self.language.now())
                ))),
            }
        });
    }

    /// Plays the loaded recording called `name` as if it were live, through the model in use:
    /// both simulated devices replay its samples as the devices' bytes, again and again, with its
    /// hand tracker (if it has one) as the ground truth.
    pub fn replay_loaded(self, app: AppState, name: &str) {
        let recording = app.entries.with_untracked(|entries| {
            entries
                .iter()
                .find(|entry| entry.name == name)
                .map(|entry| Recording::clone(&entry.recording))
        });
        match recording {
            Some(recording) => self.replay(recording),
            None => self.demo_problem.set(Some(
                self.language
                    .now()
                    .t_args("live-replay-gone", &[("name", Arg::from(name))]),
            )),
        }
    }

    /// Both simulated devices replay `recording` from now on.
    fn replay(self, recording: Recording) {
        let patient = Rc::new(RefCell::new(SimulatedPatient::replaying(
            recording,
            now_secs(),
        )));
        self.patient.set_value(Some(Rc::clone(&patient)));
        self.armband.connect_simulated(Rc::clone(&patient));
        self.exo.connect_simulated(patient);
        self.demo_problem.set(None);
    }

    /// Takes what the simulated devices delivered by now, then sends the frames now due to the
    /// model: in that order, so a frame is built only once every sample up to its time is in.
    fn tick(self, app: AppState) {
        let now = now_secs();
        self.forget_old(now);
        self.armband.pump_simulated(now);
        self.exo.pump_simulated(now);
        // With both devices simulated, the simulated patient's own hand is the ground truth.
        if self.armband.is_simulated()
            && self.exo.is_simulated()
            && let Some(patient) = self.patient.get_value()
        {
            let due = patient.borrow_mut().truth_due(now);
            self.estimator.push_truth(&due);
            // The simulated patient's hand tracker, recorded as a real one would be: a
            // recording of simulated devices carries its ground truth (a calibration's).
            let truth = self.truth.get_value();
            let mut truth = truth.borrow_mut();
            for (time, opening, _) in due {
                truth.push(time, &[opening]).ok();
            }
        }
        self.protocol.tick(self, app, now);
        let (emg, exo) = (self.armband.ingest(), self.exo.ingest());
        let (emg, exo) = (emg.borrow(), exo.borrow());
        let truth = self.truth.get_value();
        let truth = truth.borrow();
        let gaps = self.gaps.get_value();
        self.recorder.tick(
            app,
            &[emg.stream(), exo.stream(), &truth],
            gaps.borrow().markers(),
            now,
        );
        let Some(worker) = app.worker() else {
            return;
        };
        let streams: BTreeMap<StreamKind, &Stream> = [
            (StreamKind::Emg, emg.stream()),
            (StreamKind::Exo, exo.stream()),
        ]
        .into();
        self.estimator.tick(&worker, &streams, now);
    }

    /// Every [`FORGET_EVERY`] seconds, forgets the streams' and estimates' past beyond
    /// [`LIVE_MEMORY_SECS`], long since recorded: memory stays flat over a long session.
    fn forget_old(self, now: f64) {
        if now - self.forgotten_at.get_value() < FORGET_EVERY {
            return;
        }
        self.forgotten_at.set_value(now);
        let before = now - LIVE_MEMORY_SECS;
        self.armband.ingest().borrow_mut().forget_before(before);
        self.exo.ingest().borrow_mut().forget_before(before);
        self.truth.get_value().borrow_mut().forget_before(before);
        self.estimator.forget_before(before);
    }

    /// Takes fresh snapshots of every device's counts and of the estimates.
    pub fn refresh(self) {
        self.armband.refresh();
        self.exo.refresh();
        self.estimator.refresh();
        self.recorder.refresh();
    }

    /// Where a device's connection was lost, until `now` for one still lost: shaded on the chart.
    pub fn gap_ranges(self, now: f64) -> Vec<std::ops::Range<f64>> {
        self.gaps.get_value().borrow().ranges(now)
    }

    /// The devices' streams over `window`, with the losses and returns as markers: what the
    /// live chart of the inputs draws.
    pub fn inputs(self, window: &std::ops::Range<f64>) -> Recording {
        let mut inputs = Recording::default();
        for stream in [
            self.armband.ingest().borrow().stream().window(window),
            self.exo.ingest().borrow().stream().window(window),
        ] {
            if !stream.is_empty() {
                inputs.streams.insert(stream.kind(), stream);
            }
        }
        inputs.markers = self.gaps.get_value().borrow().markers().to_vec();
        inputs
    }

    /// Starts recording what the devices stream from now on.
    pub fn start_recording(self) {
        self.recorder.start(self.devices(), now_secs());
    }

    /// Stops the recording; it joins the loaded recordings.
    pub fn stop_recording(self, app: AppState) {
        self.recorder.stop(app, now_secs());
    }

    /// Sets a marker now, numbered in the recording.
    pub fn mark(self) {
        let number = self.recorder.summary.get_untracked().markers + 1;
        let label = self
            .language
            .now()
            .t_args("live-marker-label", &[("number", number.into())]);
        self.recorder.mark(now_secs(), label);
    }

    /// The modality the patient is asked for from now on (`None`: no label). A simulated
    /// patient does as asked.
    pub fn set_modality(self, modality: Option<Modality>) {
        let now = now_secs();
        self.recorder.set_modality(now, modality);
        if (self.armband.is_simulated() || self.exo.is_simulated())
            && let Some(patient) = self.patient.get_value()
        {
            patient.borrow_mut().follow(modality, now);
        }
    }

    /// Whether a device is connected (or simulated) to record from.
    pub fn any_connected(self) -> bool {
        !self.devices().is_empty()
    }

    /// The devices connected, for a recording's metadata.
    fn devices(self) -> BTreeMap<StreamKind, Device> {
        [
            (StreamKind::Emg, self.armband.connection.get_untracked()),
            (StreamKind::Exo, self.exo.connection.get_untracked()),
        ]
        .into_iter()
        .filter_map(|(kind, connection)| Some((kind, connection.device()?)))
        .collect()
    }

    /// Offers the live estimates kept (the last [`LIVE_MEMORY_SECS`]) as a CSV download
    /// (`time_s,y_o_hat,y_c_hat`).
    pub fn export_estimates(self) {
        let mut csv = Vec::new();
        match self
            .estimator
            .with_estimates(|estimates| estimates.write_csv(&mut csv))
        {
            Ok(()) => files::download_bytes("live-estimates.csv", &csv),
            Err(error) => self.export_error.set(Some(self.language.now().t_args(
                "live-export-estimates-failed",
                &[("error", Arg::from(error.to_string()))],
            ))),
        }
    }

    /// Offers what every device streamed in the last [`LIVE_MEMORY_SECS`] as one `.hsrec`
    /// download (a recording keeps a whole session).
    pub fn export(self) {
        let mut recording = Recording {
            metadata: Metadata {
                devices: self.devices(),
                notes: self.language.now().t("live-recorded-notes"),
                ..Metadata::default()
            },
            ..Recording::default()
        };
        recording.markers = self.gaps.get_value().borrow().markers().to_vec();
        for stream in [self.armband.stream(), self.exo.stream()] {
            if !stream.is_empty() {
                recording.streams.insert(stream.kind(), stream);
            }
        }
        match write_recording(&recording, Vec::new()) {
            Ok(bytes) => {
                self.export_error.set(None);
                files::download_bytes("live-session.hsrec", &bytes);
            }
            Err(error) => self.export_error.set(Some(self.language.now().t_args(
                "live-export-recording-failed",
                &[("error", Arg::from(error.localize(self.language.now())))],
            ))),
        }
    }
}
