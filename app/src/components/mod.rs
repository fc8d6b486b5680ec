//! Components shared by several pages, and the Live page's device panels.

pub mod angle_unit;
pub mod armband;
pub mod calibrated_models;
pub mod chart_text;
pub mod exoskeleton;
pub mod live_chart;
pub mod loader;
pub mod protocol;
pub mod recorder;
pub mod recordings;
pub mod review_chart;
pub mod scores;
mod stream_counts;
pub mod this_computer;
pub mod tracker_import;
