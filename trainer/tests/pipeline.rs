//! The pipeline from recordings to a model file and back over a held-out recording.

use handscope_domain::features::FeatureSet;
use handscope_domain::sim::{SessionKind, SimConfig, simulate_dataset};
use handscope_domain::stream::StreamKind;
use handscope_domain::sync::SyncConfig;
use handscope_estimate::estimate;
use handscope_locale::{Locale, Localize as _};
use handscope_model_runtime::HandStateModel;
use handscope_trainer::{
    Framed, ModelKind, NamedRecording, PipelineError, TrainConfig, UnusableEstimates, train,
};

use crate::util::quick;

/// Two users' calibration sequences of `secs` seconds, named after their files.
fn recordings(secs: f64) -> Vec<NamedRecording> {
    let config = SimConfig {
        n_users: 2,
        sequence_secs: secs,
        second_day_sequences_per_modality: 0,
        online_secs: 0.0,
        ..SimConfig::default()
    };
    simulate_dataset(&config)
        .into_iter()
        .filter(|s| s.kind == SessionKind::Calibration)
        .map(|s| NamedRecording {
            name: s.file_stem(),
            recording: s.recording,
        })
        .collect()
}

fn config(kind: ModelKind, patients: &[&str]) -> TrainConfig {
    TrainConfig {
        fit: quick(kind),
        features: FeatureSet::All,
        sync: SyncConfig::default(),
        seed: 1,
        patients: patients.iter().map(|p| p.to_string()).collect(),
    }
}

#[test]
fn trains_on_the_selected_patient_and_estimates_a_held_out_recording() {
    let mut all = recordings(10.0);
    let held_out = all.remove(0);
    let training = train(&all, &config(ModelKind::Linear, &["sim-user-1"])).unwrap();
    assert_eq!(training.patients, ["sim-user-1"]);
    assert_eq!(training.n_recordings, 8);
    assert!(
        training
            .summary()
            .localize(Locale::En)
            .starts_with("linear (seed 1) on features f at 50 Hz: 8 recordings")
    );
    let model = HandStateModel::from_bytes(&training.to_onnx().unwrap()).unwrap();
    assert_eq!(model.metadata().feature_mean, training.normaliser.mean);
    let estimates = estimate(&model, &held_out.recording).unwrap();
    assert_eq!(estimates.n_frames(), estimates.estimates.len());
    let [opening, _] = estimates.scores();
    assert!(opening.unwrap().r2 > 0.5, "{opening:?}");
    let mut csv = Vec::new();
    estimates.write_csv(&mut csv).unwrap();
    let csv = String::from_utf8(csv).unwrap();
    assert!(
        csv.starts_with("time_s,motor_position_rad,motor_current_a,emg_"),
        "{csv:.80}"
    );
    assert_eq!(csv.lines().count(), 1 + estimates.n_frames());
}

#[test]
fn an_unknown_patient_is_refused_with_the_known_ones() {
    let error = train(&recordings(2.0), &config(ModelKind::Dummy, &["sim-user-9"])).unwrap_err();
    assert!(matches!(error, PipelineError::UnknownPatient { .. }));
    assert_eq!(
        error.to_string(),
        "no recording of patient \"sim-user-9\": the recordings are of \"sim-user-1\", \"sim-user-2\""
    );
}

#[test]
fn estimates_of_a_recording_the_model_cannot_run_over_are_refused() {
    let all = recordings(10.0);
    let training = train(&all, &config(ModelKind::Linear, &["sim-user-1"])).unwrap();
    let sync = SyncConfig::default();
    let framed = Framed::new(&all[0], &sync).unwrap();
    assert!(training.predict_finite(&framed).is_ok());

    let mut without_emg = all[0].clone();
    without_emg.recording.streams.remove(&StreamKind::Emg);
    let unusable = training
        .predict_finite(&Framed::new(&without_emg, &sync).unwrap())
        .unwrap_err();
    assert!(
        matches!(unusable, UnusableEstimates::Failed(_)),
        "{unusable:?}"
    );
}
