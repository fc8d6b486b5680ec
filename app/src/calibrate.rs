//! A patient's calibration in the tab: the patient's recordings sent to the calibration worker,
//! its progress and losses as they come, the validation, and the model used once accepted.
//!
//! Held at the root, so a calibration goes on while the therapist looks at another page.

use std::rc::Rc;
use std::sync::Arc;

use handscope_domain::calibration_protocol::{Calibration, CalibrationReply, CalibrationRequest};
use handscope_domain::chart::FitLosses;
use handscope_domain::features::FeatureSet;
use handscope_locale::{Localize, Message, args};
use leptos::prelude::*;

use crate::adapters::calibration::{CalibrationRun, Received, RunError};
use crate::adapters::clock::now_secs;
use crate::adapters::files;
use crate::library::CalibratedModel;
use crate::state::AppState;

/// Where a calibration stands.
#[derive(Clone, Debug, PartialEq)]
pub enum CalibrationState {
    /// None started.
    Idle,
    /// Training: fit `fit` (of the plan's), `epochs` of it done.
    Running {
        /// The fit under way.
        fit: usize,
        /// Its epochs done.
        epochs: usize,
    },
    /// Done: the validation, for the therapist to accept or not.
    Done(Arc<Calibration>),
    /// It could not run, or failed; why.
    Failed(Failure),
    /// Cancelled by the therapist.
    Cancelled,
}

/// Why a calibration did not run to its end.
#[derive(Clone, Debug, PartialEq)]
pub enum Failure {
    /// The worker could not start, be reached or be understood.
    Run(RunError),
    /// The worker finished without sending the model.
    NoModel,
    /// The trainer's own message.
    Trainer(Message),
}

impl Localize for Failure {
    fn message(&self) -> Message {
        match self {
            Failure::Run(error) => error.message(),
            Failure::NoModel => Message::new("calibrate-error-no-model"),
            Failure::Trainer(message) => message.clone(),
        }
    }
}

impl CalibrationState {
    /// The state in a word, for `data-state`.
    pub fn word(&self) -> &'static str {
        match self {
            CalibrationState::Idle => "idle",
            CalibrationState::Running { .. } => "running",
            CalibrationState::Done(_) => "done",
            CalibrationState::Failed(_) => "failed",
            CalibrationState::Cancelled => "cancelled",
        }
    }
}

/// The plan the worker reported.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Plan {
    /// A label per fit.
    pub fits: Vec<Message>,
    /// Most epochs per fit.
    pub max_epochs: usize,
    /// What the worker said about the recordings (left out, read in part).
    pub notes: Vec<Message>,
}

/// A finished calibration's model: the patient's and its ONNX file.
#[derive(Clone)]
struct Calibrated {
    /// The file name it goes by: the patient's, with the date and time.
    name: String,
    patient: String,
    model: Rc<Vec<u8>>,
}

/// What the therapist chose to calibrate, kept while they visit other pages.
#[derive(Clone, Copy)]
pub struct Settings {
    /// The patient (`None`: the first with recordings).
    pub patient: RwSignal<Option<String>>,
    /// The model, by the trainer's name.
    pub model: RwSignal<String>,
    /// The feature set.
    pub features: RwSignal<FeatureSet>,
    /// Short fits, for a first look.
    pub quick: RwSignal<bool>,
}

/// Handles to the calibration.
#[derive(Clone, Copy)]
pub struct CalibrateState {
    /// What to calibrate.
    pub settings: Settings,
    /// Where it stands.
    pub state: RwSignal<CalibrationState>,
    /// The fits ahead.
    pub plan: RwSignal<Plan>,
    /// Each fit's losses so far.
    pub losses: RwSignal<Vec<FitLosses>>,
    /// The name of the calibrated model once accepted (then the model in use).
    pub accepted: RwSignal<Option<String>>,
    /// When the calibration started, on the session clock.
    started_at: StoredValue<f64>,
    /// The final model of the calibration, once done.
    result: StoredValue<Option<Calibrated>, LocalStorage>,
    run: StoredValue<Option<CalibrationRun>, LocalStorage>,
}

impl CalibrateState {
    /// Nothing calibrated yet.
    pub fn new() -> CalibrateState {
        CalibrateState {
            settings: Settings {
                patient: RwSignal::new(None),
                model: RwSignal::new("lstm".to_owned()),
                features: RwSignal::new(FeatureSet::All),
                quick: RwSignal::new(false),
            },
            state: RwSignal::new(CalibrationState::Idle),
            plan: RwSignal::new(Plan::default()),
            losses: RwSignal::new(Vec::new()),
            accepted: RwSignal::new(None),
            started_at: StoredValue::new(0.0),
            result: StoredValue::new_local(None),
            run: StoredValue::new_local(None),
        }
    }

    /// Calibrates `patient`'s model from their loaded recordings, with the settings chosen.
    pub fn start(self, app: AppState, patient: &str) {
        let files: Vec<(String, Rc<Vec<u8>>)> = app.entries.with_untracked(|entries| {
            entries
                .iter()
                .filter(|entry| entry.recording.metadata.patient == patient)
                .map(|entry| (entry.name.clone(), Rc::clone(&entry.bytes)))
                .collect()
        });
        let request = CalibrationRequest {
            patient: patient.to_owned(),
            model: self.settings.model.get_untracked(),
            features: self.settings.features.get_untracked(),
            quick: self.settings.quick.get_untracked(),
            seed: 0,
        };
        self.plan.set(Plan::default());
        self.losses.set(Vec::new());
        self.accepted.set(None);
        self.result.set_value(None);
        self.started_at.set_value(now_secs());
        self.state
            .set(CalibrationState::Running { fit: 0, epochs: 0 });
        let patient = patient.to_owned();
        let started = CalibrationRun::start(&request, &files, move |received| {
            self.receive(&patient, received);
        });
        match started {
            Ok(run) => self.run.set_value(Some(run)),
            Err(error) => self
                .state
                .set(CalibrationState::Failed(Failure::Run(error))),
        }
    }

