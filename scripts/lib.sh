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

# Every process a run starts inherits HANDSCOPE_RUN, so the run can find the ones that outlive it
# (a browser the tests did not end, a static server, Node) wherever they were reparented.
# The end-to-end browsers name their profiles after it too (tests/src/browser.rs).
track_processes() {
  HANDSCOPE_RUN="$$-$(date +%s%N)"
  export HANDSCOPE_RUN
}

# leftovers: fails, naming each, when a process of this run (other than this shell) is still
# running or a browser profile of this run is still in the temp folder;
# kills and removes them, so a failed check leaves the machine clean for the next run. Only bash
# builtins read /proc, so the check starts no process of its own that it could find.
leftovers() {
  local found=0 proc pid vars args
  for proc in /proc/[0-9]*; do
    pid=${proc#/proc/}
    [ "$pid" = $$ ] || [ "$pid" = "$BASHPID" ] && continue
    mapfile -d '' -t vars 2>/dev/null <"$proc/environ" || vars=()
    mapfile -d '' -t args 2>/dev/null <"$proc/cmdline" || args=()
    # Chromium's zygote-forked helpers do not keep the environment; they name the profile.
    [[ " ${vars[*]} " == *" HANDSCOPE_RUN=$HANDSCOPE_RUN "* ||
      "${args[*]}" == *"handscope-e2e-$HANDSCOPE_RUN-"* ]] || continue
    printf 'left running: pid %s: %.160s\n' "$pid" "${args[*]}" >&2
    kill -KILL "$pid" 2>/dev/null || true
    found=1
  done
  local profile
  for profile in "${TMPDIR:-/tmp}/handscope-e2e-$HANDSCOPE_RUN-"*; do
    [ -e "$profile" ] || continue
    printf 'left behind: browser profile %s\n' "$profile" >&2
    rm -rf "$profile"
    found=1
  done
  return "$found"
}
