//! The progress chart: per session, the mean range of motion (estimated and true) above the
//! shares of time spent stiff, neutral and compliant, sessions in date order along the x axis.
//! Each panel has a legend beside it; the tracker's truth is dashed with hollow points, and each
//! share has a marker shape of its own, so that nothing tells apart by colour alone.

use handscope_locale::{Arg, Locale};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::legend::{LegendEntry, MarkerShape, Swatch, draw_marker, with_entries};
use super::theme;
use crate::progress::SessionProgress;
use crate::units::AngleUnit;

/// Draws the two trend panels of `sessions` (already in date order), its texts, numbers and dates
/// in `locale`.
///
/// Returns the backend's error if drawing fails.
pub fn draw_progress<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    sessions: &[SessionProgress],
    angles: AngleUnit,
    locale: Locale,
) -> DrawResult<(), DB> {
    area.fill(&theme::BACKGROUND)?;
    let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 / 2);
    let has_truth = sessions.iter().any(|s| s.mean_true_rom_rad().is_some());
    let mut rom_legend = vec![LegendEntry::new(
        locale.t("chart-estimated"),
        theme::ESTIMATE,
        Swatch::Marker(MarkerShape::Circle),
    )];
    if has_truth {
        rom_legend.push(LegendEntry::new(
            locale.t("chart-tracker-truth"),
            theme::TRUTH,
            Swatch::Marker(MarkerShape::Ring),
        ));
    }
    let top = with_entries(&top, &rom_legend)?;
    let share_legend = SHARES
        .map(|(id, color, shape)| LegendEntry::new(locale.t(id), color, Swatch::Marker(shape)));
    let bottom = with_entries(&bottom, &share_legend)?;
    let n = sessions.len().max(1) as f64;
    let label = |x: &f64| {
        let idx = x.round();
        if (x - idx).abs() > 1e-6 || idx < 0.0 {
            return String::new();
        }
        sessions
            .get(idx as usize)
            .map(|s| locale.date(&s.date))
            .unwrap_or_default()
    };
    let rom_max = angles.of_radians(
        sessions
            .iter()
            .flat_map(|s| [s.mean_rom_rad(), s.mean_true_rom_rad()])
            .flatten()
            .fold(0.5f64, f64::max)
            * 1.1,
    );
    let mut chart = ChartBuilder::on(&top)
        .margin(8)
        .x_label_area_size(24)
        .y_label_area_size(56)
        .caption(locale.t("chart-rom-per-cycle"), theme::text(12))
        .build_cartesian_2d(-0.5..(n - 0.5), 0.0..rom_max)?;
    let unit = Arg::from(angles.symbol());
    let rom_title = locale.t_args("chart-rom-axis", &[("unit", unit)]);
    let tick = |value: &f64| theme::tick_label(locale, *value);
    theme::mesh(&mut chart, 12)
        .x_label_formatter(&label)
        .x_labels(sessions.len().clamp(1, 12))
        .y_label_formatter(&tick)
        .y_desc(rom_title.as_str())
        .draw()?;
    for (color, shape, values) in [
        (
            theme::ESTIMATE,
            MarkerShape::Circle,
            sessions
                .iter()
                .map(SessionProgress::mean_rom_rad)
                .collect::<Vec<_>>(),
        ),
        (
            theme::TRUTH,
            MarkerShape::Ring,
            sessions
                .iter()
                .map(SessionProgress::mean_true_rom_rad)
                .collect(),
        ),
    ] {
        let points: Vec<(f64, f64)> = values
            .iter()
            .enumerate()
            .filter_map(|(idx, v)| Some((idx as f64, angles.of_radians((*v)?))))
            .collect();
        draw_trend(&mut chart, &points, color, shape)?;
    }
    let mut chart = ChartBuilder::on(&bottom)
        .margin(8)
        .x_label_area_size(24)
        .y_label_area_size(56)
        .caption(locale.t("chart-shares"), theme::text(12))
        .build_cartesian_2d(-0.5..(n - 0.5), 0.0..100.0)?;
    theme::mesh(&mut chart, 12)
        .x_label_formatter(&label)
        .x_labels(sessions.len().clamp(1, 12))
        .y_label_formatter(&tick)
        .y_desc(locale.t("chart-shares-axis"))
        .draw()?;
    for (share_idx, (_, color, shape)) in SHARES.into_iter().enumerate() {
        let points: Vec<(f64, f64)> = sessions
            .iter()
            .enumerate()
            .map(|(idx, s)| (idx as f64, 100.0 * s.shares()[share_idx]))
            .collect();
        draw_trend(&mut chart, &points, color, shape)?;
    }
    area.present()
}

