//! The end-to-end harness: the built app served on loopback, Debian's Chromium driven over
//! WebDriver BiDi.
//!
//! BiDi, not classic WebDriver or CDP, because it is the one protocol that gives us everything the
//! later tests need in one connection: console and network events, preload scripts (the
//! `navigator.serial` shim) and Chromium's Bluetooth emulation (docs/design.md, Testing in a real browser). The client is a plain
//! WebSocket with JSON messages; no browser is ever downloaded.

pub mod axe;
pub mod bidi;
pub mod browser;
pub mod server;
