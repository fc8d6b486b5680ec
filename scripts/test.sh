#!/usr/bin/env bash
# Command two: set up, then every check CI runs, quickest first. What each step alone catches is
# in the README ("What make test runs"); the table of step times is printed at the end, pass or fail.
. "$(dirname "$0")/lib.sh"
STEP_LOG=$(mktemp)
export STEP_LOG
trap 'print_step_times; printf "make test: %ss in all\n" "$SECONDS"; rm -f "$STEP_LOG"' EXIT
scripts/setup.sh test
RETRY="make test"

step "cargo fmt --check" cargo fmt --all -- --check
# `--test e2e`: `--all-targets` skips a test target with `test = false`.
step "clippy (native)" cargo clippy --locked --all-targets --test e2e -- -D warnings
# Only the code native clippy cannot see: the two browser crates, the wasm benchmark, and
# model-runtime's browser tests. The domain and trainer are the same source on both targets.
step "clippy (wasm32)" cargo clippy --locked --target wasm32-unknown-unknown \
  -p handscope-app -p handscope-app-worker -p handscope-model-runtime -p handscope-wasm-bench \
  --all-targets -- -D warnings
# Every native test (the house rules in tests/tidy.rs among them) but the end-to-end ones (`test = false` in tests/Cargo.toml): the same
# package selection as the end-to-end step, so that step and its CLI reuse this build.
native=(--locked --workspace --exclude handscope-app)
step "native tests" cargo test "${native[@]}"
# The release profile, as the shipped app: tract's wasm32 SIMD kernels and the DOM and canvas code,
# one test binary per crate (wasm-bindgen-test-runner is the runner in .cargo/config.toml).
step "wasm tests in headless Chromium" env CHROMEDRIVER=/usr/bin/chromedriver \
  cargo test --locked --release --target wasm32-unknown-unknown \
  -p handscope-model-runtime -p handscope-app -p handscope-app-worker --test integration --test web
scripts/build-app.sh
# The CLI the native step built, by absolute path (the tests run in tests/).
cli="$(cd "$TARGET_DIR" && pwd)/debug/handscope"
step "end-to-end tests in headless Chromium" env HANDSCOPE_CLI="$cli" \
  cargo test "${native[@]}" --test e2e
