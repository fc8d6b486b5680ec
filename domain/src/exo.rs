//! The exoskeleton's serial line protocol, sans IO: bytes from the port into lines, lines into
//! samples through a column mapping a therapist can change, sequence numbers into counts of
//! dropped lines, and the commands' bytes. The protocol, with units, is in docs/exoskeleton.md.

use handscope_locale::{Arg, Locale, Localize, Message};
use serde::{Deserialize, Serialize};

use crate::format::args;

/// A line longer than this is noise, not a sample: it is dropped and counted.
pub const MAX_LINE_BYTES: usize = 256;

/// How a device's sample lines are read: which column holds what, and in which unit.
///
/// The default is Handscope's own protocol, `T,<seq>,<t_ms>,<position_rad>,<current_a>`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineFormat {
    /// The first field of a sample line (empty: every line is a sample).
    pub tag: String,
    /// The field separator.
    pub separator: char,
    /// The column (from 0) of the sequence number, if the device sends one.
    pub seq_column: Option<usize>,
    /// The column of the device's clock in milliseconds, if it sends one.
    pub time_ms_column: Option<usize>,
    /// The column of the motor position.
    pub position_column: usize,
    /// Radians per unit of the position column.
    pub position_scale: f64,
    /// The column of the motor current.
    pub current_column: usize,
    /// Amperes per unit of the current column.
    pub current_scale: f64,
}

impl Default for LineFormat {
    fn default() -> LineFormat {
        LineFormat {
            tag: "T".to_owned(),
            separator: ',',
            seq_column: Some(1),
            time_ms_column: Some(2),
            position_column: 3,
            position_scale: 1.0,
            current_column: 4,
            current_scale: 1.0,
        }
    }
}

/// One setting of a [`LineFormat`], as a form edits it: its label, its value as text, and
/// setting it from text with the reason when the text does not fit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MappingField {
    /// [`LineFormat::tag`].
    Tag,
    /// [`LineFormat::separator`].
    Separator,
    /// [`LineFormat::seq_column`].
    SeqColumn,
    /// [`LineFormat::time_ms_column`].
    TimeColumn,
    /// [`LineFormat::position_column`].
    PositionColumn,
    /// [`LineFormat::position_scale`].
    PositionScale,
    /// [`LineFormat::current_column`].
    CurrentColumn,
    /// [`LineFormat::current_scale`].
    CurrentScale,
}

impl MappingField {
    /// Every setting, in the order a form shows them.
    pub const ALL: [MappingField; 8] = [
        MappingField::Tag,
        MappingField::Separator,
        MappingField::SeqColumn,
        MappingField::TimeColumn,
        MappingField::PositionColumn,
        MappingField::PositionScale,
        MappingField::CurrentColumn,
        MappingField::CurrentScale,
    ];

    /// A short name, for element ids.
    pub fn key(self) -> &'static str {
        match self {
            MappingField::Tag => "tag",
            MappingField::Separator => "separator",
            MappingField::SeqColumn => "seq-column",
            MappingField::TimeColumn => "time-column",
            MappingField::PositionColumn => "position-column",
            MappingField::PositionScale => "position-scale",
            MappingField::CurrentColumn => "current-column",
            MappingField::CurrentScale => "current-scale",
        }
    }

    /// What the setting means, for its label, in `locale`.
    pub fn label(self, locale: Locale) -> String {
        locale.t(match self {
            MappingField::Tag => "live-mapping-tag",
            MappingField::Separator => "live-mapping-separator",
            MappingField::SeqColumn => "live-mapping-seq-column",
            MappingField::TimeColumn => "live-mapping-time-column",
            MappingField::PositionColumn => "live-mapping-position-column",
            MappingField::PositionScale => "live-mapping-position-scale",
            MappingField::CurrentColumn => "live-mapping-current-column",
            MappingField::CurrentScale => "live-mapping-current-scale",
        })
    }

    /// The setting's value in `format`, as text.
    pub fn value(self, format: &LineFormat) -> String {
        let optional = |column: Option<usize>| column.map_or(String::new(), |c| c.to_string());
        match self {
            MappingField::Tag => format.tag.clone(),
            MappingField::Separator => format.separator.to_string(),
            MappingField::SeqColumn => optional(format.seq_column),
            MappingField::TimeColumn => optional(format.time_ms_column),
            MappingField::PositionColumn => format.position_column.to_string(),
            MappingField::PositionScale => format.position_scale.to_string(),
            MappingField::CurrentColumn => format.current_column.to_string(),
            MappingField::CurrentScale => format.current_scale.to_string(),
        }
    }

    /// `format` with this setting read from `text`.
    ///
    /// Errors, saying what is expected, when `text` is not a column number (from 0), a single
    /// separator character, or a finite, non-zero scale.
    pub fn set(
        self,
        format: &LineFormat,
        text: &str,
        locale: Locale,
    ) -> Result<LineFormat, String> {
        // A separator may be a space or a tab: it is the one setting not trimmed.
        let raw = text;
        let text = text.trim();
        let refused =
            |id, text: &str| locale.t_args(id, &[("text", Arg::from(format!("{text:?}")))]);
        let column = |text: &str| {
            text.parse::<usize>()
                .map_err(|_| refused("live-mapping-not-column", text))
        };
        let optional = |text: &str| (!text.is_empty()).then(|| column(text)).transpose();
        let scale = |text: &str| {
            text.parse::<f64>()
                .ok()
                .filter(|scale| scale.is_finite() && *scale != 0.0)
                .ok_or_else(|| refused("live-mapping-not-scale", text))
        };
        let mut format = format.clone();
        match self {
            MappingField::Tag => format.tag = text.to_owned(),
            MappingField::Separator => {
                let mut chars = raw.chars();
                format.separator = match (chars.next(), chars.next()) {
                    (Some(separator), None) => separator,
                    _ => return Err(refused("live-mapping-not-separator", raw)),
                };
            }
            MappingField::SeqColumn => format.seq_column = optional(text)?,
            MappingField::TimeColumn => format.time_ms_column = optional(text)?,
            MappingField::PositionColumn => format.position_column = column(text)?,
            MappingField::PositionScale => format.position_scale = scale(text)?,
            MappingField::CurrentColumn => format.current_column = column(text)?,
            MappingField::CurrentScale => format.current_scale = scale(text)?,
        }
        Ok(format)
    }
}

