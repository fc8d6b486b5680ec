//! Helpers shared by the simulator's tests: statistics of streams and a small dataset simulated
//! once.

use std::sync::OnceLock;

use super::dataset::{SimConfig, SimulatedSession, simulate_dataset};
use super::effects::Effects;

/// The `fraction` quantile of `values` (nearest rank).
pub(crate) fn quantile(values: &[f64], fraction: f64) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let Some(last) = sorted.len().checked_sub(1) else {
        return f64::NAN;
    };
    sorted[((last as f64) * fraction).round() as usize]
}

/// The range a signal covers, robust to outliers: 98th minus 2nd percentile.
pub(crate) fn spread(values: &[f64]) -> f64 {
    quantile(values, 0.98) - quantile(values, 0.02)
}

/// The mean.
pub(crate) fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

/// The (population) standard deviation.
pub(crate) fn standard_deviation(values: &[f64]) -> f64 {
    let centre = mean(values);
    mean(
        &values
            .iter()
            .map(|v| (v - centre).powi(2))
            .collect::<Vec<_>>(),
    )
    .sqrt()
}

/// The configuration of [`small_dataset`]: 3 users, 2 calibration sequences per modality, the
/// second day, and a 90 s online run, with the base physics only (each realism effect has tests
/// of its own).
pub(crate) fn small_config() -> SimConfig {
    SimConfig {
        n_users: 3,
        n_sequences_per_modality: 2,
        online_secs: 90.0,
        effects: Effects::none(),
        ..SimConfig::default()
    }
}

/// [`small_config`]'s dataset, simulated once for all tests.
pub(crate) fn small_dataset() -> &'static [SimulatedSession] {
    static DATASET: OnceLock<Vec<SimulatedSession>> = OnceLock::new();
    DATASET.get_or_init(|| simulate_dataset(&small_config()))
}
