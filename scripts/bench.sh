#!/usr/bin/env bash
# Every benchmark, each printing its figures beside a peer in the same run:
# reading and synchronising a one-hour recording, inference natively (vs Python onnxruntime when
# installed) and in headless Chromium (vs onnxruntime-web in the same page), and LSTM training
# natively and in wasm32 under Node (vs PyTorch when installed).
. "$(dirname "$0")/lib.sh"
track_processes
trap '[ "$?" = 0 ] || leftovers || true' EXIT
scripts/setup.sh test
RETRY="make bench"
ORT_WEB_VERSION=1.31.1
page="$TARGET_DIR"/bench-dist
ort_dir="$TOOLS_DIR/onnxruntime-web-$ORT_WEB_VERSION"

ort_web() {
  [ -f "$ort_dir/node_modules/onnxruntime-web/dist/ort.wasm.min.mjs" ] && return 0
  mkdir -p "$ort_dir"
  npm install --no-audit --no-fund --prefix "$ort_dir" "onnxruntime-web@$ORT_WEB_VERSION"
}

step "onnxruntime-web $ORT_WEB_VERSION from npm" ort_web
step "cargo build wasm bench (web profile, wasm32)" \
  cargo build --locked --profile web --target wasm32-unknown-unknown -p handscope-wasm-bench
step "wasm-bindgen (bench)" wasm-bindgen --target web --no-typescript --out-dir "$page" \
  "$TARGET_DIR"/wasm32-unknown-unknown/web/handscope_wasm_bench.wasm
step "wasm-bindgen (training bench, Node)" wasm-bindgen --target nodejs --no-typescript \
  --out-dir "$TARGET_DIR"/bench-node "$TARGET_DIR"/wasm32-unknown-unknown/web/handscope_wasm_bench.wasm
step "copy the bench page" cp tests/bench/bench.html model-runtime/tests/data/lstm_states.onnx \
  "$ort_dir"/node_modules/onnxruntime-web/dist/ort.wasm.min.mjs \
  "$ort_dir"/node_modules/onnxruntime-web/dist/ort-wasm-simd-threaded.wasm \
  "$ort_dir"/node_modules/onnxruntime-web/dist/ort-wasm-simd-threaded.mjs "$page"/
step "bench: read and synchronise one hour; a two-hour live session's memory" cargo bench --locked -p handscope-domain
step "bench: inference natively" cargo bench --locked -p handscope-model-runtime
HANDSCOPE_WASM_TRAINER="$(realpath "$TARGET_DIR")/bench-node/handscope_wasm_bench.js" \
  step "bench: LSTM training natively, in wasm32 (Node) and in PyTorch" \
  cargo bench --locked -p handscope-trainer
# The Review page's benchmark (tests/benches/review.rs) runs the built app in dist/.
scripts/build-app.sh
HANDSCOPE_BENCH_DIST="$(realpath "$page")" step "bench: in headless Chromium (inference, Review page, Live page, Calibrate page)" cargo bench --locked -p handscope-e2e
# Last: the benchmarks ended everything they started (browsers, Node, Python).
step "nothing left running: no process of this run, no browser profile" leftovers
