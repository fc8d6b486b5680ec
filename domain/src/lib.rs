//! The hand-state domain: everything between a device's bytes and a chart, as plain Rust.
//!
//! Data flows one way: devices or log files become time-stamped streams, streams become synchronised
//! frames, frames become features, a model turns features into estimates, and estimates end in charts,
//! recordings and reports. This crate holds every stage that is not the model runtime or the browser,
//! and it is sans-IO: it takes bytes, readers and timestamps as arguments and never reads a clock, so
//! the same code runs natively and in wasm32.
//!
//! Charts are drawn over any [`plotters::prelude::DrawingBackend`], so the app's canvas and the CLI's
//! SVG reports come from the same functions:
//!
//! ```
//! use handscope_domain::chart::{self, HandStateView, Trace, TraceRole};
//! use plotters::prelude::*;
//!
//! let opening = [(0.0, 0.2), (1.0, 1.4), (2.0, 0.3)];
//! let view = HandStateView {
//!     window_secs: 0.0..2.0,
//!     opening: vec![Trace { label: "estimate".into(), role: TraceRole::Estimate, points: &opening }],
//!     compliance: vec![],
//!     gaps: vec![],
//!     angles: handscope_domain::units::AngleUnit::Degrees,
//!     locale: handscope_locale::Locale::En,
//! };
//! let mut svg = String::new();
//! {
//!     let area = plotters_svg::SVGBackend::with_string(&mut svg, (640, 360)).into_drawing_area();
//!     chart::draw_hand_state(&area, &view).unwrap();
//! }
//! assert!(svg.contains("<polyline"));
//! ```
#![warn(missing_docs)]

pub mod calibration_protocol;
pub mod chart;
pub mod clock;
pub mod exo;
pub mod features;
pub mod format;
pub mod live;
pub mod metrics;
pub mod myo;
pub mod paper;
pub mod progress;
pub mod recording;
pub mod session_date;
pub mod sim;
pub mod stream;
pub mod sync;
pub mod tracker;
pub mod units;
pub mod worker_protocol;
