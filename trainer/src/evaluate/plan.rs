//! The evaluation as independent fits: which model trains on which recordings and predicts which.
//!
//! Every [`Job`] is one fit with its own seed, derived from the evaluation's seed and the job's
//! identity, so results do not depend on the order or the thread jobs run in; the caller decides
//! how to run them (the command-line tool spreads them over its cores, a Web Worker runs them in
//! turn).

use handscope_domain::features::FeatureSet;
use handscope_domain::sync::SyncConfig;
use handscope_locale::{Message, args};

use super::dataset::EvalDataset;
use super::results::Table;
use crate::lstm::LstmReport;
use crate::pipeline::{Framed, TrainConfig, UnusableEstimates, train_framed_observed};
use crate::{FitConfig, ModelKind};

/// What to evaluate and how; [`EvalConfig::paper`] is the paper's protocol.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalConfig {
    /// The settings of every model kind (its `kind` is set per job).
    pub fit: FitConfig,
    /// The kinds cross-validated per patient.
    pub kinds: Vec<ModelKind>,
    /// The feature sets of every protocol.
    pub feature_sets: Vec<FeatureSet>,
    /// The kind trained across users (the paper: the LSTM, its best model).
    pub across_users_kind: ModelKind,
    /// The kind and feature set run over the online runs (the paper: the LSTM on f).
    pub online: (ModelKind, FeatureSet),
    /// Most folds of the per-patient cross-validation (the paper: 3).
    pub n_folds: usize,
    /// How frames are built.
    pub sync: SyncConfig,
    /// The level of the interval over patients (the paper: 0.8).
    pub interval_level: f64,
    /// The seed every fit's seed derives from.
    pub seed: u64,
}

impl EvalConfig {
    /// The paper's protocol with its models' settings.
    pub fn paper(seed: u64) -> EvalConfig {
        EvalConfig {
            fit: FitConfig::new(ModelKind::Lstm),
            kinds: ModelKind::ALL.to_vec(),
            feature_sets: FeatureSet::ALL.to_vec(),
            across_users_kind: ModelKind::Lstm,
            online: (ModelKind::Lstm, FeatureSet::All),
            n_folds: 3,
            sync: SyncConfig::default(),
            interval_level: 0.8,
            seed,
        }
    }

    /// Only `kinds` and `feature_sets` (each as given; empty for all), also across users and
    /// online where they leave out the paper's choice there (then the last kind and the first
    /// feature set, so the LSTM on f when it is in them).
    pub fn restricted(mut self, kinds: &[ModelKind], feature_sets: &[FeatureSet]) -> EvalConfig {
        if !kinds.is_empty() {
            self.kinds = kinds.to_vec();
        }
        if !feature_sets.is_empty() {
            self.feature_sets = feature_sets.to_vec();
        }
        let last_kind = *self.kinds.last().unwrap_or(&ModelKind::Lstm);
        let first_features = *self.feature_sets.first().unwrap_or(&FeatureSet::All);
        if !self.kinds.contains(&self.across_users_kind) {
            self.across_users_kind = last_kind;
        }
        if !self.kinds.contains(&self.online.0) || !self.feature_sets.contains(&self.online.1) {
            self.online = (last_kind, first_features);
        }
        self
    }

    /// The same protocol with short fits, for a first look and for tests: the LSTM stops after 4
    /// epochs, the MLP after 15, and the SVR trains on at most 600 frames.
    pub fn quick(seed: u64) -> EvalConfig {
        let mut config = EvalConfig::paper(seed);
        config.fit.lstm.max_epochs = 4;
        config.fit.lstm.patience = 2;
        config.fit.mlp.max_epochs = 15;
        config.fit.svr.max_rows = 600;
        config
    }
}

/// Which protocol a fit belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Protocol {
    /// Per-patient cross-validation; the fold models also predict the later-day sequences.
    CrossValidation,
    /// Trained on every other patient, tested on this one's calibration sequences.
    AcrossUsers,
    /// Trained on all of the patient's calibration sequences, tested on their online runs.
    Online,
}

impl Protocol {
    /// Every protocol, in the order they run and are reported.
    pub const ALL: [Protocol; 3] = [
        Protocol::CrossValidation,
        Protocol::AcrossUsers,
        Protocol::Online,
    ];