/// The shares' legend entries (message ids), colours and marker shapes, in
/// `SessionProgress::shares`' order: each its own shape, so that they tell apart without colour
/// (and where they coincide).
const SHARES: [(&str, RGBColor, MarkerShape); 3] = [
    ("chart-share-stiff", theme::STIFF, MarkerShape::Triangle),
    ("chart-share-neutral", theme::NEUTRAL, MarkerShape::Square),
    (
        "chart-share-compliant",
        theme::COMPLIANT,
        MarkerShape::Circle,
    ),
];

/// One trend: a line through the sessions' points (dashed for the truth, drawn as a ring), each
/// marked in `shape`.
fn draw_trend<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    points: &[(f64, f64)],
    color: RGBColor,
    shape: MarkerShape,
) -> DrawResult<(), DB> {
    let style = color.stroke_width(theme::LINE_WIDTH);
    if shape == MarkerShape::Ring {
        chart.draw_series(DashedLineSeries::new(points.iter().copied(), 6, 4, style))?;
    } else {
        chart.draw_series(LineSeries::new(points.iter().copied(), style))?;
    }
    let area = chart.plotting_area().strip_coord_spec();
    for &point in points {
        let at = chart.backend_coord(&point);
        let (left, top) = area.get_base_pixel();
        draw_marker(&area, (at.0 - left, at.1 - top), shape, 4, color.to_rgba())?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use plotters_svg::SVGBackend;

    use super::*;

    #[test]
    fn draws_both_panels_with_a_point_per_session() {
        let session = |date: &str, rom: f64| SessionProgress {
            session: "s".into(),
            date: date.into(),
            rom_rad: vec![rom],
            true_rom_rad: None,
            stiff_secs: 1.0,
            neutral_secs: 2.0,
            compliant_secs: 1.0,
        };
        let sessions = [session("2026-01-01", 0.8), session("2026-01-08", 1.0)];
        let draw = |locale| {
            let mut svg = String::new();
            {
                let area = SVGBackend::with_string(&mut svg, (600, 400)).into_drawing_area();
                draw_progress(&area, &sessions, AngleUnit::Degrees, locale).unwrap();
            }
            svg
        };
        let svg = draw(Locale::En);
        assert!(svg.contains("range of motion per cycle"));
        for label in [
            "range of motion (°)",
            "share of the session (%)",
            "estimated",
            "stiff (est.)",
            "neutral (est.)",
            "compliant (est.)",
        ] {
            assert!(svg.contains(label), "no {label:?}");
        }
        assert!(!svg.contains("tracker (truth)"), "no truth to name");
        assert!(svg.contains("2026-01-08"));
        // Two sessions, each share in its shape (and once more in the legend): discs for the
        // estimated range and compliant, triangles for stiff; no true range, no rings.
        assert_eq!(svg.matches("<circle").count(), 2 + 2 + 2);
        assert_eq!(svg.matches("<polygon").count(), 2 + 1);
        assert!(!svg.contains("#969696"), "nothing in the truth's grey");
        let italian = draw(Locale::It);
        assert!(italian.contains("08/01/2026"), "dates the Italian way");
        assert!(italian.contains("ampiezza di movimento (°)"));
    }
}
