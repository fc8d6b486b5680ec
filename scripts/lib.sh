# Shared by the scripts: run named steps that stop with a clear message on failure.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
. scripts/versions.sh
export PATH="$HOME/.cargo/bin:$PATH"
# Where cargo puts what it builds: target/ unless CARGO_TARGET_DIR says otherwise.
TARGET_DIR=${CARGO_TARGET_DIR:-target}

# step NAME COMMAND...: runs COMMAND, and on failure names the step and how to retry it.
step() {
  local name=$1
  shift
  printf '\n==> %s\n' "$name"
  local started=$SECONDS
  if ! "$@"; then
    printf '\nerror: step "%s" failed.\n  command: %s\n  retry:   %s\n' "$name" "$*" "${RETRY:-$*}" >&2
    exit 1
  fi
  printf '    %s: %ss\n' "$name" "$((SECONDS - started))"
}

as_root() {
  if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi
}
