//! Helpers shared by the end-to-end tests.
#![expect(clippy::unwrap_used, reason = "the helpers fail the test by panicking")]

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
    browser
        .navigate(&format!("{}/#/live", server.origin))
        .expect("opening the app");
    (server, browser)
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
    let dir = std::env::temp_dir().join(format!("{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (secs, online_secs) = (secs.to_string(), online_secs.to_string());
    handscope(&[
        "simulate",
        "--out",
        dir.to_str().unwrap(),
        "--users",
        "1",
        "--sequences",
        "1",
        "--secs",
        &secs,
        "--second-day",
        "0",
        "--online-secs",
        &online_secs,
    ]);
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