/// One sample line, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExoLine {
    /// The device's sequence number, if it sends one.
    pub seq: Option<u32>,
    /// The device's clock, in milliseconds, if it sends one.
    pub device_ms: Option<u32>,
    /// Motor position, rad.
    pub position_rad: f32,
    /// Motor current, A.
    pub current_a: f32,
}

/// Why a line is not a sample.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LineError {
    /// The line has fewer columns than the mapping reads.
    MissingColumn {
        /// The line.
        line: String,
        /// The column the mapping reads.
        column: usize,
    },
    /// A column that must hold a number does not.
    NotANumber {
        /// The line.
        line: String,
        /// The column.
        column: usize,
    },
    /// The line was longer than [`MAX_LINE_BYTES`] or not text.
    Garbled {
        /// How long it was.
        bytes: usize,
    },
}

impl Localize for LineError {
    fn message(&self) -> Message {
        match self {
            LineError::MissingColumn { line, column } => Message::with(
                "error-exo-missing-column",
                &[
                    ("line", args::debug(line)),
                    ("column", args::count(*column)),
                ],
            ),
            LineError::NotANumber { line, column } => Message::with(
                "error-exo-not-a-number",
                &[
                    ("line", args::debug(line)),
                    ("column", args::count(*column)),
                ],
            ),
            LineError::Garbled { bytes } => {
                Message::with("error-exo-garbled", &[("bytes", args::count(*bytes))])
            }
        }
    }
}

handscope_locale::english_display!(LineError);

/// What one line from the device says.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Line {
    /// A sample.
    Sample(ExoLine),
    /// Anything else the device says (an acknowledgement `A,…`, a banner): not a sample, not an
    /// error.
    Other,
}

/// Reads `line` (without its line ending) with `format`.
///
/// Errors when a sample line lacks a column the mapping reads or a column is not a number (or
/// not finite).
pub fn parse_line(line: &str, format: &LineFormat) -> Result<Line, LineError> {
    let fields: Vec<&str> = line.split(format.separator).map(str::trim).collect();
    if !format.tag.is_empty() && fields.first() != Some(&format.tag.as_str()) {
        return Ok(Line::Other);
    }
    let field = |column: usize| {
        fields.get(column).copied().ok_or(LineError::MissingColumn {
            line: line.to_owned(),
            column,
        })
    };
    let not_a_number = |column: usize| LineError::NotANumber {
        line: line.to_owned(),
        column,
    };
    let number = |column: usize| -> Result<f64, LineError> {
        field(column)?
            .parse::<f64>()
            .ok()
            .filter(|value| value.is_finite())
            .ok_or_else(|| not_a_number(column))
    };
    let counter = |column: Option<usize>| -> Result<Option<u32>, LineError> {
        column
            .map(|column| {
                field(column)?
                    .parse::<u32>()
                    .map_err(|_| not_a_number(column))
            })
            .transpose()
    };
    Ok(Line::Sample(ExoLine {
        seq: counter(format.seq_column)?,
        device_ms: counter(format.time_ms_column)?,
        position_rad: (number(format.position_column)? * format.position_scale) as f32,
        current_a: (number(format.current_column)? * format.current_scale) as f32,
    }))
}

