//! The calibration the page runs, natively: its scores are `handscope evaluate`'s, its model
//! `handscope train`'s, and bad calibration data is refused before training, saying why.
// Native only: the wasm32 build of the browser crates compiles every target, and this one would
// only link the trainer a second time there (the browser runs it in tests/calibrate.rs, e2e).
#![cfg(not(target_arch = "wasm32"))]
#![expect(clippy::unwrap_used, reason = "a test fails by panicking")]

use handscope_calibrate_worker::calibrate;
use handscope_domain::calibration_protocol::{CalibrationReply, CalibrationRequest};
use handscope_domain::features::FeatureSet;
use handscope_domain::format::native::write_recording;
use handscope_domain::sim::{SimConfig, simulate_dataset};
use handscope_locale::{Locale, Localize as _};
use handscope_model_runtime::HandStateModel;
use handscope_trainer::evaluate::{EvalConfig, EvalDataset, Table, assemble, plan};
use handscope_trainer::{ModelKind, NamedRecording};

/// One simulated patient: 3 calibration sequences of each modality (`secs` long) and one later
/// day sequence of each, as files.
fn patient_files(secs: f64) -> Vec<(String, Vec<u8>)> {
    let config = SimConfig {
        n_users: 1,
        n_sequences_per_modality: 3,
        sequence_secs: secs,
        second_day_sequences_per_modality: 1,
        online_secs: 0.0,
        seed: 5,
        ..SimConfig::default()
    };
    simulate_dataset(&config)
        .into_iter()
        .map(|session| {
            let bytes = write_recording(&session.recording, Vec::new()).unwrap();
            (format!("{}.hsrec", session.file_stem()), bytes)
        })
        .collect()
}

fn request(patient: &str) -> CalibrationRequest {
    CalibrationRequest {
        patient: patient.to_owned(),
        model: "lstm".to_owned(),
        features: FeatureSet::All,
        quick: true,
        seed: 11,
    }
}

fn patient_of(files: &[(String, Vec<u8>)]) -> String {
    let recordings = named(files);
    recordings[0].recording.metadata.patient.clone()
}

fn named(files: &[(String, Vec<u8>)]) -> Vec<NamedRecording> {
    files
        .iter()
        .map(|(name, bytes)| NamedRecording {
            name: name.clone(),
            recording: handscope_domain::format::named::read_named(name, bytes.as_slice())
                .unwrap()
                .recording,
        })
        .collect()
}

