//! `handscope`: argument parsing and glue; the work happens in the library crates.

mod commands;
mod load;
mod report;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Hand-state estimation for exoskeleton therapy, from the command line.
#[derive(Debug, Parser)]
#[command(name = "handscope", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Simulate sessions: by default the paper's 5 users × (9 + 3) sequences and an online run.
    Simulate(commands::simulate::Args),
    /// Describe a recording: streams, rates, gaps, segments and the clock offset.
    Info(commands::info::Args),
    /// Draw every stream of a recording on one time axis, as SVG.
    Plot(commands::plot::Args),
    /// Write a recording's synchronised frames as a CSV table for spreadsheets.
    Frames(commands::frames::Args),
    /// Train a model on every recording under a directory and write it as ONNX.
    Train(commands::train::Args),
    /// Run a model file over a recording: estimates per frame as CSV, and R² and RMSE.
    Predict(commands::predict::Args),
    /// Run the paper's evaluation on every recording under a directory and write a report.
    Evaluate(commands::evaluate::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(args) => commands::simulate::run(&args),
        Command::Info(args) => commands::info::run(&args),
        Command::Plot(args) => commands::plot::run(&args),
        Command::Frames(args) => commands::frames::run(&args),
        Command::Train(args) => commands::train::run(&args),
        Command::Predict(args) => commands::predict::run(&args),
        Command::Evaluate(args) => commands::evaluate::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::FAILURE
        }
    }
}
