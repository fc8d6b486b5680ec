//! The paper's protocols on a small simulated dataset: roles, folds, pooled scores against a
//! hand-made reference, skips with reasons and determinism.

use handscope_domain::features::{FeatureSet, targets};
use handscope_domain::metrics::scores;
use handscope_domain::recording::Modality;
use handscope_domain::sim::{SimConfig, simulate_dataset};
use handscope_locale::{Locale, Localize as _};
use handscope_trainer::evaluate::{
    EvalConfig, EvalDataset, Evaluation, Role, Table, assemble, plan,
};
use handscope_trainer::{ModelKind, NamedRecording, TrainConfig, train_framed};

use crate::util::quick;

/// Two users: 2 calibration sequences per modality of 20 s, one later-day sequence per modality
/// and a 30 s online run.
fn recordings() -> Vec<NamedRecording> {
    let config = SimConfig {
        n_users: 2,
        n_sequences_per_modality: 2,
        sequence_secs: 20.0,
        online_secs: 30.0,
        online_switch_secs: 10.0,
        ..SimConfig::default()
    };
    simulate_dataset(&config)
        .into_iter()
        .map(|s| NamedRecording {
            name: s.file_stem(),
            recording: s.recording,
        })
        .collect()
}

/// Quick settings with the closed-form kinds only, unless `kinds` says otherwise.
fn config(kinds: &[ModelKind]) -> EvalConfig {
    let mut config = EvalConfig::quick(3);
    config.fit = quick(ModelKind::Lstm);
    config.kinds = kinds.to_vec();
    config.across_users_kind = ModelKind::Linear;
    config.online = (ModelKind::Linear, FeatureSet::All);
    config
}

fn evaluate(recordings: &[NamedRecording], config: &EvalConfig) -> Evaluation {
    let dataset = EvalDataset::new(recordings, &config.sync);
    let plan = plan(&dataset, config);
    let outputs: Vec<_> = plan.jobs.iter().map(|j| j.run(&dataset, config)).collect();
    assemble(&dataset, config, &plan, &outputs)
}

#[test]
fn recordings_are_sorted_into_days_and_runs_by_their_dates_and_segments() {
    let recordings = recordings();
    let dataset = EvalDataset::new(&recordings, &EvalConfig::quick(0).sync);
    assert_eq!(dataset.patients.len(), 2);
    let patient = &dataset.patients[0];
    assert_eq!(patient.id, "sim-user-1");
    assert_eq!(
        (
            patient.calibration.len(),
            patient.later_day.len(),
            patient.online.len()
        ),
        (6, 3, 1)
    );
    assert!(matches!(
        dataset.recordings[patient.online[0]].role,
        Role::Online
    ));
    let folds = dataset.folds(patient, 3).unwrap();
    // Two sequences per modality allow two folds, each holding out one of each modality.
    assert_eq!(folds.len(), 2);
    for fold in &folds {
        let mut modalities: Vec<_> = fold.iter().map(|&i| dataset.modality(i).unwrap()).collect();
        modalities.sort();
        assert_eq!(modalities, Modality::ALL);
    }
}

#[test]
fn cross_validation_pools_the_folds_as_a_hand_made_reference_does() {
    let recordings = recordings();
    let config = config(&[ModelKind::Dummy, ModelKind::Linear]);
    let evaluation = evaluate(&recordings, &config);

    // The reference: fit the linear model on each fold by hand, pool the held-out frames.
    let dataset = EvalDataset::new(&recordings, &config.sync);
    let patient = &dataset.patients[1];
    let mut truth = Vec::new();
    let mut estimates = Vec::new();
    for held_out in dataset.folds(patient, 3).unwrap() {
        let train: Vec<_> = patient
            .calibration
            .iter()
            .filter(|i| !held_out.contains(i))
            .map(|&i| &dataset.recordings[i].framed)
            .collect();
        let mut fit = config.fit.clone();
        fit.kind = ModelKind::Linear;
        let training = train_framed(
            &train,
            &TrainConfig {
                fit,
                features: FeatureSet::All,
                sync: config.sync.clone(),
                seed: 0,
                patients: Vec::new(),
            },
        )
        .unwrap();
        for i in held_out {
            let framed = &dataset.recordings[i].framed;
            truth.extend(targets(&framed.frames));
            estimates.extend(training.predict(framed).unwrap());
        }
    }
    let (y_true, y_pred): (Vec<f64>, Vec<f64>) = truth
        .iter()
        .zip(&estimates)
        .filter(|(t, _)| t[0].is_finite())
        .map(|(t, p)| (f64::from(t[0]), f64::from(p[0])))
        .unzip();
    let reference = scores(&y_true, &y_pred).unwrap();

    let row = evaluation
        .row(Table::CrossValidation, ModelKind::Linear, FeatureSet::All)
        .unwrap();
    let (name, ours) = &row.per_patient[1];
    assert_eq!(name, "sim-user-2");
    assert!(
        (ours[0].r2 - reference.r2).abs() < 1e-12,
        "{ours:?} vs {reference:?}"
    );
    assert!((ours[0].rmse - reference.rmse).abs() < 1e-12);
    // Two patients: a mean with an interval around it.
    let (low, high) = row.r2[0].interval.unwrap();
    assert!(low <= row.r2[0].mean && row.r2[0].mean <= high);
    // The training mean explains nothing of held-out data; least squares does.
    let dummy = evaluation
        .row(Table::CrossValidation, ModelKind::Dummy, FeatureSet::All)
        .unwrap();
    assert!(dummy.r2[0].mean < 0.05, "{:?}", dummy.r2);
    assert!(row.r2[0].mean > dummy.r2[0].mean + 0.3, "{:?}", row.r2);
}