#[test]
fn calibrates_with_the_evaluations_folds_and_reports_every_epoch() {
    let files = patient_files(20.0);
    let patient = patient_of(&files);
    let mut replies = Vec::new();
    let (calibration, model) =
        calibrate(&request(&patient), &files, &mut |reply| replies.push(reply)).unwrap();

    // The plan first: 3 folds and the final model, over the 9 calibration sequences and the
    // 3 of the later day.
    let CalibrationReply::Planned {
        fits,
        max_epochs,
        calibration: sequences,
        later_day,
        ..
    } = &replies[0]
    else {
        panic!("no plan first: {:?}", replies[0]);
    };
    assert_eq!(fits.len(), 4, "{fits:?}");
    assert_eq!((*max_epochs, sequences.len(), later_day.len()), (4, 9, 3));
    // Every fit reported its epochs in order, then its end.
    for fit in 0..4 {
        let epochs: Vec<usize> = replies
            .iter()
            .filter_map(|reply| match reply {
                CalibrationReply::Epoch { fit: f, epoch, .. } if *f == fit => Some(*epoch),
                _ => None,
            })
            .collect();
        assert!(
            !epochs.is_empty() && epochs.len() <= 4,
            "fit {fit}: {epochs:?}"
        );
        assert_eq!(epochs, (1..=epochs.len()).collect::<Vec<_>>());
        assert!(
            replies.iter().any(
                |reply| matches!(reply, CalibrationReply::FitDone { fit: f, .. } if *f == fit)
            )
        );
    }

    // The scores are the evaluation's for the same data, seed and settings, exactly (the same
    // code on the same target).
    let config = EvalConfig::quick(11).restricted(&[ModelKind::Lstm], &[FeatureSet::All]);
    let dataset = EvalDataset::new(&named(&files), &config.sync);
    let mut whole = plan(&dataset, &config);
    whole
        .jobs
        .retain(|job| job.protocol == handscope_trainer::evaluate::Protocol::CrossValidation);
    let outputs: Vec<_> = whole
        .jobs
        .iter()
        .map(|job| job.run(&dataset, &config))
        .collect();
    let evaluation = assemble(&dataset, &config, &whole, &outputs);
    for (table, row) in [Table::CrossValidation, Table::LaterDay]
        .into_iter()
        .zip(&calibration.rows)
    {
        assert_eq!(row.table, table.name());
        let expected = evaluation
            .row(table, ModelKind::Lstm, FeatureSet::All)
            .unwrap();
        assert_eq!(row.scores, expected.per_patient[0].1, "{}", table.name());
    }
    assert_eq!(calibration.rows.len(), 2);
    // Each held-out sequence once, then the later day's.
    assert_eq!(calibration.held_out.len(), 9 + 3);
    assert!(
        calibration
            .held_out
            .iter()
            .all(|held| !held.opening[0].is_empty()
                && held.opening[1].len() >= held.opening[0].len() / 2)
    );

    // The final model is a file the runtime loads, trained on all 9 sequences.
    let loaded = HandStateModel::from_bytes(&model).unwrap();
    assert_eq!(loaded.metadata().features.len(), 10);
    assert!(
        calibration
            .summary
            .localize(Locale::En)
            .contains("9 recordings"),
        "{}",
        calibration.summary.localize(Locale::En)
    );
}

#[test]
fn bad_calibration_data_is_refused_before_training_saying_what_is_missing() {
    let files = patient_files(12.0);
    let patient = patient_of(&files);
    let mut trained = false;
    let mut refuse = |files: &[(String, Vec<u8>)], request: &CalibrationRequest| -> String {
        let outcome = calibrate(request, files, &mut |reply| {
            trained |= matches!(reply, CalibrationReply::Epoch { .. });
        });
        outcome
            .err()
            .unwrap_or_else(|| panic!("calibrated on bad data"))
            .localize(Locale::En)
    };

    let no_opposing: Vec<_> = files
        .iter()
        .filter(|(name, _)| !name.contains("opposing"))
        .cloned()
        .collect();
    let message = refuse(&no_opposing, &request(&patient));
    assert!(message.contains("no opposing sequence"), "{message}");

    let mut not_hsrec = files.clone();
    not_hsrec[0].1 = b"not a recording".to_vec();
    let message = refuse(&not_hsrec, &request(&patient));
    assert!(message.starts_with(&not_hsrec[0].0), "{message}");

    let message = refuse(&files, &request("someone else"));
    assert!(message.contains("\"someone else\""), "{message}");

    let mut svr = request(&patient);
    svr.model = "svr".to_owned();
    assert!(refuse(&files, &svr).contains("cannot be calibrated here"));

    let message = refuse(&[], &request(&patient));
    assert!(message.starts_with("no recordings"), "{message}");
    assert!(!trained, "a fit started on bad data");
}

#[test]
fn a_file_cut_short_is_named_and_the_rest_calibrates() {
    let mut files = patient_files(12.0);
    let patient = patient_of(&files);
    // A fourth helping sequence, cut short in its first samples: read, said, and left out.
    let mut cut = files[0].clone();
    cut.0 = "user1/day1-helping-4.hsrec".to_owned();
    cut.1.truncate(cut.1.len() / 3);
    files.push(cut);
    let mut notes = Vec::new();
    let outcome = calibrate(&request(&patient), &files, &mut |reply| {
        if let CalibrationReply::Planned { warnings, .. } = reply {
            notes = warnings;
        }
    });
    assert!(outcome.is_ok(), "{:?}", outcome.err());
    assert!(
        notes.iter().any(|note| note
            .localize(Locale::En)
            .starts_with("user1/day1-helping-4.hsrec")),
        "{notes:?}"
    );
}
