# Shared by the scripts: run named steps that stop with a clear message on failure.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
. scripts/versions.sh
# Where `cargo install` puts the tools: $CARGO_HOME/bin.
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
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
  local took=$((SECONDS - started))
  printf '    %s: %ss\n' "$name" "$took"
  # Scripts called by scripts share one log, so `make test` can print every step's time at its end.
  if [ -n "${STEP_LOG:-}" ]; then printf '%s\t%s\n' "$took" "$name" >>"$STEP_LOG"; fi
}

# print_step_times: the table of every step logged in $STEP_LOG, and their total.
print_step_times() {
  [ -s "${STEP_LOG:-}" ] || return 0
  printf '\n%8s  %s\n' seconds step
  awk -F '\t' '{ printf "%8d  %s\n", $1, $2; total += $1 } END { printf "%8d  total of the steps\n", total }' "$STEP_LOG"
}

as_root() {
  if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi
}
