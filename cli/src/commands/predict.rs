//! `handscope predict`: a model file's estimates over a recording, as a CSV table, with R² and
//! RMSE where the recording has ground truth, for the whole recording and per modality segment
//! (the same function the app's Review page scores with).

use std::fs::File;
use std::io::BufWriter;
use std::path::PathBuf;

use anyhow::{Context as _, Result, anyhow};
use handscope_domain::chart::{EstimateSeries, ReviewView, draw_review};
use handscope_domain::units::AngleUnit;
use handscope_estimate::estimate;
use handscope_locale::Locale;
use plotters::prelude::IntoDrawingArea as _;
use plotters_svg::SVGBackend;

use crate::load;

/// Arguments of `handscope predict`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The recording.
    recording: PathBuf,
    /// The ONNX model file; its metadata gives the frame rate, features and normalisation. Weights
    /// the file keeps in another (PyTorch's `model.onnx.data`) are read from beside it.
    #[arg(long)]
    model: PathBuf,
    /// Where to write the CSV table of inputs and estimates.
    #[arg(long)]
    out: PathBuf,
    /// Where to write R² and RMSE, whole and per segment, at full precision, as CSV.
    #[arg(long)]
    scores: Option<PathBuf>,
    /// Where to draw the estimates against the ground truth and the inputs, as SVG (the app's
    /// Review chart, drawn by the same function).
    #[arg(long)]
    plot: Option<PathBuf>,
}

/// Runs the model over the recording and writes one row per frame.
pub fn run(args: &Args) -> Result<()> {
    let model = load::model(&args.model)?;
    let imported = load::recording(&args.recording)?;
    let estimates = estimate(&model, &imported.recording)
        .with_context(|| format!("running the model on {}", args.recording.display()))?;
    let file =
        File::create(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    estimates
        .write_csv(BufWriter::new(file))
        .with_context(|| format!("writing {}", args.out.display()))?;
    println!(
        "estimated {} of {} frames at {} Hz ({}), written to {}",
        estimates.n_estimated(),
        estimates.n_frames(),
        model.metadata().frame_rate_hz,
        if model.can_stream() {
            "streamed"
        } else {
            "in batch"
        },
        args.out.display()
    );
    for (target, scores) in estimates.targets.iter().zip(estimates.scores()) {
        match scores {
            Some(scores) => println!(
                "{target}: R² {}, RMSE {:.3}",
                scores.r2_text(Locale::En),
                scores.rmse
            ),
            None => println!("{target}: no ground truth to score against"),
        }
    }
    let segments = &imported.recording.segments;
    for segment in estimates.segment_scores(segments) {
        let figures: Vec<String> = estimates
            .targets
            .iter()
            .zip(segment.scores)
            .map(|(target, scores)| match scores {
                Some(s) => format!("{target} R² {}, RMSE {:.3}", s.r2_text(Locale::En), s.rmse),
                None => format!("{target} unscored"),
            })
            .collect();
        println!(
            "  {:.1}–{:.1} s {}: {}",
            segment.segment.start,
            segment.segment.end,
            segment.segment.modality,
            figures.join("; ")
        );
    }
    if let Some(path) = &args.scores {
        let file = File::create(path).with_context(|| format!("creating {}", path.display()))?;
        estimates
            .write_scores_csv(segments, BufWriter::new(file))
            .with_context(|| format!("writing {}", path.display()))?;
    }
    if let Some(path) = &args.plot {
        let recording = &imported.recording;
        let (start, end) = recording.time_span().unwrap_or((0.0, 1.0));
        let view = ReviewView {
            recording,
            estimates: Some(EstimateSeries {
                times: &estimates.times,
                values: &estimates.estimates,
            }),
            window_secs: start..end.max(start + 1e-3),
            cursor_secs: None,
            angles: AngleUnit::default(),
            locale: Locale::En,
        };
        let area = SVGBackend::new(path, (1400, 1000)).into_drawing_area();
        draw_review(&area, &view)
            .map_err(|error| anyhow!("{error:?}"))
            .with_context(|| format!("drawing {}", path.display()))?;
    }
    Ok(())
}
