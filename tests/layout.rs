//! Every page at the two window sizes a clinic's screens have (issue #19): 1400×900, where the
//! Review page shows its whole chart without scrolling, and 1024×768, where every page still
//! fits its width. Each state is kept as a screenshot in `tests/artifacts/` (`layout-*.png`), and
//! checked by axe-core against WCAG 2.2 AA.
#![expect(
    clippy::unwrap_used,
    reason = "the helpers fail the test by panicking, as the tests do"
)]

use handscope_e2e::axe;
use handscope_e2e::browser::Browser;

use crate::util::{
    LIVE_RUNNING, drawn_fraction, estimate_with_demo_model, open_app, open_page,
    pick_demo_recording,
};

/// The window sizes, widest first.
const SIZES: [(u32, u32); 2] = [(1400, 900), (1024, 768)];

/// JavaScript: the page is no wider than the window (nothing to scroll sideways to).
const FITS_WIDTH: &str =
    "document.documentElement.scrollWidth <= document.documentElement.clientWidth";

/// JavaScript: every visible chart's drawing buffer is the size CSS lays it out at (so it is
/// drawn for the width it has, not stretched).
const CHARTS_FITTED: &str = "[...document.querySelectorAll('canvas.chart')] \
    .filter((c) => c.clientWidth > 0) \
    .every((c) => c.width === c.clientWidth && c.height === c.clientHeight)";

/// JavaScript: `selector`'s box as `[left, top, right, bottom]` in the viewport.
fn rect(selector: &str) -> String {
    format!(
        "(() => {{ const r = document.querySelector({selector:?}).getBoundingClientRect(); \
           return [r.left, r.top, r.right, r.bottom]; }})()"
    )
}

/// Sets each size, waits for the charts to take it, checks what every page must, and keeps a
/// screenshot named `layout-<page>-<width>x<height>`; `check` adds the page's own checks.
/// Returns what axe-core found on the page, each line prefixed with the page and size.
fn at_each_size(
    browser: &mut Browser,
    page: &str,
    mut check: impl FnMut(&mut Browser, (u32, u32)),
) -> Vec<String> {
    let mut found = Vec::new();
    for (width, height) in SIZES {
        browser.set_viewport(width, height).unwrap();
        browser
            .wait_for(&format!("window.innerWidth === {width}"))
            .unwrap();
        if let Err(error) = browser.wait_for(CHARTS_FITTED) {
            let sizes = browser
                .eval("[...document.querySelectorAll('canvas.chart')].map((c) => \
                    `${c.id || c.className}: buffer ${c.width}×${c.height}, box ${c.clientWidth}×${c.clientHeight}`)")
                .unwrap();
            panic!("{page} at {width}×{height}: {sizes}: {error:#}");
        }
        let fits = browser.eval(FITS_WIDTH).unwrap();
        assert_eq!(
            fits, true,
            "{page} at {width}×{height} is wider than the window"
        );
        check(browser, (width, height));
        browser
            .screenshot(&format!("layout-{page}-{width}x{height}"))
            .unwrap();
        let violations = axe::violations(browser).unwrap();
        found.extend(
            violations
                .into_iter()
                .map(|line| format!("{page} at {width}×{height}: {line}")),
        );
    }
    found
}

/// The four numbers of a [`rect`].
fn rect_of(browser: &mut Browser, selector: &str) -> [f64; 4] {
    let value = browser.eval(&rect(selector)).unwrap();
    let numbers: Vec<f64> = value
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_f64().unwrap())
        .collect();
    numbers.try_into().unwrap()
}

