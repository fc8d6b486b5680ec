//! R² and RMSE per target, for the whole recording and per modality segment.

use handscope_domain::metrics::Scores;
use handscope_domain::paper;
use handscope_domain::recording::{Modality, Segment};
use handscope_domain::units::AngleUnit;
use handscope_locale::{Arg, decimal};
use leptos::prelude::*;

use crate::i18n::{language, tr};
use crate::library::Estimated;
use crate::state::AppState;

/// A row of the scores table: its segment (start, end, modality; none for the whole
/// recording), its scope's name in `data-scope`, and the scores of both targets.
type ScoreRow = (Option<(f64, f64, Modality)>, String, [Option<Scores>; 2]);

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
    let language = language();
    // Each row's scope: the whole recording, or a segment's start, end and modality.
    let mut rows = vec![(None, "recording".to_owned(), estimated.scores.whole)];
    rows.extend(
        segments
            .iter()
            .zip(&estimated.scores.segments)
            .enumerate()
            .map(|(idx, (segment, scores))| {
                (
                    Some((segment.start, segment.end, segment.modality)),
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
                "r2" => s.r2_text(language.get()),
                _ if opening_rmse => angles.get().format(language.get(), s.rmse),
                _ => language.get().number(s.rmse, 3),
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
        .map(|(segment, scope, [opening, compliance]): ScoreRow| {
            let label = move || {
                let locale = language.get();
                match &segment {
                    None => locale.t("review-scores-whole"),
                    Some((start, end, modality)) => locale.t_args(
                        "review-scores-segment",
                        &[
                            ("start", decimal(*start, 1)),
                            ("end", decimal(*end, 1)),
                            ("modality", Arg::from(modality.label(locale))),
                        ],
                    ),
                }
            };
            view! {
                <tr>
                    <th scope="row">{label}</th>
                    {cell(&scope, "y_o", "r2", opening)}
                    {cell(&scope, "y_o", "rmse", opening)}
                    {cell(&scope, "y_c", "r2", compliance)}
                    {cell(&scope, "y_c", "rmse", compliance)}
                </tr>
            }
        })
        .collect_view();
    let unit = move || angles.get().symbol();
    view! {
        <div class="scores-with-guide">
            <table class="scores" id="scores">
                <thead>
                    <tr>
                        <th scope="col">{tr("review-scores-over")}</th>
                        <th>{tr("review-scores-opening-r2")}</th>
                        <th>
                            {move || {
                                language
                                    .get()
                                    .t_args("review-scores-opening-rmse", &[("unit", Arg::from(unit()))])
                            }}
                        </th>
                        <th>{tr("review-scores-compliance-r2")}</th>
                        <th>{tr("review-scores-compliance-rmse")}</th>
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
    let language = language();
    let (cv, online) = (paper::CROSS_VALIDATION, paper::ONLINE);
    let reference = move || {
        let locale = language.get();
        locale.t_args(
            "review-guide-reference",
            &[
                ("cv-opening-r2", decimal(cv.opening.0, 2)),
                (
                    "cv-opening-rmse",
                    Arg::from(angles.format(locale, cv.opening.1)),
                ),
                ("cv-compliance-r2", decimal(cv.compliance.0, 2)),
                ("cv-compliance-rmse", decimal(cv.compliance.1, 2)),
                ("online-opening-r2", decimal(online.opening.0, 2)),
                (
                    "online-opening-rmse",
                    Arg::from(angles.format(locale, online.opening.1)),
                ),
                ("online-compliance-r2", decimal(online.compliance.0, 2)),
                ("online-compliance-rmse", decimal(online.compliance.1, 2)),
            ],
        )
    };
    let rmse = move || {
        let locale = language.get();
        locale.t_args(
            "review-guide-rmse",
            &[
                ("unit", Arg::from(angles.word(locale))),
                (
                    "closed",
                    Arg::from(angles.format(locale, std::f64::consts::FRAC_PI_2)),
                ),
            ],
        )
    };
    view! {
        <aside class="score-guide" id="score-guide" aria-label=tr("review-guide-label")>
            <h4>{tr("review-guide-heading")}</h4>
            <p>{tr("review-guide-r2")}</p>
            <p>{rmse}</p>
            <p>{reference}</p>
        </aside>
    }
}
