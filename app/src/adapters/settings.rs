//! Small settings kept in the browser's `localStorage`, on this machine only: a therapist's
//! choices that should outlast a reload (the exoskeleton's column mapping and baud rate).

/// The text stored under `key`, if there is any and storage is allowed.
pub fn load(key: &str) -> Option<String> {
    local_storage()?.get_item(key).ok().flatten()
}

/// Stores `value` under `key`; a browser that refuses storage (private mode, full) keeps the
/// setting for this visit only, which is what the caller's signal already holds.
pub fn save(key: &str, value: &str) {
    if let Some(storage) = local_storage() {
        storage.set_item(key, value).ok();
    }
}

fn local_storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}
