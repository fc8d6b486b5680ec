//! `handscope train`: a model trained on every recording under a directory, written as ONNX.

use handscope_locale::{Locale, Localize as _};
use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context as _, Result};
use handscope_domain::features::FeatureSet;
use handscope_domain::sync::SyncConfig;
use handscope_trainer::{FitConfig, ModelKind, TrainConfig, train};

use crate::load;

/// The models that export to ONNX.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum Arch {
    /// The paper's LSTM: 2 layers of 32 units.
    Lstm,
    /// Two hidden layers of 100 ReLU units.
    Mlp,
    /// Ordinary least squares.
    Linear,
    /// The training mean.
    Dummy,
}

/// Arguments of `handscope train`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The directory to read every recording under, recursively (.hsrec, .xdf, .csv, or a
    /// directory of per-stream CSV files).
    #[arg(long)]
    data: PathBuf,
    /// The model.
    #[arg(long, value_enum)]
    arch: Arch,
    /// The feature set: `f` (exoskeleton and EMG), `f_exo` or `f_emg`.
    #[arg(long, default_value = "f", value_parser = parse_feature_set)]
    features: FeatureSet,
    /// Where to write the ONNX model file.
    #[arg(long)]
    out: PathBuf,
    /// Pseudonyms of the patients to train on, comma-separated (default: every patient).
    #[arg(long, value_delimiter = ',')]
    patients: Vec<String>,
    /// Seed of every random draw: the same seed trains the same model.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Frames per second.
    #[arg(long, default_value_t = SyncConfig::default().rate_hz)]
    rate: f64,
    /// Most epochs of the MLP or LSTM (default: the paper's settings).
    #[arg(long)]
    max_epochs: Option<usize>,
    /// Hidden units per LSTM layer (default: the paper's 32).
    #[arg(long)]
    lstm_hidden: Option<usize>,
    /// Frames per window of the LSTM's truncated back-propagation (default: 100).
    #[arg(long)]
    lstm_window: Option<usize>,
    /// Adam's learning rate for the MLP or LSTM (default: 0.001).
    #[arg(long)]
    learning_rate: Option<f64>,
}

/// Trains the model and writes it with its metadata.
pub fn run(args: &Args) -> Result<()> {
    let recordings = load::recordings_under(&args.data)?;
    let config = TrainConfig {
        fit: fit_config(args),
        features: args.features,
        sync: SyncConfig {
            rate_hz: args.rate,
            ..SyncConfig::default()
        },
        seed: args.seed,
        patients: args.patients.clone(),
    };
    let started = Instant::now();
    // The errors name the recording at fault themselves, with its path last.
    let training = train(&recordings, &config)?;
    let trained_secs = started.elapsed().as_secs_f64();
    let bytes = training.to_onnx().context("exporting the model")?;
    std::fs::write(&args.out, &bytes).with_context(|| format!("writing {}", args.out.display()))?;
    println!("trained {}", training.summary().localize(Locale::En));
    if training.n_without_ground_truth > 0 {
        println!(
            "left out {} recordings without ground truth",
            training.n_without_ground_truth
        );
    }
    println!(
        "{} in {trained_secs:.1} s; wrote {} bytes to {}",
        training.report.summary().localize(Locale::En),
        bytes.len(),
        args.out.display()
    );
    Ok(())
}

fn fit_config(args: &Args) -> FitConfig {
    let kind = match args.arch {
        Arch::Lstm => ModelKind::Lstm,
        Arch::Mlp => ModelKind::Mlp,
        Arch::Linear => ModelKind::Linear,
        Arch::Dummy => ModelKind::Dummy,
    };
    let mut config = FitConfig::new(kind);
    if let Some(max_epochs) = args.max_epochs {
        config.mlp.max_epochs = max_epochs;
        config.lstm.max_epochs = max_epochs;
    }
    if let Some(hidden) = args.lstm_hidden {
        config.lstm.hidden = hidden;
    }
    if let Some(window) = args.lstm_window {
        config.lstm.window = window;
    }
    if let Some(learning_rate) = args.learning_rate {
        config.mlp.adam.learning_rate = learning_rate;
        config.lstm.adam.learning_rate = learning_rate;
    }
    config
}

fn parse_feature_set(name: &str) -> Result<FeatureSet, String> {
    FeatureSet::from_name(name).ok_or_else(|| format!("{name:?} is not one of f, f_exo, f_emg"))
}
