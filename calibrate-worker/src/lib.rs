//! The Calibrate page's Web Worker: trains a patient's model and validates it by the paper's
//! protocol, with the trainer `handscope train` and `handscope evaluate` use.
//!
//! Why a worker of its own (not the model worker's): training holds a core for seconds to
//! minutes. Here the page and the model worker (live estimates, Review) go on meanwhile, and the
//! page cancels by ending this worker. The model worker stays free of training code, and this
//! module loads only when a calibration starts. `worker.js` beside this crate is its script; the
//! messages are [`handscope_domain::calibration_protocol`]'s.
//!
//! What it runs is [`calibrate`]'s, plain Rust tested natively: the folds are
//! `handscope evaluate`'s cross-validation jobs (same plan, same per-job seeds), the scores its
//! tables, the final model `handscope train`'s fit on every calibration sequence.

use handscope_domain::calibration_protocol::{
    Calibration, CalibrationReply, CalibrationRequest, HeldOut, ValidationRow,
};
use handscope_domain::chart::decimate_min_max;
use handscope_domain::features::targets;
use handscope_domain::format::args;
use handscope_domain::format::named::read_named;
use handscope_domain::recording::Modality;
use handscope_locale::Message;
use handscope_trainer::evaluate::{
    EvalConfig, EvalDataset, Evaluation, JobOutput, LeftOut, Patient, Plan, Protocol, Role, Table,
    assemble, plan,
};
use handscope_trainer::lstm::LstmReport;
use handscope_trainer::{
    Framed, ModelKind, NamedRecording, TrainConfig, Training, UnusableEstimates,
    train_framed_observed,
};

// The browser's entry point: only the wasm32 build has it (and wasm-bindgen), so the native
// build and tests compile no JS bindings.
#[cfg(target_arch = "wasm32")]
mod worker;

/// The least share of a calibration sequence's frames that must have ground truth.
const MIN_TRUTH_SHARE: f64 = 0.5;
/// Columns a held-out sequence's traces are reduced to for the page's chart.
const HELD_OUT_COLUMNS: usize = 160;

/// Calibrates `request.patient`'s model from `files` (name and bytes of each recording),
/// reporting the plan, every epoch and every fit through `report`. Returns the validation and
/// the final model's ONNX file.
///
/// Errors, naming what is missing, before any training when the data cannot make a calibration
/// (a file that does not read, no ground truth, a modality missing or too few sequences for the
/// folds, ground truth missing for most of a sequence); and when a fit fails or diverges. Every
/// text is a [`Message`] the page words in its language.
pub fn calibrate(
    request: &CalibrationRequest,
    files: &[(String, Vec<u8>)],
    report: &mut dyn FnMut(CalibrationReply),
) -> Result<(Calibration, Vec<u8>), Message> {
    let kind = ModelKind::from_name(&request.model)
        .filter(|kind| matches!(kind, ModelKind::Lstm | ModelKind::Mlp | ModelKind::Linear))
        .ok_or_else(|| {
            Message::with(
                "error-calibration-model",
                &[("model", args::debug(&request.model))],
            )
        })?;
    let (recordings, warnings) = read_all(files)?;
    let base = if request.quick {
        EvalConfig::quick(request.seed)
    } else {
        EvalConfig::paper(request.seed)
    };
    let config = base.restricted(&[kind], &[request.features]);
    let dataset = EvalDataset::new(&recordings, &config.sync);
    drop(recordings);
    let patient_idx = dataset
        .patients
        .iter()
        .position(|patient| patient.id == request.patient)
        .ok_or_else(|| no_patient(&dataset, &request.patient))?;
    let patient = &dataset.patients[patient_idx];
    check_calibration(&dataset, patient)?;
    let plan = folds_plan(&dataset, &config, patient_idx)?;
    let n_folds = plan.jobs.len();
    let fold_of = |fold: usize| {
        Message::with(
            "error-calibration-fold",
            &[
                ("fold", args::count(fold)),
                ("n_folds", args::count(n_folds)),
            ],
        )
    };
    let mut fits: Vec<Message> = (1..=n_folds).map(fold_of).collect();
    fits.push(Message::new("error-calibration-final-model"));
    let names = |indices: &[usize]| -> Vec<String> {
        indices
            .iter()
            .map(|&idx| dataset.recordings[idx].framed.name.clone())
            .collect()
    };
    report(CalibrationReply::Planned {
        fits,
        max_epochs: if kind == ModelKind::Lstm {
            config.fit.lstm.max_epochs
        } else {
            1
        },
        calibration: names(&patient.calibration),
        later_day: names(&patient.later_day),
        left_out: dataset.left_out.iter().map(left_out).collect(),
        warnings,
    });

    let mut outputs = Vec::new();
    for (fit, job) in plan.jobs.iter().enumerate() {
        let output = job.run_observed(&dataset, &config, &mut epochs_to(fit, report));
        if let Err(reason) = &output.result {
            return Err(Message::joined(
                [fold_of(fit + 1).into(), reason.clone().into()],
                ": ",
            ));
        }
        if let Some(summary) = &output.fit_summary {
            report(CalibrationReply::FitDone {
                fit,
                summary: summary.clone(),
            });
        }
        outputs.push(output);
    }
    let evaluation = assemble(&dataset, &config, &plan, &outputs);

    let final_fit = plan.jobs.len();
    let training = final_model(
        &dataset,
        &config,
        patient,
        &mut epochs_to(final_fit, report),
    )?;
    report(CalibrationReply::FitDone {
        fit: final_fit,
        summary: training.report.summary(),
    });
    let model = training.to_onnx().map_err(|error| {
        Message::with(
            "error-calibration-onnx",
            &[("error", args::message(&error))],
        )
    })?;
    let calibration = Calibration {
        rows: validation_rows(&evaluation, kind, request)?,
        held_out: held_out(&dataset, &outputs, &evaluation),
        summary: training.summary(),
        n_frames: training.n_frames,
    };
    Ok((calibration, model))
}

