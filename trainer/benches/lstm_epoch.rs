//! Trains the paper's LSTM on one simulated user's 6 training sequences (feature set f) and prints
//! seconds per epoch, seconds to early stop and the validation loss. Beside it, in the same run:
//! the same training compiled to wasm32 and run in Node, when `$HANDSCOPE_WASM_TRAINER` names
//! the `wasm-bindgen --target nodejs` build of `tests/wasm-bench`; and, when `python3` has torch,
//! the same architecture in PyTorch (1 thread) from the same initial weights on the same windows,
//! batches and optimiser. It prints the ratios. The MLP is timed too.
//!
//! Run: `make bench` (builds the wasm), or `cargo bench -p handscope-trainer` for native and
//! PyTorch only.

mod shared {
    pub mod simulated_user;
}

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use handscope_trainer::Sequence;
use handscope_trainer::dataset::labelled_rows;
use handscope_trainer::lstm::{Batch, Lstm, LstmConfig, TbpttPlan};
use handscope_trainer::mlp::{Mlp, MlpConfig};
use serde_json::json;
use shared::simulated_user::{paper_lstm, simulated_user};

/// One row of the printed table.
struct Row {
    model: &'static str,
    implementation: &'static str,
    epochs: usize,
    total_secs: f64,
    val_loss: f64,
    test_mse: f64,
    /// Validation loss after each of the first epochs, to see where runs part.
    first_val: Vec<f64>,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (train, test) = simulated_user()?;
    let n_frames: usize = train.iter().map(Sequence::n_frames).sum();
    println!(
        "one simulated user: {} training sequences, {n_frames} frames",
        train.len()
    );
    let (config, plan, initial) = paper_lstm(&train)?;
    let mut rows = Vec::new();

    let start = Instant::now();
    let (lstm, report) = initial.clone().train(&config, &plan, &mut |_| {});
    rows.push(Row {
        model: "LSTM 2×32",
        implementation: "handscope (Rust, f32)",
        epochs: report.val_loss.len(),
        total_secs: start.elapsed().as_secs_f64(),
        val_loss: report.best_val_loss(),
        test_mse: lstm.loss(&test),
        first_val: report.val_loss.iter().copied().take(FIRST_EPOCHS).collect(),
    });
    if let Some(wasm) = wasm_in_node()? {
        rows.push(wasm);
    }
    if let Some(torch) = pytorch(&config, &plan, &initial, &test)? {
        rows.push(torch);
    }

    let start = Instant::now();
    let (mlp, mlp_report) = Mlp::fit(&MlpConfig::default(), &labelled_rows(&train)?, 0)?;
    let test_mse = mse(&test, |s| mlp.predict(&s.imputed_features()));
    rows.push(Row {
        model: "MLP 2×100",
        implementation: "handscope (Rust, f32)",
        epochs: mlp_report.loss_curve.len(),
        total_secs: start.elapsed().as_secs_f64(),
        val_loss: *mlp_report.loss_curve.last().unwrap_or(&f64::NAN),
        test_mse,
        first_val: Vec::new(),
    });
    print_table(&rows);
    Ok(())
}

/// Mean squared error over both targets of every labelled frame.
fn mse(sequences: &[Sequence], predict: impl Fn(&Sequence) -> Vec<[f32; 2]>) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for sequence in sequences {
        for (pred, y) in predict(sequence).iter().zip(sequence.targets()) {
            for k in 0..2 {
                if y[k].is_finite() {
                    sum += f64::from(pred[k] - y[k]).powi(2);
                    n += 1;
                }
            }
        }
    }
    sum / n as f64
}

/// How many epochs' validation losses the table's footnote compares.
const FIRST_EPOCHS: usize = 5;

/// The first validation losses of a run's JSON (`val_loss`, a list).
fn first_val(result: &serde_json::Value) -> Vec<f64> {
    result["val_loss"]
        .as_array()
        .map(|losses| {
            losses
                .iter()
                .take(FIRST_EPOCHS)
                .map(|v| v.as_f64().unwrap_or(f64::NAN))
                .collect()
        })
        .unwrap_or_default()
}

