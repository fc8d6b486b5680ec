//! Helpers shared by the test modules.

/// Comparing two runs' numbers.
pub mod difference;
/// Reading the reference files the fixture scripts write.
pub mod json;
/// Reproducible weights and frames without a new dependency.
pub mod lcg;
