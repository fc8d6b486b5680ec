//! `handscope evaluate`: the paper's protocols on every recording under a directory, with a
//! progress bar, the time of each stage, and a report in HTML, Markdown and CSV.
//!
//! The protocols live in `handscope_trainer::evaluate` as independent jobs; this command only
//! runs them on a thread pool (rayon), shows progress (indicatif) and writes the report.

use handscope_locale::{Locale, Localize as _};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{Result, bail};
use handscope_domain::features::FeatureSet;
use handscope_trainer::ModelKind;
use handscope_trainer::evaluate::{
    EvalConfig, EvalDataset, Evaluation, JobOutput, Plan, Protocol, assemble, plan,
};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::load;
use crate::report::{self, Provenance, StageTime};

/// Arguments of `handscope evaluate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The directory to read every recording under, recursively (as `train`).
    #[arg(long)]
    data: PathBuf,
    /// The directory to write the report to (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Short fits (LSTM 4 epochs, MLP 15, SVR on 600 frames) for a first look.
    #[arg(long)]
    quick: bool,
    /// Seed every fit's seed derives from: the same seed gives the same report.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Threads to fit on (default: every core).
    #[arg(long)]
    jobs: Option<usize>,
    /// Only these models, comma-separated: dummy, linear, mlp, svr, lstm (default: all).
    #[arg(long, value_delimiter = ',', value_parser = parse_kind)]
    models: Vec<ModelKind>,
    /// Only these feature sets, comma-separated: f, f_exo, f_emg (default: all).
    #[arg(long, value_delimiter = ',', value_parser = parse_feature_set)]
    features: Vec<FeatureSet>,
}

fn parse_kind(name: &str) -> Result<ModelKind, String> {
    ModelKind::from_name(name)
        .ok_or_else(|| format!("{name:?} is not one of dummy, linear, mlp, svr, lstm"))
}

fn parse_feature_set(name: &str) -> Result<FeatureSet, String> {
    FeatureSet::from_name(name).ok_or_else(|| format!("{name:?} is not one of f, f_exo, f_emg"))
}

/// Runs the evaluation and writes the report.
pub fn run(args: &Args) -> Result<()> {
    let started = Instant::now();
    let config = if args.quick {
        EvalConfig::quick(args.seed)
    } else {
        EvalConfig::paper(args.seed)
    }
    .restricted(&args.models, &args.features);
    let recordings = load::recordings_under(&args.data)?;
    let provenance = Provenance::new(&args.data, &recordings, args.quick, args.seed);
    let dataset = EvalDataset::new(&recordings, &config.sync);
    drop(recordings);
    for left_out in &dataset.left_out {
        eprintln!(
            "left out {}: {}",
            left_out.name,
            left_out.reason.localize(Locale::En)
        );
    }
    if dataset.patients.is_empty() {
        bail!(
            "none of the recordings under {} has ground truth to evaluate against",
            args.data.display()
        );
    }
    let mut stages = vec![StageTime {
        name: "loading and synchronising".to_owned(),
        n_fits: 0,
        time: started.elapsed(),
    }];
    println!(
        "{} recordings of {} patients in {:.1} s, sorted by patient, day and role:",
        dataset.recordings.len(),
        dataset.patients.len(),
        started.elapsed().as_secs_f64()
    );
    for line in dataset.sorting() {
        println!("  {line}");
    }
    let plan = plan(&dataset, &config);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()?;
    let outputs = pool.install(|| run_stages(&dataset, &config, &plan, &mut stages));
    let evaluation = assemble(&dataset, &config, &plan, &outputs);
    let writing = Instant::now();
    report::write(&args.out, &evaluation, &provenance, &stages)?;
    stages.push(StageTime {
        name: "writing the report".to_owned(),
        n_fits: 0,
        time: writing.elapsed(),
    });
    print_summary(&evaluation);
    for stage in &stages {
        println!("{:<28} {:>7.1} s", stage.name, stage.time.as_secs_f64());
    }
    println!(
        "evaluated in {:.1} s; report in {}",
        started.elapsed().as_secs_f64(),
        args.out.join("index.html").display()
    );
    Ok(())
}

/// Runs the plan's jobs stage by stage (one per protocol), longest first within a stage so the
/// cores stay busy to the end, and returns the outputs in the plan's order.
fn run_stages(
    dataset: &EvalDataset,
    config: &EvalConfig,
    plan: &Plan,
    stages: &mut Vec<StageTime>,
) -> Vec<JobOutput> {
    let mut outputs: Vec<Option<JobOutput>> = vec![None; plan.jobs.len()];
    for protocol in Protocol::ALL {
        let mut indices: Vec<usize> = (0..plan.jobs.len())
            .filter(|&idx| plan.jobs[idx].protocol == protocol)
            .collect();
        if indices.is_empty() {
            continue;
        }
        indices.sort_by_key(|&idx| std::cmp::Reverse(plan.jobs[idx].n_train_frames(dataset)));
        let bar = progress_bar(protocol.name(), indices.len());
        let started = Instant::now();
        let results: Vec<(usize, JobOutput, Duration)> = indices
            .par_iter()
            .map(|&idx| {
                let job = &plan.jobs[idx];
                let fit_started = Instant::now();
                let output = job.run(dataset, config);
                let fit_time = fit_started.elapsed();
                if let Err(reason) = &output.result {
                    bar.println(format!(
                        "skipped {}: {}",
                        job.label(dataset),
                        reason.localize(Locale::En)
                    ));
                }
                bar.set_message(job.label(dataset));
                bar.inc(1);
                (idx, output, fit_time)
            })
            .collect();
        bar.finish_and_clear();
        let time = started.elapsed();
        println!(
            "{}: {} fits in {:.1} s",
            protocol.name(),
            indices.len(),
            time.as_secs_f64()
        );
        let mut per_kind: BTreeMap<&str, (usize, Duration)> = BTreeMap::new();
        for (idx, _, fit_time) in &results {
            let entry = per_kind.entry(plan.jobs[*idx].kind.name()).or_default();
            entry.0 += 1;
            entry.1 += *fit_time;
        }
        let per_kind: Vec<String> = per_kind
            .iter()
            .map(|(kind, (n, time))| {
                format!("{kind} {n} × {:.2} s", time.as_secs_f64() / *n as f64)
            })
            .collect();
        println!("  mean fit time: {}", per_kind.join(", "));
        stages.push(StageTime {
            name: protocol.name().to_owned(),
            n_fits: indices.len(),
            time,
        });
        for (idx, output, _) in results {
            outputs[idx] = Some(output);
        }
    }
    outputs
        .into_iter()
        .map(|output| {
            output.unwrap_or_else(|| JobOutput {
                result: Err(handscope_locale::Message::plain("not run")),
                fit_summary: None,
            })
        })
        .collect()
}

/// A bar on stderr; hidden when stderr is not a terminal (pipes, CI logs).
fn progress_bar(stage: &str, n_jobs: usize) -> ProgressBar {
    let bar = ProgressBar::new(n_jobs as u64);
    let style = ProgressStyle::with_template(
        "{prefix:>16} [{bar:30}] {pos}/{len} fits, {elapsed} (eta {eta}) {wide_msg}",
    )
    .map(|style| style.progress_chars("=> "))
    .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_prefix(stage.to_owned());
    bar.enable_steady_tick(Duration::from_millis(200));
    bar
}

/// The headline rows on the terminal: the LSTM on f beside the paper's numbers.
fn print_summary(evaluation: &Evaluation) {
    for line in report::headline_lines(evaluation) {
        println!("{line}");
    }
}
