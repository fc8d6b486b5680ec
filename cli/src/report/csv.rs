//! The report's numbers as CSV: one row per table, model, feature set, target and metric, and one
//! per patient as well, for spreadsheets and for checking other tools against ours.

use std::fmt::Write as _;

use handscope_domain::metrics::Scores;
use handscope_trainer::evaluate::{Evaluation, Spread, TARGETS};

/// `scores.csv`: the mean over patients and its interval (empty for one patient).
pub fn scores(evaluation: &Evaluation) -> String {
    let mut csv = String::from("table,model,features,target,metric,mean,low,high,n_patients\n");
    for row in &evaluation.rows {
        for (target_idx, target) in TARGETS.iter().enumerate() {
            for (metric, spread) in [("r2", &row.r2[target_idx]), ("rmse", &row.rmse[target_idx])] {
                let Spread { mean, interval } = spread;
                let (low, high) = interval.map_or((String::new(), String::new()), |(l, h)| {
                    (l.to_string(), h.to_string())
                });
                let _ = writeln!(
                    csv,
                    "{},{},{},{target},{metric},{mean},{low},{high},{}",
                    row.table.name(),
                    row.kind.name(),
                    row.features,
                    row.per_patient.len()
                );
            }
        }
    }
    csv
}

/// `per_patient.csv`: every patient's scores.
pub fn per_patient(evaluation: &Evaluation) -> String {
    let mut csv = String::from("table,model,features,patient,target,r2,rmse\n");
    for row in &evaluation.rows {
        for (patient, scores) in &row.per_patient {
            for (target, Scores { r2, rmse, .. }) in TARGETS.iter().zip(scores) {
                let _ = writeln!(
                    csv,
                    "{},{},{},{},{target},{r2},{rmse}",
                    row.table.name(),
                    row.kind.name(),
                    row.features,
                    quote(patient)
                );
            }
        }
    }
    csv
}

/// A CSV field, quoted when it holds a comma, quote or line break.
fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_owned()
    }
}
