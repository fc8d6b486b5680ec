//! The window's own: the location hash that names the page, and printing.

/// The window's location hash (`#/review`), or `""` when it has none.
pub fn location_hash() -> String {
    web_sys::window()
        .and_then(|window| window.location().hash().ok())
        .unwrap_or_default()
}

/// Opens the browser's print dialog for the page.
pub fn print() {
    if let Some(window) = web_sys::window() {
        window.print().ok();
    }
}
