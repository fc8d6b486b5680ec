#!/usr/bin/env bash
# Makes the app's bundled demo: a simulated patient's online run and an LSTM trained by our trainer
# on the same patient's day-one calibration sequences (the paper's protocol, simulated).
# Then refresh onnxruntime's reference for the new model: python3 scripts/fixtures/demo_model.py
# (onnx, onnxruntime and numpy at the versions it names).
. "$(dirname "$0")/lib.sh"
work=$(mktemp -d)
cargo build --locked --release -p handscope-cli
"$TARGET_DIR"/release/handscope simulate --out "$work" --users 1 --seed 1
mkdir -p "$work/day1"
cp "$work"/user1/day1-*.hsrec "$work/day1/"
"$TARGET_DIR"/release/handscope train --data "$work/day1" --arch lstm --features f --seed 1 --out assets/demo/model.onnx
cp "$work/user1/online.hsrec" assets/demo/online.hsrec
"$TARGET_DIR"/release/handscope predict --model assets/demo/model.onnx assets/demo/online.hsrec --out "$work/estimates.csv"
rm -rf "$work"
