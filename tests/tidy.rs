//! The house rules, checked by `cargo test` (as rust-analyzer's `xtask/src/tidy.rs` does): which
//! crate may depend on which (docs/design.md, Layers), where the app may touch the browser, and
//! that the code's comments cite documents the repository carries.
#![expect(clippy::unwrap_used, reason = "tests fail by panicking")]

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root.
fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The crates `package` depends on for `target` (normal edges only), down to `depth` if given.
fn dependencies(package: &str, target: &str, depth: Option<u32>) -> BTreeSet<String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let mut command = Command::new(cargo);
    command
        .args(["tree", "--locked", "-e", "normal", "--prefix", "none"])
        .args(["--format", "{p}", "-p", package, "--target", target])
        .current_dir(workspace());
    if let Some(depth) = depth {
        command.args(["--depth", &depth.to_string()]);
    }
    let output = command.output().unwrap();
    assert!(
        output.status.success(),
        "cargo tree -p {package} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|line| line.split_whitespace().next().map(str::to_owned))
        .filter(|name| name != package)
        .collect()
}

/// The names in `found` that `forbidden` matches: exact names, or prefixes ending in `*`.
fn matching(found: &BTreeSet<String>, forbidden: &[&str]) -> Vec<String> {
    found
        .iter()
        .filter(|name| {
            forbidden.iter().any(|rule| match rule.strip_suffix('*') {
                Some(prefix) => name.starts_with(prefix),
                None => name == rule,
            })
        })
        .cloned()
        .collect()
}

/// The target this machine builds for by default, from `rustc -vV`.
fn host() -> String {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_owned());
    let output = Command::new(rustc).arg("-vV").output().unwrap();
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .find_map(|line| line.strip_prefix("host: ").map(str::to_owned))
        .unwrap()
}

/// Stands for the host target in [`RULES`].
const HOST: &str = "host";
const WASM: &str = "wasm32-unknown-unknown";

/// One line of the layer table of docs/design.md: `package`, built for each of `targets`, must
/// not depend on any of `forbidden` (exact names, or prefixes ending in `*`), looking `depth`
/// levels down (all levels when `None`).
struct Rule {
    package: &'static str,
    targets: &'static [&'static str],
    depth: Option<u32>,
    forbidden: &'static [&'static str],
}

const fn rule(
    package: &'static str,
    targets: &'static [&'static str],
    depth: Option<u32>,
    forbidden: &'static [&'static str],
) -> Rule {
    Rule {
        package,
        targets,
        depth,
        forbidden,
    }
}

const RULES: &[Rule] = &[
    // The catalogues are plain data: the domain, the workers and the CLI use them too.
    rule(
        "handscope-locale",
        &[HOST, WASM],
        None,
        &[
            "leptos*",
            "web-sys",
            "js-sys",
            "wasm-bindgen",
            "tract-*",
            "handscope-*",
        ],
    ),
    rule(
        "handscope-domain",
        &[HOST, WASM],
        None,
        &[
            "leptos*",
            "tract-*",
            "plotters-canvas",
            "plotters-svg",
            "plotters-bitmap",
            "gloo-*",
        ],
    ),
    // plotters measures text through web-sys on wasm32; the domain itself must not use it.
    rule(
        "handscope-domain",
        &[HOST, WASM],
        Some(1),
        &["web-sys", "js-sys", "wasm-bindgen"],
    ),
    rule(
        "handscope-model-runtime",
        &[HOST, WASM],
        None,
        &["leptos*", "web-sys", "gloo-*"],
    ),
    rule(
        "handscope-estimate",
        &[HOST, WASM],
        None,
        &["leptos*", "gloo-*", "handscope-trainer"],
    ),
    rule(
        "handscope-estimate",
        &[HOST, WASM],
        Some(1),
        &["web-sys", "js-sys", "wasm-bindgen"],
    ),
    rule("handscope-trainer", &[HOST, WASM], None, &["leptos*"]),
    // tract only through model-runtime, which writes the model files.
    rule(
        "handscope-trainer",
        &[HOST, WASM],
        Some(1),
        &["tract-*", "web-sys", "js-sys", "wasm-bindgen"],
    ),
    // The inference worker links no training code and no UI.
    rule(
        "handscope-app-worker",
        &[WASM],
        None,
        &["handscope-trainer", "leptos*", "smartcore"],
    ),
    // The calibration worker trains; it draws nothing and has no UI.
    rule(
        "handscope-calibrate-worker",
        &[WASM],
        None,
        &["leptos*", "plotters-canvas"],
    ),
    // The page never loads tract: models run in the worker.
    rule(
        "handscope-app",
        &[WASM],
        None,
        &["tract-*", "handscope-model-runtime"],
    ),
    rule("handscope-cli", &[HOST], None, &["leptos*", "web-sys"]),
];

