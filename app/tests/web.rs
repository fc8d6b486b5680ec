//! Wiring tests of the app in headless Chromium: mount, act, tick, then look at the DOM.
#![expect(
    clippy::unwrap_used,
    reason = "wasm_bindgen_test functions fail by panicking"
)]

use handscope_app::{App, Page};
use wasm_bindgen::JsCast as _;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn document() -> web_sys::Document {
    web_sys::window().unwrap().document().unwrap()
}

#[wasm_bindgen_test]
fn hashes_name_pages_and_unknown_ones_land_on_live() {
    assert_eq!(Page::from_hash("#/review"), Page::Review);
    assert_eq!(Page::from_hash("#progress"), Page::Progress);
    assert_eq!(Page::from_hash(""), Page::Live);
    assert_eq!(Page::from_hash("#/nonsense"), Page::Live);
    for page in Page::ALL {
        assert_eq!(Page::from_hash(&page.href()), page);
    }
}

#[wasm_bindgen_test]
async fn mounted_app_shows_navigation_and_draws_the_landing_chart() {
    leptos::mount::mount_to_body(App);
    leptos::task::tick().await;

    let links = document().query_selector_all(".app-nav a").unwrap();
    let titles: Vec<String> = (0..links.length())
        .map(|idx| links.item(idx).unwrap().text_content().unwrap())
        .collect();
    assert_eq!(titles, ["Live", "Review", "Calibrate", "Progress"]);

    let canvas: web_sys::HtmlCanvasElement = document()
        .query_selector("canvas.chart")
        .unwrap()
        .unwrap()
        .unchecked_into();
    let context: web_sys::CanvasRenderingContext2d =
        canvas.get_context("2d").unwrap().unwrap().unchecked_into();
    let pixels = context
        .get_image_data(0, 0, canvas.width() as i32, canvas.height() as i32)
        .unwrap()
        .data();
    let drawn = pixels
        .chunks_exact(4)
        .filter(|rgba| rgba[..3] != [255, 255, 255])
        .count();
    let total = pixels.len() / 4;
    assert!(
        drawn > total / 100,
        "only {drawn} of {total} pixels differ from the background"
    );
}

/// The session simulator makes in the browser the bytes it makes natively (where
/// `domain/src/sim/dataset.rs` checks the same fingerprint).
#[wasm_bindgen_test]
fn the_simulator_makes_the_native_bytes_in_wasm32() {
    use handscope_domain::sim::{REFERENCE_FINGERPRINT, fingerprint, reference_sequence};
    assert_eq!(fingerprint(&reference_sequence()), REFERENCE_FINGERPRINT);
}
