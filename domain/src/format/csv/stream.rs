//! The files that hold one thing each: a stream's samples, modality segments, or markers.

use std::io::Read;

use super::rows::{
    field_count, for_each_row, parse_finite, parse_modality, push_marker, push_segment,
};
use super::{CsvError, MARKERS_HEADER, MAX_ROWS, SEGMENTS_HEADER, TIME_COLUMN};
use crate::format::ImportWarning;
use crate::recording::{Marker, Segment};
use crate::stream::{Stream, StreamKind};
use handscope_locale::{Localize, Message};

/// Reads one stream from a file with the header `time_s` and the channel names of `kind`.
///
/// Returns the stream and a warning for each skipped row: a number that does not parse or is not
/// finite, a wrong number of fields (a cut-short last line among them), a timestamp before the
/// previous one. Errs when the header is not exactly the expected one, when the input has more than
/// [`MAX_ROWS`] rows, or when no valid row remains.
pub fn read_stream_csv(
    kind: StreamKind,
    reader: impl Read,
) -> Result<(Stream, Vec<ImportWarning>), CsvError> {
    let header = stream_header(kind);
    let mut stream = Stream::new(kind);
    let mut values = Vec::with_capacity(kind.n_channels());
    let warnings = for_each_row(reader, &header, MAX_ROWS, |_, fields, _| {
        let (time, channels) = fields
            .split_first()
            .ok_or_else(|| Message::new("error-import-row-empty"))?;
        let time = parse_finite::<f64>(TIME_COLUMN, time)?;
        values.clear();
        for (text, column) in channels.iter().zip(kind.channels()) {
            values.push(parse_finite::<f32>(column, text)?);
        }
        stream.push(time, &values).map_err(|error| error.message())
    })?;
    if stream.is_empty() {
        return Err(warnings.nothing_valid(match kind {
            StreamKind::Emg => "emg samples",
            StreamKind::Exo => "exo samples",
            StreamKind::Tracker => "tracker samples",
        }));
    }
    Ok((stream, warnings.finish()))
}

/// Reads modality segments from a file with the header `start_s,end_s,modality`.
///
/// Rows must be in time order and must not overlap; a row whose end is not after its start, whose
/// modality is not `helping`, `passive` or `opposing`, or which starts before the previous segment
/// ends is skipped with a warning. Errs as [`read_stream_csv`] does.
pub fn read_segments_csv(
    reader: impl Read,
) -> Result<(Vec<Segment>, Vec<ImportWarning>), CsvError> {
    let mut segments = Vec::new();
    let warnings = for_each_row(reader, &SEGMENTS_HEADER, MAX_ROWS, |_, fields, _| {
        let &[start, end, modality] = fields else {
            return Err(field_count(fields.len(), &SEGMENTS_HEADER, false));
        };
        let segment = Segment {
            start: parse_finite(SEGMENTS_HEADER[0], start)?,
            end: parse_finite(SEGMENTS_HEADER[1], end)?,
            modality: parse_modality(SEGMENTS_HEADER[2], modality)?,
        };
        push_segment(&mut segments, segment)
    })?;
    if segments.is_empty() {
        return Err(warnings.nothing_valid("segments"));
    }
    Ok((segments, warnings.finish()))
}

/// Reads markers from a file with the header `time_s,label`.
///
/// Rows must be in time order; a row with an empty label or a time before the previous marker's is
/// skipped with a warning. Errs as [`read_stream_csv`] does.
pub fn read_markers_csv(reader: impl Read) -> Result<(Vec<Marker>, Vec<ImportWarning>), CsvError> {
    let mut markers = Vec::new();
    let warnings = for_each_row(reader, &MARKERS_HEADER, MAX_ROWS, |_, fields, _| {
        let &[time, label] = fields else {
            return Err(field_count(fields.len(), &MARKERS_HEADER, false));
        };
        let time = parse_finite(MARKERS_HEADER[0], time)?;
        push_marker(&mut markers, time, label)
    })?;
    if markers.is_empty() {
        return Err(warnings.nothing_valid("markers"));
    }
    Ok((markers, warnings.finish()))
}

/// The header of a stream file of `kind`: `time_s`, then the channel names.
pub fn stream_header(kind: StreamKind) -> Vec<&'static str> {
    std::iter::once(TIME_COLUMN)
        .chain(kind.channels().iter().copied())
        .collect()
}
