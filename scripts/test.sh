#!/usr/bin/env bash
# Command two: set up, then every check CI runs, quickest first. What each step alone catches is
# in the README ("What make test runs"); the table of step times is printed at the end, pass or fail.
. "$(dirname "$0")/lib.sh"
STEP_LOG=$(mktemp)
export STEP_LOG
track_processes
# A failed run cleans up too: whatever it left running is named and killed.
trap 'status=$?; [ "$status" = 0 ] || leftovers || true
  print_step_times; printf "make test: %ss in all\n" "$SECONDS"; rm -f "$STEP_LOG"' EXIT
scripts/setup.sh test
RETRY="make test"

step "cargo fmt --check" cargo fmt --all -- --check

# Clippy rides on the test builds: with clippy-driver as the workspace's rustc wrapper, each
# workspace crate is linted (warnings denied) while it is compiled for its tests, so no crate is
# compiled a second time just to be checked. Cargo's own `cargo clippy` would check every
# dependency again, once per target.
RUSTC_WORKSPACE_WRAPPER=$(rustup which clippy-driver)
CLIPPY_ARGS="-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__"
export RUSTC_WORKSPACE_WRAPPER CLIPPY_ARGS

# Every native crate, target and benchmark. (`--test e2e` names the end-to-end tests, which are
# `test = false`; in the cold run their binary was still compiled, and linted, in their own step.)
# The workspace's default members (Cargo.toml): every crate but the three browser-only ones.
native=(--locked)
step "native build, linted by clippy" cargo test "${native[@]}" --all-targets --test e2e --no-run
# The house rules (tests/tidy.rs) are among these; the end-to-end tests run last, on the built app.
step "native tests" cargo test "${native[@]}"

# The browser crates, the wasm benchmark and model-runtime's browser tests, for wasm32, in the
# profile the app ships in: the app's build below reuses every crate this step compiles
# (Cargo.toml, profile.web), so tract is compiled once for wasm32.
wasm=(--locked --profile web --target wasm32-unknown-unknown -p handscope-model-runtime
  -p handscope-app -p handscope-app-worker -p handscope-calibrate-worker -p handscope-wasm-bench)
step "wasm32 build (web profile, shared with the app), linted by clippy" \
  cargo test "${wasm[@]}" --all-targets --no-run
# What only wasm32 shows: tract's simd128 kernels against onnxruntime's numbers, the components in
# a real DOM and canvas (wasm-bindgen-test-runner is the runner in .cargo/config.toml).
step "wasm tests in headless Chromium" env CHROMEDRIVER=/usr/bin/chromedriver \
  cargo test "${wasm[@]}" --test integration --test web

# The app from the crates the wasm32 step compiled. Still under clippy-driver, which is rustc with
# lints added (the code it generates is rustc's): without it, cargo would compile our crates
# again for a changed wrapper.
scripts/build-app.sh
# The CLI the native step built, by absolute path (the tests run in tests/).
cli="$(cd "$TARGET_DIR" && pwd)/debug/handscope"
step "end-to-end tests in headless Chromium" env HANDSCOPE_CLI="$cli" HANDSCOPE_AXE="$AXE_CORE" \
  cargo test "${native[@]}" --test e2e
# Last: the run ended everything it started (browsers, chromedriver, the wasm tests' runner).
step "nothing left running: no process of this run, no browser profile" leftovers
