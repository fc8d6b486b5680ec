//! Live streams from devices, sans IO: the bytes each device delivers, time-stamped on arrival,
//! decoded into streams with everything that could not be stored counted ([`ingest`]), and the
//! frames a model runs on, built as the samples arrive by the rule a replay uses ([`frames`]),
//! the estimates that come back, for the live chart ([`estimates`]), and the recording being
//! made, stored as it grows ([`recorder`]), with the gaps where a device was lost ([`gaps`]).
//! The app's adapters hand over bytes and the arrival time; nothing here reads a clock.

pub mod estimates;
pub mod frames;
pub mod gaps;
pub mod ingest;
pub mod recorder;
pub mod simulated;

pub use estimates::{LiveEstimates, compliance_word};
pub use frames::{FrameBuilder, LIVE_INPUTS, LiveFrames};
pub use gaps::GapLog;
pub use ingest::{Counts, EmgIngest, ExoIngest};
pub use recorder::{LiveRecorder, Part, RecorderSummary, Recovered, recover};
pub use simulated::SimulatedPatient;
