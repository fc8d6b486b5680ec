//! The LSTM training benchmark's data and network, shared by the native bench
//! (`benches/lstm_epoch.rs`) and the wasm32 one (`tests/wasm-bench`, which includes this file by
//! path), so that both train the same network on the same windows.

use std::error::Error;

use handscope_domain::features::{FeatureMatrix, FeatureSet, Normaliser, targets};
use handscope_domain::sim::{SessionKind, SimConfig, simulate_dataset};
use handscope_domain::sync::{SyncConfig, synchronise};
use handscope_trainer::Sequence;
use handscope_trainer::lstm::{Lstm, LstmConfig, Shape, TbpttPlan};

/// The first simulated user's 9 first-day sequences (feature set f): 6 to train on (two per
/// modality), 3 to test on.
pub fn simulated_user() -> Result<(Vec<Sequence>, Vec<Sequence>), Box<dyn Error>> {
    let sessions = simulate_dataset(&SimConfig {
        n_users: 1,
        ..SimConfig::default()
    });
    let frames: Vec<_> = sessions
        .iter()
        .filter(|s| s.kind == SessionKind::Calibration)
        .filter_map(|s| synchronise(&s.recording, &SyncConfig::default()))
        .collect();
    let matrices = frames
        .iter()
        .map(|f| FeatureMatrix::from_frames(f, FeatureSet::All))
        .collect::<Result<Vec<_>, _>>()?;
    let normaliser = Normaliser::fit(&matrices[..6])?;
    let mut sequences = matrices
        .iter()
        .zip(&frames)
        .map(|(m, f)| Sequence::from_matrix(m, &normaliser, targets(f)))
        .collect::<Result<Vec<_>, _>>()?;
    let test = sequences.split_off(6);
    Ok((sequences, test))
}

/// The paper's LSTM with the default training configuration, the plan of its windows over
/// `train`, and its initial weights (seed 0).
pub fn paper_lstm(train: &[Sequence]) -> Result<(LstmConfig, TbpttPlan, Lstm), Box<dyn Error>> {
    let config = LstmConfig::default();
    let plan = TbpttPlan::new(&config, train)?;
    let n_in = train.first().map_or(0, Sequence::n_features);
    let shape = Shape {
        n_in,
        hidden: config.hidden,
        n_layers: config.n_layers,
    };
    Ok((config, plan, Lstm::init(shape, 0)))
}
