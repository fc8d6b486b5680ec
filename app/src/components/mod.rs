//! Components shared by several pages.

pub mod chart;
pub mod loader;
pub mod recordings;
pub mod review_chart;
pub mod scores;
