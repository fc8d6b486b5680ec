// The Web Worker that runs models for the app (app-worker/src/lib.rs does the work).
// Messages in: {id, kind: "model", bytes} and {id, kind: "estimate", name, bytes}, bytes an
// ArrayBuffer the page transferred. Messages out: {id, kind: "progress", done, total},
// {id, kind: "model", summary}, {id, kind: "estimates", times, estimates, scores} (typed arrays,
// transferred) and {id, kind: "error", message, crashed}.
import init, { load_model, estimate } from "./handscope_worker.js";

const ready = init();

self.onmessage = async ({ data }) => {
  await ready;
  const { id, kind } = data;
  try {
    if (kind === "model") {
      self.postMessage({ id, kind, summary: load_model(new Uint8Array(data.bytes)) });
    } else if (kind === "estimate") {
      const progress = (done, total) => self.postMessage({ id, kind: "progress", done, total });
      const result = estimate(data.name, new Uint8Array(data.bytes), progress);
      const arrays = [result.times, result.estimates, result.scores];
      self.postMessage({ id, kind: "estimates", ...result }, arrays.map((array) => array.buffer));
    }
  } catch (error) {
    // A Rust panic ends as a trap (wasm32 does not unwind): this instance may be left broken, so
    // say so and close; the page starts a fresh worker (app/src/adapters/worker.rs).
    const crashed = error instanceof WebAssembly.RuntimeError;
    self.postMessage({ id, kind: "error", message: String(error?.message ?? error), crashed });
    if (crashed) self.close();
  }
};
