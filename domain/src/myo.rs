//! The Myo armband's Bluetooth LE protocol, sans IO: the UUIDs to ask the browser for, the bytes
//! of each command, and the decoding of what the armband sends (docs/design.md, "Myo armband
//! over Bluetooth LE"). The app's Bluetooth adapter only moves these bytes.

use std::fmt;

use handscope_locale::{Arg, Locale, Localize, Message};

use crate::format::args;

/// A 128-bit UUID of the Myo's own services, from its 16-bit short id: the base is
/// `d506XXXX-a904-deb9-4748-2c7f4a124842`.
pub fn uuid(short: u16) -> String {
    format!("d506{short:04x}-a904-deb9-4748-2c7f4a124842")
}

/// The control service, which the armband advertises: the chooser filters on it.
pub const CONTROL_SERVICE: u16 = 0x0001;
/// Firmware version: four little-endian u16 (major, minor, patch, hardware revision).
pub const FIRMWARE_CHARACTERISTIC: u16 = 0x0201;
/// Where commands are written (with response).
pub const COMMAND_CHARACTERISTIC: u16 = 0x0401;
/// The service of the 50 Hz filtered EMG.
pub const FILTERED_EMG_SERVICE: u16 = 0x0004;
/// The 50 Hz filtered, rectified EMG: 17-byte notifications.
pub const FILTERED_EMG_CHARACTERISTIC: u16 = 0x0104;
/// The service of the raw 200 Hz EMG.
pub const RAW_EMG_SERVICE: u16 = 0x0005;
/// The four raw EMG characteristics, each two samples per 16-byte notification.
pub const RAW_EMG_CHARACTERISTICS: [u16; 4] = [0x0105, 0x0205, 0x0305, 0x0405];
/// The standard battery service and its level characteristic (u8 percent, read and notify).
pub const BATTERY_SERVICE: &str = "battery_service";
/// The battery level characteristic's standard name.
pub const BATTERY_LEVEL: &str = "battery_level";

/// Which EMG the armband streams.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EmgMode {
    /// Filtered and rectified, 50 Hz (mode 1, undocumented; what the open clients use).
    Filtered50Hz,
    /// Raw, 200 Hz, for research recordings (mode 3).
    Raw200Hz,
}

impl EmgMode {
    /// Samples per second per channel.
    pub fn rate_hz(self) -> f64 {
        match self {
            EmgMode::Filtered50Hz => 50.0,
            EmgMode::Raw200Hz => 200.0,
        }
    }
}

/// `set_mode`: EMG as asked, IMU data on, classifier off (`01 03 emg imu classifier`).
pub fn set_mode(mode: EmgMode) -> [u8; 5] {
    let emg = match mode {
        EmgMode::Filtered50Hz => 1,
        EmgMode::Raw200Hz => 3,
    };
    [0x01, 0x03, emg, 0x01, 0x00]
}

/// `set_sleep_mode`: never sleep while connected (`09 01 01`).
pub const NEVER_SLEEP: [u8; 3] = [0x09, 0x01, 0x01];

/// `vibrate` for `strength` 1 (short) to 3 (long) (`03 01 t`).
pub fn vibrate(strength: u8) -> [u8; 3] {
    [0x03, 0x01, strength.min(3)]
}

/// Firmware version, as the armband reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Firmware {
    /// Major version.
    pub major: u16,
    /// Minor version.
    pub minor: u16,
    /// Patch.
    pub patch: u16,
    /// Hardware revision.
    pub hardware_rev: u16,
}

impl Firmware {
    /// The version as a reader is shown it, `1.5.1970 (hardware rev. 2)`, in `locale`.
    pub fn text(&self, locale: Locale) -> String {
        let version = format!("{}.{}.{}", self.major, self.minor, self.patch);
        locale.t_args(
            "live-firmware",
            &[
                ("version", Arg::from(version)),
                ("revision", self.hardware_rev.into()),
            ],
        )
    }
}

impl fmt::Display for Firmware {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text(Locale::En))
    }
}

/// A packet that is not what its characteristic sends.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub struct PacketError {
    /// What the packet should have been.
    pub what: &'static str,
    /// Its length.
    pub got: usize,
    /// The length it should have.
    pub expected: usize,
}

impl Localize for PacketError {
    fn message(&self) -> Message {
        Message::with(
            "error-myo-packet",
            &[
                ("what", packet_name(self.what)),
                ("got", args::count(self.got)),
                ("expected", args::count(self.expected)),
            ],
        )
    }
}

handscope_locale::english_display!(PacketError);

/// A packet's name (`PacketError::what`) as a message argument.
fn packet_name(what: &str) -> Arg {
    let id = match what {
        "firmware version" => "error-myo-packet-firmware",
        "battery level" => "error-myo-packet-battery",
        "battery level (0 to 100)" => "error-myo-packet-battery-range",
        "filtered EMG" => "error-myo-packet-filtered-emg",
        "raw EMG" => "error-myo-packet-raw-emg",
        _ => return args::text(what),
    };
    Message::new(id).into()
}

fn check(bytes: &[u8], what: &'static str, expected: usize) -> Result<(), PacketError> {
    if bytes.len() == expected {
        Ok(())
    } else {
        Err(PacketError {
            what,
            got: bytes.len(),
            expected,
        })
    }
}

