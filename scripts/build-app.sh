#!/usr/bin/env bash
# Builds the release app into dist/: cargo, wasm-bindgen, wasm-opt, then the static files.
#
# These are the steps trunk would run; we call them directly because installing trunk takes 10 to
# 17 minutes on 2 cores (docs/design.md, Toolchain), a third of CI's budget, for no output we need.
# Two modules: the page (app/) and its model worker (app-worker/), so tract never weighs on the page.
. "$(dirname "$0")/lib.sh"
RETRY="make dist"
release=${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/release
# Outside the clone, beside the pinned tools: every clone on this machine reuses the results.
opt_cache="$TOOLS_DIR/wasm-opt-cache"
opt_flags=(-O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
  --enable-mutable-globals --enable-reference-types --enable-multivalue)

# optimise MODULE: wasm-opt -O3 in place. The worker takes about 200 s, so each result is kept
# under the hash of its input (and of binaryen's version and flags) and reused while the module
# is unchanged, in this clone or any other.
optimise() {
  local key
  key=$(cat "$1" <(printf '%s' "binaryen $BINARYEN_VERSION ${opt_flags[*]}") | sha256sum | cut -c1-32)
  if [ -f "$opt_cache/$key.wasm" ]; then
    echo "    unchanged since the last build: reusing its wasm-opt output"
    cp "$opt_cache/$key.wasm" "$1"
    return
  fi
  "$WASM_OPT" "${opt_flags[@]}" "$1" -o "$1"
  mkdir -p "$opt_cache"
  find "$opt_cache" -name '*.wasm' -mtime +7 -delete
  cp "$1" "$opt_cache/$key.wasm"
}

step "cargo build app and worker (release, wasm32)" \
  cargo build --locked --release --target wasm32-unknown-unknown -p handscope-app -p handscope-app-worker
for pair in handscope_app:handscope-app handscope_worker:handscope_app_worker; do
  module=${pair%%:*}
  step "wasm-bindgen ($module)" wasm-bindgen --target web --no-typescript --out-dir dist \
    --out-name "$module" "$release/${pair#*:}.wasm"
  step "wasm-opt -O3 ($module)" optimise "dist/${module}_bg.wasm"
done
step "copy static files" cp -r index.html assets app-worker/worker.js dist/
for module in handscope_app handscope_worker; do
  printf '\ndist/%s_bg.wasm: %s bytes, %s gzipped' "$module" \
    "$(stat -c %s "dist/${module}_bg.wasm")" "$(gzip -9c "dist/${module}_bg.wasm" | wc -c)"
done
printf '\n'
