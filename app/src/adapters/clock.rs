//! The wall clock, for naming and dating a recording (the computer's local date and time), and
//! waiting on the browser's timer.
//! (Sample times are on the session's monotonic clock, `state::now_secs`.)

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