    /// A short name for tables and progress lines.
    pub fn name(self) -> &'static str {
        match self {
            Protocol::CrossValidation => "cross-validation",
            Protocol::AcrossUsers => "across users",
            Protocol::Online => "online",
        }
    }
}

/// One fit of the evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct Job {
    /// The protocol.
    pub protocol: Protocol,
    /// The patient tested, as an index into [`EvalDataset::patients`].
    pub patient_idx: usize,
    /// The fold, for cross-validation; 0 otherwise.
    pub fold_idx: usize,
    /// The model kind.
    pub kind: ModelKind,
    /// The feature set.
    pub features: FeatureSet,
    /// Recordings to train on.
    pub train: Vec<usize>,
    /// Recordings to predict.
    pub predict: Vec<usize>,
}

/// Estimates of one recording: its index in [`EvalDataset::recordings`] and `[y_o, y_c]` per
/// frame.
pub type RecordingEstimates = (usize, Vec<[f32; 2]>);

/// What a job produced: the estimates of each predicted recording, or why it could not run.
#[derive(Clone, Debug, PartialEq)]
pub struct JobOutput {
    /// `(recording index, estimate per frame)`, or the reason the fit or a prediction failed.
    pub result: Result<Vec<RecordingEstimates>, Message>,
    /// One line on the fit, e.g. `svr trained on 3000 of 18000 frames`; none for a fit that
    /// failed.
    pub fit_summary: Option<Message>,
}

/// A table's entry left out for a patient, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Skip {
    /// The table.
    pub table: Table,
    /// The patient's pseudonym.
    pub patient: String,
    /// Why.
    pub reason: Message,
}

/// Every job of the evaluation, and the steps that cannot run.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// The fits, by protocol, then patient, fold, kind and feature set.
    pub jobs: Vec<Job>,
    /// What cannot run, and why.
    pub skips: Vec<Skip>,
}

/// The jobs the protocols of `config` need on `dataset`.
pub fn plan(dataset: &EvalDataset, config: &EvalConfig) -> Plan {
    let mut jobs = Vec::new();
    let mut skips = Vec::new();
    let mut skip = |table, patient: &str, reason: Message| {
        skips.push(Skip {
            table,
            patient: patient.to_owned(),
            reason,
        });
    };
    for (patient_idx, patient) in dataset.patients.iter().enumerate() {
        let folds = match dataset.folds(patient, config.n_folds) {
            Ok(folds) => folds,
            Err(reason) => {
                skip(Table::LaterDay, &patient.id, reason.clone());
                skip(Table::CrossValidation, &patient.id, reason);
                continue;
            }
        };
        for (fold_idx, held_out) in folds.iter().enumerate() {
            let train: Vec<usize> = patient
                .calibration
                .iter()
                .copied()
                .filter(|idx| !held_out.contains(idx))
                .collect();
            let predict: Vec<usize> = held_out.iter().chain(&patient.later_day).copied().collect();
            for &kind in &config.kinds {
                for &features in &config.feature_sets {
                    jobs.push(Job {
                        protocol: Protocol::CrossValidation,
                        patient_idx,
                        fold_idx,
                        kind,
                        features,
                        train: train.clone(),
                        predict: predict.clone(),
                    });
                }
            }
        }
    }
    for (patient_idx, patient) in dataset.patients.iter().enumerate() {
        let others: Vec<usize> = dataset
            .patients
            .iter()
            .filter(|other| other.id != patient.id)
            .flat_map(|other| other.calibration.iter().copied())
            .collect();
        if others.is_empty() || patient.calibration.is_empty() {
            let reason = if others.is_empty() {
                Message::new("error-eval-no-other-patient")
            } else {
                Message::with(
                    "error-eval-nothing-to-test",
                    &[("patient", args::text(&patient.id))],
                )
            };
            skip(Table::AcrossUsers, &patient.id, reason);
            continue;
        }
        for &features in &config.feature_sets {
            jobs.push(Job {
                protocol: Protocol::AcrossUsers,
                patient_idx,
                fold_idx: 0,
                kind: config.across_users_kind,
                features,
                train: others.clone(),
                predict: patient.calibration.clone(),
            });
        }
    }
    for (patient_idx, patient) in dataset.patients.iter().enumerate() {
        if patient.online.is_empty() || patient.calibration.is_empty() {
            let id = if patient.online.is_empty() {
                "error-eval-no-online-run"
            } else {
                "error-eval-nothing-to-train"
            };
            let reason = Message::with(id, &[("patient", args::text(&patient.id))]);
            skip(Table::Online, &patient.id, reason);
            continue;
        }
        let (kind, features) = config.online;
        jobs.push(Job {
            protocol: Protocol::Online,
            patient_idx,
            fold_idx: 0,
            kind,
            features,
            train: patient.calibration.clone(),
            predict: patient.online.clone(),
        });
    }
    Plan { jobs, skips }
}