/// A sample line of Handscope's own protocol (the default [`LineFormat`]), with its line ending:
/// what the firmware sends, and what the simulated exoskeleton sends. Numbers are written in
/// their shortest form that reads back to the same `f32`.
pub fn sample_line(seq: u32, device_ms: u32, position_rad: f32, current_a: f32) -> String {
    format!("T,{seq},{device_ms},{position_rad},{current_a}\n")
}

/// Cuts the bytes a serial port delivers, in chunks of any size, into lines.
#[derive(Debug, Default)]
pub struct LineSplitter {
    pending: Vec<u8>,
    /// Whether the current line already overflowed (it is dropped when it ends).
    overflowed: bool,
}

impl LineSplitter {
    /// The lines that `bytes` complete, in order: each as text without `\r\n`, or an error for a
    /// line that was too long or not UTF-8.
    pub fn push(&mut self, bytes: &[u8]) -> Vec<Result<String, LineError>> {
        let mut lines = Vec::new();
        for &byte in bytes {
            if byte == b'\n' {
                let line = std::mem::take(&mut self.pending);
                if std::mem::take(&mut self.overflowed) {
                    lines.push(Err(LineError::Garbled {
                        bytes: MAX_LINE_BYTES + 1,
                    }));
                    continue;
                }
                let text = line.strip_suffix(b"\r").unwrap_or(&line);
                lines.push(
                    String::from_utf8(text.to_vec())
                        .map_err(|_| LineError::Garbled { bytes: text.len() }),
                );
            } else if self.pending.len() < MAX_LINE_BYTES {
                self.pending.push(byte);
            } else {
                self.overflowed = true;
            }
        }
        lines
    }
}

/// Counts lines lost between sequence numbers (which wrap at `u32::MAX`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SequenceTracker {
    last: Option<u32>,
    /// Lines missing so far.
    pub dropped: u64,
    /// Sequence numbers that went back or repeated (a device restart, or a duplicate).
    pub went_back: u64,
}

impl SequenceTracker {
    /// Takes the next sequence number; returns how many lines were missing before it.
    pub fn next(&mut self, seq: u32) -> u64 {
        let gap = match self.last {
            None => 0,
            Some(last) => {
                let step = seq.wrapping_sub(last);
                if step == 0 || step > u32::MAX / 2 {
                    self.went_back += 1;
                    0
                } else {
                    u64::from(step - 1)
                }
            }
        };
        self.last = Some(seq);
        self.dropped += gap;
        gap
    }
}

/// What the host tells the device.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    /// Start the open–close cycle.
    StartCycle,
    /// Finish the current cycle and hold.
    StopCycle,
    /// Stop the motor now.
    Stop,
}

