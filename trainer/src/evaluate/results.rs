//! From the jobs' estimates to the paper's tables: scores per patient, their mean and interval
//! over patients, and the traces its figures draw.
//!
//! - **Cross-validation:** the held-out estimates of a patient's folds are pooled, then scored
//!   once (the paper: "we compute the metrics across the 3 folds considered together").
//! - **Later day:** the fold models' estimates of each later-day sequence are averaged (the
//!   paper: "we average the prediction of these 3 models"), pooled over the sequences, scored.
//! - **Across users and online:** each patient's estimates, pooled over their test recordings.
//!
//! A score is only ever computed from finite numbers: frames without ground truth for a target
//! are left out of that target, and a patient whose fit failed is left out of the row with the
//! reason in [`Evaluation::skips`]. Nothing becomes NaN.

use std::collections::BTreeMap;

use handscope_domain::features::{FeatureSet, targets};
use handscope_domain::metrics::{MeanInterval, Scores, mean_interval, scores};
use handscope_domain::recording::Modality;
use handscope_locale::{Locale, Localize as _, Message, args};

use super::dataset::{EvalDataset, LeftOut, Role};
use super::plan::{EvalConfig, Job, JobOutput, Plan, Protocol, Skip};
use crate::ModelKind;

/// The tables of the report, one per way of testing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Table {
    /// Per-patient cross-validation on the first day.
    CrossValidation,
    /// The fold models on the later day's sequences.
    LaterDay,
    /// Trained on the other patients.
    AcrossUsers,
    /// The online run.
    Online,
}

impl Table {
    /// Every table, in the report's order.
    pub const ALL: [Table; 4] = [
        Table::CrossValidation,
        Table::LaterDay,
        Table::AcrossUsers,
        Table::Online,
    ];

    /// A short name, e.g. `cross-validation`.
    pub fn name(self) -> &'static str {
        match self {
            Table::CrossValidation => "cross-validation",
            Table::LaterDay => "later day",
            Table::AcrossUsers => "across users",
            Table::Online => "online",
        }
    }
}

/// The two targets' names, in the models' output order.
pub const TARGETS: [&str; 2] = ["y_o", "y_c"];

/// A mean over patients, with its interval when there are at least two.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The mean.
    pub mean: f64,
    /// The interval at the evaluation's level; `None` for a single patient.
    pub interval: Option<(f64, f64)>,
}

/// One row of a table: a model kind and feature set, scored per patient and over patients.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The table.
    pub table: Table,
    /// The model kind.
    pub kind: ModelKind,
    /// The feature set.
    pub features: FeatureSet,
    /// Per patient, R² and RMSE of each target.
    pub per_patient: Vec<(String, [Scores; 2])>,
    /// Per target, the mean R² over patients.
    pub r2: [Spread; 2],
    /// Per target, the mean RMSE over patients.
    pub rmse: [Spread; 2],
}

/// One recording's ground truth and estimates, for a figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Traces {
    /// The patient.
    pub patient: String,
    /// The recording's name.
    pub recording: String,
    /// Its modality; `None` for an online run.
    pub modality: Option<Modality>,
    /// Seconds since the recording's first frame, per frame.
    pub times: Vec<f64>,
    /// Ground truth `[y_o, y_c]` per frame, NaN where absent.
    pub truth: Vec<[f32; 2]>,
    /// The estimates of each model drawn.
    pub estimates: Vec<TraceEstimate>,
}

/// One model's estimates of a recording.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceEstimate {
    /// The model kind.
    pub kind: ModelKind,
    /// Its feature set.
    pub features: FeatureSet,
    /// `[y_o, y_c]` per frame.
    pub values: Vec<[f32; 2]>,
}

/// Everything the evaluation found.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The rows of every table, in table, kind and feature-set order.
    pub rows: Vec<Row>,
    /// What was left out of a table for a patient, and why.
    pub skips: Vec<Skip>,
    /// Recordings that took no part, and why.
    pub left_out: Vec<LeftOut>,
    /// The distinct fit summaries that say a model used fewer frames than it had (the SVR's
    /// subsample).
    pub subsampled: Vec<String>,
    /// The later-day sequences of one patient with the fold-averaged estimates of each feature
    /// set (the paper's figures of helping, passive and opposing sequences).
    pub later_day_traces: Vec<Traces>,
    /// One patient's online run with its estimate.
    pub online_traces: Vec<Traces>,
    /// The interval level.
    pub interval_level: f64,
}

