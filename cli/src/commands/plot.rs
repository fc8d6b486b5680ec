//! `handscope plot`: every stream of a recording on one time axis, drawn as the Review page draws
//! a recording before a model has run over it.

use std::path::PathBuf;

use anyhow::{Context as _, Result, anyhow};
use handscope_domain::chart::{ReviewView, draw_review};
use handscope_domain::units::AngleUnit;
use handscope_locale::Locale;
use plotters::prelude::IntoDrawingArea as _;
use plotters_svg::SVGBackend;

use crate::load;

/// Arguments of `handscope plot`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The recording to draw.
    recording: PathBuf,
    /// Where to write the SVG.
    #[arg(long)]
    out: PathBuf,
    /// Start of the time window, in seconds (default: the recording's start).
    #[arg(long)]
    from: Option<f64>,
    /// End of the time window, in seconds (default: the recording's end).
    #[arg(long)]
    to: Option<f64>,
    /// Width and height in pixels.
    #[arg(long, default_value = "1400x900", value_parser = parse_size)]
    size: (u32, u32),
    /// Angles (the opening, the motor position) in radians rather than degrees.
    #[arg(long)]
    radians: bool,
}

/// Draws the recording into an SVG file.
pub fn run(args: &Args) -> Result<()> {
    let imported = load::recording(&args.recording)?;
    let angles = if args.radians {
        AngleUnit::Radians
    } else {
        AngleUnit::Degrees
    };
    let mut view = ReviewView::whole(&imported.recording, angles, Locale::En);
    view.window_secs =
        args.from.unwrap_or(view.window_secs.start)..args.to.unwrap_or(view.window_secs.end);
    let area = SVGBackend::new(&args.out, args.size).into_drawing_area();
    draw_review(&area, &view)
        .map_err(|error| anyhow!("{error:?}"))
        .with_context(|| format!("drawing {}", args.out.display()))?;
    drop(area);
    println!("wrote {}", args.out.display());
    Ok(())
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (width, height) = text
        .split_once('x')
        .ok_or("expected WIDTHxHEIGHT, e.g. 1400x900")?;
    let parse = |part: &str| {
        part.parse::<u32>()
            .map_err(|error| format!("{part:?}: {error}"))
    };
    Ok((parse(width)?, parse(height)?))
}
