//! The Live page on the demo, in headless Chromium (issue #14's targets): the redraw of every
//! series in a 60 s window (at least 60 frames a second: a redraw within the 16.7 ms of a frame)
//! and the delay from a sample's arrival to its estimate drawn (20 ms at the median, 50 ms at the
//! 99th percentile), beside the same browser's animation-frame rate on a page that draws nothing,
//! and the same figures in the 10 s window, which draws a sixth of the points; with each, how long
//! the page's rendering keeps the main thread busy after the charts are drawn.
//!
//! And the first estimate after a reload, against the first load's (issue #18: 1 s or less
//! from the cache).
//!
//! Needs the built app (`HANDSCOPE_DIST`, or `dist/`). The landing page plays the demo
//! recording through the demo model; the window fills for 60 s before anything is measured.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::{Context as _, Result};
use handscope_e2e::browser::Browser;
use handscope_e2e::server::StaticServer;

/// Times every animation-frame callback the page runs (the live charts draw in theirs), and how
/// long after each the page's main thread is still busy before a task can run: the rendering
/// (style, layout, paint, the canvases' rasterisation) that follows the callbacks.
const TIME_FRAMES: &str = "() => { \
  const request = window.requestAnimationFrame.bind(window); \
  window.__frameMs = []; window.__renderMs = []; \
  window.requestAnimationFrame = (callback) => request((time) => { \
    const start = performance.now(); callback(time); const end = performance.now(); \
    window.__frameMs.push(end - start); \
    const channel = new MessageChannel(); \
    channel.port1.onmessage = () => window.__renderMs.push(performance.now() - end); \
    channel.port2.postMessage(0); }); }";

/// JavaScript: animation frames per second over `secs`, counted by a loop of its own.
fn frame_rate(secs: f64) -> String {
    format!(
        "new Promise((resolve) => {{ let n = 0; const t0 = performance.now(); \
           const tick = () => {{ n++; const t = performance.now() - t0; \
             if (t < {ms}) requestAnimationFrame(tick); else resolve(n / (t / 1000)); }}; \
           requestAnimationFrame(tick); }})",
        ms = secs * 1000.0
    )
}

/// Keeps in `window.__firstEstimate` the page's clock (ms since navigation) when the Live page
/// first shows an estimate (`#live-estimates`'s frame count above 0).
const FIRST_ESTIMATE: &str = "() => { \
  const seen = () => { const el = document.querySelector('#live-estimates'); \
    if (window.__firstEstimate === undefined && el && Number(el.dataset.frames) > 0) \
      window.__firstEstimate = performance.now(); }; \
  new MutationObserver(seen).observe(document, { subtree: true, childList: true, attributes: true }); }";

/// Milliseconds from navigation to the Live page's first estimate on the demo, at the first
/// load in a fresh profile and at the next two reloads (the service worker's cache, and V8's
/// code cache for the worker's module, in use).
fn first_estimates(origin: &str) -> Result<Vec<f64>> {
    let mut browser = Browser::launch("bench-live-reload")?;
    browser.add_preload_script(FIRST_ESTIMATE)?;
    browser.navigate(&format!("{origin}/"))?;
    let mut times = Vec::new();
    for load in 0..3 {
        if load > 0 {
            browser.reload()?;
        }
        browser.wait_for("window.__firstEstimate !== undefined")?;
        times.push(
            browser
                .eval("window.__firstEstimate")?
                .as_f64()
                .context("no time")?,
        );
        if load == 0 {
            browser.wait_for("navigator.serviceWorker.controller !== null")?;
            // Time for V8 to optimise and cache the worker's module, as a therapist's first
            // minutes would give it.
            std::thread::sleep(Duration::from_secs(10));
        }
    }
    Ok(times)
}

/// Sets the Live page's window to `window` s, waits `fill` s for it (and the delays measured over
/// it) to fill, then measures and prints the redraw and the delay.
fn live_figures(browser: &mut Browser, window: u32, fill: u64, idle_fps: f64) -> Result<()> {
    browser.eval(&format!(
        "(select => (select.value = '{window}', select.dispatchEvent(new Event('change'))))\
         (document.querySelector('#live-window'))"
    ))?;
    std::thread::sleep(Duration::from_secs(fill));
    browser.eval("(window.__frameMs.length = 0, window.__renderMs.length = 0)")?;
    let live_fps = browser
        .eval(&frame_rate(10.0))?
        .as_f64()
        .context("live rate")?;
    let sorted = |name: &str, browser: &mut Browser| -> Result<Vec<f64>> {
        let mut ms: Vec<f64> = serde_json::from_value(browser.eval(name)?)?;
        ms.sort_by(f64::total_cmp);
        Ok(ms)
    };
    let draw_ms = sorted("window.__frameMs", browser)?;
    let render_ms = sorted("window.__renderMs", browser)?;
    let delay = |name: &str, browser: &mut Browser| -> Result<f64> {
        Ok(browser
            .eval(&format!(
                "Number(document.querySelector('#live-estimates').dataset.{name})"
            ))?
            .as_f64()
            .context("no delay yet")?
            * 1e3)
    };
    let (median, p99) = (delay("delayMedian", browser)?, delay("delayP99", browser)?);
    let frames =
        browser.eval("Number(document.querySelector('#live-estimates').dataset.frames)")?;
    println!("  {window} s window:");
    println!(
        "    frames per second      {live_fps:6.1}   (target ≥ 60; the same browser drawing nothing: {idle_fps:.1})"
    );
    println!(
        "    animation-frame work   median {:.2} ms, 99 % {:.2} ms, max {:.2} ms over {} frames   (a 60 fps frame: 16.7 ms)",
        percentile(&draw_ms, 0.5),
        percentile(&draw_ms, 0.99),
        draw_ms.last().copied().unwrap_or(f64::NAN),
        draw_ms.len()
    );
    println!(
        "    rendering after it     median {:.2} ms, 99 % {:.2} ms   (the main thread busy until a task can run)",
        percentile(&render_ms, 0.5),
        percentile(&render_ms, 0.99),
    );
    println!(
        "    sample to drawn estimate median {median:.1} ms, 99 % {p99:.1} ms   (target 20 / 50 ms; from the arrival of each frame's new sample to the animation frame that draws its estimate)"
    );
    println!("    frames estimated       {frames}");
    Ok(())
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn main() -> Result<()> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let dist = std::env::var_os("HANDSCOPE_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("dist"));
    let server = StaticServer::start(&dist)?;

    // The peer: the browser's own frame rate on the Calibrate page, which draws nothing.
    let mut idle = Browser::launch("bench-live-idle")?;
    idle.navigate(&format!("{}/#/calibrate", server.origin))?;
    let idle_fps = idle.eval(&frame_rate(5.0))?.as_f64().context("idle rate")?;
    drop(idle);

    let mut browser = Browser::launch("bench-live")?;
    browser.add_preload_script(TIME_FRAMES)?;
    browser.navigate(&format!("{}/", server.origin))?;
    browser.wait_for("document.querySelector('#live-model')?.dataset.state === 'running'")?;
    println!("Live page, demo recording through the demo model (headless Chromium):");
    // The 60 s window is the target's; the 10 s window draws a sixth of the points.
    for (window, fill) in [(60, 62), (10, 12)] {
        live_figures(&mut browser, window, fill, idle_fps)?;
    }
    drop(browser);
    let loads = first_estimates(&server.origin)?;
    println!(
        "  first estimate after navigation: first load {:.0} ms, reload {:.0} ms, again {:.0} ms   (target for a cached load ≤ 1,000 ms)",
        loads[0], loads[1], loads[2]
    );
    Ok(())
}
