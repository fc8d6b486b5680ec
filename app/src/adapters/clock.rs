//! The wall clock, for naming and dating a recording: the computer's local date and time.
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