fn u16_at(bytes: &[u8], idx: usize) -> u16 {
    u16::from_le_bytes([bytes[2 * idx], bytes[2 * idx + 1]])
}

/// Decodes the firmware characteristic.
///
/// Errors when it is not 8 bytes.
pub fn decode_firmware(bytes: &[u8]) -> Result<Firmware, PacketError> {
    check(bytes, "firmware version", 8)?;
    Ok(Firmware {
        major: u16_at(bytes, 0),
        minor: u16_at(bytes, 1),
        patch: u16_at(bytes, 2),
        hardware_rev: u16_at(bytes, 3),
    })
}

/// Decodes a battery level, in percent.
///
/// Errors when it is not one byte, or above 100.
pub fn decode_battery(bytes: &[u8]) -> Result<u8, PacketError> {
    check(bytes, "battery level", 1)?;
    match bytes[0] {
        level @ 0..=100 => Ok(level),
        _ => Err(PacketError {
            what: "battery level (0 to 100)",
            got: 1,
            expected: 1,
        }),
    }
}

/// One 50 Hz filtered EMG packet: eight envelope values (little-endian u16) and a last byte.
///
/// Errors when it is not 17 bytes.
pub fn decode_filtered_emg(bytes: &[u8]) -> Result<[f32; 8], PacketError> {
    check(bytes, "filtered EMG", 17)?;
    Ok(std::array::from_fn(|ch| f32::from(u16_at(bytes, ch))))
}

/// The 50 Hz filtered EMG packet the armband sends for eight envelope values (rounded and held
/// to the u16 scale): what the simulated armband sends.
pub fn encode_filtered_emg(values: &[f32; 8]) -> [u8; 17] {
    let mut bytes = [0; 17];
    for (ch, value) in values.iter().enumerate() {
        let level = value.round().clamp(0.0, f32::from(u16::MAX)) as u16;
        bytes[2 * ch..2 * ch + 2].copy_from_slice(&level.to_le_bytes());
    }
    bytes
}

/// One raw EMG packet: two consecutive samples of eight signed bytes.
///
/// Errors when it is not 16 bytes.
pub fn decode_raw_emg(bytes: &[u8]) -> Result<[[f32; 8]; 2], PacketError> {
    check(bytes, "raw EMG", 16)?;
    Ok(std::array::from_fn(|sample| {
        std::array::from_fn(|ch| f32::from(bytes[8 * sample + ch] as i8))
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_filtered_packet_decodes_to_what_was_encoded() {
        let values = [0.0, 1.0, 2.4, 2.6, 300.0, 65_535.0, 70_000.0, -3.0];
        assert_eq!(
            decode_filtered_emg(&encode_filtered_emg(&values)),
            Ok([0.0, 1.0, 2.0, 3.0, 300.0, 65_535.0, 65_535.0, 0.0])
        );
    }

    #[test]
    fn uuids_and_commands_are_the_armbands() {
        assert_eq!(
            uuid(CONTROL_SERVICE),
            "d5060001-a904-deb9-4748-2c7f4a124842"
        );
        assert_eq!(
            uuid(FILTERED_EMG_CHARACTERISTIC),
            "d5060104-a904-deb9-4748-2c7f4a124842"
        );
        assert_eq!(
            set_mode(EmgMode::Filtered50Hz),
            [0x01, 0x03, 0x01, 0x01, 0x00]
        );
        assert_eq!(set_mode(EmgMode::Raw200Hz), [0x01, 0x03, 0x03, 0x01, 0x00]);
        assert_eq!(NEVER_SLEEP, [0x09, 0x01, 0x01]);
        assert_eq!(vibrate(9), [0x03, 0x01, 0x03]);
    }

    #[test]
    fn packets_decode_little_endian() {
        let mut packet = Vec::new();
        for value in [1u16, 256, 1000, 0, 65535, 7, 8, 9] {
            packet.extend(value.to_le_bytes());
        }
        packet.push(0x80);
        assert_eq!(
            decode_filtered_emg(&packet).unwrap(),
            [1.0, 256.0, 1000.0, 0.0, 65535.0, 7.0, 8.0, 9.0]
        );
        let raw: Vec<u8> = (0..16).map(|b: i8| (b - 8) as u8).collect();
        let [first, second] = decode_raw_emg(&raw).unwrap();
        assert_eq!(first[0], -8.0);
        assert_eq!(second[7], 7.0);
        let firmware = decode_firmware(&[1, 0, 5, 0, 0xb2, 0x07, 2, 0]).unwrap();
        assert_eq!(firmware.to_string(), "1.5.1970 (hardware rev. 2)");
        assert_eq!(decode_battery(&[87]), Ok(87));
    }

    #[test]
    fn a_packet_of_the_wrong_length_is_refused_with_its_length() {
        let error = decode_filtered_emg(&[0; 16]).unwrap_err();
        assert_eq!(
            error.to_string(),
            "a filtered EMG packet has 16 bytes, expected 17"
        );
        assert!(decode_raw_emg(&[0; 17]).is_err());
        assert!(decode_firmware(&[0; 7]).is_err());
        assert!(decode_battery(&[101]).is_err());
        assert!(decode_battery(&[]).is_err());
    }
}
