#!/usr/bin/env bash
# Command two: set up, then every check CI runs, in order from quickest to slowest.
. "$(dirname "$0")/lib.sh"
scripts/setup.sh test
RETRY="make test"
wasm_crates=(-p handscope-app -p handscope-app-worker -p handscope-domain -p handscope-model-runtime -p handscope-trainer -p handscope-wasm-bench)

step "cargo fmt --check" cargo fmt --all -- --check
step "dependency rules (STYLE §1)" scripts/check-dependencies.sh
step "clippy (native)" cargo clippy --locked --all-targets -- -D warnings
step "clippy (wasm32)" cargo clippy --locked --target wasm32-unknown-unknown "${wasm_crates[@]}" --all-targets -- -D warnings
step "native unit and integration tests" cargo test --locked --workspace --exclude handscope-app --exclude handscope-e2e
for crate in model-runtime app; do
  step "wasm tests in headless Chromium ($crate)" \
    wasm-pack test --headless --chrome --release --mode no-install --chromedriver /usr/bin/chromedriver "$crate"
done
scripts/build-app.sh
step "end-to-end tests in headless Chromium" cargo test --locked -p handscope-e2e
printf '\nall checks passed in %ss\n' "$SECONDS"
