//! The paper's headline numbers (docs/design.md, The paper's evaluation), shown beside ours.

use handscope_domain::features::FeatureSet;
use handscope_domain::paper;
use handscope_trainer::ModelKind;
use handscope_trainer::evaluate::{Evaluation, Table};

/// A number the paper reports: R² and RMSE of y_o, then of y_c.
pub struct Reported {
    /// The table it belongs to.
    pub table: Table,
    /// `[(R², RMSE) of y_o, (R², RMSE) of y_c]`.
    pub scores: [(f64, f64); 2],
}

/// The paper's headline numbers, all of the LSTM on f (`handscope_domain::paper`).
pub const REPORTED: [Reported; 2] = [
    Reported {
        table: Table::CrossValidation,
        scores: [
            paper::CROSS_VALIDATION.opening,
            paper::CROSS_VALIDATION.compliance,
        ],
    },
    Reported {
        table: Table::Online,
        scores: [paper::ONLINE.opening, paper::ONLINE.compliance],
    },
];

/// The paper's finding across users, in words (it gives no numbers).
pub const ACROSS_USERS: &str =
    "across users the paper reports low R² for every feature set, f_exo the best of them";

/// Lines for the terminal: per headline, the paper's numbers and ours.
pub fn headline_lines(evaluation: &Evaluation) -> Vec<String> {
    REPORTED
        .iter()
        .map(|reported| {
            let [(r2_o, rmse_o), (r2_c, rmse_c)] = reported.scores;
            let ours = evaluation
                .row(reported.table, ModelKind::Lstm, FeatureSet::All)
                .map_or_else(
                    || "not evaluated".to_owned(),
                    |row| {
                        format!(
                            "y_o R² {:.2} RMSE {:.2}, y_c R² {:.2} RMSE {:.2}",
                            row.r2[0].mean, row.rmse[0].mean, row.r2[1].mean, row.rmse[1].mean
                        )
                    },
                );
            format!(
                "{} lstm f: ours {ours}; paper y_o R² {r2_o:.2} RMSE {rmse_o:.2}, y_c R² {r2_c:.2} RMSE {rmse_c:.2}",
                reported.table.name()
            )
        })
        .collect()
}