impl Evaluation {
    /// The row of `table`, `kind` and `features`, if it has any patient.
    pub fn row(&self, table: Table, kind: ModelKind, features: FeatureSet) -> Option<&Row> {
        self.rows
            .iter()
            .find(|row| row.table == table && row.kind == kind && row.features == features)
    }
}

/// Per row key, per patient index: the pooled frames, or why the patient has none.
type Pools = BTreeMap<RowKey, BTreeMap<usize, Result<Pool, Message>>>;

/// A row's identity.
type RowKey = (Table, ModelKind, FeatureSet);

/// Pooled truth and estimates of one patient for one row, scored on demand.
#[derive(Default)]
struct Pool {
    truth: Vec<[f32; 2]>,
    estimates: Vec<[f32; 2]>,
}

impl Pool {
    fn extend(&mut self, truth: &[[f32; 2]], estimates: &[[f32; 2]]) {
        self.truth.extend_from_slice(truth);
        self.estimates.extend_from_slice(estimates);
    }

    fn scores(&self) -> Result<[Scores; 2], Message> {
        let score = |target: usize| {
            let (y_true, y_pred): (Vec<f64>, Vec<f64>) = self
                .truth
                .iter()
                .zip(&self.estimates)
                .map(|(t, p)| (f64::from(t[target]), f64::from(p[target])))
                .filter(|(t, _)| t.is_finite())
                .unzip();
            scores(&y_true, &y_pred).map_err(|error| {
                Message::with(
                    "error-eval-no-score",
                    &[
                        ("target", args::text(TARGETS[target])),
                        ("error", args::message(&error)),
                    ],
                )
            })
        };
        Ok([score(0)?, score(1)?])
    }
}

/// Scores the jobs' outputs (`outputs[i]` is `plan.jobs[i]`'s) into the evaluation's tables.
pub fn assemble(
    dataset: &EvalDataset,
    config: &EvalConfig,
    plan: &Plan,
    outputs: &[JobOutput],
) -> Evaluation {
    let mut skips = plan.skips.clone();
    let truth: Vec<Vec<[f32; 2]>> = dataset
        .recordings
        .iter()
        .map(|recording| targets(&recording.framed.frames))
        .collect();
    // Per (table, kind, features), per patient: the pool, or why there is none.
    let mut pools = Pools::new();
    let mut later_day_sums: BTreeMap<(ModelKind, FeatureSet, usize), Vec<[f32; 2]>> =
        BTreeMap::new();
    for (job, output) in plan.jobs.iter().zip(outputs) {
        let table = match job.protocol {
            Protocol::CrossValidation => Table::CrossValidation,
            Protocol::AcrossUsers => Table::AcrossUsers,
            Protocol::Online => Table::Online,
        };
        let cell = pools
            .entry((table, job.kind, job.features))
            .or_default()
            .entry(job.patient_idx)
            .or_insert_with(|| Ok(Pool::default()));
        let estimates = match (&output.result, cell.is_ok()) {
            (Ok(estimates), true) => estimates,
            (Err(reason), true) => {
                *cell = Err(describe(job, reason));
                continue;
            }
            (_, false) => continue,
        };
        for (recording_idx, estimate) in estimates {
            let is_later_day = matches!(dataset.recordings[*recording_idx].role, Role::LaterDay(_));
            if job.protocol == Protocol::CrossValidation && is_later_day {
                let sum = later_day_sums
                    .entry((job.kind, job.features, *recording_idx))
                    .or_insert_with(|| vec![[0.0; 2]; estimate.len()]);
                for (total, value) in sum.iter_mut().zip(estimate) {
                    total[0] += value[0];
                    total[1] += value[1];
                }
            } else if let Ok(pool) = cell {
                pool.extend(&truth[*recording_idx], estimate);
            }
        }
    }
    let later_day_means = fold_means(&later_day_sums, plan);
    add_later_day_pools(dataset, &later_day_means, &truth, &mut pools, &mut skips);

    let mut rows = Vec::new();
    for ((table, kind, features), per_patient) in pools {
        let mut scored = Vec::new();
        for (patient_idx, pool) in per_patient {
            let patient = &dataset.patients[patient_idx].id;
            match pool.and_then(|pool| pool.scores()) {
                Ok(scores) => scored.push((patient.clone(), scores)),
                Err(reason) => skips.push(Skip {
                    table,
                    patient: patient.clone(),
                    reason,
                }),
            }
        }
        if scored.is_empty() {
            continue;
        }
        let spread = |metric: fn(&Scores) -> f64, target: usize| {
            let values: Vec<f64> = scored.iter().map(|(_, s)| metric(&s[target])).collect();
            spread(&values, config.interval_level)
        };
        rows.push(Row {
            table,
            kind,
            features,
            r2: [spread(|s| s.r2, 0), spread(|s| s.r2, 1)],
            rmse: [spread(|s| s.rmse, 0), spread(|s| s.rmse, 1)],
            per_patient: scored,
        });
    }
    rows.sort_by_key(|row| (row.table, row.kind, row.features));
    skips.sort_by(|a, b| (a.table, &a.patient).cmp(&(b.table, &b.patient)));
    skips.dedup();
    let mut subsampled: Vec<String> = plan
        .jobs
        .iter()
        .zip(outputs)
        .filter(|(job, _)| job.kind == ModelKind::Svr)
        .filter_map(|(_, output)| output.fit_summary.as_ref().map(|s| s.localize(Locale::En)))
        .collect();
    subsampled.sort();
    subsampled.dedup();
    Evaluation {
        later_day_traces: later_day_traces(dataset, config, &later_day_means, &truth),
        online_traces: online_traces(dataset, plan, outputs, &truth),
        rows,
        skips,
        left_out: dataset.left_out.clone(),
        subsampled,
        interval_level: config.interval_level,
    }
}

