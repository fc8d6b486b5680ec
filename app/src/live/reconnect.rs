//! Trying a lost device again: a few attempts with growing pauses, each shown in the device's
//! connection state, before the user is asked to connect it again.

use std::time::Duration;

use leptos::prelude::*;

use super::Connection;
use crate::adapters::clock;

/// The pauses before each automatic attempt; after the last one fails, the user is asked.
pub const PAUSES: [Duration; 4] = [
    Duration::from_millis(500),
    Duration::from_secs(1),
    Duration::from_secs(2),
    Duration::from_secs(4),
];

/// Makes `attempt` after each of [`PAUSES`], with `connection` saying which attempt is under
/// way, until one gives a value. Stops early, with `None`, once `current()` no longer holds (the
/// user connected or disconnected the device meanwhile); `None` too when every attempt failed.
pub async fn reconnect<T, F>(
    connection: RwSignal<Connection>,
    current: impl Fn() -> bool,
    mut attempt: impl FnMut() -> F,
) -> Option<T>
where
    F: Future<Output = Option<T>>,
{
    for (idx, pause) in PAUSES.into_iter().enumerate() {
        connection.try_set(Connection::Reconnecting {
            attempt: idx + 1,
            of: PAUSES.len(),
        });
        clock::sleep(pause).await;
        if !current() {
            return None;
        }
        if let Some(value) = attempt().await {
            return current().then_some(value);
        }
        if !current() {
            return None;
        }
    }
    None
}
