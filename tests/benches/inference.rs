//! tract in headless Chromium beside onnxruntime-web in the same page, on the paper's LSTM.
//!
//! Needs the page built by `scripts/bench.sh` (`make bench` runs both), whose directory is
//! `$HANDSCOPE_BENCH_DIST`. Prints a Markdown table.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{Context as _, Result, bail};
use handscope_e2e::browser::Browser;
use handscope_e2e::server::StaticServer;
use serde_json::Value;

fn main() -> Result<()> {
    let dir = std::env::var_os("HANDSCOPE_BENCH_DIST")
        .map(PathBuf::from)
        .context("set HANDSCOPE_BENCH_DIST (make bench does)")?;
    let server = StaticServer::start_isolated(&dir)?;
    let mut browser = Browser::launch("bench")?;
    browser.navigate(&format!("{}/bench.html", server.origin))?;
    let deadline = Instant::now() + Duration::from_secs(180);
    let result = loop {
        let result = browser.eval("window.benchResult || null")?;
        if !result.is_null() {
            break result;
        }
        if Instant::now() > deadline {
            bail!("the benchmark page gave no result within 180 s");
        }
        std::thread::sleep(Duration::from_millis(200));
    };
    if let Some(error) = result.get("error") {
        bail!("the benchmark page failed: {error}");
    }
    let row = |name: &str, v: &Value| {
        println!(
            "| {name} | {:.0} | {:.1} | {:.1} |",
            v["load_ms"].as_f64().unwrap_or(f64::NAN),
            v["frame_us"].as_f64().unwrap_or(f64::NAN),
            v["batch_ms"].as_f64().unwrap_or(f64::NAN)
        );
    };
    println!(
        "headless Chromium, cross-origin isolated: {}",
        result["crossOriginIsolated"]
    );
    println!(
        "| runtime in the page | load (ms) | one frame, streaming (µs) | 9,000 frames, batch (ms) |"
    );
    println!("|---|---|---|---|");
    row(
        "tract 0.23.10 + our fused LSTM (wasm32, simd128)",
        &result["tract"],
    );
    row(
        "tract 0.23.10, its own LSTM (wasm32, simd128)",
        &result["tract_scan"],
    );
    row(
        &format!(
            "onnxruntime-web {} (wasm, SIMD, 1 thread)",
            result["ort"]["version"].as_str().unwrap_or("?")
        ),
        &result["ort"],
    );
    let errors = browser.console_errors()?;
    if !errors.is_empty() {
        println!("console errors: {errors:?}");
    }
    Ok(())
}