/// Why a job's row has no score for its patient.
fn describe(job: &Job, reason: &Message) -> Message {
    Message::joined(
        [
            args::text(format!("{} {}", job.kind.name(), job.features)),
            reason.clone().into(),
        ],
        ": ",
    )
}

/// The later-day estimates averaged over the fold models, where every fold of the patient ran.
fn fold_means(
    sums: &BTreeMap<(ModelKind, FeatureSet, usize), Vec<[f32; 2]>>,
    plan: &Plan,
) -> BTreeMap<(ModelKind, FeatureSet, usize), Vec<[f32; 2]>> {
    sums.iter()
        .map(|(&(kind, features, recording_idx), sum)| {
            let n = plan
                .jobs
                .iter()
                .filter(|job| {
                    job.protocol == Protocol::CrossValidation
                        && job.kind == kind
                        && job.features == features
                        && job.predict.contains(&recording_idx)
                })
                .count() as f32;
            let mean = sum.iter().map(|total| [total[0] / n, total[1] / n]);
            ((kind, features, recording_idx), mean.collect())
        })
        .collect()
}

/// Pools the fold-averaged later-day estimates per patient; a patient whose folds did not all
/// run, or who has no later-day sequence, is a skip.
fn add_later_day_pools(
    dataset: &EvalDataset,
    means: &BTreeMap<(ModelKind, FeatureSet, usize), Vec<[f32; 2]>>,
    truth: &[Vec<[f32; 2]>],
    pools: &mut Pools,
    skips: &mut Vec<Skip>,
) {
    // Per cross-validated kind and feature set, per patient: whether every fold ran.
    let cross_validated: Vec<(RowKey, Vec<(usize, bool)>)> = pools
        .iter()
        .filter(|((table, ..), _)| *table == Table::CrossValidation)
        .map(|(&key, per_patient)| {
            let patients = per_patient
                .iter()
                .map(|(&patient_idx, pool)| (patient_idx, pool.is_ok()))
                .collect();
            (key, patients)
        })
        .collect();
    for ((_, kind, features), patients) in cross_validated {
        for (patient_idx, folds_ran) in patients {
            let patient = &dataset.patients[patient_idx];
            if patient.later_day.is_empty() {
                skips.push(Skip {
                    table: Table::LaterDay,
                    patient: patient.id.clone(),
                    reason: Message::with(
                        "error-eval-no-later-day",
                        &[("patient", args::text(&patient.id))],
                    ),
                });
                continue;
            }
            let pool = if folds_ran {
                let mut pool = Pool::default();
                for &idx in &patient.later_day {
                    if let Some(mean) = means.get(&(kind, features, idx)) {
                        pool.extend(&truth[idx], mean);
                    }
                }
                Ok(pool)
            } else {
                Err(Message::joined(
                    [
                        args::text(format!("{} {features}", kind.name())),
                        Message::new("error-eval-fold-failed").into(),
                    ],
                    ": ",
                ))
            };
            pools
                .entry((Table::LaterDay, kind, features))
                .or_default()
                .insert(patient_idx, pool);
        }
    }
}

