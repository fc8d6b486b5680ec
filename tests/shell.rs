//! The app's shell in a real browser: issue #2.

use crate::util::{drawn_fraction, open_app};

#[test]
fn shell_loads_navigates_and_draws_without_errors_or_foreign_requests() {
    let (server, mut browser) = open_app("shell");

    browser
        .wait_for(&format!("{} > 0.01", drawn_fraction("canvas.chart")))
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
}
