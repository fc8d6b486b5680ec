//! The Myo armband over Web Bluetooth: the chooser, the GATT connection, the commands and the
//! notifications. This file only moves bytes; what they mean is `domain::myo`'s.
//!
//! Every GATT operation is awaited before the next (the browser refuses overlapping ones), writes
//! use `writeValueWithResponse`, and notifications are started with `startNotifications()` (the
//! CCCD descriptor is on Web Bluetooth's blocklist): docs/design.md, "Myo armband over
//! Bluetooth LE".

use std::fmt;
use std::rc::Rc;

use handscope_domain::myo::{self, EmgMode, Firmware};
use handscope_locale::{Arg, Locale, Localize, Message};
use js_sys::{JsString, Uint8Array};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::JsFuture;
use web_sys::{
    BluetoothDevice, BluetoothLeScanFilterInit, BluetoothRemoteGattCharacteristic,
    BluetoothRemoteGattServer, BluetoothRemoteGattService, RequestDeviceOptions,
};

use super::js_message;

/// Why the armband could not be connected; its text is in each language (`Localize`), its
/// `Display` the English one.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BluetoothError {
    /// The browser has no Web Bluetooth (Firefox, Safari, or Chromium on Linux without the
    /// feature flag).
    Unsupported,
    /// The user closed the chooser, or no armband was found.
    NotChosen(String),
    /// The device has no GATT server to connect to.
    NoGattServer,
    /// A step of the connection failed.
    Failed {
        /// What was being done: the id of the message saying it failed.
        step: &'static str,
        /// The browser's message.
        detail: String,
    },
}

impl Localize for BluetoothError {
    fn message(&self) -> Message {
        match self {
            BluetoothError::Unsupported => Message::new("live-bluetooth-unsupported"),
            BluetoothError::NotChosen(detail) => Message::with(
                "live-bluetooth-not-chosen",
                &[("detail", Arg::from(detail.as_str()))],
            ),
            BluetoothError::NoGattServer => Message::new("live-bluetooth-no-gatt-server"),
            BluetoothError::Failed { step, detail } => {
                Message::with(step, &[("detail", Arg::from(detail.as_str()))])
            }
        }
    }
}

impl fmt::Display for BluetoothError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.localize(Locale::En))
    }
}

/// What the armband said when it connected.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmbandInfo {
    /// The device's name, if it has one.
    pub name: Option<String>,
    /// Its firmware, if the characteristic could be read.
    pub firmware: Option<Firmware>,
    /// Its battery level in percent, if it has the battery service.
    pub battery: Option<u8>,
}

/// Where the armband's notifications go; shared, so a reconnection sends them to the same place.
#[derive(Clone)]
pub struct ArmbandHandlers {
    /// Each EMG notification's bytes.
    pub on_emg: Rc<dyn Fn(Vec<u8>)>,
    /// Each battery notification's bytes.
    pub on_battery: Rc<dyn Fn(Vec<u8>)>,
    /// The connection was lost.
    pub on_disconnect: Rc<dyn Fn()>,
}

/// A connected armband; dropping it disconnects and frees its listeners.
pub struct Armband {
    device: BluetoothDevice,
    mode: EmgMode,
    handlers: ArmbandHandlers,
    /// Kept for the connection's life: the browser calls them.
    _listeners: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

impl Drop for Armband {
    fn drop(&mut self) {
        self.device.set_ongattserverdisconnected(None);
        if let Some(server) = self.device.gatt() {
            server.disconnect();
        }
    }
}

/// Whether this browser has Web Bluetooth at all.
pub fn supported() -> bool {
    web_sys::window().is_some_and(|window| window.navigator().bluetooth().is_some())
}

fn failed(step: &'static str) -> impl Fn(JsValue) -> BluetoothError {
    move |error| BluetoothError::Failed {
        step,
        detail: js_message(&error),
    }
}

/// Opens the browser's chooser filtered on the armband's control service, connects, reads the
/// firmware and battery, keeps the armband awake, sets `mode`, and subscribes to its EMG (and
/// battery) notifications, which go to `handlers`. Must be called from a user's click.
///
/// Errors when the browser has no Web Bluetooth, no armband is chosen, or a step fails.
pub async fn connect(
    mode: EmgMode,
    handlers: ArmbandHandlers,
) -> Result<(Armband, ArmbandInfo), BluetoothError> {
    let bluetooth = web_sys::window()
        .and_then(|window| window.navigator().bluetooth())
        .ok_or(BluetoothError::Unsupported)?;
    let filter = BluetoothLeScanFilterInit::new();
    filter.set_services(&[JsString::from(myo::uuid(myo::CONTROL_SERVICE))]);
    let options = RequestDeviceOptions::new();
    options.set_filters(&[filter]);
    let optional = [
        myo::uuid(myo::FILTERED_EMG_SERVICE),
        myo::uuid(myo::RAW_EMG_SERVICE),
        myo::BATTERY_SERVICE.to_owned(),
    ];
    options.set_optional_services(&optional.map(JsString::from));
    let device: BluetoothDevice = JsFuture::from(bluetooth.request_device(&options))
        .await
        .map_err(|error| BluetoothError::NotChosen(js_message(&error)))?
        .unchecked_into();
    let mut armband = Armband {
        device,
        mode,
        handlers,
        _listeners: Vec::new(),
    };
    let info = armband.set_up().await?;
    Ok((armband, info))
}

impl Armband {
    /// Connects again to the same armband after its connection was lost, without the chooser:
    /// the armband is kept awake, the mode set and the notifications subscribed again, to the
    /// same handlers.
    ///
    /// Errors when the armband does not answer or a step fails; it can be tried again.
    pub async fn reconnect(&mut self) -> Result<ArmbandInfo, BluetoothError> {
        self.set_up().await
    }