    /// Ends the calibration under way; nothing is kept.
    pub fn cancel(self) {
        self.run.set_value(None);
        if matches!(self.state.get_untracked(), CalibrationState::Running { .. }) {
            self.state.set(CalibrationState::Cancelled);
        }
    }

    fn receive(self, patient: &str, received: Received) {
        let (reply, model) = match received {
            Ok(received) => received,
            Err(error) => {
                self.run.set_value(None);
                return self
                    .state
                    .set(CalibrationState::Failed(Failure::Run(error)));
            }
        };
        match reply {
            CalibrationReply::Planned {
                fits,
                max_epochs,
                left_out,
                warnings,
                ..
            } => {
                // Labelled when drawn, in the page's language then.
                self.losses.set(vec![FitLosses::default(); fits.len()]);
                self.plan.set(Plan {
                    fits,
                    max_epochs,
                    notes: left_out.into_iter().chain(warnings).collect(),
                });
            }
            CalibrationReply::Epoch {
                fit,
                epoch,
                train_loss,
                val_loss,
            } => {
                self.losses.update(|losses| {
                    if let Some(losses) = losses.get_mut(fit) {
                        losses.train.push(train_loss);
                        losses.validation.push(val_loss);
                    }
                });
                self.state
                    .set(CalibrationState::Running { fit, epochs: epoch });
            }
            CalibrationReply::FitDone { fit, .. } => {
                self.state.set(CalibrationState::Running {
                    fit: fit + 1,
                    epochs: 0,
                });
            }
            CalibrationReply::Done(calibration) => {
                self.run.set_value(None);
                match model {
                    Some(model) => {
                        let (date, time) = crate::adapters::clock::local_date_time();
                        self.result.set_value(Some(Calibrated {
                            name: format!("{patient} calibrated {date} {time}.onnx"),
                            patient: patient.to_owned(),
                            model: Rc::new(model),
                        }));
                        self.state
                            .set(CalibrationState::Done(Arc::from(calibration)));
                    }
                    None => self.state.set(CalibrationState::Failed(Failure::NoModel)),
                }
            }
            CalibrationReply::Failed { message } => {
                self.run.set_value(None);
                self.state
                    .set(CalibrationState::Failed(Failure::Trainer(message)));
            }
        }
    }

    /// The share of the work done (fits and their epochs) and the seconds left at this pace.
    pub fn progress(self) -> (f64, Option<f64>) {
        let CalibrationState::Running { fit, epochs } = self.state.get() else {
            return (0.0, None);
        };
        let (n_fits, max_epochs) = self.plan.with(|plan| (plan.fits.len(), plan.max_epochs));
        if n_fits == 0 {
            return (0.0, None);
        }
        let per_fit = epochs as f64 / max_epochs.max(1) as f64;
        let done = ((fit as f64 + per_fit.min(1.0)) / n_fits as f64).min(1.0);
        let elapsed = now_secs() - self.started_at.get_value();
        let left = (done > 0.0).then(|| elapsed / done * (1.0 - done));
        (done, left)
    }

    /// Uses the calibrated model: it is kept among the patient's models and becomes the model
    /// in use (Live and Review), both stored, its validation noted beside it.
    pub fn accept(self, app: AppState) {
        let (Some(calibrated), CalibrationState::Done(calibration)) =
            (self.result.get_value(), self.state.get_untracked())
        else {
            return;
        };
        app.keep_calibrated(CalibratedModel {
            name: calibrated.name.clone(),
            patient: calibrated.patient.clone(),
            note: validation_note(&calibration),
            bytes: Rc::clone(&calibrated.model),
        });
        app.use_model(calibrated.name.clone(), calibrated.model.to_vec());
        self.accepted.set(Some(calibrated.name));
    }

    /// Offers the calibrated model as an `.onnx` download.
    pub fn download(self) {
        if let Some(calibrated) = self.result.get_value() {
            files::download_bytes(&calibrated.name, &calibrated.model);
        }
    }
}

/// A calibration's validation in one line, kept beside its model: R² of opening and compliance
/// per way of validating, and what the model was trained on.
pub fn validation_note(calibration: &Calibration) -> Message {
    let rows = calibration.rows.iter().map(|row| {
        Message::with(
            "calibrate-note-row",
            &[
                ("table", table_label(&row.table).into()),
                ("opening", args::decimal(row.scores[0].r2, 2)),
                ("compliance", args::decimal(row.scores[1].r2, 2)),
            ],
        )
        .into()
    });
    Message::joined(
        [args::joined(rows, ", "), calibration.summary.clone().into()],
        "; ",
    )
}

/// A way of validating as a reader is told it, from the name the calibration worker gives it
/// (`cross-validation`, `across users`, `online`: the trainer's table names, also the rows'
/// `data-table`); a name it does not know is shown as it is.
pub fn table_label(table: &str) -> Message {
    let id = match table {
        "cross-validation" => "calibrate-table-cross-validation",
        "across users" => "calibrate-table-across-users",
        "online" => "calibrate-table-online",
        _ => return Message::plain(table),
    };
    Message::new(id)
}
