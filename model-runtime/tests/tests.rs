//! model-runtime's integration tests: one binary, one module per concern, so that each build
//! (native, and wasm32 in headless Chromium) links tract once.
#![expect(clippy::unwrap_used, reason = "tests fail by panicking")]

#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// Files that are not hand-state models, each refused with a message that says what is wrong.
#[cfg(not(target_arch = "wasm32"))]
mod bad_models;
/// The bundled demo model against onnxruntime, natively and in the browser.
mod demo_model;
/// Every architecture the trainer exports, loaded back and run against a plain forward pass.
#[cfg(not(target_arch = "wasm32"))]
mod export;
/// LSTMs from both of PyTorch's exporters (TorchScript and dynamo) against onnxruntime, natively
/// and in the browser.
mod exporters;
/// The fused LSTM operator against tract's own lowering.
mod lstm_kernel;
/// Models exported by `torch.onnx.export` against onnxruntime (natively).
#[cfg(not(target_arch = "wasm32"))]
mod pytorch;
/// Helpers shared by the modules.
mod support;
/// The PyTorch fixtures in headless Chromium, from the runtime compiled to wasm32.
#[cfg(target_arch = "wasm32")]
mod web;