impl Job {
    /// A label for progress lines, e.g. `cross-validation sim-user-1 fold 2 lstm f`.
    pub fn label(&self, dataset: &EvalDataset) -> String {
        let patient = &dataset.patients[self.patient_idx].id;
        let fold = match self.protocol {
            Protocol::CrossValidation => format!(" fold {}", self.fold_idx + 1),
            Protocol::AcrossUsers | Protocol::Online => String::new(),
        };
        format!(
            "{} {patient}{fold} {} {}",
            self.protocol.name(),
            self.kind.name(),
            self.features
        )
    }

    /// Training frames, a rough measure of the job's cost for ordering work.
    pub fn n_train_frames(&self, dataset: &EvalDataset) -> usize {
        self.train
            .iter()
            .map(|&idx| dataset.recordings[idx].framed.frames.n_frames)
            .sum()
    }

    /// Fits the job's model and predicts its recordings. Never panics on bad data: a fit or
    /// prediction that fails, or estimates that are not finite, come back as the reason.
    pub fn run(&self, dataset: &EvalDataset, config: &EvalConfig) -> JobOutput {
        self.run_observed(dataset, config, &mut |_| {})
    }

    /// [`Job::run`], calling `on_epoch` after every epoch of an LSTM's fit.
    pub fn run_observed(
        &self,
        dataset: &EvalDataset,
        config: &EvalConfig,
        on_epoch: &mut dyn FnMut(&LstmReport),
    ) -> JobOutput {
        let train: Vec<&Framed> = self
            .train
            .iter()
            .map(|&idx| &dataset.recordings[idx].framed)
            .collect();
        let mut fit = config.fit.clone();
        fit.kind = self.kind;
        let train_config = TrainConfig {
            fit,
            features: self.features,
            sync: config.sync.clone(),
            seed: self.seed(dataset, config.seed),
            patients: Vec::new(),
        };
        let training = match train_framed_observed(&train, &train_config, on_epoch) {
            Ok(training) => training,
            Err(error) => {
                return JobOutput {
                    result: Err(Message::with(
                        "error-eval-training-failed",
                        &[("error", args::message(&error))],
                    )),
                    fit_summary: None,
                };
            }
        };
        let result = self
            .predict
            .iter()
            .map(|&idx| {
                let framed = &dataset.recordings[idx].framed;
                let name = ("name", args::text(&framed.name));
                let estimates =
                    training
                        .predict_finite(framed)
                        .map_err(|unusable| match unusable {
                            UnusableEstimates::Failed(error) => Message::with(
                                "error-eval-predicting",
                                &[name, ("error", args::message(&error))],
                            ),
                            UnusableEstimates::NotFinite => {
                                Message::with("error-eval-diverged", &[name])
                            }
                        })?;
                Ok((idx, estimates))
            })
            .collect();
        JobOutput {
            result,
            fit_summary: Some(training.report.summary()),
        }
    }

    /// The job's seed: the evaluation's seed mixed with what identifies the job, so every job
    /// has its own stream of draws whatever order the jobs run in.
    fn seed(&self, dataset: &EvalDataset, seed: u64) -> u64 {
        let identity = format!(
            "{}/{}/{}/{}/{}",
            self.protocol.name(),
            dataset.patients[self.patient_idx].id,
            self.fold_idx,
            self.kind.name(),
            self.features
        );
        // FNV-1a over the identity, then SplitMix64's finaliser with the seed.
        let hash = identity
            .bytes()
            .fold(0xcbf2_9ce4_8422_2325_u64, |hash, byte| {
                (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3)
            });
        let mut z = (hash ^ seed).wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}
