//! What every layout shares: the header check, the row loop, the warnings and the field parsers.

use std::io::{self, Read};
use std::str::FromStr;

use super::{CsvError, MAX_WARNINGS};
use crate::format::{ImportWarning, Location, args};
use crate::recording::{Marker, Modality, Segment};
use crate::stream::Timestamp;
use handscope_locale::Message;

/// The warnings of one import: the first [`MAX_WARNINGS`], and how many there were.
#[derive(Debug, Default)]
pub(super) struct Warnings {
    listed: Vec<ImportWarning>,
    n_total: u64,
    first_unlisted_line: Option<u64>,
}

impl Warnings {
    pub(super) fn push(&mut self, line: u64, message: Message) {
        self.n_total += 1;
        if self.listed.len() < MAX_WARNINGS {
            self.listed.push(ImportWarning {
                location: Location::Line(line),
                message,
            });
        } else if self.first_unlisted_line.is_none() {
            self.first_unlisted_line = Some(line);
        }
    }

    /// The listed warnings in line order, with a last one counting the others.
    pub(super) fn finish(mut self) -> Vec<ImportWarning> {
        self.listed.sort_by_key(|warning| match warning.location {
            Location::Line(line) => line,
            _ => 0,
        });
        let n_unlisted = self.n_total.saturating_sub(self.listed.len() as u64);
        if let Some(line) = self.first_unlisted_line {
            self.listed.push(ImportWarning {
                location: Location::Line(line),
                message: Message::new("error-import-not-listed")
                    .arg("count", args::int(n_unlisted)),
            });
        }
        self.listed
    }

    pub(super) fn nothing_valid(self, what: &'static str) -> CsvError {
        let n_warnings = self.n_total;
        CsvError::NoValidRows {
            what,
            n_warnings,
            first: self.finish().into_iter().next(),
        }
    }
}

/// A reader that remembers the last byte it passed on, to tell whether the input ends a line.
struct LastByte<R> {
    inner: R,
    last: Option<u8>,
}

impl<R: Read> Read for LastByte<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        if let Some(&last) = buf.get(..n).and_then(<[u8]>::last) {
            self.last = Some(last);
        }
        Ok(n)
    }
}

