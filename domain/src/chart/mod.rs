//! Chart drawing, written once over `plotters::DrawingBackend`.
//!
//! The caller picks the backend (a canvas in the app, SVG in the CLI and in tests) and passes a
//! prepared view value; nothing here knows about signals, the DOM or files.

mod bars;
mod decimate;
mod hand_state;
mod legend;
mod losses;
mod progress;
mod review;
pub mod theme;
mod viewport;

pub use bars::{Bar, BarSeries, BarsView, draw_bars};
pub use decimate::decimate_min_max;
pub use hand_state::{
    HandStateView, Trace, TraceRole, draw_hand_state, hand_state_summary, hand_state_table,
};
pub use losses::{FitLosses, LossesView, draw_losses};
pub use progress::draw_progress;
pub use review::{
    ChartTable, EstimateSeries, Reading, ReviewLayout, ReviewView, draw_review, read_out, summary,
    table,
};
pub use viewport::{Drag, MIN_WINDOW_SECS, Playback, Viewport, format_clock};
