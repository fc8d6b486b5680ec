// The service worker: keeps one version of the app on this computer, so that it opens and works
// with no network (docs/offline.md). scripts/build-app.sh fills in VERSION (a hash of the
// files) and FILES (every file of dist/); a changed VERSION is a new version to the browser.
const VERSION = "@VERSION@";
const FILES = [@FILES@];
const CACHE = `handscope-${VERSION}`;

self.addEventListener("install", (event) => {
  event.waitUntil(
    (async () => {
      const cache = await caches.open(CACHE);
      // `no-store`: from the server, past the HTTP cache (never an older copy, and no wait on
      // the page fetching the same file at the same time).
      await cache.addAll(FILES.map((file) => new Request(file, { cache: "no-store" })));
      // The first version takes over at once. A later one waits until a page asks for it: the
      // page does when it is the only Handscope tab and has not started yet (app/src/adapters/
      // offline.rs), so no open tab ever mixes two versions' files.
      if (!self.registration.active) await self.skipWaiting();
    })(),
  );
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    (async () => {
      for (const key of await caches.keys()) {
        if (key.startsWith("handscope-") && key !== CACHE) await caches.delete(key);
      }
      await self.clients.claim();
    })(),
  );
});

self.addEventListener("message", (event) => {
  if (event.data === "activate-if-alone") {
    // Every Handscope window of the origin, whichever version runs it. A reloading tab may be
    // listed twice for a moment (the page going and the page coming), so the count is taken
    // again for up to two seconds. The page hears the answer either way.
    event.waitUntil(
      (async () => {
        let alone = false;
        for (let attempt = 0; attempt < 10 && !alone; attempt++) {
          const windows = await self.clients.matchAll({ type: "window", includeUncontrolled: true });
          alone = windows.length <= 1;
          if (!alone) await new Promise((resolve) => setTimeout(resolve, 200));
        }
        event.source?.postMessage({ activating: alone });
        if (alone) await self.skipWaiting();
      })(),
    );
  } else if (event.data === "version") {
    event.source?.postMessage({ version: VERSION });
  }
});

// The app's own files come from the cache; nothing else is the app's (the Content-Security-Policy
// refuses other origins anyway). A file missing from the cache is fetched as usual.
self.addEventListener("fetch", (event) => {
  const { request } = event;
  if (request.method !== "GET" || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(
    (async () => {
      const cache = await caches.open(CACHE);
      const key = request.mode === "navigate" ? "index.html" : request;
      return (await cache.match(key, { ignoreSearch: true })) ?? fetch(request);
    })(),
  );
});
