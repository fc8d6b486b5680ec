//! Helpers shared by the end-to-end tests.
#![expect(clippy::unwrap_used, reason = "the helpers fail the test by panicking")]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use handscope_domain::format::Imported;
use handscope_domain::format::native::{Limits, read_recording};
use handscope_e2e::browser::Browser;
use handscope_e2e::server::StaticServer;

/// The built app: `$HANDSCOPE_DIST`, or `dist/` at the workspace root.
pub fn dist_dir() -> PathBuf {
    let dir = std::env::var_os("HANDSCOPE_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../dist"));
    assert!(
        dir.join("index.html").exists(),
        "no built app in {}: run `make dist` first (make test does)",
        dir.display()
    );
    dir
}

/// The app, served on loopback and opened at its Live page, for the test called `name`. (At
/// the bare address the demo would play by itself: `shell.rs` tests that.)
pub fn open_app(name: &str) -> (StaticServer, Browser) {
    let server = StaticServer::start(&dist_dir()).expect("serving the app");
    let mut browser = Browser::launch(name).expect("launching Chromium");
    browser.watch_requests().expect("watching the requests");
    browser
        .navigate(&format!("{}/#/live", server.origin))
        .expect("opening the app");
    (server, browser)
}

/// JavaScript: the Live page's model running with more than 100 frames estimated (on the landing
/// page, the demo playing through the demo model).
pub const LIVE_RUNNING: &str = "document.querySelector('#live-model')?.dataset.state === 'running' \
    && Number(document.querySelector('#live-estimates').dataset.frames) > 100";

/// Presses the Review page's *use the demo model* and waits until it has estimated `recordings`
/// recordings.
pub fn estimate_with_demo_model(browser: &mut Browser, recordings: usize) {
    browser
        .eval("document.querySelector('#demo-model').click()")
        .unwrap();
    browser
        .wait_for(&format!(
            "document.querySelectorAll('li.recording[data-status=done]').length === {recordings}"
        ))
        .unwrap();
}

/// Picks the demo recording (`assets/demo/online.hsrec`) in the Review page's file input,
/// once the page shows it.
pub fn pick_demo_recording(browser: &mut Browser) {
    browser
        .wait_for("document.querySelector('#file-input')")
        .unwrap();
    // Chromium reads picked files by their plain path: no `..` in it.
    let recording = workspace()
        .join("assets/demo/online.hsrec")
        .canonicalize()
        .unwrap();
    browser.set_files("#file-input", &[&recording]).unwrap();
}

/// JavaScript: the fraction of a canvas's pixels that differ from its white background.
pub fn drawn_fraction(selector: &str) -> String {
    format!(
        "(() => {{
            const canvas = document.querySelector({selector:?});
            if (!canvas) return 0;
            const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
            let drawn = 0;
            for (let i = 0; i < data.length; i += 4) {{
                if (data[i] !== 255 || data[i + 1] !== 255 || data[i + 2] !== 255) drawn++;
            }}
            return drawn / (data.length / 4);
        }})()"
    )
}

