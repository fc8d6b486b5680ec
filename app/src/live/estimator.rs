//! The live run of the model in use: frames built from the devices' streams as they grow
//! (`domain::live::FrameBuilder`), sent to the model worker a batch at a time, and the recent
//! estimates kept for the chart, the readouts and an export.
//!
//! One batch is in flight at a time: frames that come due meanwhile wait for the next tick, so a
//! slow worker delays estimates but never drops frames.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::rc::Rc;

use handscope_domain::live::{FrameBuilder, LiveEstimates};
use handscope_domain::stream::{Stream, StreamKind};
use handscope_domain::sync::SyncConfig;
use handscope_locale::{Arg, Locale, Message};
use leptos::prelude::*;

use crate::adapters::worker::{ModelWorker, Reply};

/// Where the live run stands.
#[derive(Clone, Debug, PartialEq)]
pub enum RunState {
    /// No model is loaded.
    NoModel,
    /// The worker is starting the run.
    Starting,
    /// Running; waiting for these streams before the first frame.
    Waiting(Vec<StreamKind>),
    /// Frames are estimated as they come due.
    Running,
    /// The run failed; the message says why.
    Failed(Message),
    /// The run failed: the worker answered other frames than were sent.
    Mismatched,
}

impl RunState {
    /// The state in a word, for `data-state`.
    pub fn word(&self) -> &'static str {
        match self {
            RunState::NoModel => "no-model",
            RunState::Starting => "starting",
            RunState::Waiting(_) => "waiting",
            RunState::Running => "running",
            RunState::Failed(_) | RunState::Mismatched => "failed",
        }
    }

    /// The state as the page says it, in `locale`.
    pub fn text(&self, locale: Locale) -> String {
        let failed =
            |message: String| locale.t_args("live-run-failed", &[("message", Arg::from(message))]);
        match self {
            RunState::NoModel => locale.t("live-run-no-model"),
            RunState::Starting => locale.t("live-run-starting"),
            RunState::Waiting(needed) => {
                let names: Vec<String> = needed
                    .iter()
                    .map(|kind| locale.t(device_name(*kind)))
                    .collect();
                // " and " around the word, which Fluent would trim.
                let and = format!(" {} ", locale.t("live-run-waiting-and"));
                locale.t_args(
                    "live-run-waiting",
                    &[("devices", Arg::from(names.join(&and)))],
                )
            }
            RunState::Running => locale.t("live-run-running"),
            RunState::Failed(message) => failed(locale.word(message)),
            RunState::Mismatched => failed(locale.t("live-run-mismatched")),
        }
    }
}

/// The id of the device's name as the run waits for it.
fn device_name(kind: StreamKind) -> &'static str {
    match kind {
        StreamKind::Emg => "live-run-waiting-armband",
        StreamKind::Exo => "live-run-waiting-exo",
        StreamKind::Tracker => "live-run-waiting-tracker",
    }
}

/// A snapshot of the run for the readouts and the diagnostics strip.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EstimateSnapshot {
    /// Frames estimated so far.
    pub frames: usize,
    /// The latest estimate `[y_o, y_c]`.
    pub latest: Option<[f32; 2]>,
    /// Median and 99th percentile of the delay from a frame's newest input sample to its
    /// estimate drawn, s.
    pub delay: Option<(f64, f64)>,
}

/// Handles to the live run.
#[derive(Clone, Copy)]
pub struct Estimator {
    /// Where the run stands.
    pub state: RwSignal<RunState>,
    /// The counts and latest values, refreshed by [`Estimator::refresh`].
    pub snapshot: RwSignal<EstimateSnapshot>,
    inner: StoredValue<Rc<RefCell<Inner>>, LocalStorage>,
}

#[derive(Default)]
struct Inner {
    builder: Option<FrameBuilder>,
    in_flight: bool,
    estimates: LiveEstimates,
    /// Bumped by every restart, so that a reply to an older run is ignored.
    generation: u64,
}

impl Inner {
    fn snapshot(&self) -> EstimateSnapshot {
        EstimateSnapshot {
            frames: self.estimates.estimated(),
            latest: self.estimates.latest().map(|(_, values)| values),
            delay: self.estimates.delay_percentiles(),
        }
    }
}

