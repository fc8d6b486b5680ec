//! `handscope simulate`: the paper's dataset (or a smaller one) from the session simulator.

use std::fs::File;
use std::io::BufWriter;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context as _, Result};
use handscope_domain::format::native::write_recording;
use handscope_domain::sim::{Effects, SimConfig, simulate_dataset};

/// Arguments of `handscope simulate`; the defaults are the paper's dataset (docs/simulator.md).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The directory to write `userN/*.hsrec` into.
    #[arg(long)]
    out: PathBuf,
    /// Seed of every random draw: the same seed writes the same files.
    #[arg(long, default_value_t = SimConfig::default().seed)]
    seed: u64,
    /// Number of users.
    #[arg(long, default_value_t = SimConfig::default().n_users)]
    users: usize,
    /// Day-one sequences per modality (helping, passive, opposing).
    #[arg(long, default_value_t = SimConfig::default().n_sequences_per_modality)]
    sequences: usize,
    /// Length of each sequence, in seconds.
    #[arg(long, default_value_t = SimConfig::default().sequence_secs)]
    secs: f64,
    /// Second-day sequences per modality.
    #[arg(long, default_value_t = SimConfig::default().second_day_sequences_per_modality)]
    second_day: usize,
    /// Length of the online run, in seconds (0 for none).
    #[arg(long, default_value_t = SimConfig::default().online_secs)]
    online_secs: f64,
    /// Effects to switch off, comma-separated (docs/simulator.md, Effects): spasticity, tremor,
    /// weakness, effort_habits, range_of_motion, inconsistency, timing, fat_layer, fatigue, sweat,
    /// band_sliding, motion_artefacts, contact_spikes, lift_off, mains_hum, backlash, glove_play,
    /// fitting_drift, occlusion, tracker_jitter, tracker_latency; `all` switches every one off.
    #[arg(long, value_delimiter = ',')]
    without: Vec<String>,
}

/// Simulates the dataset and writes one `.hsrec` file per sequence.
pub fn run(args: &Args) -> Result<()> {
    let mut effects = Effects::all();
    for name in &args.without {
        effects = if name == "all" {
            Effects::none()
        } else {
            effects.without(name)?
        };
    }
    let config = SimConfig {
        n_users: args.users,
        n_sequences_per_modality: args.sequences,
        sequence_secs: args.secs,
        second_day_sequences_per_modality: args.second_day,
        online_secs: args.online_secs,
        seed: args.seed,
        effects,
        ..SimConfig::default()
    };
    let started = Instant::now();
    let sessions = simulate_dataset(&config);
    let simulated_secs = started.elapsed().as_secs_f64();
    for session in &sessions {
        let path = args.out.join(format!("{}.hsrec", session.file_stem()));
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        let file = File::create(&path).with_context(|| format!("creating {}", path.display()))?;
        write_recording(&session.recording, BufWriter::new(file))
            .with_context(|| format!("writing {}", path.display()))?;
    }
    println!(
        "simulated {} recordings of {} users in {simulated_secs:.1} s, written to {}",
        sessions.len(),
        config.n_users,
        args.out.display()
    );
    Ok(())
}