#[test]
fn every_crate_keeps_to_its_layer() {
    let host = host();
    let mut broken = Vec::new();
    for rule in RULES {
        let package = rule.package;
        for &target in rule.targets {
            let target = if target == HOST {
                host.as_str()
            } else {
                target
            };
            let found = matching(&dependencies(package, target, rule.depth), rule.forbidden);
            if !found.is_empty() {
                broken.push(format!("{package} ({target}) must not depend on {found:?}"));
            }
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

#[test]
fn the_rule_matcher_sees_prefixes_and_exact_names() {
    let found: BTreeSet<String> = ["leptos_router", "tract-core", "web-sys-extra", "serde"]
        .map(String::from)
        .into();
    assert_eq!(
        matching(&found, &["leptos*", "tract-*", "web-sys"]),
        ["leptos_router", "tract-core"]
    );
}

/// The browser's APIs are called from `app/src/adapters/` only (app/src/adapters/mod.rs): a
/// component or the app's state that needs one gets a function there.
#[test]
fn only_the_adapters_touch_web_sys() {
    let src = workspace().join("app/src");
    let mut using = BTreeSet::new();
    for path in rust_files(&src) {
        let relative = path
            .strip_prefix(&src)
            .unwrap()
            .to_string_lossy()
            .into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        if !relative.starts_with("adapters/") && text.contains("web_sys::") {
            using.insert(relative);
        }
    }
    assert!(
        using.is_empty(),
        "web-sys outside app/src/adapters/, in {using:?}: move each use into an adapter"
    );
}

#[test]
fn comments_cite_only_documents_in_the_repository() {
    let root = workspace();
    let top = [
        "README.md",
        "ARCHITECTURE.md",
        "CHANGELOG.md",
        "Cargo.toml",
        "Makefile",
    ]
    .map(|f| root.join(f));
    let dirs = [
        "app",
        "app-worker",
        "cli",
        "docs",
        "domain",
        "estimate",
        "model-runtime",
        "scripts",
        "tests",
        "trainer",
        ".cargo",
        ".ci",
    ];
    let mut citing = Vec::new();
    for path in top
        .into_iter()
        .chain(dirs.iter().flat_map(|dir| files(&root.join(dir))))
    {
        {
            let Ok(text) = std::fs::read_to_string(&path) else {
                continue;
            };
            let cites = [
                concat!("DESIGN", " §"),
                concat!("STYLE", " §"),
                concat!("..", "/shared/"),
            ]
            .iter()
            .any(|c| text.contains(c));
            if cites {
                citing.push(path.display().to_string());
            }
        }
    }
    assert!(
        citing.is_empty(),
        "these files cite documents outside the repository (point them at docs/): {citing:?}"
    );
}

/// Every file under `dir`, skipping build output and test artifacts.
fn files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut dirs = vec![dir.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy();
            if path.is_dir() {
                if !matches!(name.as_ref(), "target" | "artifacts" | "node_modules") {
                    dirs.push(path);
                }
            } else {
                found.push(path);
            }
        }
    }
    found.sort();
    found
}

fn rust_files(dir: &Path) -> Vec<PathBuf> {
    files(dir)
        .into_iter()
        .filter(|path| path.extension().is_some_and(|ext| ext == "rs"))
        .collect()
}

/// Each crate built for wasm32 by `packages` (with their dev-dependencies when `dev`), with the
/// features it is built with: `name version features` per line.
fn wasm_features(packages: &[&str], dev: bool) -> BTreeSet<String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let mut command = Command::new(cargo);
    command
        .args(["tree", "--locked", "--prefix", "none", "--target", WASM])
        .args(["--format", "{p} {f}", "-e"])
        .arg(if dev {
            "normal,build,dev"
        } else {
            "normal,build"
        })
        .current_dir(workspace());
    for package in packages {
        command.args(["-p", package]);
    }
    let output = command.output().unwrap();
    assert!(
        output.status.success(),
        "cargo tree failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|line| line.trim_end_matches(" (*)").to_owned())
        .filter(|line| !line.contains("(proc-macro)"))
        .collect()
}

/// The crate in a [`wasm_features`] line: its name and version.
fn crate_of(line: &str) -> String {
    line.split_whitespace()
        .take(2)
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
fn the_app_reuses_the_wasm_tests_build() {
    // scripts/test.sh builds these for the wasm tests, then scripts/build-app.sh the app alone:
    // each crate the app needs must be resolved with the same features both times, or cargo
    // compiles it (and all that depends on it) a second time.
    let tests = wasm_features(
        &[
            "handscope-model-runtime",
            "handscope-app",
            "handscope-app-worker",
            "handscope-calibrate-worker",
            "handscope-wasm-bench",
        ],
        true,
    );
    let app = wasm_features(
        &[
            "handscope-app",
            "handscope-app-worker",
            "handscope-calibrate-worker",
        ],
        false,
    );
    let tested: BTreeSet<String> = tests.iter().map(|line| crate_of(line)).collect();
    let differ: Vec<&String> = app
        .iter()
        .filter(|line| tested.contains(&crate_of(line)) && !tests.contains(*line))
        .collect();
    assert!(
        differ.is_empty(),
        "built with other features for the wasm tests than for the app (add them to the \
         unifying list in app-worker/Cargo.toml): {differ:#?}"
    );
}
