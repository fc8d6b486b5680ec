//! The guided calibration on the Live page: the paper's protocol (`domain::live::protocol`)
//! driving the recorder, one recording per sequence with the modality asked for, each stopped
//! when its time is up.

use handscope_domain::live::{GuidedProtocol, ProtocolStep};
use leptos::prelude::*;

use super::LiveState;
use crate::adapters::clock::now_secs;
use crate::state::AppState;

/// Handles to the guided calibration.
#[derive(Clone, Copy)]
pub struct ProtocolLive {
    /// The protocol under way, if one is.
    protocol: RwSignal<Option<GuidedProtocol>>,
    /// Where it stands (time left in whole seconds), refreshed by the live tick.
    pub step: RwSignal<Option<ProtocolStep>>,
    /// Recordings the protocol has made so far, by name.
    pub recorded: RwSignal<Vec<String>>,
}

impl ProtocolLive {
    /// None under way.
    pub fn new() -> ProtocolLive {
        ProtocolLive {
            protocol: RwSignal::new(None),
            step: RwSignal::new(None),
            recorded: RwSignal::new(Vec::new()),
        }
    }

    /// Sequences in the protocol under way (0 for none).
    pub fn total(self) -> usize {
        self.protocol
            .with(|protocol| protocol.as_ref().map_or(0, GuidedProtocol::len))
    }

    /// Begins a guided calibration of 3 sequences of each modality, `sequence_secs` each.
    pub fn begin(self, sequence_secs: f64) {
        let protocol = GuidedProtocol::new(sequence_secs, 3);
        self.step.set(Some(protocol.step(now_secs())));
        self.protocol.set(Some(protocol));
        self.recorded.set(Vec::new());
    }

    /// Starts the next sequence: a recording of its modality, the simulated patient doing it.
    pub fn start_sequence(self, live: LiveState) {
        let now = now_secs();
        let modality = self
            .protocol
            .try_update(|protocol| protocol.as_mut().and_then(|p| p.start(now)))
            .flatten();
        let Some(modality) = modality else { return };
        live.start_recording();
        live.set_modality(Some(modality));
        self.refresh(now);
    }

    /// Ends the guided calibration; a sequence under way stops, not counted, and is kept as a
    /// plain recording.
    pub fn end(self, live: LiveState, app: AppState) {
        let running = self
            .step
            .with_untracked(|step| matches!(step, Some(ProtocolStep::Running { .. })));
        if running {
            live.stop_recording(app);
        }
        self.protocol.set(None);
        self.step.set(None);
    }

    /// Stops the sequence whose time is up (the recording joins the loaded ones).
    pub(super) fn tick(self, live: LiveState, app: AppState, now: f64) {
        if self.protocol.with_untracked(Option::is_none) {
            return;
        }
        let ended = self
            .protocol
            .try_update(|protocol| protocol.as_mut().and_then(|p| p.end_if_due(now)))
            .flatten();
        if ended.is_some() {
            live.set_modality(None);
            if let Some(name) = live.recorder.recording.get_untracked() {
                self.recorded.update(|all| all.push(name));
            }
            live.stop_recording(app);
        }
        self.refresh(now);
    }

    /// Takes the step at `now`, its time left in whole seconds, so the page redraws once a
    /// second.
    fn refresh(self, now: f64) {
        let step = self.protocol.with_untracked(|protocol| {
            protocol.as_ref().map(|p| match p.step(now) {
                ProtocolStep::Running {
                    idx,
                    modality,
                    left_secs,
                } => ProtocolStep::Running {
                    idx,
                    modality,
                    left_secs: left_secs.ceil(),
                },
                step => step,
            })
        });
        if self.step.get_untracked() != step {
            self.step.set(step);
        }
    }
}
