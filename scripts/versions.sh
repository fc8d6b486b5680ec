# Pinned tool versions, in one place. wasm-bindgen must equal the wasm-bindgen crate in Cargo.lock.
WASM_BINDGEN_VERSION=0.2.130
# Debian's wasm-opt (binaryen 108) breaks the module (docs/design.md, Toolchain); binaryen 132 from npm works.
BINARYEN_VERSION=132
# axe-core, the accessibility checker the e2e tests inject into every page they reach.
AXE_CORE_VERSION=4.11.0
TOOLS_DIR="${XDG_CACHE_HOME:-$HOME/.cache}/handscope"
WASM_OPT="$TOOLS_DIR/binaryen-$BINARYEN_VERSION/node_modules/.bin/wasm-opt"
AXE_CORE="$TOOLS_DIR/axe-core-$AXE_CORE_VERSION/node_modules/axe-core/axe.min.js"