#[test]
fn every_page_fits_both_window_sizes_and_the_review_chart_needs_no_scrolling() {
    let (server, mut browser) = open_app("layout");
    browser.navigate(&format!("{}/", server.origin)).unwrap();
    // The landing page plays the demo through the demo model; a screen reader hears the
    // modality once it holds, not every estimate.
    browser.wait_for(LIVE_RUNNING).unwrap();
    browser
        .wait_for(
            "(document.querySelector('#live-announcement[aria-live=polite]')?.textContent ?? '') \
             .startsWith('compliance now ')",
        )
        .unwrap();
    let mut violations = at_each_size(&mut browser, "live", |browser, (width, _)| {
        let [left, _, right, _] = rect_of(browser, "#live-chart");
        // The chart takes the page's width, less its margins.
        assert!(
            right - left >= f64::from(width) - 80.0,
            "live chart {left}–{right}"
        );
        let drawn = browser.eval(&drawn_fraction("#live-chart")).unwrap();
        assert!(drawn.as_f64().unwrap() > 0.02, "live chart drawn {drawn}");
    });

    open_page(&mut browser, "review");
    pick_demo_recording(&mut browser);
    estimate_with_demo_model(&mut browser, 1);
    browser
        .wait_for("document.querySelector('canvas.review-chart')")
        .unwrap();
    violations.extend(at_each_size(
        &mut browser,
        "review",
        |browser, (width, height)| {
            let [left, top, right, bottom] = rect_of(browser, "canvas.review-chart");
            let drawn = browser
                .eval(&drawn_fraction("canvas.review-chart"))
                .unwrap();
            assert!(drawn.as_f64().unwrap() > 0.02, "review chart drawn {drawn}");
            if width >= 1400 {
                // Beside the files and scores, and whole in the window.
                assert!(
                    top >= 0.0 && bottom <= f64::from(height),
                    "review chart {top}–{bottom}"
                );
                assert!(right - left >= 900.0, "review chart {left}–{right}");
            } else {
                // Below them, as wide as the page.
                assert!(
                    right - left >= f64::from(width) - 80.0,
                    "review chart {left}–{right}"
                );
            }
        },
    ));

    // The chart as text: a summary and a table of every series across the window.
    browser
        .eval("document.querySelector('#chart-as-text').click()")
        .unwrap();
    browser
        .wait_for("document.querySelectorAll('#review-as-text tbody tr').length === 20")
        .unwrap();
    let summary = browser
        .eval("document.querySelector('#review-summary').textContent")
        .unwrap();
    let summary = summary.as_str().unwrap_or_default();
    for part in [
        "From 00:00.0 to 03:00.0",
        "Hand opening: tracker (truth)",
        "estimate",
        "Asked: helping 2×",
    ] {
        assert!(summary.contains(part), "{part:?} not in {summary:?}");
    }
    violations.extend(at_each_size(&mut browser, "review-as-text", |_, _| {}));

    open_page(&mut browser, "progress");
    browser
        .wait_for("document.querySelectorAll('#progress-table tr.session').length === 1")
        .unwrap();
    violations.extend(at_each_size(
        &mut browser,
        "progress",
        |browser, (width, _)| {
            let [left, _, right, _] = rect_of(browser, "canvas.progress-chart");
            assert!(
                right - left >= f64::from(width) - 80.0,
                "progress chart {left}–{right}"
            );
            let drawn = browser
                .eval(&drawn_fraction("canvas.progress-chart"))
                .unwrap();
            assert!(
                drawn.as_f64().unwrap() > 0.02,
                "progress chart drawn {drawn}"
            );
        },
    ));

    open_page(&mut browser, "calibrate");
    browser
        .wait_for("document.querySelector('.page h2')")
        .unwrap();
    violations.extend(at_each_size(&mut browser, "calibrate", |_, _| {}));
    assert!(
        violations.is_empty(),
        "axe-core found {} violation(s):\n{}",
        violations.len(),
        violations.join("\n")
    );
}

/// JavaScript: how many times the live chart's pixels changed over 3 s, looked at every 100 ms.
const LIVE_CHART_CHANGES: &str = "new Promise((resolve) => { \
    const canvas = document.querySelector('#live-chart'); const context = canvas.getContext('2d'); \
    let last = null, changes = 0, looks = 0; \
    const look = () => { \
      const data = context.getImageData(0, 0, canvas.width, canvas.height).data; \
      let hash = 0; for (let i = 0; i < data.length; i += 61) hash = (hash * 31 + data[i]) >>> 0; \
      if (last !== null && hash !== last) changes++; last = hash; \
      if (++looks < 30) setTimeout(look, 100); else resolve(changes); }; \
    look(); })";

#[test]
fn the_live_chart_steps_once_a_second_when_the_system_asks_for_less_motion() {
    let (server, mut browser) = open_app("reduced-motion");
    let mut changes = Vec::new();
    for motion in ["reduce", "no-preference"] {
        browser
            .cdp(
                "Emulation.setEmulatedMedia",
                serde_json::json!({ "features": [{ "name": "prefers-reduced-motion", "value": motion }] }),
            )
            .unwrap();
        browser.navigate(&format!("{}/", server.origin)).unwrap();
        browser.wait_for(LIVE_RUNNING).unwrap();
        let counted = browser.eval(LIVE_CHART_CHANGES).unwrap();
        changes.push(counted.as_u64().unwrap());
    }
    // Once a second is at most 4 changes in 3 s; scrolling redraws on nearly every look.
    assert!(changes[0] <= 4, "with less motion: {changes:?}");
    assert!(changes[1] >= 15, "without: {changes:?}");
}