/// Reads every file by its name's format; returns the recordings and what could be read only
/// in part (e.g. `name: …cut short…`).
fn read_all(files: &[(String, Vec<u8>)]) -> Result<(Vec<NamedRecording>, Vec<Message>), Message> {
    if files.is_empty() {
        return Err(Message::new("error-calibration-no-recordings"));
    }
    let mut warnings = Vec::new();
    let recordings = files
        .iter()
        .map(|(name, bytes)| {
            let imported = read_named(name, bytes.as_slice()).map_err(|error| {
                Message::joined([args::text(name), args::message(&error)], ": ")
            })?;
            warnings.extend(imported.warnings.iter().map(|warning| {
                Message::joined([args::text(name), args::message(&warning.message)], ": ")
            }));
            Ok(NamedRecording {
                name: name.clone(),
                recording: imported.recording,
            })
        })
        .collect::<Result<Vec<_>, Message>>()?;
    Ok((recordings, warnings))
}

/// A recording left out, and why: `name: reason`.
fn left_out(left: &LeftOut) -> Message {
    Message::joined([args::text(&left.name), left.reason.clone().into()], ": ")
}

/// Why `patient` is not among the dataset's patients, and the recordings left out.
fn no_patient(dataset: &EvalDataset, patient: &str) -> Message {
    let why = Message::with(
        "error-calibration-no-patient",
        &[("patient", args::debug(patient))],
    );
    let left = dataset.left_out.iter().map(|left| left_out(left).into());
    Message::joined(std::iter::once(why.into()).chain(left), "; ")
}

/// The paper's calibration: every modality, each with ground truth for most of its frames.
fn check_calibration(dataset: &EvalDataset, patient: &Patient) -> Result<(), Message> {
    let have: Vec<Modality> = patient
        .calibration
        .iter()
        .filter_map(|&idx| dataset.modality(idx))
        .collect();
    let missing: Vec<_> = Modality::ALL
        .iter()
        .filter(|modality| !have.contains(modality))
        .map(|modality| args::text(modality.name()))
        .collect();
    if !missing.is_empty() {
        return Err(Message::with(
            "error-calibration-missing-modality",
            &[
                ("patient", args::text(&patient.id)),
                (
                    "missing",
                    args::joined_by_word(missing, "error-calibration-or"),
                ),
            ],
        ));
    }
    for &idx in &patient.calibration {
        let framed = &dataset.recordings[idx].framed;
        let truth = targets(&framed.frames);
        let with_truth = truth.iter().filter(|pair| pair[0].is_finite()).count();
        let share = with_truth as f64 / truth.len().max(1) as f64;
        if share < MIN_TRUTH_SHARE {
            return Err(Message::with(
                "error-calibration-little-truth",
                &[
                    ("name", args::text(&framed.name)),
                    ("share", args::fixed(share * 100.0, 0)),
                    ("needed", args::fixed(MIN_TRUTH_SHARE * 100.0, 0)),
                ],
            ));
        }
    }
    Ok(())
}

/// The evaluation's cross-validation jobs of one patient (one per fold).
fn folds_plan(
    dataset: &EvalDataset,
    config: &EvalConfig,
    patient_idx: usize,
) -> Result<Plan, Message> {
    let mut whole = plan(dataset, config);
    if let Some(skip) = whole
        .skips
        .iter()
        .find(|skip| skip.table == Table::CrossValidation)
    {
        return Err(skip.reason.clone());
    }
    whole
        .jobs
        .retain(|job| job.protocol == Protocol::CrossValidation && job.patient_idx == patient_idx);
    whole
        .skips
        .retain(|skip| skip.table == Table::CrossValidation || skip.table == Table::LaterDay);
    Ok(whole)
}

/// Reports each finished epoch of fit `fit` (only finite losses: a fit whose loss is not a
/// number ends with its estimates, which the job refuses as diverged).
fn epochs_to<'a>(
    fit: usize,
    report: &'a mut dyn FnMut(CalibrationReply),
) -> impl FnMut(&LstmReport) + 'a {
    move |so_far: &LstmReport| {
        let (Some(&train_loss), Some(&val_loss)) =
            (so_far.train_loss.last(), so_far.val_loss.last())
        else {
            return;
        };
        if train_loss.is_finite() && val_loss.is_finite() {
            report(CalibrationReply::Epoch {
                fit,
                epoch: so_far.val_loss.len(),
                train_loss,
                val_loss,
            });
        }
    }
}