impl Command {
    /// The command's line, with its line ending.
    pub fn bytes(self) -> &'static [u8] {
        match self {
            Command::StartCycle => b"C,start\n",
            Command::StopCycle => b"C,cycle_stop\n",
            Command::Stop => b"C,stop\n",
        }
    }

    /// What the command does, in words, in `locale`.
    pub fn describe(self, locale: Locale) -> String {
        locale.t(match self {
            Command::StartCycle => "live-command-start-cycle",
            Command::StopCycle => "live-command-stop-cycle",
            Command::Stop => "live-command-stop",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_format_reads_handscopes_lines() {
        let line = parse_line("T,17,850,1.25,-0.5", &LineFormat::default()).unwrap();
        assert_eq!(
            line,
            Line::Sample(ExoLine {
                seq: Some(17),
                device_ms: Some(850),
                position_rad: 1.25,
                current_a: -0.5,
            })
        );
        assert_eq!(
            parse_line("A,start", &LineFormat::default()),
            Ok(Line::Other)
        );
    }

    #[test]
    fn sample_lines_read_back_exactly() {
        let values = [0.0f32, 1.0e-7, 0.1, -0.333_333_34, 3.25, 1234.567];
        for (idx, &position) in values.iter().enumerate() {
            let current = -position / 7.0;
            let line = sample_line(idx as u32, 50 * idx as u32, position, current);
            let text = line.strip_suffix('\n').unwrap();
            let Line::Sample(sample) = parse_line(text, &LineFormat::default()).unwrap() else {
                panic!("{line:?} is not a sample");
            };
            assert_eq!(
                (
                    sample.seq,
                    sample.device_ms,
                    sample.position_rad,
                    sample.current_a
                ),
                (Some(idx as u32), Some(50 * idx as u32), position, current)
            );
        }
    }

    #[test]
    fn another_devices_columns_and_units_are_mapped() {
        // pos in degrees, current in mA, no sequence number, semicolons.
        let format = LineFormat {
            tag: String::new(),
            separator: ';',
            seq_column: None,
            time_ms_column: Some(0),
            position_column: 2,
            position_scale: std::f64::consts::PI / 180.0,
            current_column: 1,
            current_scale: 1e-3,
        };
        let Line::Sample(sample) = parse_line("1000; 250 ;90", &format).unwrap() else {
            panic!("not a sample");
        };
        assert_eq!((sample.seq, sample.device_ms), (None, Some(1000)));
        assert!((sample.position_rad - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert!((sample.current_a - 0.25).abs() < 1e-7);
    }

    #[test]
    fn a_form_edits_the_mapping_field_by_field() {
        let default = LineFormat::default();
        for field in MappingField::ALL {
            assert_eq!(
                field.set(&default, &field.value(&default), Locale::En),
                Ok(default.clone())
            );
        }
        let format = MappingField::SeqColumn
            .set(&default, " ", Locale::En)
            .unwrap();
        let format = MappingField::CurrentScale
            .set(&format, "0.001", Locale::En)
            .unwrap();
        let format = MappingField::Separator
            .set(&format, ";", Locale::En)
            .unwrap();
        assert_eq!(
            (format.seq_column, format.current_scale, format.separator),
            (None, 0.001, ';')
        );
        assert_eq!(
            MappingField::PositionColumn.set(&default, "-1", Locale::En),
            Err("\"-1\" is not a column number (0 is the first column)".to_owned())
        );
        assert!(
            MappingField::PositionScale
                .set(&default, "0", Locale::En)
                .is_err()
        );
        assert!(
            MappingField::CurrentScale
                .set(&default, "inf", Locale::En)
                .is_err()
        );
        assert!(
            MappingField::Separator
                .set(&default, ",;", Locale::En)
                .is_err()
        );
        assert_eq!(
            MappingField::Separator
                .set(&default, "\t", Locale::En)
                .unwrap()
                .separator,
            '\t'
        );
    }

    #[test]
    fn bad_lines_say_what_is_wrong() {
        let format = LineFormat::default();
        assert_eq!(
            parse_line("T,1,2,0.5", &format).unwrap_err().to_string(),
            "the line \"T,1,2,0.5\" has no column 4"
        );
        assert!(matches!(
            parse_line("T,1,2,abc,0.1", &format),
            Err(LineError::NotANumber { column: 3, .. })
        ));
        assert!(parse_line("T,1,2,NaN,0.1", &format).is_err());
        assert!(parse_line("T,-1,2,0.5,0.1", &format).is_err());
    }

    #[test]
    fn lines_are_cut_from_chunks_of_any_size() {
        let mut splitter = LineSplitter::default();
        assert!(splitter.push(b"T,1,0,0.1,").is_empty());
        let lines = splitter.push(b"0.2\r\nT,2,50,0.2,0.3\nT,3");
        assert_eq!(
            lines,
            vec![
                Ok("T,1,0,0.1,0.2".to_owned()),
                Ok("T,2,50,0.2,0.3".to_owned())
            ]
        );
        let mut long = vec![b'x'; MAX_LINE_BYTES + 10];
        long.push(b'\n');
        assert!(matches!(
            splitter.push(&long)[..],
            [Err(LineError::Garbled { .. })]
        ));
        assert_eq!(splitter.push(b"A,ok\n"), vec![Ok("A,ok".to_owned())]);
        assert!(matches!(
            splitter.push(b"\xff\xfe\n")[..],
            [Err(LineError::Garbled { bytes: 2 })]
        ));
    }

    #[test]
    fn sequence_gaps_are_counted_across_the_wrap() {
        let mut tracker = SequenceTracker::default();
        assert_eq!(tracker.next(u32::MAX - 1), 0);
        assert_eq!(tracker.next(1), 2);
        assert_eq!(tracker.next(2), 0);
        assert_eq!(tracker.next(2), 0);
        assert_eq!((tracker.dropped, tracker.went_back), (2, 1));
    }

    #[test]
    fn commands_are_lines() {
        assert_eq!(Command::StartCycle.bytes(), b"C,start\n");
        assert_eq!(Command::Stop.bytes(), b"C,stop\n");
    }
}
