//! The Review page on a one-hour simulated recording in headless Chromium: load, inference in the
//! worker, first draw, and the frame rate while panning (issue #6's targets: inference < 1 s,
//! first draw < 300 ms, panning ≥ 30 fps).
//!
//! Needs the built app in `dist/` (`scripts/bench.sh` builds it). Times come from the page's own
//! performance marks (`handscope:load-start`, `:loaded`, `:estimated`, `:first-draw`).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::{Context as _, Result, bail};
use handscope_e2e::browser::Browser;
use handscope_e2e::server::StaticServer;

fn main() -> Result<()> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let dist = std::env::var_os("HANDSCOPE_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("dist"));
    let dir = std::env::temp_dir().join(format!("handscope-bench-{}", std::process::id()));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let status = Command::new(cargo)
        .args([
            "run",
            "--quiet",
            "--release",
            "-p",
            "handscope-cli",
            "--",
            "simulate",
        ])
        .args([
            "--users",
            "1",
            "--sequences",
            "0",
            "--second-day",
            "0",
            "--online-secs",
            "3600",
        ])
        .arg("--out")
        .arg(&dir)
        .current_dir(&root)
        .status()
        .context("running handscope simulate")?;
    if !status.success() {
        bail!("handscope simulate failed");
    }
    let recording = dir.join("user1/online.hsrec");
    let size_mb = std::fs::metadata(&recording)?.len() as f64 / 1e6;

    let server = StaticServer::start(&dist)?;
    let mut browser = Browser::launch("bench-review")?;
    browser.navigate(&format!("{}/#/review", server.origin))?;
    browser.wait_for("document.querySelector('#demo-model')")?;
    browser.eval("document.querySelector('#demo-model').click()")?;
    browser
        .wait_for("document.querySelector('#model-status').textContent.includes('model.onnx')")?;
    browser.set_files("#file-input", &[&recording])?;
    let deadline = Instant::now() + Duration::from_secs(120);
    while browser
        .eval("performance.getEntriesByName('handscope:first-draw').length")?
        .as_u64()
        != Some(1)
    {
        if Instant::now() > deadline {
            bail!("the recording was not estimated and drawn within 120 s");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let mark = |browser: &mut Browser, name: &str| -> Result<f64> {
        browser
            .eval(&format!(
                "performance.getEntriesByName('handscope:{name}').at(-1).startTime"
            ))?
            .as_f64()
            .with_context(|| format!("no mark {name}"))
    };
    let start = mark(&mut browser, "load-start")?;
    let loaded = mark(&mut browser, "loaded")?;
    let estimated = mark(&mut browser, "estimated")?;
    let drawn = mark(&mut browser, "first-draw")?;
    // Zoom to a ten-minute window, then pan by a tenth of it per animation frame.
    let pan = browser.eval(
        "(async () => {
            const canvas = document.querySelector('canvas.review-chart');
            const key = (k) => canvas.dispatchEvent(new KeyboardEvent('keydown', { key: k, bubbles: true }));
            for (let i = 0; i < 8; i++) key('+');
            const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
            await frame();
            const n = 120;
            let drawing = 0;
            const t0 = performance.now();
            for (let i = 0; i < n; i++) {
                const before = performance.now();
                key(i < n / 2 ? 'ArrowRight' : 'ArrowLeft');
                drawing += performance.now() - before;
                await frame();
            }
            const secs = (performance.now() - t0) / 1000;
            return { fps: n / secs, draw_ms: drawing / n };
        })()",
    )?;
    println!(
        "one-hour simulated recording ({size_mb:.1} MB .hsrec), demo LSTM, headless Chromium:"
    );
    println!("| step | figure | target |");
    println!("|---|---|---|");
    println!(
        "| load (read and parse on the page) | {:.0} ms | |",
        loaded - start
    );
    println!(
        "| inference (worker: parse, 180,000 frames, scores, transfer) | {:.0} ms | < 1000 ms |",
        estimated - loaded
    );
    println!("| first draw | {:.0} ms | < 300 ms |", drawn - estimated);
    println!(
        "| panning a 10-minute window | {:.1} fps ({:.1} ms per redraw) | ≥ 30 fps |",
        pan["fps"].as_f64().unwrap_or(f64::NAN),
        pan["draw_ms"].as_f64().unwrap_or(f64::NAN)
    );
    let errors = browser.console_errors()?;
    if !errors.is_empty() {
        println!("console errors: {errors:?}");
    }
    std::fs::remove_dir_all(&dir).ok();
    Ok(())
}
