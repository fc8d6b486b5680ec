#!/usr/bin/env bash
# The quick lane while developing (`make check`): formatting, clippy natively, the native unit
# tests and the house rules. `make test` runs all of it and everything else.
. "$(dirname "$0")/lib.sh"
STEP_LOG=$(mktemp)
export STEP_LOG
trap 'print_step_times; rm -f "$STEP_LOG"' EXIT
RETRY="make check"
step "cargo fmt --check" cargo fmt --all -- --check
step "clippy (native)" cargo clippy --locked --all-targets --test e2e -- -D warnings
step "native unit tests and the house rules" cargo test --locked --lib --bins --test tidy
