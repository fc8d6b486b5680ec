#!/usr/bin/env bash
# Builds the release app into dist/: cargo, wasm-bindgen, wasm-opt, then the static files.
#
# These are the steps trunk would run; we call them directly because installing trunk takes 10 to
# 17 minutes on 2 cores (docs/design.md, Toolchain), a third of CI's budget, for no output we need.
# Three modules: the page (app/), its model worker (app-worker/), so tract never weighs on the
# page, and the calibration worker (calibrate-worker/), loaded only when a calibration starts.
. "$(dirname "$0")/lib.sh"
RETRY="make dist"
web=${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/web
# Outside the clone, beside the pinned tools: every clone on this machine reuses the results.
opt_cache="$TOOLS_DIR/wasm-opt-cache"
features=(--enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
  --enable-mutable-globals --enable-reference-types --enable-multivalue)

# optimise LEVEL MODULE: wasm-opt at LEVEL in place. Each result is kept under the hash of its
# input (and of binaryen's version and flags) and reused while the module is unchanged, in this
# clone or any other.
optimise() {
  local level=$1 module=$2 key
  key=$(cat "$module" <(printf '%s' "binaryen $BINARYEN_VERSION $level ${features[*]}") | sha256sum | cut -c1-32)
  if [ -f "$opt_cache/$key.wasm" ]; then
    echo "    unchanged since the last build: reusing its wasm-opt output"
    cp "$opt_cache/$key.wasm" "$module"
    return
  fi
  "$WASM_OPT" "$level" "${features[@]}" "$module" -o "$module"
  mkdir -p "$opt_cache"
  find "$opt_cache" -name '*.wasm' -mtime +7 -delete
  cp "$module" "$opt_cache/$key.wasm"
}

step "cargo build app and workers (web profile, wasm32)" \
  cargo build --locked --profile web --target wasm32-unknown-unknown -p handscope-app -p handscope-app-worker \
  -p handscope-calibrate-worker
# The worker at -O1: rustc has optimised it at opt-level 3 already, and on its 16 MB binaryen's
# -O1 takes 86 s where -O3 took 446 s, for a module 2 % larger that gzips 2 % smaller (README,
# Figures). The page, 1.4 MB, gets -O3 in half a minute. The calibration worker, as large, -O1.
for triple in handscope_app:handscope-app:-O3 handscope_worker:handscope_app_worker:-O1 \
  handscope_calibrate:handscope_calibrate_worker:-O1; do
  IFS=: read -r module crate level <<<"$triple"
  step "wasm-bindgen ($module)" wasm-bindgen --target web --no-typescript --out-dir dist \
    --out-name "$module" "$web/$crate.wasm"
  step "wasm-opt $level ($module)" optimise "$level" "dist/${module}_bg.wasm"
done
copy_static() {
  rm -rf dist/assets
  cp -r index.html assets app-worker/worker.js dist/
  cp app/static/main.js app/static/manifest.webmanifest app/static/_headers dist/
  cp calibrate-worker/worker.js dist/calibrate.js
  write_service_worker
}
# The service worker (app/static/sw.js) with the list of every file it keeps for offline use and
# a version that is the hash of their contents: any changed file is a new version.
write_service_worker() {
  local files version
  mapfile -t files < <(cd dist && find . -type f ! -name sw.js ! -name _headers | sed 's|^\./||' | sort)
  version=$(cd dist && sha256sum "${files[@]}" | sha256sum | cut -c1-16)
  local list
  list=$(printf '"%s", ' "${files[@]}")
  sed -e "s|@VERSION@|$version|" -e "s|@FILES@|${list%, }|" app/static/sw.js >dist/sw.js
}
step "copy static files" copy_static
for module in handscope_app handscope_worker handscope_calibrate; do
  printf '\ndist/%s_bg.wasm: %s bytes, %s gzipped' "$module" \
    "$(stat -c %s "dist/${module}_bg.wasm")" "$(gzip -9c "dist/${module}_bg.wasm" | wc -c)"
done
printf '\n'
