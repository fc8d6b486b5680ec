//! The Live page's estimates (issue #14): the demo model runs frame by frame on the simulated
//! patient's armband and exoskeleton, whose bytes go through the same ingests as real devices'.
//! The estimates appear and move, the chart is drawn, and the exported recording, run through
//! `handscope predict`, gives the estimates drawn live, frame by frame, to 1e-5. Without Web
//! Bluetooth and Web Serial (as in Firefox or Safari) the page names the browser to use, and the
//! demo still runs.
#![expect(clippy::unwrap_used, reason = "tests fail by panicking")]

use std::collections::BTreeSet;
use std::time::{Duration, Instant};

use handscope_e2e::browser::TIMEOUT;

use crate::util::{drawn_fraction, handscope, open_app};

/// Frames to estimate before exporting: 12 s at the demo model's 50 Hz.
const FRAMES: usize = 600;

/// The rows of a CSV file with `time_s` first and the two estimates in the columns `y_o_hat` and
/// `y_c_hat`: `(time, y_o, y_c)`, NaN for an empty cell.
fn estimates_csv(text: &str) -> Vec<(f64, f32, f32)> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| h.ends_with(name)).unwrap();
    let (y_o, y_c) = (column("y_o_hat"), column("y_c_hat"));
    let number = |cell: &str| cell.parse::<f32>().unwrap_or(f32::NAN);
    lines
        .map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            (
                cells[0].parse().unwrap(),
                number(cells[y_o]),
                number(cells[y_c]),
            )
        })
        .collect()
}

#[test]
fn live_estimates_move_and_equal_handscope_predict_on_the_exported_recording() {
    let (server, mut browser) = open_app("live-estimates");
    let downloads =
        std::env::temp_dir().join(format!("handscope-estimates-{}", std::process::id()));
    std::fs::create_dir_all(&downloads).unwrap();
    browser.save_downloads_to(&downloads).unwrap();
    browser
        .navigate(&format!("{}/#/live", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#live-model')?.dataset.state === 'no-model'")
        .unwrap();
    browser
        .eval("document.querySelector('#live-demo-model').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#live-model').dataset.state === 'waiting'")
        .unwrap();
    browser
        .eval(
            "document.querySelector('#simulate-armband').click(), \
             document.querySelector('#simulate-exo').click()",
        )
        .unwrap();
    browser
        .wait_for("document.querySelector('#live-model').dataset.state === 'running'")
        .unwrap();

    // The readouts move while frames are estimated.
    let mut openings = BTreeSet::new();
    let deadline = Instant::now() + TIMEOUT;
    loop {
        let frames: usize = browser
            .eval("Number(document.querySelector('#live-estimates').dataset.frames)")
            .unwrap()
            .as_u64()
            .unwrap() as usize;
        let opening = browser
            .eval("document.querySelector('#live-estimates').dataset.opening")
            .unwrap();
        if let Some(value) = opening.as_str().and_then(|v| v.parse::<f32>().ok()) {
            assert!((-0.3..=1.9).contains(&value), "opening {value} rad");
            openings.insert(value.to_bits());
        }
        if frames >= FRAMES {
            break;
        }
        assert!(Instant::now() < deadline, "only {frames} frames estimated");
        std::thread::sleep(Duration::from_millis(250));
    }
    assert!(
        openings.len() > 5,
        "the opening estimate hardly moved: {openings:?}"
    );
    let drawn = browser.eval(&drawn_fraction("#live-chart")).unwrap();
    assert!(drawn.as_f64().unwrap() > 0.02, "live chart drawn: {drawn}");

    // The recording first, then the estimates: these then cover every frame of the recording.
    browser
        .eval("document.querySelector('#export-live').click()")
        .unwrap();
    let recording = browser.next_download().unwrap();
    browser
        .eval("document.querySelector('#export-estimates').click()")
        .unwrap();
    let live_csv = browser.next_download().unwrap();
    let live = estimates_csv(&std::fs::read_to_string(&live_csv).unwrap());

    let predicted_csv = downloads.join("predicted.csv");
    handscope(&[
        "predict",
        recording.to_str().unwrap(),
        "--model",
        "assets/demo/model.onnx",
        "--out",
        predicted_csv.to_str().unwrap(),
    ]);
    let replayed = estimates_csv(&std::fs::read_to_string(&predicted_csv).unwrap());
    assert!(
        replayed.len() >= FRAMES - 50,
        "{} frames replayed",
        replayed.len()
    );
    assert!(
        live.len() >= replayed.len(),
        "{} live, {} replayed",
        live.len(),
        replayed.len()
    );
    let mut compared = 0;
    for (frame_idx, (replay, live)) in replayed.iter().zip(&live).enumerate() {
        // predict writes times to the microsecond.
        assert!(
            (replay.0 - live.0).abs() < 1e-6,
            "frame {frame_idx}: {replay:?} vs {live:?}"
        );
        for (a, b) in [(replay.1, live.1), (replay.2, live.2)] {
            assert!(
                (a - b).abs() <= 1e-5 || (a.is_nan() && b.is_nan()),
                "frame {frame_idx}: replayed {replay:?}, live {live:?}"
            );
        }
        compared += usize::from(replay.1.is_finite());
    }
    assert!(
        compared > FRAMES - 100,
        "{compared} frames with an estimate compared"
    );

    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
    std::fs::remove_dir_all(&downloads).ok();
}

#[test]
fn without_web_bluetooth_and_web_serial_the_page_names_the_browser_to_use_and_the_demo_still_runs()
{
    let server = handscope_e2e::server::StaticServer::start(&crate::util::dist_dir()).unwrap();
    let mut browser = handscope_e2e::browser::Browser::launch("live-unsupported").unwrap();
    // Firefox and Safari have neither API: take both away before the page loads.
    browser
        .add_preload_script(
            "() => { delete Navigator.prototype.bluetooth; delete Navigator.prototype.serial; }",
        )
        .unwrap();
    browser
        .navigate(&format!("{}/#/live", server.origin))
        .unwrap();
    browser
        .wait_for("document.querySelector('#live-demo')")
        .unwrap();
    for (selector, sentence) in [
        (
            "#no-bluetooth",
            "open Handscope in Chrome or Edge to connect the armband",
        ),
        (
            "#no-serial",
            "open Handscope in Chrome or Edge to connect the exoskeleton",
        ),
    ] {
        let text = browser
            .eval(&format!(
                "document.querySelector({selector:?})?.textContent ?? ''"
            ))
            .unwrap();
        assert!(
            text.as_str().unwrap().contains(sentence),
            "{selector}: {text}"
        );
    }
    // A real exoskeleton cannot connect, and the strip says so; the simulated devices work.
    browser
        .eval("document.querySelector('#connect-exo').click()")
        .unwrap();
    browser
        .wait_for("document.querySelector('#exo-diagnostics').dataset.state === 'failed'")
        .unwrap();
    browser
        .eval("document.querySelector('#live-demo').click()")
        .unwrap();
    browser
        .wait_for("Number(document.querySelector('#live-estimates').dataset.frames) > 100")
        .unwrap();
    assert_eq!(
        browser
            .eval("document.querySelector('#exo-diagnostics').dataset.state")
            .unwrap(),
        "connected"
    );
    let errors = browser.console_errors().unwrap();
    assert!(errors.is_empty(), "console errors: {errors:?}");
}
