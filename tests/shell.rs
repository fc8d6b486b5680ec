//! The app's shell in a real browser (issue #2), its landing page, which plays the demo
//! recording through the demo model with its ground truth drawn (issue #14), and a browser that
//! ends with nothing left running (issue #20).

use handscope_e2e::browser::{Browser, processes_using};
use handscope_e2e::server::StaticServer;

use crate::util::{LIVE_RUNNING, dist_dir, drawn_fraction};

#[test]
fn shell_loads_plays_the_demo_navigates_and_draws_without_errors_or_foreign_requests() {
    let server = StaticServer::start(&dist_dir()).unwrap();
    let mut browser = Browser::launch("shell").unwrap();
    browser.watch_requests().unwrap();
    browser.navigate(&format!("{}/", server.origin)).unwrap();

    // The landing page: the demo recording replayed through the devices' bytes into the demo
    // model, its estimates and the recording's ground truth drawn.
    browser.wait_for(LIVE_RUNNING).unwrap();
    for device in ["armband", "exo"] {
        let state = browser
            .eval(&format!(
                "document.querySelector('#{device}-diagnostics').dataset.state"
            ))
            .unwrap();
        assert_eq!(state, "connected", "{device}");
    }
    // The ground truth's grey (theme::TRUTH) and the estimate's near-black are both on the chart.
    let colours = browser
        .eval(
            "(() => { const canvas = document.querySelector('#live-chart'); \
               const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data; \
               let truth = 0, estimate = 0; \
               for (let i = 0; i < data.length; i += 4) { \
                 if (data[i] === 150 && data[i + 1] === 150 && data[i + 2] === 150) truth++; \
                 if (data[i] === 20 && data[i + 1] === 24 && data[i + 2] === 32) estimate++; \
               } \
               return [truth, estimate]; })()",
        )
        .unwrap();
    assert!(
        colours[0].as_u64().unwrap() > 200 && colours[1].as_u64().unwrap() > 200,
        "truth and estimate pixels: {colours}"
    );
    // The devices' EMG and motor streams are drawn below, over the same window.
    browser
        .wait_for(&format!("{} > 0.03", drawn_fraction("#live-inputs")))
        .unwrap();
    let title = browser
        .eval("document.querySelector('.brand').textContent")
        .unwrap();
    assert_eq!(title, "Handscope");

    for (slug, heading) in [
        ("review", "Review a recording"),
        ("calibrate", "Calibrate a patient's model"),
        ("progress", "Progress over sessions"),
        ("live", "Live session"),
    ] {
        browser
            .eval(&format!(
                "document.querySelector('.app-nav a[data-page={slug}]').click()"
            ))
            .unwrap();
        browser
            .wait_for(&format!(
                "document.querySelector('main').dataset.page === '{slug}' \
                 && document.querySelector('main h2').textContent === {heading:?}"
            ))
            .unwrap();
        let active = browser
            .eval("document.querySelector('.app-nav a.active').dataset.page")
            .unwrap();
        assert_eq!(active, slug);
    }
    // Back on Live, the chart is drawn again.
    browser
        .wait_for(&format!("{} > 0.01", drawn_fraction("canvas.chart")))
        .unwrap();

    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    let urls = browser.requested_urls().unwrap();
    assert!(
        urls.iter().any(|url| url.ends_with(".wasm")),
        "the app's wasm was not requested: {urls:?}"
    );
    // data: URLs never leave the page (Chromium's own date-picker icon is one).
    let foreign: Vec<_> = urls
        .iter()
        .filter(|url| !url.starts_with(&server.origin) && !url.starts_with("data:"))
        .collect();
    assert!(
        foreign.is_empty(),
        "requests beyond {}: {foreign:?}",
        server.origin
    );

    // Ending the browser ends all of it (issue #20): no process uses its profile, which is gone.
    let profile = browser.profile().to_owned();
    assert!(
        !processes_using(&profile).is_empty(),
        "no process found for {profile:?}"
    );
    drop(browser);
    let left = processes_using(&profile);
    assert!(left.is_empty(), "processes left running: {left:?}");
    assert!(!profile.exists(), "profile left behind: {profile:?}");
}
