//! `index.html`: the report as one page that opens offline and prints on A4.

use handscope_locale::{Locale, Localize as _};
use std::fmt::Write as _;

use handscope_trainer::evaluate::Evaluation;

use super::figures::Figure;
use super::tables::TextTable;
use super::{Provenance, StageTime};

const STYLE: &str = "body{font-family:sans-serif;max-width:960px;margin:2em auto;padding:0 1em;color:#222}\
table{border-collapse:collapse;margin:0.5em 0 1em}th,td{border:1px solid #ccc;padding:4px 8px;text-align:right}\
th:first-child,td:first-child,td:nth-child(2){text-align:left}thead{background:#f3f4f6}\
figure{margin:1em 0}figure img{max-width:100%}figcaption{font-size:0.9em;color:#555}\
.caption{color:#555}.simulated{background:#fff7e0;border:1px solid #e8c66b;padding:0.5em 1em}\
@media print{body{margin:0}figure{break-inside:avoid}}";

/// The whole HTML page.
pub fn page(
    evaluation: &Evaluation,
    provenance: &Provenance,
    stages: &[StageTime],
    tables: &[TextTable],
    figures: &[Figure],
) -> String {
    let mut html = format!(
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Handscope evaluation</title><style>{STYLE}</style></head><body>\n<h1>Handscope evaluation</h1>\n"
    );
    let class = if provenance.simulated {
        " class=\"simulated\""
    } else {
        ""
    };
    let _ = writeln!(
        html,
        "<p{class}>Data: {}.</p>",
        escape(&provenance.sentence())
    );
    for table in tables {
        let _ = writeln!(
            html,
            "<h2>{}</h2>\n<p class=\"caption\">{}</p>\n<table><thead><tr>{}</tr></thead><tbody>",
            escape(&table.title),
            escape(&table.caption),
            table
                .header
                .iter()
                .map(|h| format!("<th>{}</th>", escape(h)))
                .collect::<String>()
        );
        for row in &table.rows {
            let cells: String = row
                .iter()
                .map(|c| format!("<td>{}</td>", escape(c)))
                .collect();
            let _ = writeln!(html, "<tr>{cells}</tr>");
        }
        html.push_str("</tbody></table>\n");
        for figure in figures
            .iter()
            .filter(|f| f.table.is_some() && f.table == table.table)
        {
            push_figure(&mut html, figure);
        }
    }
    let traces: Vec<&Figure> = figures.iter().filter(|f| f.table.is_none()).collect();
    if !traces.is_empty() {
        html.push_str("<h2>Estimates over time</h2>\n");
        for figure in traces {
            push_figure(&mut html, figure);
        }
    }
    html.push_str("<h2>Notes</h2>\n<ul>\n");
    for line in notes(evaluation, stages) {
        let _ = writeln!(html, "<li>{}</li>", escape(&line));
    }
    html.push_str("</ul>\n</body></html>\n");
    html
}

/// What was skipped, subsampled or left out, and how long each stage took.
pub fn notes(evaluation: &Evaluation, stages: &[StageTime]) -> Vec<String> {
    let mut notes = Vec::new();
    for skip in &evaluation.skips {
        notes.push(format!(
            "{}: {} left out: {}",
            skip.table.name(),
            skip.patient,
            skip.reason.localize(Locale::En)
        ));
    }
    for left_out in &evaluation.left_out {
        notes.push(format!(
            "recording {} left out: {}",
            left_out.name,
            left_out.reason.localize(Locale::En)
        ));
    }
    for summary in &evaluation.subsampled {
        notes.push(format!("SVR subsampled to stay fast: {summary}"));
    }
    for stage in stages {
        let fits = if stage.n_fits > 0 {
            format!(", {} fits", stage.n_fits)
        } else {
            String::new()
        };
        notes.push(format!(
            "{}: {:.1} s{fits}",
            stage.name,
            stage.time.as_secs_f64()
        ));
    }
    notes
}

fn push_figure(html: &mut String, figure: &Figure) {
    let _ = writeln!(
        html,
        "<figure><img src=\"figures/{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
        escape(&figure.file_name),
        escape(&figure.caption),
        escape(&figure.caption)
    );
}

/// Text safe inside HTML elements and attributes.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
