#!/usr/bin/env bash
# Fails when a crate depends on what its layer forbids (docs/design.md, Layers), natively and for wasm32.
. "$(dirname "$0")/lib.sh"
status=0
forbid() { # forbid CRATE TARGET PATTERN [cargo tree flags]
  local found
  found=$(cargo tree --locked -p "$1" -e normal --target "$2" --prefix none --format '{p}' "${@:4}" |
    grep -E "^($3) " | sort -u || true)
  if [ -n "$found" ]; then
    printf '%s (%s) must not depend on:\n%s\n' "$1" "$2" "$found" >&2
    status=1
  fi
}
host=$(rustc -vV | sed -n 's/^host: //p')
for target in "$host" wasm32-unknown-unknown; do
  forbid handscope-domain "$target" 'leptos|leptos_.*|tract-.*|plotters-canvas|plotters-svg|plotters-bitmap|gloo-.*'
  # plotters itself measures text through web-sys on wasm32; the domain must not use it directly.
  forbid handscope-domain "$target" 'web-sys|js-sys|wasm-bindgen' --depth 1
  forbid handscope-model-runtime "$target" 'leptos|leptos_.*|web-sys|gloo-.*'
  forbid handscope-trainer "$target" 'leptos|leptos_.*'
  # tract only through model-runtime, which writes the model files; web-sys only through
  # plotters' text layout on wasm32, as for the domain.
  forbid handscope-trainer "$target" 'tract-.*|web-sys|js-sys|wasm-bindgen' --depth 1
done
forbid handscope-cli "$host" 'leptos|leptos_.*|web-sys'
exit $status