/// Runs the CLI with `args`, panicking with its stderr on failure: the binary `$HANDSCOPE_CLI`
/// names (`make test` passes the one its native step built, so nothing is compiled again here), or
/// else `cargo run -p handscope-cli`.
pub fn handscope(args: &[&str]) -> String {
    let mut command = match std::env::var_os("HANDSCOPE_CLI") {
        Some(binary) => Command::new(binary),
        None => {
            let mut cargo = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
            cargo.args(["run", "--quiet", "-p", "handscope-cli", "--"]);
            cargo
        }
    };
    let output = command
        .args(args)
        .current_dir(workspace())
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "handscope {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// Simulates one user (one sequence of each modality lasting `secs`, and an online run of
/// `online_secs`, 0 for none) into a fresh temporary directory named after `name`.
pub fn simulate_user(name: &str, secs: u32, online_secs: u32) -> PathBuf {
    let (secs, online_secs) = (secs.to_string(), online_secs.to_string());
    simulate(
        name,
        &[
            "--sequences",
            "1",
            "--secs",
            &secs,
            "--second-day",
            "0",
            "--online-secs",
            &online_secs,
        ],
    )
}

/// Runs `handscope simulate --users 1` with `args` into a fresh temporary directory named after
/// `name`, and returns it.
pub fn simulate(name: &str, args: &[&str]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut all = vec!["simulate", "--out", dir.to_str().unwrap(), "--users", "1"];
    all.extend_from_slice(args);
    handscope(&all);
    dir
}

/// The workspace root.
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Clicks the button `selector` and reads the recording it downloads (the downloads must be
/// saved: `Browser::save_downloads_to`).
pub fn export_recording(browser: &mut Browser, selector: &str) -> Imported {
    browser
        .eval(&format!("document.querySelector({selector:?}).click()"))
        .unwrap();
    let file = browser.next_download().unwrap();
    read_recording(std::fs::File::open(&file).unwrap(), &Limits::default()).unwrap()
}

/// The bundled demo model.
pub fn demo_model() -> PathBuf {
    workspace().join("assets/demo/model.onnx")
}

/// The CLI's full-precision scores of `recording` under `model`, keyed `(scope, target, metric)`
/// with scope `recording` or `segment-<idx>`.
pub fn cli_scores(
    model: &Path,
    recording: &Path,
    dir: &Path,
) -> BTreeMap<(String, String, String), f64> {
    let scores = dir.join("scores.csv");
    handscope(&[
        "predict",
        "--model",
        model.to_str().unwrap(),
        recording.to_str().unwrap(),
        "--out",
        dir.join("estimates.csv").to_str().unwrap(),
        "--scores",
        scores.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&scores).unwrap();
    let mut out = BTreeMap::new();
    let mut n_segment_rows = 0;
    for line in text.lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        let scope = if cells[0] == "recording" {
            "recording".to_owned()
        } else {
            // Two rows (y_o, y_c) per segment.
            n_segment_rows += 1;
            format!("segment-{}", (n_segment_rows - 1) / 2)
        };
        for (metric, cell) in [("r2", cells[6]), ("rmse", cells[7])] {
            if let Ok(value) = cell.parse::<f64>() {
                out.insert(
                    (scope.clone(), cells[4].to_owned(), metric.to_owned()),
                    value,
                );
            }
        }
    }
    assert!(n_segment_rows > 0, "the recording has segments: {text}");
    out
}

/// JavaScript: the scores the page shows, as `[[scope, target, metric, value], …]`.
const PAGE_SCORES: &str = "[...document.querySelectorAll('#scores td.score')]\
    .filter((td) => td.dataset.value !== '')\
    .map((td) => [td.dataset.scope, td.dataset.target, td.dataset.metric, Number(td.dataset.value)])";

/// Selects the recording `name` and checks its chart is drawn and its scores are the CLI's.
pub fn check_shown(
    browser: &mut Browser,
    name: &str,
    expected: &BTreeMap<(String, String, String), f64>,
) {
    browser
        .eval(&format!(
            "document.querySelector('li.recording[data-file=\"{name}\"]').click()"
        ))
        .unwrap();
    browser
        .wait_for(&format!(
            "document.querySelector('h3.shown')?.dataset.file === '{name}' && document.querySelector('#scores')"
        ))
        .unwrap();
    browser
        .wait_for(&format!("{} > 0.05", drawn_fraction("canvas.review-chart")))
        .unwrap();
    let shown = browser.eval(PAGE_SCORES).unwrap();
    let mut page = BTreeMap::new();
    for row in shown.as_array().unwrap() {
        let text = |idx: usize| row[idx].as_str().unwrap().to_owned();
        page.insert((text(0), text(1), text(2)), row[3].as_f64().unwrap());
    }
    assert_eq!(
        page.keys().collect::<Vec<_>>(),
        expected.keys().collect::<Vec<_>>(),
        "{name}: the page scores what the CLI scores"
    );
    for (key, value) in expected {
        let got = page[key];
        assert!(
            (got - value).abs() < 1e-6,
            "{name} {key:?}: page {got}, CLI {value}"
        );
    }
}

/// Opens the app's page `slug` through its navigation link, as a user would.
pub fn open_page(browser: &mut Browser, slug: &str) {
    browser
        .eval(&format!(
            "document.querySelector('.app-nav a[data-page={slug}]').click()"
        ))
        .unwrap();
}

/// Opens the Review page at `origin` and waits for its file input.
pub fn open_review(browser: &mut Browser, origin: &str) {
    browser.navigate(&format!("{origin}/#/review")).unwrap();
    browser
        .wait_for("document.querySelector('#file-input')")
        .unwrap();
}

/// Writes ten seconds of the exoskeleton alone as a long CSV (docs/csv.md) to `path`: a
/// recording with no EMG, no pseudonym and no date.
pub fn write_exo_only_csv(path: &Path) {
    let mut csv = String::from("time_s,stream,channel,value\n");
    for idx in 0..200 {
        let t = f64::from(idx) * 0.05;
        csv.push_str(&format!(
            "{t},exo,motor_position_rad,{}\n{t},exo,motor_current_a,0.2\n",
            t.sin()
        ));
    }
    std::fs::write(path, csv).unwrap();
}
