//! R² and RMSE per target, for the whole recording and per modality segment.

use handscope_domain::metrics::Scores;
use handscope_domain::paper;
use handscope_domain::recording::Segment;
use handscope_domain::units::AngleUnit;
use leptos::prelude::*;

use crate::library::Estimated;
use crate::state::AppState;

/// The scores table; each figure also carries its full-precision value in `data-value`.
#[component]
pub fn ScoresTable(
    /// The recording's segments, in order.
    segments: Vec<Segment>,
    /// The estimates and their scores.
    estimated: std::rc::Rc<Estimated>,
) -> impl IntoView {
    // The opening's typical error, the header and the guide follow the angle unit chosen.
    let angles = expect_context::<AppState>().angles;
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
    let cell = |scope: &str, target: &str, metric: &str, scores: Option<Scores>| {
        let metric_name = metric.to_owned();
        let opening_rmse = target == "y_o" && metric == "rmse";
        let text = move || {
            scores.map_or("—".to_owned(), |s| match metric_name.as_str() {
                "r2" => s.r2_text(),
                _ if opening_rmse => angles.get().format(s.rmse),
                _ => format!("{:.3}", s.rmse),
            })
        };
        // The full-precision value (scikit-learn's R² even where it is not defined, the RMSE in
        // radians), for comparison with `handscope predict --scores`.
        let full = scores.map_or(String::new(), |s| {
            if metric == "r2" { s.r2 } else { s.rmse }.to_string()
        });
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
                        {cell(&scope, "y_o", "r2", opening)}
                        {cell(&scope, "y_o", "rmse", opening)}
                        {cell(&scope, "y_c", "r2", compliance)}
                        {cell(&scope, "y_c", "rmse", compliance)}
                    </tr>
                }
            },
        )
        .collect_view();
    let unit = move || angles.get().symbol();
    view! {
        <div class="scores-with-guide">
            <table class="scores" id="scores">
                <thead>
                    <tr>
                        <th scope="col">"scored over"</th>
                        <th>"hand opening: R²"</th>
                        <th>{move || format!("hand opening: typical error ({})", unit())}</th>
                        <th>"compliance: R²"</th>
                        <th>"compliance: typical error"</th>
                    </tr>
                </thead>
                <tbody>{body}</tbody>
            </table>
            {move || view! { <ScoreGuide angles=angles.get() /> }}
        </div>
    }
}

/// What R² and the typical error (RMSE) mean for each target, with the paper's figures as a
/// reference point.
#[component]
fn ScoreGuide(angles: AngleUnit) -> impl IntoView {
    let (cv, online) = (paper::CROSS_VALIDATION, paper::ONLINE);
    let reference = format!(
        "For reference, the paper's model on its five users: hand opening R² {:.2}, typical \
         error {}; compliance R² {:.2}, typical error {:.2} (each user's sessions, held out in \
         turn). In an online run: {:.2}, {}; {:.2}, {:.2}.",
        cv.opening.0,
        angles.format(cv.opening.1),
        cv.compliance.0,
        cv.compliance.1,
        online.opening.0,
        angles.format(online.opening.1),
        online.compliance.0,
        online.compliance.1,
    );
    view! {
        <aside class="score-guide" id="score-guide" aria-label="how to read these scores">
            <h4>"How to read these scores"</h4>
            <p>
                "R² says how much of the movement the estimate follows: 1 is perfect, 0 no \
                 better than always guessing the average, below 0 worse than that. It is not \
                 defined where the truth does not vary (a segment has one compliance label)."
            </p>
            <p>
                {format!(
                    "The typical error (RMSE) is the size of a usual miss in the target's unit: \
                     hand opening in {} (0 open, {} closed), compliance on its scale from −1 \
                     (opposing) to 1 (helping).",
                    angles.name(),
                    angles.format(std::f64::consts::FRAC_PI_2),
                )}
            </p>
            <p>{reference}</p>
        </aside>
    }
}
