//! The report's tables as text cells, rendered alike as HTML and Markdown.

use handscope_domain::features::FeatureSet;
use handscope_trainer::ModelKind;
use handscope_trainer::evaluate::{Evaluation, Spread, TARGETS, Table};

use super::paper::REPORTED;

/// A table of text cells with a title and a caption.
pub struct TextTable {
    /// The table it shows, if it is one of the evaluation's.
    pub table: Option<Table>,
    /// The heading.
    pub title: String,
    /// A sentence on what the numbers are.
    pub caption: String,
    /// Column headings.
    pub header: Vec<String>,
    /// Rows of cells.
    pub rows: Vec<Vec<String>>,
}

/// The comparison with the paper, then one table per evaluation table that has rows.
pub fn all(evaluation: &Evaluation) -> Vec<TextTable> {
    let mut tables = vec![paper(evaluation)];
    tables.extend(
        Table::ALL
            .iter()
            .filter_map(|&table| scores(evaluation, table)),
    );
    tables
}

/// `0.74 [0.70, 0.78]`, or the mean alone without an interval.
pub fn spread(spread: &Spread) -> String {
    match spread.interval {
        Some((low, high)) => format!("{:.2} [{low:.2}, {high:.2}]", spread.mean),
        None => format!("{:.2}", spread.mean),
    }
}

fn header() -> Vec<String> {
    let mut header = vec!["model".to_owned(), "features".to_owned()];
    for target in TARGETS {
        header.push(format!("R² {target}"));
        header.push(format!("RMSE {target}"));
    }
    header.push("patients".to_owned());
    header
}

fn scores(evaluation: &Evaluation, table: Table) -> Option<TextTable> {
    let rows: Vec<Vec<String>> = evaluation
        .rows
        .iter()
        .filter(|row| row.table == table)
        .map(|row| {
            let mut cells = vec![row.kind.name().to_owned(), row.features.to_string()];
            for target in 0..2 {
                cells.push(spread(&row.r2[target]));
                cells.push(spread(&row.rmse[target]));
            }
            cells.push(row.per_patient.len().to_string());
            cells
        })
        .collect();
    if rows.is_empty() {
        return None;
    }
    let level = (evaluation.interval_level * 100.0).round();
    let how = match table {
        Table::CrossValidation => {
            "per patient, the held-out estimates of the folds pooled, then scored"
        }
        Table::LaterDay => {
            "the fold models' estimates of each later-day sequence averaged, pooled per patient"
        }
        Table::AcrossUsers => "trained on every other patient, tested on this one's first day",
        Table::Online => "trained on the patient's first day, run over their online run",
    };
    Some(TextTable {
        table: Some(table),
        title: capitalise(table.name()),
        caption: format!("Mean over patients [{level} % interval]; {how}. RMSE in rad for y_o."),
        header: header(),
        rows,
    })
}

fn paper(evaluation: &Evaluation) -> TextTable {
    let mut rows = Vec::new();
    for reported in &REPORTED {
        let mut paper = vec![format!("{} (paper)", reported.table.name()), "f".to_owned()];
        for (r2, rmse) in reported.scores {
            paper.push(format!("{r2:.2}"));
            paper.push(format!("{rmse:.2}"));
        }
        paper.push("-".to_owned());
        rows.push(paper);
        let mut ours = vec![format!("{} (ours)", reported.table.name()), "f".to_owned()];
        match evaluation.row(reported.table, ModelKind::Lstm, FeatureSet::All) {
            Some(row) => {
                for target in 0..2 {
                    ours.push(spread(&row.r2[target]));
                    ours.push(spread(&row.rmse[target]));
                }
                ours.push(row.per_patient.len().to_string());
            }
            None => ours.extend([
                "not evaluated".to_owned(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
            ]),
        }
        rows.push(ours);
    }
    let mut header = header();
    header[0] = "test".to_owned();
    TextTable {
        table: None,
        title: "Beside the paper".to_owned(),
        caption: format!(
            "The paper's headline numbers (the LSTM on f) and ours; {}.",
            super::paper::ACROSS_USERS
        ),
        header,
        rows,
    }
}

fn capitalise(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |first| {
        first.to_uppercase().chain(chars).collect()
    })
}
