//! The evaluation's report: one directory with `index.html`, the same tables as `report.md`,
//! the numbers as CSV (`scores.csv`, `per_patient.csv`) and the figures as SVG under `figures/`,
//! drawn by the same chart code as the app's.

mod csv;
mod figures;
mod html;
mod markdown;
mod paper;
mod tables;

use std::path::Path;
use std::time::Duration;

use anyhow::{Context as _, Result};
use handscope_trainer::NamedRecording;
use handscope_trainer::evaluate::Evaluation;

pub use paper::headline_lines;

/// What the report ran on, stated at its top.
#[derive(Clone, Debug)]
pub struct Provenance {
    /// The data directory as given.
    pub data_dir: String,
    /// Recordings found there.
    pub n_recordings: usize,
    /// Whether every recording came from the simulator (its notes say so).
    pub simulated: bool,
    /// Whether the short `--quick` fits were used.
    pub quick: bool,
    /// The seed.
    pub seed: u64,
}

impl Provenance {
    /// The provenance of an evaluation of `recordings` read from `data_dir`.
    pub fn new(
        data_dir: &Path,
        recordings: &[NamedRecording],
        quick: bool,
        seed: u64,
    ) -> Provenance {
        Provenance {
            data_dir: data_dir.display().to_string(),
            n_recordings: recordings.len(),
            simulated: !recordings.is_empty()
                && recordings
                    .iter()
                    .all(|r| r.recording.metadata.notes.starts_with("simulated by")),
            quick,
            seed,
        }
    }

    /// One sentence on the data, e.g. `65 simulated recordings from data/sim`.
    pub fn sentence(&self) -> String {
        let kind = if self.simulated {
            "simulated recordings (handscope simulate), not patient data"
        } else {
            "recordings"
        };
        let fits = if self.quick {
            "quick fits (--quick: fewer epochs, smaller SVR subsample), not the paper's settings"
        } else {
            "the paper's model settings"
        };
        format!(
            "{} {kind} from {}; {fits}; seed {}",
            self.n_recordings, self.data_dir, self.seed
        )
    }
}

/// How long one stage of the evaluation took.
#[derive(Clone, Debug)]
pub struct StageTime {
    /// The stage.
    pub name: String,
    /// Models fitted in it.
    pub n_fits: usize,
    /// Wall-clock time.
    pub time: Duration,
}

/// Writes the report into `dir`, creating it.
///
/// Errors, naming the file, when one cannot be written.
pub fn write(
    dir: &Path,
    evaluation: &Evaluation,
    provenance: &Provenance,
    stages: &[StageTime],
) -> Result<()> {
    let figures_dir = dir.join("figures");
    std::fs::create_dir_all(&figures_dir)
        .with_context(|| format!("creating {}", figures_dir.display()))?;
    let figures = figures::draw(evaluation)?;
    for figure in &figures {
        let path = figures_dir.join(&figure.file_name);
        std::fs::write(&path, &figure.svg)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    let tables = tables::all(evaluation);
    let files = [
        (
            "index.html",
            html::page(evaluation, provenance, stages, &tables, &figures),
        ),
        (
            "report.md",
            markdown::page(evaluation, provenance, stages, &tables, &figures),
        ),
        ("scores.csv", csv::scores(evaluation)),
        ("per_patient.csv", csv::per_patient(evaluation)),
    ];
    for (name, text) in files {
        let path = dir.join(name);
        std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(())
}
