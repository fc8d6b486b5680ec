//! A whole calibration on the Calibrate page in headless Chromium (issue #15's targets: 3 fold
//! fits and the final fit of the LSTM on f over 9 one-minute sequences in 60 s or less, and the
//! page's main thread never blocked for more than 50 ms meanwhile), beside the same work in the
//! CLI (`handscope evaluate --models lstm --features f` for the folds, `handscope train` for the
//! final model), on one thread and on every core.
//!
//! Needs the built app in `dist/` (`scripts/bench.sh` builds it). The page's time runs from the
//! click to the status saying done; the longest task is the longest `longtask` entry a
//! PerformanceObserver saw on the page's main thread.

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
    let dir =
        std::env::temp_dir().join(format!("handscope-bench-calibrate-{}", std::process::id()));
    let cli = release_cli(&root)?;
    let path = |path: &Path| {
        path.to_str()
            .map(str::to_owned)
            .context("a temporary path that is not UTF-8")
    };
    let (dir_arg, user_arg) = (path(&dir)?, path(&dir.join("user1"))?);
    let (report_arg, model_arg) = (path(&dir.join("report"))?, path(&dir.join("model.onnx"))?);
    run(
        &cli,
        &[
            "simulate",
            "--users",
            "1",
            "--sequences",
            "3",
            "--secs",
            "60",
            "--second-day",
            "0",
            "--online-secs",
            "0",
            "--out",
            &dir_arg,
        ],
    )?;
    let user = dir.join("user1");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&user)?
        .map(|entry| Ok(entry?.path()))
        .collect::<Result<_>>()?;
    files.retain(|path| path.extension().is_some_and(|ext| ext == "hsrec"));
    files.sort();
    if files.len() != 9 {
        bail!("expected 9 calibration sequences, found {files:?}");
    }

    // The CLI: the same folds, then the same final fit, on one thread and on every core.
    let mut cli_secs = Vec::new();
    for jobs in ["1", "0"] {
        let started = Instant::now();
        run(
            &cli,
            &[
                "evaluate",
                "--models",
                "lstm",
                "--features",
                "f",
                "--jobs",
                jobs,
                "--data",
                &user_arg,
                "--out",
                &report_arg,
            ],
        )?;
        run(
            &cli,
            &[
                "train",
                "--arch",
                "lstm",
                "--features",
                "f",
                "--data",
                &user_arg,
                "--out",
                &model_arg,
            ],
        )?;
        cli_secs.push(started.elapsed().as_secs_f64());
    }

    let server = StaticServer::start(&dist)?;
    let mut browser = Browser::launch("bench-calibrate")?;
    browser.navigate(&format!("{}/#/review", server.origin))?;
    browser.wait_for("document.querySelector('#file-input')")?;
    let paths: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    browser.set_files("#file-input", &paths)?;
    browser.wait_for("document.querySelectorAll('li.recording').length === 9")?;
    browser.eval("document.querySelector('.app-nav a[data-page=calibrate]').click()")?;
    browser.wait_for("document.querySelector('#calibrate-start')")?;
    browser.eval(
        "(() => { window.__tasks = []; \
           new PerformanceObserver((list) => window.__tasks.push(...list.getEntries().map((e) => [e.startTime - window.__started, e.duration]))) \
             .observe({ type: 'longtask' }); \
           const status = document.querySelector('#calibrate-status'); \
           new MutationObserver(() => { \
             if (status.dataset.state !== 'running' && window.__ended === undefined) window.__ended = performance.now(); \
           }).observe(status, { attributes: true }); \
           window.__started = performance.now(); \
           document.querySelector('#calibrate-start').click(); })()",
    )?;
    let deadline = Instant::now() + Duration::from_secs(600);
    while browser.eval("window.__ended === undefined")?.as_bool() == Some(true) {
        if Instant::now() > deadline {
            bail!("the calibration did not end within 600 s");
        }
        std::thread::sleep(Duration::from_millis(250));
    }
    let state = browser.eval("document.querySelector('#calibrate-status').dataset.state")?;
    if state != "done" {
        let text = browser.eval("document.querySelector('#calibrate-status').textContent")?;
        bail!("the calibration ended {state}: {text}");
    }
    let page_secs = browser
        .eval("(window.__ended - window.__started) / 1000")?
        .as_f64()
        .context("no time")?;
    let longest = browser
        .eval("Math.max(0, ...window.__tasks.map((t) => t[1]))")?
        .as_f64()
        .unwrap_or(0.0);
    let n_tasks = browser.eval("window.__tasks.length")?;
    let when = browser.eval(
        "window.__tasks.map(([at, ms]) => `${(at / 1000).toFixed(1)} s: ${ms.toFixed(0)} ms`).join(', ')",
    )?;
    let scores = browser.eval(
        "[...document.querySelectorAll('#calibrate-scores tbody tr')].map((tr) => tr.textContent).join('; ')",
    )?;

    println!(
        "Calibration of one patient, LSTM on f, 9 sequences of 60 s, 3 folds and the final fit:"
    );
    println!(
        "  Calibrate page (headless Chromium, its worker)   {page_secs:6.1} s   (target ≤ 60 s)"
    );
    println!(
        "  longest main-thread task meanwhile               {longest:6.0} ms  ({n_tasks} tasks over 50 ms, at {when}; target ≤ 50 ms)"
    );
    println!(
        "  CLI, evaluate + train, 1 thread / every core     {:6.1} s / {:.1} s",
        cli_secs[0], cli_secs[1]
    );
    println!("  the page's validation: {scores}");
    std::fs::remove_dir_all(&dir).ok();
    Ok(())
}

/// Builds the release CLI and returns its path.
fn release_cli(root: &Path) -> Result<PathBuf> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let status = Command::new(cargo)
        .args([
            "build",
            "--quiet",
            "--locked",
            "--release",
            "-p",
            "handscope-cli",
        ])
        .current_dir(root)
        .status()
        .context("building the CLI")?;
    if !status.success() {
        bail!("building the CLI failed");
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    Ok(target.join("release/handscope"))
}

/// Runs the CLI with `args`, quietly, failing with its stderr.
fn run(cli: &Path, args: &[&str]) -> Result<()> {
    let output = Command::new(cli)
        .args(args)
        .output()
        .with_context(|| format!("running handscope {args:?}"))?;
    if !output.status.success() {
        bail!(
            "handscope {args:?} failed: {}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
    Ok(())
}
