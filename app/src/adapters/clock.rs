//! The browser's clocks: the monotonic one that times a live session's samples, the wall clock
//! for naming and dating a recording (the computer's local date and time), waiting on the
//! browser's timer, and named points on the page's performance timeline.

/// Seconds since the page loaded, on the browser's monotonic clock: the live session's clock.
pub fn now_secs() -> f64 {
    web_sys::window()
        .and_then(|window| window.performance())
        .map_or(0.0, |performance| performance.now() / 1000.0)
}

/// A named point on the page's performance timeline (`performance.mark`), read by the
/// benchmarks.
pub fn mark(name: &str) {
    if let Some(performance) = web_sys::window().and_then(|window| window.performance()) {
        performance.mark(name).ok();
    }
}

/// The local date `YYYY-MM-DD` and time `HH-MM-SS` now (with dashes, to be part of a file name).
pub fn local_date_time() -> (String, String) {
    let now = js_sys::Date::new_0();
    (
        format!(
            "{:04}-{:02}-{:02}",
            now.get_full_year(),
            now.get_month() + 1,
            now.get_date()
        ),
        format!(
            "{:02}-{:02}-{:02}",
            now.get_hours(),
            now.get_minutes(),
            now.get_seconds()
        ),
    )
}

/// Waits `duration` (on the browser's timer; at least a few milliseconds).
pub async fn sleep(duration: std::time::Duration) {
    let millis = i32::try_from(duration.as_millis()).unwrap_or(i32::MAX);
    let promise = js_sys::Promise::new(&mut |resolve, _reject| {
        if let Some(window) = web_sys::window() {
            window
                .set_timeout_with_callback_and_timeout_and_arguments_0(&resolve, millis)
                .ok();
        }
    });
    wasm_bindgen_futures::JsFuture::from(promise).await.ok();
}
