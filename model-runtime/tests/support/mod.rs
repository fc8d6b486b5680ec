//! Helpers shared by the test modules.

/// Comparing two runs' numbers.
pub mod difference;
/// Reading the reference files the fixture scripts write.
pub mod json;
/// Reproducible weights and frames without a new dependency (for the native-only modules).
#[cfg(not(target_arch = "wasm32"))]
pub mod lcg;
/// Running a model one frame at a time.
pub mod streaming;
