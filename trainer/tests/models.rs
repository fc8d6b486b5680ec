//! Every model kind fits a (short) simulated user through [`Model`] and predicts every frame.

use handscope_locale::{Locale, Localize as _};
use handscope_trainer::{FitConfig, FitDetail, Model, ModelKind, Sequence, TrainError};

use crate::util::{quick, simulated_user};

#[test]
fn every_kind_fits_predicts_and_is_deterministic() {
    let (train, test) = simulated_user(12.0);
    for kind in ModelKind::ALL {
        let config = quick(kind);
        let (model, report) = Model::fit(&config, &train, 7).unwrap();
        let predicted = model.predict(&test[0]).unwrap();
        assert_eq!(predicted.len(), test[0].n_frames(), "{kind:?}");
        assert!(
            predicted.iter().flatten().all(|v| v.is_finite()),
            "{kind:?}"
        );
        assert_eq!(Model::fit(&config, &train, 7).unwrap().0, model, "{kind:?}");
        if let FitDetail::Svr(svr) = &report.detail {
            assert_eq!(svr.n_rows_used, 300);
            assert!(
                report
                    .summary()
                    .localize(Locale::En)
                    .starts_with("svr trained on 300 of ")
            );
        }
    }
}

#[test]
fn refuses_a_sequence_of_another_width() {
    let (train, _) = simulated_user(4.0);
    let (model, _) = Model::fit(&FitConfig::new(ModelKind::Linear), &train, 0).unwrap();
    let narrow = Sequence::unlabelled(vec![0.0; 4], 2).unwrap();
    assert_eq!(
        model.predict(&narrow),
        Err(TrainError::FeatureWidth {
            sequence_idx: 0,
            expected: 10,
            found: 2
        })
    );
}