/// The same training in wasm32 under Node, or `None` when `$HANDSCOPE_WASM_TRAINER` is unset.
fn wasm_in_node() -> Result<Option<Row>, Box<dyn std::error::Error>> {
    let Some(module) = std::env::var_os("HANDSCOPE_WASM_TRAINER") else {
        println!("HANDSCOPE_WASM_TRAINER unset: wasm run skipped (make bench sets it)");
        return Ok(None);
    };
    if !Path::new(&module).is_file() {
        return Err(format!("no wasm-bindgen module at HANDSCOPE_WASM_TRAINER={module:?}").into());
    }
    let output = Command::new("node")
        .args([
            "-e",
            "console.log(require(process.argv[1]).bench_lstm_training())",
        ])
        .arg(&module)
        .output()?;
    if !output.status.success() {
        return Err(format!(
            "the wasm run failed: {}",
            String::from_utf8_lossy(&output.stderr)
        )
        .into());
    }
    let version = Command::new("node").arg("--version").output()?;
    let result: serde_json::Value = serde_json::from_slice(&output.stdout)?;
    let number = |key: &str| result[key].as_f64().unwrap_or(f64::NAN);
    println!(
        "wasm32 in Node {}",
        String::from_utf8_lossy(&version.stdout).trim()
    );
    Ok(Some(Row {
        model: "LSTM 2×32",
        implementation: "handscope in wasm32 (Node, simd128)",
        epochs: number("epochs") as usize,
        total_secs: number("secs"),
        val_loss: number("best_val"),
        test_mse: number("test_mse"),
        first_val: first_val(&result),
    }))
}

fn batch_json(batch: &Batch) -> serde_json::Value {
    let y: Vec<f32> = batch
        .y
        .iter()
        .flatten()
        .map(|v| if v.is_finite() { *v } else { 0.0 })
        .collect();
    let mask: Vec<u8> = batch
        .y
        .iter()
        .flatten()
        .map(|v| u8::from(v.is_finite()))
        .collect();
    json!({ "n_lanes": batch.n_lanes, "x": batch.x, "y": y, "mask": mask })
}

