//! A chart for whoever cannot see it: its summary in a few sentences and its values as a table.

use handscope_domain::chart::{ChartTable, format_clock};
use leptos::prelude::*;

use crate::i18n::{language, tr};

/// A chart in words, then as a table of every series at evenly spaced times across the window
/// shown; both follow `described` as it changes (the window moving, another sequence chosen).
#[component]
pub fn ChartAsText(
    /// The chart's summary and table, once made.
    described: RwSignal<Option<(String, ChartTable)>>,
    /// The section's id.
    id: &'static str,
    /// The summary paragraph's id.
    summary_id: &'static str,
) -> impl IntoView {
    let language = language();
    let summary = move || described.with(|d| d.as_ref().map(|(summary, _)| summary.clone()));
    let header = move || {
        described.with(|d| {
            d.as_ref().map(|(_, table)| {
                table
                    .columns
                    .iter()
                    .map(|column| view! { <th scope="col">{column.clone()}</th> })
                    .collect_view()
            })
        })
    };
    let rows = move || {
        described.with(|d| {
            d.as_ref().map(|(_, table)| {
                table
                    .rows
                    .iter()
                    .map(|(time, cells)| {
                        view! {
                            <tr>
                                <th scope="row">{format_clock(language.now(), *time)}</th>
                                {cells.iter().map(|cell| view! { <td>{cell.clone()}</td> }).collect_view()}
                            </tr>
                        }
                    })
                    .collect_view()
            })
        })
    };
    view! {
        <section class="chart-as-text" id=id aria-label=tr("review-chart-text-label") tabindex="0">
            <p id=summary_id>{summary}</p>
            <table class="scores">
                <thead><tr><th scope="col">{tr("review-chart-time")}</th>{header}</tr></thead>
                <tbody>{rows}</tbody>
            </table>
        </section>
    }
}

/// The button that shows and hides a chart's [`ChartAsText`].
#[component]
pub fn ChartTextToggle(
    /// Whether the text is shown.
    shown: RwSignal<bool>,
    /// The button's id.
    id: &'static str,
) -> impl IntoView {
    let language = language();
    view! {
        <button id=id type="button" aria-expanded=move || shown.get().to_string()
            on:click=move |_| shown.update(|shown| *shown = !*shown)>
            {move || {
                language
                    .get()
                    .t(if shown.get() { "review-chart-hide-text" } else { "review-chart-as-text" })
            }}
        </button>
    }
}
