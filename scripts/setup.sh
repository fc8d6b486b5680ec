#!/usr/bin/env bash
# Installs what is missing and skips what is there. `setup.sh build`: what building the app needs;
# `setup.sh test`: that plus what the tests need.
. "$(dirname "$0")/lib.sh"
what=${1:-build}

wasm_target() {
  rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
}

cargo_tool() { # cargo_tool BINARY CRATE VERSION [cargo install flags]
  local binary=$1 crate=$2 version=$3
  shift 3
  if "$binary" --version 2>/dev/null | grep -q " $version\$"; then return 0; fi
  echo "installing $crate $version (several minutes on 2 cores)"
  cargo install "$crate" --version "$version" "$@"
}

wasm_bindgen_matches_lock() {
  local locked
  locked=$(grep -A1 '^name = "wasm-bindgen"$' Cargo.lock | sed -n 's/^version = "\(.*\)"/\1/p')
  [ "$locked" = "$WASM_BINDGEN_VERSION" ] || {
    echo "Cargo.lock has wasm-bindgen $locked but scripts/versions.sh pins $WASM_BINDGEN_VERSION" >&2
    return 1
  }
}

binaryen() {
  [ -x "$WASM_OPT" ] && "$WASM_OPT" --version | grep -q "version $BINARYEN_VERSION" && return 0
  mkdir -p "$TOOLS_DIR/binaryen-$BINARYEN_VERSION"
  npm install --no-audit --no-fund --prefix "$TOOLS_DIR/binaryen-$BINARYEN_VERSION" "binaryen@$BINARYEN_VERSION"
}

axe_core() {
  [ -f "$AXE_CORE" ] && return 0
  mkdir -p "$TOOLS_DIR/axe-core-$AXE_CORE_VERSION"
  npm install --no-audit --no-fund --prefix "$TOOLS_DIR/axe-core-$AXE_CORE_VERSION" "axe-core@$AXE_CORE_VERSION"
}

chromium() {
  dpkg -s chromium chromium-driver >/dev/null 2>&1 && return 0
  export DEBIAN_FRONTEND=noninteractive
  as_root apt-get install -y --no-install-recommends chromium chromium-driver ||
    { as_root apt-get update && as_root apt-get install -y --no-install-recommends chromium chromium-driver; }
}

RETRY="make ${what/build/serve}"
step "rust target wasm32-unknown-unknown" wasm_target
step "wasm-bindgen version matches Cargo.lock" wasm_bindgen_matches_lock
# Without --locked: with it, a pinned dependency of 0.2.130 is missing from the registry
# (docs/design.md, "Toolchain"). Without default features: no TLS stack (aws-lc-rs, a C build),
# which only a remote WebDriver over https would need. It brings wasm-bindgen-test-runner, the
# wasm tests' runner, so wasm-pack is not needed.
step "wasm-bindgen-cli $WASM_BINDGEN_VERSION" cargo_tool wasm-bindgen wasm-bindgen-cli "$WASM_BINDGEN_VERSION" --no-default-features
step "binaryen $BINARYEN_VERSION (wasm-opt) from npm" binaryen
if [ "$what" = test ]; then
  step "Debian chromium and chromium-driver" chromium
  step "axe-core $AXE_CORE_VERSION from npm" axe_core
fi
