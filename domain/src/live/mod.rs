//! Live streams from devices, sans IO: the bytes each device delivers, time-stamped on arrival,
//! decoded into streams with everything that could not be stored counted ([`ingest`]), and the
//! frames a model runs on, built as the samples arrive by the rule a replay uses ([`frames`]),
//! the estimates that come back, for the live chart ([`estimates`]), and the recording being
//! made, stored as it grows ([`recorder`]), with the gaps where a device was lost ([`gaps`]), and
//! the guided calibration protocol that times its sequences ([`protocol`]), and what a screen
//! reader is told of the estimates ([`announce`]).
//! The app's adapters hand over bytes and the arrival time; nothing here reads a clock.
//!
//! A live session runs for hours: the streams and estimates in memory keep only the last
//! [`LIVE_MEMORY_SECS`], the recording's parts leave memory as they are stored, so the page's
//! memory stays flat however long it runs (`make bench` measures two hours).

/// How much of its recent past a live session keeps in memory, in seconds: twice the longest
/// chart window. What is older lives on only in the recording.
pub const LIVE_MEMORY_SECS: f64 = 120.0;

pub mod announce;
pub mod estimates;
pub mod frames;
pub mod gaps;
pub mod ingest;
pub mod protocol;
pub mod recorder;
pub mod simulated;

pub use announce::Announcer;
pub use estimates::{LiveEstimates, nearest_modality};
pub use frames::{FrameBuilder, LIVE_INPUTS, LiveFrames};
pub use gaps::GapLog;
pub use ingest::{Counts, EmgIngest, ExoIngest};
pub use protocol::{GuidedProtocol, ProtocolStep};
pub use recorder::{LiveRecorder, Part, RecorderSummary, Recovered, recover};
pub use simulated::SimulatedPatient;
