//! R² and RMSE per target, for the whole recording and per modality segment.

use handscope_domain::metrics::Scores;
use handscope_domain::recording::Segment;
use leptos::prelude::*;

use crate::library::Estimated;

/// The scores table; each figure also carries its full-precision value in `data-value`.
#[component]
pub fn ScoresTable(
    /// The recording's segments, in order.
    segments: Vec<Segment>,
    /// The estimates and their scores.
    estimated: std::rc::Rc<Estimated>,
) -> impl IntoView {
    let mut rows = vec![(
        "whole recording".to_owned(),
        "recording".to_owned(),
        estimated.scores.whole,
    )];
    rows.extend(
        segments
            .iter()
            .zip(&estimated.scores.segments)
            .enumerate()
            .map(|(idx, (segment, scores))| {
                (
                    format!(
                        "{:.1}–{:.1} s {}",
                        segment.start, segment.end, segment.modality
                    ),
                    format!("segment-{idx}"),
                    *scores,
                )
            }),
    );
    // The shown text, and the full-precision value (scikit-learn's R² even where it is not
    // defined, for comparison with `handscope predict --scores`).
    let cell = |scope: &str, target: &str, metric: &str, value: Option<(String, f64)>| {
        let text = value
            .as_ref()
            .map_or("—".to_owned(), |(text, _)| text.clone());
        let full = value.map_or(String::new(), |(_, v)| v.to_string());
        view! {
            <td class="score" data-scope=scope.to_owned() data-target=target.to_owned() data-metric=metric.to_owned() data-value=full>
                {text}
            </td>
        }
    };
    let body = rows
        .into_iter()
        .map(
            |(label, scope, [opening, compliance]): (String, String, [Option<Scores>; 2])| {
                view! {
                    <tr>
                        <th scope="row">{label}</th>
                        {cell(&scope, "y_o", "r2", opening.map(r2))}
                        {cell(&scope, "y_o", "rmse", opening.map(rmse))}
                        {cell(&scope, "y_c", "r2", compliance.map(r2))}
                        {cell(&scope, "y_c", "rmse", compliance.map(rmse))}
                    </tr>
                }
            },
        )
        .collect_view();
    view! {
        <table class="scores" id="scores">
            <thead>
                <tr>
                    <th></th>
                    <th>"y_o R²"</th>
                    <th>"y_o RMSE (rad)"</th>
                    <th>"y_c R²"</th>
                    <th>"y_c RMSE"</th>
                </tr>
            </thead>
            <tbody>{body}</tbody>
        </table>
    }
}

fn r2(scores: Scores) -> (String, f64) {
    (scores.r2_text(), scores.r2)
}

fn rmse(scores: Scores) -> (String, f64) {
    (format!("{:.3}", scores.rmse), scores.rmse)
}
