//! `session.csv`: whose session a directory of per-stream files holds, and when it was recorded.
//!
//! One fact per row under the header `key,value` (docs/csv.md): `patient`, `date`, `session`,
//! `hand`, `notes`, and for each stream `<stream>_device` and `<stream>_firmware` (`emg_device`,
//! …). A row with an unknown key, a key given twice, a date that is no date or a hand that is
//! neither `left` nor `right` is skipped with a warning that names it, like any bad row.

use std::io::Read;

use super::rows::{Warnings, field_count, for_each_row};
use super::{CsvError, MAX_ROWS};
use crate::format::{ImportWarning, args};
use crate::recording::{Hand, Metadata};
use crate::session_date::SessionDate;
use crate::stream::StreamKind;
use handscope_locale::{Arg, Message};

/// The header of a session file.
pub const SESSION_HEADER: [&str; 2] = ["key", "value"];

/// The keys of a session file, in the order the docs list them.
pub const SESSION_KEYS: [&str; 11] = [
    "patient",
    "date",
    "session",
    "hand",
    "notes",
    "emg_device",
    "emg_firmware",
    "exo_device",
    "exo_firmware",
    "tracker_device",
    "tracker_firmware",
];

/// Reads a session file into the metadata it states; what it does not state stays empty.
///
/// Errs as the stream readers do (a wrong header, no valid row).
pub fn read_session_csv(reader: impl Read) -> Result<(Metadata, Vec<ImportWarning>), CsvError> {
    let mut metadata = Metadata::default();
    let mut seen: Vec<String> = Vec::new();
    let warnings = for_each_row(
        reader,
        &SESSION_HEADER,
        MAX_ROWS,
        |_, fields, _: &mut Warnings| {
            let &[key, value] = fields else {
                return Err(field_count(fields.len(), &SESSION_HEADER, false));
            };
            if seen.iter().any(|k| k == key) {
                return Err(Message::new("error-import-key-twice").arg("key", args::debug(key)));
            }
            set(&mut metadata, key, value)?;
            seen.push(key.to_owned());
            Ok(())
        },
    )?;
    if seen.is_empty() {
        return Err(warnings.nothing_valid("session facts"));
    }
    Ok((metadata, warnings.finish()))
}

fn set(metadata: &mut Metadata, key: &str, value: &str) -> Result<(), Message> {
    match key {
        "patient" => metadata.patient = value.to_owned(),
        "session" => metadata.session = value.to_owned(),
        "notes" => metadata.notes = value.to_owned(),
        "date" => {
            let date = SessionDate::parse(value);
            if !date.is_known() {
                return Err(
                    Message::new("error-import-session-date").arg("value", args::debug(value))
                );
            }
            metadata.date = date.canonical();
        }
        "hand" => {
            metadata.hand = Some(Hand::from_name(value).ok_or_else(|| {
                Message::new("error-import-session-hand").arg("value", args::debug(value))
            })?);
        }
        _ => {
            let device = key.split_once('_').and_then(|(stream, field)| {
                StreamKind::ALL
                    .into_iter()
                    .find(|kind| kind.name() == stream)
                    .map(|kind| (kind, field))
            });
            match device {
                Some((kind, "device")) => {
                    metadata.devices.entry(kind).or_default().name = value.to_owned()
                }
                Some((kind, "firmware")) => {
                    metadata.devices.entry(kind).or_default().firmware = value.to_owned();
                }
                _ => {
                    return Err(Message::new("error-import-session-key")
                        .arg("key", args::debug(key))
                        .arg("keys", Arg::Text(SESSION_KEYS.join(", "))));
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recording::Device;

    fn read(text: &str) -> (Metadata, Vec<String>) {
        let (metadata, warnings) = read_session_csv(text.as_bytes()).unwrap();
        (metadata, warnings.iter().map(ToString::to_string).collect())
    }

    #[test]
    fn reads_every_key() {
        let (metadata, warnings) = read(
            "# rig B\nkey,value\npatient,P07\ndate,2026-03-02\nsession,seq 4\nhand,left\n\
             notes,\"tired, asked to stop early\"\nemg_device,Myo\nemg_firmware,1.5.1970\n\
             exo_device,soft glove v2\ntracker_device,Meta Quest 3\n",
        );
        assert!(warnings.is_empty(), "{warnings:?}");
        assert_eq!(metadata.patient, "P07");
        assert_eq!(metadata.date, "2026-03-02");
        assert_eq!(metadata.session, "seq 4");
        assert_eq!(metadata.hand, Some(Hand::Left));
        assert_eq!(metadata.notes, "tired, asked to stop early");
        assert_eq!(
            metadata.devices[&StreamKind::Emg],
            Device {
                name: "Myo".to_owned(),
                firmware: "1.5.1970".to_owned()
            }
        );
        assert_eq!(metadata.devices[&StreamKind::Tracker].name, "Meta Quest 3");
        assert_eq!(metadata.devices.len(), 3);
    }

    #[test]
    fn a_numbered_day_is_written_one_way() {
        assert_eq!(read("key,value\ndate,Day_03\n").0.date, "day 3");
    }

    #[test]
    fn bad_rows_are_skipped_with_their_reason() {
        let (metadata, warnings) = read(
            "key,value\npatient,P07\npatient,P08\ndate,2026-02-30\nhand,both\npatiant,P09\n\
             emg_serial,123\n",
        );
        assert_eq!(metadata.patient, "P07");
        assert_eq!(metadata.date, "");
        assert_eq!(metadata.hand, None);
        assert_eq!(
            warnings,
            [
                "line 3: \"patient\" is given a second time; row skipped",
                "line 4: date is \"2026-02-30\", expected YYYY-MM-DD (a date that exists) or \
                 \"day N\"; row skipped",
                "line 5: hand is \"both\", expected left or right; row skipped",
                "line 6: unknown key \"patiant\"; the keys are patient, date, session, hand, \
                 notes, emg_device, emg_firmware, exo_device, exo_firmware, tracker_device, \
                 tracker_firmware; row skipped",
                "line 7: unknown key \"emg_serial\"; the keys are patient, date, session, hand, \
                 notes, emg_device, emg_firmware, exo_device, exo_firmware, tracker_device, \
                 tracker_firmware; row skipped",
            ]
        );
    }

    #[test]
    fn a_wrong_header_or_no_fact_is_an_error() {
        let error = read_session_csv("patient,P07\n".as_bytes()).unwrap_err();
        assert_eq!(
            error.to_string(),
            "header column 1 is \"patient\", not \"key\"; the header must be \"key,value\""
        );
        let error = read_session_csv("key,value\nhand,both\n".as_bytes()).unwrap_err();
        assert_eq!(
            error.to_string(),
            "no valid session facts in the CSV input (1 problems); the first at line 2: hand is \
             \"both\", expected left or right; row skipped"
        );
    }
}
