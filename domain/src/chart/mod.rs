//! Chart drawing, written once over `plotters::DrawingBackend`.
//!
//! The caller picks the backend (a canvas in the app, SVG in the CLI and in tests) and passes a
//! prepared view value; nothing here knows about signals, the DOM or files.

mod bars;
mod decimate;
mod hand_state;
mod legend;
mod recording;
pub mod theme;

pub use bars::{Bar, BarSeries, BarsView, draw_bars};
pub use decimate::decimate_min_max;
pub use hand_state::{HandStateView, Trace, TraceRole, draw_hand_state};
pub use recording::{RecordingView, draw_recording};