#[test]
fn every_table_is_filled_with_finite_numbers_and_traces_for_the_figures() {
    let recordings = recordings();
    let evaluation = evaluate(&recordings, &config(&[ModelKind::Linear]));
    for table in Table::ALL {
        let rows: Vec<_> = evaluation
            .rows
            .iter()
            .filter(|r| r.table == table)
            .collect();
        assert!(!rows.is_empty(), "no rows for {table:?}");
        for row in rows {
            let values = row.r2.iter().chain(&row.rmse);
            assert!(values.clone().all(|s| s.mean.is_finite()), "{row:?}");
        }
    }
    assert!(evaluation.skips.is_empty(), "{:?}", evaluation.skips);
    assert_eq!(evaluation.later_day_traces.len(), 3);
    let helping = &evaluation.later_day_traces[0];
    assert_eq!(helping.modality, Some(Modality::Helping));
    assert_eq!(helping.estimates.len(), 3, "one estimate per feature set");
    assert_eq!(helping.times.len(), helping.truth.len());
    assert_eq!(evaluation.online_traces.len(), 1);
}

#[test]
fn a_patient_without_enough_sequences_is_skipped_with_the_reason() {
    let mut recordings = recordings();
    // Drop one of user 2's opposing calibration sequences: one is left, too few for a fold.
    recordings.retain(|r| r.name != "user2/day1-opposing-2");
    let evaluation = evaluate(&recordings, &config(&[ModelKind::Linear]));
    let skip = evaluation
        .skips
        .iter()
        .find(|s| s.table == Table::CrossValidation)
        .unwrap();
    assert_eq!(skip.patient, "sim-user-2");
    assert!(
        skip.reason
            .localize(Locale::En)
            .contains("1 opposing calibration sequence"),
        "{:?}",
        skip.reason
    );
    let row = evaluation
        .row(Table::CrossValidation, ModelKind::Linear, FeatureSet::All)
        .unwrap();
    assert_eq!(row.per_patient.len(), 1);
    assert_eq!(row.r2[0].interval, None, "one patient has no interval");
}

#[test]
fn a_feature_set_absent_from_the_recordings_is_a_skip_not_a_nan() {
    let mut recordings = recordings();
    for named in &mut recordings {
        named
            .recording
            .streams
            .remove(&handscope_domain::stream::StreamKind::Emg);
    }
    let evaluation = evaluate(&recordings, &config(&[ModelKind::Linear]));
    assert!(
        evaluation
            .row(Table::CrossValidation, ModelKind::Linear, FeatureSet::Emg)
            .is_none()
    );
    assert!(
        evaluation
            .row(Table::CrossValidation, ModelKind::Linear, FeatureSet::Exo)
            .is_some()
    );
    let skip = evaluation
        .skips
        .iter()
        .find(|s| {
            s.table == Table::CrossValidation && s.reason.localize(Locale::En).contains("f_emg")
        })
        .unwrap();
    assert!(
        skip.reason.localize(Locale::En).contains("emg"),
        "{:?}",
        skip.reason
    );
}

#[test]
fn the_same_seed_gives_the_same_evaluation() {
    let recordings = recordings();
    let mut config = config(&[ModelKind::Mlp]);
    config.feature_sets = vec![FeatureSet::All];
    let (first, second) = (
        evaluate(&recordings, &config),
        evaluate(&recordings, &config),
    );
    // Whole evaluations hold NaN (frames without ground truth), which never equals itself.
    assert!(first.rows == second.rows, "the scores differ between runs");
    let estimates = |e: &Evaluation| {
        e.later_day_traces
            .iter()
            .map(|t| t.estimates.clone())
            .collect::<Vec<_>>()
    };
    assert!(
        estimates(&first) == estimates(&second),
        "the estimates differ between runs"
    );
}
