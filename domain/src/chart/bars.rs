//! The bar chart of the paper's result figures: one group of horizontal bars per model, one bar
//! per feature set in its colour, each with the error bar of its interval.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::legend::with_legend;
use super::theme;
use crate::features::FeatureSet;

/// One bar: a mean and, when there is one, its interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bar {
    /// The bar's length.
    pub mean: f64,
    /// The error bar's ends.
    pub interval: Option<(f64, f64)>,
}

/// The bars of one feature set, one per group (`None` where there is no value).
#[derive(Clone, Debug, PartialEq)]
pub struct BarSeries {
    /// The feature set; it names and colours the bars.
    pub features: FeatureSet,
    /// One bar per group, in the groups' order.
    pub bars: Vec<Option<Bar>>,
}

/// A bar chart: groups down the side, values along the bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct BarsView<'a> {
    /// The caption, e.g. `R² of y_o`.
    pub title: &'a str,
    /// The groups, top to bottom, e.g. the model kinds.
    pub groups: Vec<&'a str>,
    /// The series, drawn in order within each group.
    pub series: Vec<BarSeries>,
    /// The value axis.
    pub value_range: Range<f64>,
}

/// Draws `view` on `area`, with the feature sets' legend on its right; the caller presents the
/// area (several charts may share one document).
///
/// Returns the backend's error if drawing fails.
pub fn draw_bars<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    view: &BarsView<'_>,
) -> DrawResult<(), DB> {
    area.fill(&theme::BACKGROUND)?;
    let entries: Vec<(&str, RGBColor)> = view
        .series
        .iter()
        .map(|s| (s.features.name(), theme::feature_set_color(s.features)))
        .collect();
    let area = with_legend(area, &entries)?;
    let n_groups = view.groups.len().max(1);
    let mut chart = ChartBuilder::on(&area)
        .margin(8)
        .caption(view.title, theme::text(13))
        .x_label_area_size(28)
        .y_label_area_size(56)
        .build_cartesian_2d(view.value_range.clone(), -0.5..n_groups as f64 - 0.5)?;
    let groups = view.groups.clone();
    theme::mesh(&mut chart, 13)
        .disable_y_mesh()
        .y_labels(n_groups * 2 + 1)
        .y_label_formatter(&|y| {
            let idx = y.round();
            if (y - idx).abs() > 1e-6 || idx < 0.0 {
                return String::new();
            }
            // Group 0 is drawn at the top.
            let from_top = n_groups - 1 - idx as usize;
            groups
                .get(from_top)
                .map_or(String::new(), |g| (*g).to_owned())
        })
        .draw()?;
    let n_series = view.series.len().max(1) as f64;
    let height = 0.8 / n_series;
    let zero = 0.0_f64.clamp(view.value_range.start, view.value_range.end);
    for (series_idx, series) in view.series.iter().enumerate() {
        let color = theme::feature_set_color(series.features);
        let mut bars = Vec::new();
        let mut whiskers = Vec::new();
        for (group_idx, bar) in series.bars.iter().enumerate() {
            let Some(bar) = bar else { continue };
            let centre = (n_groups - 1 - group_idx) as f64;
            let top = centre + 0.4 - series_idx as f64 * height;
            let bottom = top - height * 0.9;
            let middle = (top + bottom) / 2.0;
            bars.push(Rectangle::new(
                [(zero, bottom), (bar.mean, top)],
                color.filled(),
            ));
            if let Some((low, high)) = bar.interval {
                whiskers.push(PathElement::new(
                    vec![(low, middle), (high, middle)],
                    theme::AXIS.stroke_width(1),
                ));
            }
        }
        chart.draw_series(bars)?;
        chart.draw_series(whiskers)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use plotters_svg::SVGBackend;

    use super::*;

    fn render(view: &BarsView<'_>) -> String {
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (400, 300)).into_drawing_area();
            draw_bars(&area, view).unwrap();
            area.present().unwrap();
        }
        svg
    }

    /// `(x, width)` of the filled rectangles in `color` (bars and the legend's swatch).
    fn rects(svg: &str, color: &str) -> Vec<(f64, f64)> {
        svg.split("<rect")
            .skip(1)
            .filter(|element| element.contains(&format!("fill=\"{color}\"")))
            .map(|element| {
                let attr = |name: &str| -> f64 {
                    let value = element.split(&format!(" {name}=\"")).nth(1).unwrap();
                    value.split('"').next().unwrap().parse().unwrap()
                };
                (attr("x"), attr("width"))
            })
            .collect()
    }

    #[test]
    fn bars_grow_with_their_mean_in_their_feature_set_colour_with_error_bars() {
        let svg = render(&BarsView {
            title: "R² of y_o",
            groups: vec!["linear", "lstm"],
            series: vec![
                BarSeries {
                    features: FeatureSet::Exo,
                    bars: vec![
                        Some(Bar {
                            mean: 0.2,
                            interval: Some((0.1, 0.3)),
                        }),
                        Some(Bar {
                            mean: 0.8,
                            interval: None,
                        }),
                    ],
                },
                BarSeries {
                    features: FeatureSet::All,
                    bars: vec![
                        None,
                        Some(Bar {
                            mean: 0.4,
                            interval: Some((0.3, 0.5)),
                        }),
                    ],
                },
            ],
            value_range: 0.0..1.0,
        });
        // The legend's swatch, then two green bars: the longer four times the shorter.
        let exo = theme::feature_set_color(FeatureSet::Exo);
        let green = rects(&svg, &format!("#{:02X}{:02X}{:02X}", exo.0, exo.1, exo.2));
        assert_eq!(green.len(), 3, "{green:?}");
        assert_eq!(green[0].1, 14.0, "the swatch comes first");
        let (short, long) = (green[1].1, green[2].1);
        assert!((long / short - 4.0).abs() < 0.1, "{short} {long}");
        assert_eq!(rects(&svg, "#141820").len(), 2, "one f bar and its swatch");
        let texts: Vec<&str> = svg
            .split("<text")
            .skip(1)
            .filter_map(|t| t.split('>').nth(1)?.split('<').next())
            .map(str::trim)
            .collect();
        for label in ["R² of y_o", "linear", "lstm", "f_exo", "f"] {
            assert!(texts.contains(&label), "no {label:?} in {texts:?}");
        }
    }
}
