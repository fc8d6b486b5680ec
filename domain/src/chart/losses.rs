//! The training chart: each fit's training and validation loss per epoch, as the fits run (the
//! Calibrate page draws it live from the worker's epoch reports).

use handscope_locale::Locale;
use plotters::prelude::*;

use super::legend::with_legend;
use super::theme;

/// One fit's losses so far.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FitLosses {
    /// The fit's label, e.g. `fold 1 of 3`.
    pub label: String,
    /// Mean training loss of each epoch.
    pub train: Vec<f64>,
    /// Validation loss after each epoch.
    pub validation: Vec<f64>,
}

impl FitLosses {
    /// The last epoch's training loss, once an epoch has ended.
    pub fn last_train(&self) -> Option<f64> {
        self.train.last().copied()
    }

    /// The lowest finite validation loss so far: what early stopping keeps.
    pub fn best_validation(&self) -> Option<f64> {
        self.validation
            .iter()
            .copied()
            .filter(|loss| loss.is_finite())
            .reduce(f64::min)
    }
}

/// What the training chart shows.
#[derive(Clone, Debug, PartialEq)]
pub struct LossesView<'a> {
    /// The fits, in order; each in its own colour.
    pub fits: &'a [FitLosses],
    /// Epochs the x axis spans (a fit's most epochs).
    pub max_epochs: usize,
    /// The language of its titles and numbers.
    pub locale: Locale,
}

/// Draws each fit's validation loss as a line in its colour and its training loss as a thinner
/// line of the same colour, over epochs 1 to `max_epochs`.
///
/// Returns the backend's error if drawing fails.
pub fn draw_losses<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    view: &LossesView<'_>,
) -> DrawResult<(), DB> {
    area.fill(&theme::BACKGROUND)?;
    let entries: Vec<(&str, RGBColor)> = view
        .fits
        .iter()
        .enumerate()
        .map(|(idx, fit)| (fit.label.as_str(), theme::channel_color(idx)))
        .collect();
    let area = with_legend(area, &entries)?;
    let highest = view
        .fits
        .iter()
        .flat_map(|fit| fit.train.iter().chain(&fit.validation))
        .copied()
        .filter(|loss| loss.is_finite())
        .fold(0.0_f64, f64::max);
    let top = if highest > 0.0 { highest * 1.1 } else { 1.0 };
    let epochs = view.max_epochs.max(2) as f64;
    let locale = view.locale;
    let mut chart = ChartBuilder::on(&area)
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .caption(locale.t("chart-losses-title"), theme::text(13))
        .build_cartesian_2d(1.0..epochs, 0.0..top)?;
    let tick = |value: &f64| theme::tick_label(locale, *value);
    theme::mesh(&mut chart, 13)
        .x_desc(locale.t("chart-epoch-axis"))
        .y_desc(locale.t("chart-mse-axis"))
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_labels(view.max_epochs.clamp(2, 10))
        .y_labels(5)
        .draw()?;
    for (idx, fit) in view.fits.iter().enumerate() {
        let color = theme::channel_color(idx);
        for (losses, width) in [(&fit.train, 1), (&fit.validation, theme::LINE_WIDTH + 1)] {
            let points = losses
                .iter()
                .enumerate()
                .filter(|(_, loss)| loss.is_finite())
                .map(|(epoch, &loss)| ((epoch + 1) as f64, loss));
            chart.draw_series(LineSeries::new(points, color.stroke_width(width)))?;
        }
    }
    area.present()
}

#[cfg(test)]
mod tests {
    use plotters_svg::SVGBackend;

    use super::*;

    #[test]
    fn each_fit_is_drawn_in_its_colour_with_its_label() {
        let fits = [
            FitLosses {
                label: "fold 1 of 3".to_owned(),
                train: vec![0.5, 0.3, 0.2],
                validation: vec![0.6, 0.4, 0.35],
            },
            FitLosses {
                label: "final model".to_owned(),
                train: vec![0.45, 0.4],
                validation: vec![f64::NAN, f64::NAN],
            },
        ];
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (640, 320)).into_drawing_area();
            draw_losses(
                &area,
                &LossesView {
                    fits: &fits,
                    max_epochs: 4,
                    locale: Locale::En,
                },
            )
            .unwrap();
        }
        for label in ["fold 1 of 3", "final model", "epoch", "mean squared error"] {
            assert!(svg.contains(label), "{label} missing");
        }
        let lines = |color: RGBColor| {
            let stroke = format!("stroke=\"#{:02X}{:02X}{:02X}\"", color.0, color.1, color.2);
            svg.split("<polyline")
                .skip(1)
                .filter(|line| line.contains(&stroke))
                .count()
        };
        // The first fit's two lines; the second's training line (its NaN validation has none).
        assert_eq!(lines(theme::channel_color(0)), 2);
        assert_eq!(lines(theme::channel_color(1)), 1);
    }

    #[test]
    fn a_fits_best_validation_loss_is_its_lowest_finite_one() {
        let fit = FitLosses {
            label: String::new(),
            train: vec![0.5, 0.3],
            validation: vec![0.6, f64::NAN, 0.4, 0.45],
        };
        assert_eq!(fit.best_validation(), Some(0.4));
        assert_eq!(fit.last_train(), Some(0.3));
        assert_eq!(FitLosses::default().best_validation(), None);
    }
}
