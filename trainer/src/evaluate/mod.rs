//! The paper's evaluation (docs/design.md, The paper's evaluation) on any set of recordings: per-patient cross-validation of
//! every model kind and feature set, the fold models on a later day, the LSTM across users, and
//! the online run.
//!
//! Three steps, so that the caller owns time and threads: [`EvalDataset::new`] sorts the
//! recordings into patients and roles ([`dataset`] says how), [`plan()`] lists the fits as
//! independent [`Job`]s, each of which [`Job::run`] trains and predicts, and [`assemble`] scores
//! their estimates into the tables of an [`Evaluation`].
//!
//! ```no_run
//! use handscope_trainer::evaluate::{EvalConfig, EvalDataset, assemble, plan};
//! # let recordings = Vec::new();
//! let config = EvalConfig::quick(7);
//! let dataset = EvalDataset::new(&recordings, &config.sync);
//! let plan = plan(&dataset, &config);
//! let outputs: Vec<_> = plan.jobs.iter().map(|job| job.run(&dataset, &config)).collect();
//! let evaluation = assemble(&dataset, &config, &plan, &outputs);
//! # let _ = evaluation;
//! ```

pub mod dataset;
mod plan;
mod results;

pub use dataset::{EvalDataset, EvalRecording, LeftOut, Patient, Role};
pub use plan::{EvalConfig, Job, JobOutput, Plan, Protocol, RecordingEstimates, Skip, plan};
pub use results::{Evaluation, Row, Spread, TARGETS, Table, TraceEstimate, Traces, assemble};