/// Trains the same network in PyTorch, or `None` when torch is not importable.
fn pytorch(
    config: &LstmConfig,
    plan: &TbpttPlan,
    initial: &Lstm,
    test: &[Sequence],
) -> Result<Option<Row>, Box<dyn std::error::Error>> {
    let available = Command::new("python3")
        .args(["-c", "import torch"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !available {
        println!("python3 has no torch: PyTorch comparison skipped");
        return Ok(None);
    }
    let dir = std::env::temp_dir().join("handscope-lstm-bench");
    std::fs::create_dir_all(&dir)?;
    let weights: serde_json::Map<String, serde_json::Value> = initial
        .to_pytorch_layout()
        .into_iter()
        .map(|(name, values)| (name, json!(values)))
        .collect();
    let data = json!({
        "n_in": initial.shape().n_in, "hidden": config.hidden, "n_layers": config.n_layers,
        "lr": config.adam.learning_rate, "max_epochs": config.max_epochs, "patience": config.patience,
        "weights": weights,
        "batches": plan.batches.iter().map(batch_json).collect::<Vec<_>>(),
        "validation": batch_json(&plan.validation),
        "test": batch_json(&Batch::from_sequences(test)),
    });
    let (data_path, script_path) = (dir.join("windows.json"), dir.join("train.py"));
    std::fs::write(&data_path, data.to_string())?;
    std::fs::write(&script_path, PYTORCH_SCRIPT)?;
    let output = Command::new("python3")
        .arg(&script_path)
        .arg(&data_path)
        .output()?;
    if !output.status.success() {
        println!(
            "PyTorch run failed: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        return Ok(None);
    }
    let result: serde_json::Value = serde_json::from_slice(&output.stdout)?;
    let number = |key: &str| result[key].as_f64().unwrap_or(f64::NAN);
    Ok(Some(Row {
        model: "LSTM 2×32",
        implementation: "PyTorch 1 thread (f32)",
        epochs: number("epochs") as usize,
        total_secs: number("secs"),
        val_loss: number("best_val"),
        test_mse: number("test_mse"),
        first_val: first_val(&result),
    }))
}

fn print_table(rows: &[Row]) {
    println!();
    println!(
        "| model | implementation | epochs | s / epoch | s to stop | best val loss | test MSE |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|");
    for row in rows {
        println!(
            "| {} | {} | {} | {:.3} | {:.1} | {:.4} | {:.4} |",
            row.model,
            row.implementation,
            row.epochs,
            row.total_secs / row.epochs.max(1) as f64,
            row.total_secs,
            row.val_loss,
            row.test_mse
        );
    }
    let per_epoch = |r: &Row| r.total_secs / r.epochs.max(1) as f64;
    let find = |prefix: &str| rows.iter().find(|r| r.implementation.starts_with(prefix));
    if let Some(ours) = find("handscope (Rust") {
        println!();
        if let Some(wasm) = find("handscope in wasm32") {
            println!(
                "wasm32 / native: {:.2}× the time per epoch, {:.2}× the time to stop, {:.2}× the \
                 best validation loss",
                per_epoch(wasm) / per_epoch(ours),
                wasm.total_secs / ours.total_secs,
                wasm.val_loss / ours.val_loss
            );
        }
        if let Some(torch) = find("PyTorch") {
            println!(
                "Rust / PyTorch: {:.2}× the time per epoch, {:.2}× the time to stop, {:.2}× the \
                 best validation loss",
                per_epoch(ours) / per_epoch(torch),
                ours.total_secs / torch.total_secs,
                ours.val_loss / torch.val_loss
            );
        }
    }
    println!();
    for row in rows.iter().filter(|r| !r.first_val.is_empty()) {
        let losses: Vec<String> = row.first_val.iter().map(|v| format!("{v:.5}")).collect();
        println!(
            "validation loss after epochs 1–{FIRST_EPOCHS}, {}: {}",
            row.implementation,
            losses.join(", ")
        );
    }
    println!("(MLP: the val column is scikit-learn's final training loss, 0.5·MSE + penalty)");
}

/// The same training loop in PyTorch: lanes' states carried and detached between windows,
/// masked MSE, Adam, early stopping on the validation batch with the best weights kept.
const PYTORCH_SCRIPT: &str = r#"
import json, sys, time
import torch
torch.set_num_threads(1)
d = json.load(open(sys.argv[1]))
n_in, h, L = d["n_in"], d["hidden"], d["n_layers"]

class Net(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.lstm = torch.nn.LSTM(n_in, h, L)
        self.head = torch.nn.Linear(h, 2)
    def forward(self, x, state):
        out, state = self.lstm(x, state)
        return self.head(out), state

net = Net()
with torch.no_grad():
    for name, p in net.named_parameters():
        p.copy_(torch.tensor(d["weights"][name]).reshape(p.shape))

def tensors(b):
    lanes = b["n_lanes"]
    x = torch.tensor(b["x"]).reshape(-1, lanes, n_in)
    y = torch.tensor(b["y"]).reshape(-1, lanes, 2)
    m = torch.tensor(b["mask"], dtype=torch.float32).reshape(-1, lanes, 2)
    return x, y, m, lanes

batches = [tensors(b) for b in d["batches"]]
val, test = tensors(d["validation"]), tensors(d["test"])
opt = torch.optim.Adam(net.parameters(), lr=d["lr"])

def loss_of(x, y, m, lanes):
    zeros = torch.zeros(L, lanes, h)
    with torch.no_grad():
        pred, _ = net(x, (zeros, zeros.clone()))
        return float((((pred - y) ** 2) * m).sum() / m.sum())

best, best_epoch, best_state, epochs, val_losses = float("inf"), 0, None, 0, []
start = time.perf_counter()
for epoch in range(d["max_epochs"]):
    lanes = batches[0][3]
    state = (torch.zeros(L, lanes, h), torch.zeros(L, lanes, h))
    for x, y, m, _ in batches:
        if m.sum() == 0:
            continue
        pred, state = net(x, state)
        loss = (((pred - y) ** 2) * m).sum() / m.sum()
        opt.zero_grad()
        loss.backward()
        opt.step()
        state = (state[0].detach(), state[1].detach())
    epochs += 1
    v = loss_of(*val)
    val_losses.append(v)
    if v < best or epoch == 0:
        best, best_epoch = v, epoch
        best_state = {k: t.clone() for k, t in net.state_dict().items()}
    elif epoch - best_epoch >= d["patience"]:
        break
secs = time.perf_counter() - start
net.load_state_dict(best_state)
print(json.dumps({"secs": secs, "epochs": epochs, "best_val": best, "best_epoch": best_epoch,
                  "test_mse": loss_of(*test), "val_loss": val_losses}))
"#;