/// Checks the header, then calls `on_row` with each row's line and fields, exactly as many as the
/// header has; a row it refuses, and a row with another number of fields, becomes a warning.
pub(super) fn for_each_row<R: Read>(
    reader: R,
    header: &[&'static str],
    max_rows: u64,
    mut on_row: impl FnMut(u64, &[&str], &mut Warnings) -> Result<(), Message>,
) -> Result<Warnings, CsvError> {
    let mut csv = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(LastByte {
            inner: reader,
            last: None,
        });
    let mut record = csv::ByteRecord::new();
    if !read_record(&mut csv, &mut record)? {
        return Err(CsvError::Empty {
            expected: header.join(","),
        });
    }
    check_header(&record, header)?;
    let mut warnings = Warnings::default();
    // A row with too few fields is reported once the next row shows whether it was the last.
    let mut short_row: Option<(u64, usize)> = None;
    let mut n_rows: u64 = 0;
    while read_record(&mut csv, &mut record)? {
        n_rows += 1;
        if n_rows > max_rows {
            return Err(CsvError::TooManyRows { max_rows });
        }
        if let Some((line, n_fields)) = short_row.take() {
            warnings.push(line, field_count(n_fields, header, false));
        }
        let line = record.position().map_or(0, csv::Position::line);
        if record.len() != header.len() {
            short_row = Some((line, record.len()));
            continue;
        }
        let fields: Result<Vec<&str>, _> = record.iter().map(std::str::from_utf8).collect();
        let result = match fields {
            Ok(fields) => on_row(line, &fields, &mut warnings),
            Err(_) => Err(not_utf8(&record, header)),
        };
        if let Err(message) = result {
            warnings.push(line, row_skipped(message));
        }
    }
    if let Some((line, n_fields)) = short_row {
        let cut_short = !matches!(csv.get_ref().last, Some(b'\n' | b'\r'));
        warnings.push(line, field_count(n_fields, header, cut_short));
    }
    Ok(warnings)
}

fn read_record<R: Read>(
    csv: &mut csv::Reader<R>,
    record: &mut csv::ByteRecord,
) -> Result<bool, CsvError> {
    csv.read_byte_record(record)
        .map_err(|source| CsvError::Read {
            line: csv.position().line(),
            source,
        })
}

fn check_header(record: &csv::ByteRecord, header: &[&'static str]) -> Result<(), CsvError> {
    let expected = || header.join(",");
    let mut found = record.iter().map(String::from_utf8_lossy);
    for (position, &column) in (1..).zip(header) {
        match found.next() {
            None => {
                return Err(CsvError::MissingColumn {
                    column,
                    expected: expected(),
                });
            }
            Some(name) if name != column => {
                return Err(CsvError::WrongColumn {
                    position,
                    found: name.into_owned(),
                    column,
                    expected: expected(),
                });
            }
            Some(_) => {}
        }
    }
    match found.next() {
        Some(name) => Err(CsvError::ExtraColumn {
            found: name.into_owned(),
            expected: expected(),
        }),
        None => Ok(()),
    }
}

/// `problem`, and that its row was skipped.
fn row_skipped(problem: Message) -> Message {
    Message::new("error-import-row-skipped").arg("problem", problem)
}

pub(super) fn field_count(n_fields: usize, header: &[&str], cut_short: bool) -> Message {
    let counts = Message::new("error-import-field-count")
        .arg("found", args::count(n_fields))
        .arg("expected", args::count(header.len()))
        .arg("header", args::text(header.join(",")));
    if cut_short {
        row_skipped(Message::new("error-import-cut-short").arg("counts", counts))
    } else {
        row_skipped(counts)
    }
}

fn not_utf8(record: &csv::ByteRecord, header: &[&str]) -> Message {
    let column = record
        .iter()
        .zip(header)
        .find(|(field, _)| std::str::from_utf8(field).is_err())
        .map(|(_, column)| column);
    match column {
        Some(column) => Message::new("error-import-not-utf8").arg("column", args::text(column)),
        None => Message::new("error-import-field-not-utf8"),
    }
}

pub(super) fn parse_finite<T: FromStr + Into<f64> + Copy>(
    column: &str,
    text: &str,
) -> Result<T, Message> {
    if text.is_empty() {
        return Err(Message::new("error-import-empty").arg("column", args::text(column)));
    }
    match text.parse::<T>() {
        Ok(value) if value.into().is_finite() => Ok(value),
        _ => Err(Message::new("error-import-not-finite")
            .arg("column", args::text(column))
            .arg("text", args::debug(text))),
    }
}

pub(super) fn parse_modality(column: &str, text: &str) -> Result<Modality, Message> {
    Modality::from_name(text).ok_or_else(|| {
        Message::new("error-import-modality")
            .arg("column", args::text(column))
            .arg("text", args::debug(text))
    })
}

pub(super) fn push_segment(segments: &mut Vec<Segment>, segment: Segment) -> Result<(), Message> {
    let Segment { start, end, .. } = segment;
    if end <= start {
        return Err(Message::new("error-import-segment-backwards")
            .arg("end", args::float(end))
            .arg("start", args::float(start)));
    }
    if let Some(previous) = segments.last()
        && start < previous.end
    {
        let previous_end = previous.end;
        return Err(Message::new("error-import-segment-overlap")
            .arg("start", args::float(start))
            .arg("previous", args::float(previous_end)));
    }
    segments.push(segment);
    Ok(())
}

pub(super) fn push_marker(
    markers: &mut Vec<Marker>,
    time: Timestamp,
    label: &str,
) -> Result<(), Message> {
    if label.is_empty() {
        return Err(Message::new("error-import-label-empty"));
    }
    if let Some(previous) = markers.last()
        && time < previous.time
    {
        let previous_time = previous.time;
        return Err(Message::new("error-import-marker-backwards")
            .arg("time", args::float(time))
            .arg("previous", args::float(previous_time)));
    }
    markers.push(Marker {
        time,
        label: label.to_owned(),
    });
    Ok(())
}
