// The page's only script. It is a file of its own, not inline in index.html, because the
// Content-Security-Policy allows scripts from the origin only (docs/offline.md).
import init from "./handscope_app.js";

// A new version that installed while Handscope was open takes over here, before the app starts
// anything (no worker, no fetch): the waiting service worker agrees when this is the only
// Handscope tab, and the page loads again in the new version. With other tabs open it answers
// no, this version starts, and the app says an update is ready.
async function takeWaitingUpdate() {
  const container = navigator.serviceWorker;
  const registration = await container?.getRegistration();
  if (!registration?.waiting || !container.controller) return false;
  const answer = new Promise((resolve) => {
    container.addEventListener("message", ({ data }) => {
      if (data?.activating === false) resolve(false);
    });
    container.addEventListener("controllerchange", () => resolve(true), { once: true });
    // A service worker that never answers (it went redundant meanwhile) must not stop the app.
    setTimeout(() => resolve(false), 10000);
  });
  container.startMessages();
  registration.waiting.postMessage("activate-if-alone");
  return answer;
}

if (await takeWaitingUpdate()) {
  location.reload();
} else {
  init();
}