impl Estimator {
    /// No run yet.
    pub fn new() -> Estimator {
        Estimator {
            state: RwSignal::new(RunState::NoModel),
            snapshot: RwSignal::new(EstimateSnapshot::default()),
            inner: StoredValue::new_local(Rc::default()),
        }
    }

    /// Starts a fresh run of the model the worker holds (after a model loaded); the estimates
    /// so far are dropped.
    pub fn restart(self, worker: &ModelWorker) {
        let inner = self.inner.get_value();
        let generation = {
            let mut inner = inner.borrow_mut();
            *inner = Inner {
                generation: inner.generation + 1,
                ..Inner::default()
            };
            inner.generation
        };
        self.state.set(RunState::Starting);
        let state = self.state;
        worker.live_start(move |reply| {
            if inner.borrow().generation != generation {
                return;
            }
            match reply {
                Reply::LiveStarted { rate_hz, needed } => {
                    let config = SyncConfig {
                        rate_hz,
                        ..SyncConfig::default()
                    };
                    inner.borrow_mut().builder = Some(FrameBuilder::new(config, needed.clone()));
                    state.set(RunState::Waiting(needed));
                }
                Reply::Error(message) => state.set(RunState::Failed(message)),
                _ => {}
            }
        });
    }

    /// Builds the frames due by `now` from `streams` and sends them to `worker`, unless a batch
    /// is still in flight.
    pub fn tick(self, worker: &ModelWorker, streams: &BTreeMap<StreamKind, &Stream>, now: f64) {
        let inner = self.inner.get_value();
        let (frames, generation) = {
            let mut guard = inner.borrow_mut();
            if guard.in_flight {
                return;
            }
            let generation = guard.generation;
            let Some(builder) = guard.builder.as_mut() else {
                return;
            };
            let frames = builder.advance(now, streams);
            if frames.is_empty() {
                return;
            }
            guard.in_flight = true;
            (frames, generation)
        };
        if self
            .state
            .with_untracked(|state| matches!(state, RunState::Waiting(_)))
        {
            self.state.set(RunState::Running);
        }
        let (state, snapshot) = (self.state, self.snapshot);
        let first_idx = frames.first_idx;
        let times = frames.times;
        let newest_inputs = frames.newest_inputs;
        worker.live_frames(first_idx, &frames.values, move |reply| {
            let mut guard = inner.borrow_mut();
            if guard.generation != generation {
                return;
            }
            guard.in_flight = false;
            match reply {
                Reply::LiveEstimates {
                    first_idx: answered,
                    values,
                } if answered == first_idx && values.len() == times.len() => {
                    let first = guard.estimates.estimated() == 0;
                    guard.estimates.push(&times, &newest_inputs, &values);
                    // The readouts show a run's first estimate at once, not at the next refresh.
                    if first {
                        snapshot.try_set(guard.snapshot());
                    }
                }
                Reply::LiveEstimates { .. } => {
                    guard.builder = None;
                    state.set(RunState::Mismatched);
                }
                Reply::Error(message) => {
                    guard.builder = None;
                    state.set(RunState::Failed(message));
                }
                _ => {}
            }
        });
    }

    /// Adds ground truth (a simulated patient's) to draw beside the estimates.
    pub fn push_truth(self, truth: &[(f64, f32, f32)]) {
        let inner = self.inner.get_value();
        let mut inner = inner.borrow_mut();
        for &(time, opening, compliance) in truth {
            inner.estimates.push_truth(time, opening, compliance);
        }
    }

    /// Takes a fresh snapshot for the readouts.
    pub fn refresh(self) {
        let snapshot = self.inner.get_value().borrow().snapshot();
        self.snapshot.set(snapshot);
    }

    /// The chart was drawn at `now` with every estimate so far (their delays are measured).
    pub fn drawn(self, now: f64) {
        self.inner.get_value().borrow_mut().estimates.drawn(now);
    }

    /// Forgets the estimates of frames before `time`.
    pub fn forget_before(self, time: f64) {
        self.inner
            .get_value()
            .borrow_mut()
            .estimates
            .forget_before(time);
    }

    /// Calls `with` on the estimates kept (for drawing and exporting).
    pub fn with_estimates<T>(self, with: impl FnOnce(&LiveEstimates) -> T) -> T {
        with(&self.inner.get_value().borrow().estimates)
    }
}