/// The model to use: trained on every calibration sequence, as `handscope train` does with the
/// same settings and seed.
fn final_model(
    dataset: &EvalDataset,
    config: &EvalConfig,
    patient: &Patient,
    on_epoch: &mut dyn FnMut(&LstmReport),
) -> Result<Training, Message> {
    let framed: Vec<&Framed> = patient
        .calibration
        .iter()
        .map(|&idx| &dataset.recordings[idx].framed)
        .collect();
    let mut fit = config.fit.clone();
    fit.kind = config.kinds[0];
    let train_config = TrainConfig {
        fit,
        features: config.feature_sets[0],
        sync: config.sync.clone(),
        seed: config.seed,
        patients: vec![patient.id.clone()],
    };
    let training = train_framed_observed(&framed, &train_config, on_epoch).map_err(|error| {
        Message::with(
            "error-calibration-final-not-trained",
            &[("error", args::message(&error))],
        )
    })?;
    for &recording in &framed {
        training
            .predict_finite(recording)
            .map_err(|unusable| match unusable {
                UnusableEstimates::Failed(error) => Message::with(
                    "error-calibration-final-cannot-run",
                    &[
                        ("name", args::text(&recording.name)),
                        ("error", args::message(&error)),
                    ],
                ),
                UnusableEstimates::NotFinite => Message::new("error-calibration-diverged"),
            })?;
    }
    Ok(training)
}

/// The cross-validation and later-day scores of the model kind and feature set asked for.
fn validation_rows(
    evaluation: &Evaluation,
    kind: ModelKind,
    request: &CalibrationRequest,
) -> Result<Vec<ValidationRow>, Message> {
    let rows: Vec<ValidationRow> = [Table::CrossValidation, Table::LaterDay]
        .into_iter()
        .filter_map(|table| {
            let row = evaluation.row(table, kind, request.features)?;
            let (_, scores) = row
                .per_patient
                .iter()
                .find(|(id, _)| *id == request.patient)?;
            let finite = scores
                .iter()
                .all(|s| s.r2.is_finite() && s.rmse.is_finite());
            finite.then(|| ValidationRow {
                table: table.name().to_owned(),
                scores: *scores,
            })
        })
        .collect();
    if rows.is_empty() {
        let why = evaluation
            .skips
            .iter()
            .map(|skip| skip.reason.clone().into());
        return Err(Message::with(
            "error-calibration-not-scored",
            &[("why", args::joined(why, "; "))],
        ));
    }
    Ok(rows)
}

/// Each held-out calibration sequence with its fold model's estimate, and each later-day
/// sequence with the fold models' mean (what the later-day scores score).
fn held_out(dataset: &EvalDataset, outputs: &[JobOutput], evaluation: &Evaluation) -> Vec<HeldOut> {
    let mut held = Vec::new();
    for output in outputs {
        let Ok(estimates) = &output.result else {
            continue;
        };
        for (idx, values) in estimates {
            let recording = &dataset.recordings[*idx];
            if !matches!(recording.role, Role::Calibration(_)) {
                continue;
            }
            let frames = &recording.framed.frames;
            let times: Vec<f64> = frames.times.iter().map(|t| t - frames.start).collect();
            held.push(traces(
                &recording.framed.name,
                Table::CrossValidation,
                &times,
                &targets(frames),
                values,
            ));
        }
    }
    held.sort_by(|a, b| a.recording.cmp(&b.recording));
    for trace in &evaluation.later_day_traces {
        if let Some(estimate) = trace.estimates.first() {
            held.push(traces(
                &trace.recording,
                Table::LaterDay,
                &trace.times,
                &trace.truth,
                &estimate.values,
            ));
        }
    }
    held
}

/// A held-out recording's points for the chart, the non-finite ones left out, each trace
/// reduced to its envelope in [`HELD_OUT_COLUMNS`] columns (at most four points each): the
/// page's main thread reads a tenth of a megabyte, not a few, for the same drawn lines.
fn traces(
    recording: &str,
    table: Table,
    times: &[f64],
    truth: &[[f32; 2]],
    estimates: &[[f32; 2]],
) -> HeldOut {
    let span = times.first().copied().unwrap_or(0.0)..times.last().copied().unwrap_or(0.0);
    let points = |values: &[[f32; 2]], target: usize| -> Vec<(f64, f64)> {
        decimate_min_max(
            times,
            values.iter().map(|pair| pair[target]),
            &span,
            HELD_OUT_COLUMNS,
        )
    };
    HeldOut {
        recording: recording.to_owned(),
        table: table.name().to_owned(),
        opening: [points(truth, 0), points(estimates, 0)],
        compliance: [points(truth, 1), points(estimates, 1)],
    }
}
