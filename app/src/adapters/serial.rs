//! The exoskeleton over Web Serial: the port chooser, opening the port at a baud rate, a read
//! loop that hands every chunk of bytes on as it arrives, and writing commands. This file only
//! moves bytes; what they mean is `domain::exo`'s (the protocol is in docs/exoskeleton.md).

use std::cell::Cell;
use std::fmt;
use std::rc::Rc;

use handscope_locale::{Arg, Locale, Localize, Message};
use js_sys::Uint8Array;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::{JsFuture, spawn_local};
use web_sys::{
    ReadableStreamDefaultReader, ReadableStreamReadResult, SerialOptions, SerialPort,
    WritableStreamDefaultWriter,
};

use super::js_message;

/// Why the exoskeleton's port could not be used; its text is in each language (`Localize`), its
/// `Display` the English one.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SerialError {
    /// The browser has no Web Serial (Firefox, Safari).
    Unsupported,
    /// The user closed the chooser, or chose no port.
    NotChosen(String),
    /// A step failed; the browser's message says why.
    Failed {
        /// What was being done: the id of the message saying it failed.
        step: &'static str,
        /// The browser's message.
        detail: String,
    },
}

impl Localize for SerialError {
    fn message(&self) -> Message {
        match self {
            SerialError::Unsupported => Message::new("live-serial-unsupported"),
            SerialError::NotChosen(detail) => Message::with(
                "live-serial-not-chosen",
                &[("detail", Arg::from(detail.as_str()))],
            ),
            SerialError::Failed { step, detail } => {
                Message::with(step, &[("detail", Arg::from(detail.as_str()))])
            }
        }
    }
}

impl fmt::Display for SerialError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.localize(Locale::En))
    }
}

/// Where the port's bytes go; shared, so a reopened port sends them to the same place.
#[derive(Clone)]
pub struct PortHandlers {
    /// Each chunk the port delivered, as it arrived.
    pub on_bytes: Rc<dyn Fn(Vec<u8>)>,
    /// The port stopped delivering (unplugged, or a read error): the browser's message, if any.
    /// Not called when the port is closed by dropping [`ExoPort`].
    pub on_end: Rc<dyn Fn(Option<String>)>,
}

/// A port the user chose, with how to open it: kept to open it again after it was lost.
#[derive(Clone)]
pub struct ChosenPort {
    port: SerialPort,
    baud: u32,
    handlers: PortHandlers,
}

/// An open port; dropping it stops the read loop and closes the port.
pub struct ExoPort {
    chosen: ChosenPort,
    reader: ReadableStreamDefaultReader,
    writer: WritableStreamDefaultWriter,
    /// Set when the port is being closed on purpose, so the read loop's end is not a fault.
    closing: Rc<Cell<bool>>,
    /// The USB vendor and product ids the port reports, if it is a USB one.
    usb: Option<(u16, u16)>,
}

impl Drop for ExoPort {
    fn drop(&mut self) {
        self.closing.set(true);
        let (port, reader, writer) = (
            self.chosen.port.clone(),
            self.reader.clone(),
            self.writer.clone(),
        );
        spawn_local(async move {
            // Each step may fail on a port that is already gone; closing goes on regardless.
            JsFuture::from(reader.cancel()).await.ok();
            reader.release_lock();
            writer.release_lock();
            JsFuture::from(port.close()).await.ok();
        });
    }
}

/// Whether this browser has Web Serial at all.
pub fn supported() -> bool {
    web_sys::window().is_some_and(|window| {
        js_sys::Reflect::has(&window.navigator(), &JsValue::from_str("serial")).unwrap_or(false)
    })
}

fn failed(step: &'static str) -> impl Fn(JsValue) -> SerialError {
    move |error| SerialError::Failed {
        step,
        detail: js_message(&error),
    }
}

/// Opens the browser's port chooser, opens the chosen port at `baud` and starts reading; the
/// bytes go to `handlers`. Must be called from a user's click.
///
/// Errors when the browser has no Web Serial, no port is chosen, or the port cannot be opened
/// (in use by another program, or unplugged).
pub async fn connect(baud: u32, handlers: PortHandlers) -> Result<ExoPort, SerialError> {
    if !supported() {
        return Err(SerialError::Unsupported);
    }
    let serial = web_sys::window()
        .ok_or(SerialError::Unsupported)?
        .navigator()
        .serial();
    let port: SerialPort = JsFuture::from(serial.request_port())
        .await
        .map_err(|error| SerialError::NotChosen(js_message(&error)))?
        .unchecked_into();
    ChosenPort {
        port,
        baud,
        handlers,
    }
    .open()
    .await
}

impl ChosenPort {
    /// Opens the port (again: after it was unplugged and plugged back in) and starts reading.
    ///
    /// Errors when the port cannot be opened (gone, or in use by another program).
    pub async fn open(&self) -> Result<ExoPort, SerialError> {
        let port = &self.port;
        let options = SerialOptions::new(self.baud);
        JsFuture::from(port.open(&options))
            .await
            .map_err(failed("live-serial-open-failed"))?;
        let reader: ReadableStreamDefaultReader = port.readable().get_reader().unchecked_into();
        let writer = port
            .writable()
            .get_writer()
            .map_err(failed("live-serial-writer-failed"))?;
        let info = port.get_info();
        let usb = info.get_usb_vendor_id().zip(info.get_usb_product_id());
        let closing = Rc::new(Cell::new(false));
        spawn_local(read_loop(
            reader.clone(),
            Rc::clone(&closing),
            self.handlers.clone(),
        ));
        Ok(ExoPort {
            chosen: self.clone(),
            reader,
            writer,
            closing,
            usb,
        })
    }
}

/// Hands each chunk on until the stream ends or fails; then says so unless the port is being
/// closed on purpose.
async fn read_loop(
    reader: ReadableStreamDefaultReader,
    closing: Rc<Cell<bool>>,
    handlers: PortHandlers,
) {
    let end = loop {
        let result: ReadableStreamReadResult = match JsFuture::from(reader.read()).await {
            Ok(result) => result.unchecked_into(),
            Err(error) => break Some(js_message(&error)),
        };
        if result.get_done().unwrap_or(false) {
            break None;
        }
        if let Some(chunk) = result.get_value().dyn_ref::<Uint8Array>() {
            (handlers.on_bytes)(chunk.to_vec());
        }
    };
    if !closing.get() {
        (handlers.on_end)(end);
    }
}

impl ExoPort {
    /// What the port says about itself, in `locale`, for the diagnostics strip: its USB ids
    /// (when it has them) and the baud rate.
    pub fn description(&self, locale: Locale) -> String {
        // Ids and the baud rate as the device's documentation writes them, not as numbers.
        let baud = Arg::from(self.chosen.baud.to_string());
        match self.usb {
            Some((vendor, product)) => locale.t_args(
                "live-serial-usb",
                &[
                    ("vendor", Arg::from(format!("{vendor:04x}"))),
                    ("product", Arg::from(format!("{product:04x}"))),
                    ("baud", baud),
                ],
            ),
            None => locale.t_args("live-serial-port", &[("baud", baud)]),
        }
    }

    /// The port, to open it again once it is lost.
    pub fn chosen(&self) -> ChosenPort {
        self.chosen.clone()
    }

    /// Writes `bytes` (one command's line) and waits until the port has taken them.
    pub async fn send(&self, bytes: &[u8]) -> Result<(), SerialError> {
        JsFuture::from(self.writer.write_with_chunk(&Uint8Array::from(bytes)))
            .await
            .map_err(failed("live-serial-send-failed"))?;
        Ok(())
    }
}
