//! End-to-end tests of the release app in Debian's headless Chromium.
//!
//! They need the built app in `dist/` (`make dist`; `make test` builds it first).

/// Shared helpers: serving the app and opening it in a browser.
mod util;

/// The app shell: loading, navigation, the landing chart, staying on its own origin.
mod shell;

/// The Live page's armband over Chromium's Bluetooth emulation.
mod live;

/// The Live page's exoskeleton over a shim of Web Serial.
mod exoskeleton;

/// The Live page's estimates on the simulated devices, against `handscope predict`; a browser
/// without Web Bluetooth and Web Serial.
mod live_estimates;

/// The Live page's recordings: markers, segments, recovery after a reload, a full IndexedDB.
mod recording;

/// The Calibrate page: a patient's model trained in its worker, validated like the CLI, used.
mod calibrate;

/// The app with no network, its Content-Security-Policy, updates and deleting everything.
mod offline;
/// The Review page: loading, inference in the worker, scores, playback, reloading, CSV
/// folders, a model that crashes the runtime.
mod review;

/// The Progress page: a patient's sessions in order, the CSV export, the printed report,
/// deletion after a confirmation.
mod progress;

/// Every page at 1400×900 and 1024×768, kept as screenshots.
mod layout;

/// Storage that fails: no IndexedDB, a full one.
mod storage;

/// Each page in each of the four languages, the switch remembered, the browser's language
/// followed, the printed report translated.
mod languages;