    /// Connects the GATT server and sets the armband up; the listeners replace the old ones
    /// only once every step has worked.
    async fn set_up(&mut self) -> Result<ArmbandInfo, BluetoothError> {
        let server = self.device.gatt().ok_or(BluetoothError::NoGattServer)?;
        let server: BluetoothRemoteGattServer = JsFuture::from(server.connect())
            .await
            .map_err(failed("live-bluetooth-connecting-failed"))?
            .unchecked_into();

        let control = service(&server, &myo::uuid(myo::CONTROL_SERVICE)).await?;
        let firmware =
            match characteristic(&control, &myo::uuid(myo::FIRMWARE_CHARACTERISTIC)).await {
                Ok(characteristic) => read(&characteristic)
                    .await
                    .ok()
                    .and_then(|bytes| myo::decode_firmware(&bytes).ok()),
                Err(_) => None,
            };
        let command = characteristic(&control, &myo::uuid(myo::COMMAND_CHARACTERISTIC)).await?;
        write(&command, &myo::NEVER_SLEEP, "live-bluetooth-awake-failed").await?;
        write(
            &command,
            &myo::set_mode(self.mode),
            "live-bluetooth-mode-failed",
        )
        .await?;

        let mut listeners = Vec::new();
        let emg_characteristics: Vec<(String, u16)> = match self.mode {
            EmgMode::Filtered50Hz => vec![(
                myo::uuid(myo::FILTERED_EMG_SERVICE),
                myo::FILTERED_EMG_CHARACTERISTIC,
            )],
            EmgMode::Raw200Hz => myo::RAW_EMG_CHARACTERISTICS
                .iter()
                .map(|&id| (myo::uuid(myo::RAW_EMG_SERVICE), id))
                .collect(),
        };
        for (service_uuid, id) in emg_characteristics {
            let emg_service = service(&server, &service_uuid).await?;
            let emg = characteristic(&emg_service, &myo::uuid(id)).await?;
            let on_emg = Rc::clone(&self.handlers.on_emg);
            listeners.push(subscribe(&emg, move |bytes| on_emg(bytes)).await?);
        }

        let mut battery = None;
        if let Ok(battery_service) = service(&server, myo::BATTERY_SERVICE).await
            && let Ok(level) = characteristic(&battery_service, myo::BATTERY_LEVEL).await
        {
            battery = read(&level)
                .await
                .ok()
                .and_then(|bytes| myo::decode_battery(&bytes).ok());
            let on_battery = Rc::clone(&self.handlers.on_battery);
            if let Ok(listener) = subscribe(&level, move |bytes| on_battery(bytes)).await {
                listeners.push(listener);
            }
        }

        let on_disconnect = Rc::clone(&self.handlers.on_disconnect);
        let disconnected = Closure::<dyn FnMut(web_sys::Event)>::new(move |_| on_disconnect());
        self.device
            .set_ongattserverdisconnected(Some(disconnected.as_ref().unchecked_ref()));
        listeners.push(disconnected);
        self._listeners = listeners;
        Ok(ArmbandInfo {
            name: self.device.name(),
            firmware,
            battery,
        })
    }
}

async fn service(
    server: &BluetoothRemoteGattServer,
    uuid: &str,
) -> Result<BluetoothRemoteGattService, BluetoothError> {
    Ok(JsFuture::from(server.get_primary_service_with_str(uuid))
        .await
        .map_err(failed("live-bluetooth-service-failed"))?
        .unchecked_into())
}

async fn characteristic(
    service: &BluetoothRemoteGattService,
    uuid: &str,
) -> Result<BluetoothRemoteGattCharacteristic, BluetoothError> {
    Ok(JsFuture::from(service.get_characteristic_with_str(uuid))
        .await
        .map_err(failed("live-bluetooth-characteristic-failed"))?
        .unchecked_into())
}

async fn read(
    characteristic: &BluetoothRemoteGattCharacteristic,
) -> Result<Vec<u8>, BluetoothError> {
    let view: js_sys::DataView = JsFuture::from(characteristic.read_value())
        .await
        .map_err(failed("live-bluetooth-read-failed"))?
        .unchecked_into();
    Ok(bytes_of(&view))
}

async fn write(
    characteristic: &BluetoothRemoteGattCharacteristic,
    bytes: &[u8],
    step: &'static str,
) -> Result<(), BluetoothError> {
    let promise = characteristic
        .write_value_with_response_with_u8_slice(bytes)
        .map_err(failed(step))?;
    JsFuture::from(promise).await.map_err(failed(step))?;
    Ok(())
}

/// Listens to `characteristic`'s value changes, then starts its notifications.
async fn subscribe(
    characteristic: &BluetoothRemoteGattCharacteristic,
    mut on_value: impl FnMut(Vec<u8>) + 'static,
) -> Result<Closure<dyn FnMut(web_sys::Event)>, BluetoothError> {
    let listener = Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
        let Some(target) = event.target() else {
            return;
        };
        let characteristic: BluetoothRemoteGattCharacteristic = target.unchecked_into();
        if let Some(view) = characteristic.value() {
            on_value(bytes_of(&view));
        }
    });
    characteristic.set_oncharacteristicvaluechanged(Some(listener.as_ref().unchecked_ref()));
    JsFuture::from(characteristic.start_notifications())
        .await
        .map_err(failed("live-bluetooth-subscribe-failed"))?;
    Ok(listener)
}

fn bytes_of(view: &js_sys::DataView) -> Vec<u8> {
    Uint8Array::new_with_byte_offset_and_length(
        &view.buffer(),
        view.byte_offset() as u32,
        view.byte_length() as u32,
    )
    .to_vec()
}
