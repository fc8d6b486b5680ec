//! Inference speed of the paper's LSTM natively: tract per frame (streaming) and over a 180 s
//! recording (9,000 frames at 50 Hz) in one batch, beside onnxruntime on the same file and input
//! when Python's onnxruntime is installed. Run with `cargo bench -p handscope-model-runtime`.
#![expect(clippy::unwrap_used, reason = "a benchmark fails by panicking")]

use std::hint::black_box;
use std::process::Command;
use std::time::Instant;

use handscope_model_runtime::{HandStateModel, LstmKernel, ModelMetadata};

const MODEL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/lstm_states.onnx");
const N_FEATURES: usize = 10;
const N_FRAMES: usize = 9_000;

fn main() {
    let bytes = std::fs::read(MODEL).unwrap();
    println!("| runtime | load (ms) | one frame, streaming (µs) | 9,000 frames, batch (ms) |");
    println!("|---|---|---|---|");
    for (name, kernel) in [
        (
            "tract 0.23.10 + our fused LSTM (this crate)",
            LstmKernel::Fused,
        ),
        ("tract 0.23.10, its own LSTM", LstmKernel::Tract),
    ] {
        let (load_ms, frame_us, batch_ms) = time(&bytes, kernel);
        println!("| {name} | {load_ms:.1} | {frame_us:.1} | {batch_ms:.1} |");
    }
    match onnxruntime_peer() {
        Ok(row) => println!("{row}"),
        Err(reason) => println!("| onnxruntime (Python) | not run: {reason} | | |"),
    }
}

/// Load time, one streamed frame and the 9,000-frame batch with `kernel` running the LSTM.
fn time(bytes: &[u8], kernel: LstmKernel) -> (f64, f64, f64) {
    let started = Instant::now();
    let metadata = ModelMetadata::identity(N_FEATURES, 50.0);
    let model = HandStateModel::from_bytes_using(bytes, Some(metadata), kernel).unwrap();
    let load_ms = started.elapsed().as_secs_f64() * 1e3;
    let frames: Vec<f32> = (0..N_FRAMES * N_FEATURES)
        .map(|idx| ((idx as f32) * 0.37).sin())
        .collect();

    let mut streamer = model.streamer().unwrap();
    frames.chunks(N_FEATURES).take(200).for_each(|frame| {
        black_box(streamer.step(frame).unwrap());
    });
    streamer.reset();
    let started = Instant::now();
    frames.chunks(N_FEATURES).for_each(|frame| {
        black_box(streamer.step(frame).unwrap());
    });
    let frame_us = started.elapsed().as_secs_f64() * 1e6 / N_FRAMES as f64;

    model.run_batch(&frames).unwrap();
    let runs = 5;
    let started = Instant::now();
    (0..runs).for_each(|_| {
        black_box(model.run_batch(&frames).unwrap());
    });
    let batch_ms = started.elapsed().as_secs_f64() * 1e3 / runs as f64;
    (load_ms, frame_us, batch_ms)
}

/// The same measurement with Python's onnxruntime, one thread, as a table row.
fn onnxruntime_peer() -> Result<String, String> {
    let script = format!(
        r#"
import time, numpy as np, onnxruntime as ort
opts = ort.SessionOptions(); opts.intra_op_num_threads = 1; opts.inter_op_num_threads = 1
t = time.perf_counter(); s = ort.InferenceSession("{MODEL}", opts, providers=["CPUExecutionProvider"])
load = (time.perf_counter() - t) * 1e3
x = np.sin(np.arange({N_FRAMES} * {N_FEATURES}, dtype=np.float32) * np.float32(0.37)).reshape(1, {N_FRAMES}, {N_FEATURES})
h = np.zeros((2, 1, 32), np.float32); c = np.zeros((2, 1, 32), np.float32)
for i in range(200): _, h, c = s.run(None, {{"x": x[:, i:i+1], "h0": h, "c0": c}})
t = time.perf_counter()
for i in range({N_FRAMES}): _, h, c = s.run(None, {{"x": x[:, i:i+1], "h0": h, "c0": c}})
frame = (time.perf_counter() - t) * 1e6 / {N_FRAMES}
z = np.zeros((2, 1, 32), np.float32); s.run(None, {{"x": x, "h0": z, "c0": z}})
t = time.perf_counter()
for _ in range(5): s.run(None, {{"x": x, "h0": z, "c0": z}})
batch = (time.perf_counter() - t) * 1e3 / 5
print(f"| onnxruntime {{ort.__version__}} (Python, 1 thread) | {{load:.1f}} | {{frame:.1f}} | {{batch:.1f}} |")
"#
    );
    let output = Command::new("python3")
        .arg("-c")
        .arg(script)
        .output()
        .map_err(|error| error.to_string())?;
    if !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        return Err(stderr.lines().last().unwrap_or("python3 failed").to_owned());
    }
    Ok(String::from_utf8_lossy(&output.stdout).trim().to_owned())
}
