//! `report.md`: the report's text and tables as Markdown, figures linked.

use std::fmt::Write as _;

use handscope_trainer::evaluate::Evaluation;

use super::figures::Figure;
use super::tables::TextTable;
use super::{Provenance, StageTime};

/// The whole Markdown page.
pub fn page(
    evaluation: &Evaluation,
    provenance: &Provenance,
    stages: &[StageTime],
    tables: &[TextTable],
    figures: &[Figure],
) -> String {
    let mut md = String::from("# Handscope evaluation\n\n");
    let _ = writeln!(md, "Data: {}.\n", provenance.sentence());
    for table in tables {
        let _ = writeln!(md, "## {}\n\n{}\n", table.title, table.caption);
        let _ = writeln!(md, "| {} |", table.header.join(" | "));
        let _ = writeln!(md, "|{}|", vec!["---"; table.header.len()].join("|"));
        for row in &table.rows {
            let _ = writeln!(md, "| {} |", row.join(" | "));
        }
        md.push('\n');
        for figure in figures
            .iter()
            .filter(|f| f.table.is_some() && f.table == table.table)
        {
            let _ = writeln!(md, "![{}](figures/{})\n", figure.caption, figure.file_name);
        }
    }
    let traces: Vec<&Figure> = figures.iter().filter(|f| f.table.is_none()).collect();
    if !traces.is_empty() {
        md.push_str("## Estimates over time\n\n");
        for figure in traces {
            let _ = writeln!(
                md,
                "![{}](figures/{})\n\n{}\n",
                figure.caption, figure.file_name, figure.caption
            );
        }
    }
    for line in super::html::notes(evaluation, stages) {
        let _ = writeln!(md, "- {line}");
    }
    md
}
