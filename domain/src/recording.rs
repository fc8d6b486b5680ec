//! A recording: the streams of one session as they arrived, with what is known about the session.

use std::collections::BTreeMap;
use std::fmt;

use handscope_locale::{Locale, Localize, Message};

use crate::session_date::SessionDate;
use crate::stream::{Stream, StreamKind, Timestamp};

/// How the patient takes part in a movement: the paper's three acquisition modalities.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Modality {
    /// The patient moves with the exoskeleton (compliance y_c = 1).
    Helping,
    /// The patient lets the exoskeleton move the hand (y_c = 0).
    Passive,
    /// The patient resists the exoskeleton (y_c = -1).
    Opposing,
}

impl Modality {
    /// Every modality, in the paper's order.
    pub const ALL: [Modality; 3] = [Modality::Helping, Modality::Passive, Modality::Opposing];

    /// The compliance label y_c of the modality.
    pub fn compliance(self) -> f64 {
        match self {
            Modality::Helping => 1.0,
            Modality::Passive => 0.0,
            Modality::Opposing => -1.0,
        }
    }

    /// The name in files and messages.
    pub fn name(self) -> &'static str {
        match self {
            Modality::Helping => "helping",
            Modality::Passive => "passive",
            Modality::Opposing => "opposing",
        }
    }

    /// The modality as a reader is told it was asked: `helping`, `aiutare`, …
    pub fn label(self, locale: Locale) -> String {
        locale.t(match self {
            Modality::Helping => "chart-modality-helping",
            Modality::Passive => "chart-modality-passive",
            Modality::Opposing => "chart-modality-opposing",
        })
    }

    /// The modality a file's name stands for.
    pub fn from_name(name: &str) -> Option<Modality> {
        Modality::ALL
            .into_iter()
            .find(|modality| modality.name() == name)
    }
}

impl fmt::Display for Modality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A stretch of the session with one modality; its label is the compliance ground truth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Start time (inclusive).
    pub start: Timestamp,
    /// End time (exclusive).
    pub end: Timestamp,
    /// The modality the patient was asked for.
    pub modality: Modality,
}

/// A point in time with a label: a therapist's note, a cue, a device event.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// When.
    pub time: Timestamp,
    /// What, as free text.
    pub label: String,
}

/// Which hand wears the exoskeleton.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hand {
    /// The left hand.
    Left,
    /// The right hand.
    Right,
}

impl Hand {
    /// The name in files.
    pub fn name(self) -> &'static str {
        match self {
            Hand::Left => "left",
            Hand::Right => "right",
        }
    }

    /// The hand a file's name stands for.
    pub fn from_name(name: &str) -> Option<Hand> {
        [Hand::Left, Hand::Right]
            .into_iter()
            .find(|hand| hand.name() == name)
    }
}

/// A device that produced one of the streams.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Device {
    /// Model name, e.g. `Myo`.
    pub name: String,
    /// Firmware version as the device reports it.
    pub firmware: String,
}

/// What is known about a session besides its samples.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Metadata {
    /// The patient's pseudonym (never a name: recordings travel to clinicians).
    pub patient: String,
    /// The session's identifier, e.g. `day1-seq3`.
    pub session: String,
    /// The session's date, `YYYY-MM-DD`.
    pub date: String,
    /// The hand in the exoskeleton, if known.
    pub hand: Option<Hand>,
    /// The device behind each stream.
    pub devices: BTreeMap<StreamKind, Device>,
    /// Free-text notes.
    pub notes: String,
}

impl Metadata {
    /// Sets who and when, as a person gives them for a recording that does not say (or says
    /// wrongly): a pseudonym, and a date `YYYY-MM-DD` or `day N` (kept in that form).
    ///
    /// Errors, changing nothing, on an empty pseudonym or a date in another form.
    pub fn give(&mut self, patient: &str, date: &str) -> Result<(), GivenFactsError> {
        let patient = patient.trim();
        if patient.is_empty() {
            return Err(GivenFactsError::NoPatient);
        }
        let parsed = SessionDate::parse(date.trim());
        if !parsed.is_known() {
            return Err(GivenFactsError::Date(date.trim().to_owned()));
        }
        self.patient = patient.to_owned();
        self.date = parsed.canonical();
        Ok(())
    }
}

/// Why a patient and date given for a recording were not taken.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum GivenFactsError {
    /// The pseudonym is empty.
    NoPatient,
    /// The date is in no form dates are read in.
    Date(String),
}

impl Localize for GivenFactsError {
    fn message(&self) -> Message {
        match self {
            GivenFactsError::NoPatient => Message::new("error-recording-no-patient"),
            GivenFactsError::Date(typed) => Message::with(
                "error-recording-date",
                &[
                    ("typed", crate::format::args::debug(typed)),
                    ("pattern", Message::new("date-pattern").into()),
                ],
            ),
        }
    }
}

handscope_locale::english_display!(GivenFactsError);

/// One session: its streams as they arrived, modality segments, markers and metadata.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Recording {
    /// What is known about the session.
    pub metadata: Metadata,
    /// The streams, at most one per device.
    pub streams: BTreeMap<StreamKind, Stream>,
    /// Modality segments in time order; they label compliance.
    pub segments: Vec<Segment>,
    /// Markers in time order.
    pub markers: Vec<Marker>,
}

impl Recording {
    /// The stream of `kind`, if the recording has one.
    pub fn stream(&self, kind: StreamKind) -> Option<&Stream> {
        self.streams.get(&kind)
    }

    /// The compliance label at `time`: the modality of the segment that contains it.
    pub fn modality_at(&self, time: Timestamp) -> Option<Modality> {
        self.segments
            .iter()
            .find(|segment| segment.start <= time && time < segment.end)
            .map(|segment| segment.modality)
    }

    /// Whether it holds hand-tracker samples (the opening degree's ground truth).
    pub fn has_tracker(&self) -> bool {
        self.stream(StreamKind::Tracker)
            .is_some_and(|stream| !stream.is_empty())
    }

    /// The earliest and latest timestamp of any stream, segment or marker.
    pub fn time_span(&self) -> Option<(Timestamp, Timestamp)> {
        let spans = self.streams.values().filter_map(Stream::time_span);
        let segments = self
            .segments
            .iter()
            .map(|segment| (segment.start, segment.end));
        let markers = self.markers.iter().map(|marker| (marker.time, marker.time));
        spans
            .chain(segments)
            .chain(markers)
            .reduce(|(start, end), (s, e)| (start.min(s), end.max(e)))
    }

    /// Bytes of sample data (timestamps and values) over all streams.
    pub fn sample_bytes(&self) -> usize {
        self.streams.values().map(Stream::sample_bytes).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_patient_and_date_given_are_checked_and_kept_in_their_form() {
        let mut metadata = Metadata::default();
        assert_eq!(
            metadata.give("  ", "2026-03-01"),
            Err(GivenFactsError::NoPatient)
        );
        assert_eq!(
            metadata.give("P07", "March 1st"),
            Err(GivenFactsError::Date("March 1st".to_owned()))
        );
        let impossible = metadata.give("P07", "2026-02-30").unwrap_err();
        assert!(
            impossible.to_string().contains("YYYY-MM-DD"),
            "{impossible}"
        );
        assert_eq!(
            metadata,
            Metadata::default(),
            "nothing changed by a refusal"
        );
        metadata.give(" P07 ", "Day_3").unwrap();
        assert_eq!(
            (metadata.patient.as_str(), metadata.date.as_str()),
            ("P07", "day 3")
        );
        metadata.give("P07", "2026-03-01").unwrap();
        assert_eq!(metadata.date, "2026-03-01");
    }
}