fn spread(values: &[f64], level: f64) -> Spread {
    match mean_interval(values, level) {
        Ok(MeanInterval {
            mean, low, high, ..
        }) => Spread {
            mean,
            interval: Some((low, high)),
        },
        // One patient (values are finite scores, never empty here): the mean alone.
        Err(_) => Spread {
            mean: values.iter().sum::<f64>() / values.len() as f64,
            interval: None,
        },
    }
}

/// The later-day sequences of the first patient that has them, one per modality, with the
/// fold-averaged estimates of the cross-validated kind drawn (the LSTM if it ran).
fn later_day_traces(
    dataset: &EvalDataset,
    config: &EvalConfig,
    means: &BTreeMap<(ModelKind, FeatureSet, usize), Vec<[f32; 2]>>,
    truth: &[Vec<[f32; 2]>],
) -> Vec<Traces> {
    let kind = if config.kinds.contains(&ModelKind::Lstm) {
        ModelKind::Lstm
    } else {
        match config.kinds.last() {
            Some(&kind) => kind,
            None => return Vec::new(),
        }
    };
    let Some(patient) = dataset.patients.iter().find(|patient| {
        patient.later_day.iter().any(|&idx| {
            config
                .feature_sets
                .iter()
                .any(|&features| means.contains_key(&(kind, features, idx)))
        })
    }) else {
        return Vec::new();
    };
    let mut traces = Vec::new();
    for modality in Modality::ALL {
        let Some(&idx) = patient
            .later_day
            .iter()
            .find(|&&idx| dataset.modality(idx) == Some(modality))
        else {
            continue;
        };
        let estimates = config
            .feature_sets
            .iter()
            .filter_map(|&features| {
                let mean = means.get(&(kind, features, idx))?;
                Some(TraceEstimate {
                    kind,
                    features,
                    values: mean.clone(),
                })
            })
            .collect();
        traces.push(trace(dataset, &patient.id, idx, &truth[idx], estimates));
    }
    traces
}

/// The first online run that was estimated.
fn online_traces(
    dataset: &EvalDataset,
    plan: &Plan,
    outputs: &[JobOutput],
    truth: &[Vec<[f32; 2]>],
) -> Vec<Traces> {
    plan.jobs
        .iter()
        .zip(outputs)
        .filter(|(job, _)| job.protocol == Protocol::Online)
        .find_map(|(job, output)| {
            let (idx, estimate) = output.result.as_ref().ok()?.first()?;
            let estimate = TraceEstimate {
                kind: job.kind,
                features: job.features,
                values: estimate.clone(),
            };
            let patient = &dataset.patients[job.patient_idx].id;
            Some(vec![trace(
                dataset,
                patient,
                *idx,
                &truth[*idx],
                vec![estimate],
            )])
        })
        .unwrap_or_default()
}

fn trace(
    dataset: &EvalDataset,
    patient: &str,
    recording_idx: usize,
    truth: &[[f32; 2]],
    estimates: Vec<TraceEstimate>,
) -> Traces {
    let recording = &dataset.recordings[recording_idx];
    let frames = &recording.framed.frames;
    Traces {
        patient: patient.to_owned(),
        recording: recording.framed.name.clone(),
        modality: dataset.modality(recording_idx),
        times: frames.times.iter().map(|t| t - frames.start).collect(),
        truth: truth.to_vec(),
        estimates,
    }
}
