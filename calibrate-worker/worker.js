// The Web Worker that calibrates a patient's model for the Calibrate page. The messages are
// defined in domain/src/calibration_protocol.rs; calibrate-worker/src/lib.rs answers them. This
// script only moves them: in {request, names, files}, out progress {reply} and the last
// {reply, model?} (the ONNX file transferred), or {crashed} when the wasm instance trapped.
// The page ends this worker to cancel.
import init, { calibrate } from "./handscope_calibrate.js";

const ready = init();

self.onmessage = async ({ data }) => {
  await ready;
  try {
    const progress = (reply) => self.postMessage({ reply });
    const files = data.files.map((buffer) => new Uint8Array(buffer));
    const answer = calibrate(data.request, data.names, files, progress);
    self.postMessage(answer, answer.model ? [answer.model.buffer] : []);
  } catch (error) {
    // Rust returns its failures as replies, so this is a trap (a panic: wasm32 does not unwind).
    self.postMessage({ crashed: String(error?.message ?? error) });
    self.close();
  }
};
