// The Web Worker that runs models for the app. The messages are defined in one place,
// domain/src/worker_protocol.rs; app-worker/src/lib.rs answers them. This script only moves them:
// in {id, request, bytes}, out {id, reply, times?, estimates?} (typed arrays transferred),
// {id, crashed} when the wasm instance trapped, and {started} once the module has loaded.
import init, { handle } from "./handscope_worker.js";

const ready = init();
// The page holds its requests until this arrives, and replaces a worker that never says it.
ready.then(() => self.postMessage({ started: true }));

self.onmessage = async ({ data }) => {
  await ready;
  const { id } = data;
  try {
    const progress = (reply) => self.postMessage({ id, reply });
    const answer = handle(data.request, new Uint8Array(data.bytes), progress);
    const arrays = [answer.times, answer.estimates].filter(Boolean);
    self.postMessage({ id, ...answer }, arrays.map((array) => array.buffer));
  } catch (error) {
    // Rust returns its failures as replies, so this is a trap (a panic: wasm32 does not unwind).
    // The instance may be broken: say so and close; the page starts a fresh worker
    // (app/src/adapters/worker.rs).
    self.postMessage({ id, crashed: String(error?.message ?? error) });
    self.close();
  }
};
