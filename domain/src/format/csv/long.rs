//! The long table: a whole recording in one file, one value of one sample per row.

use std::collections::BTreeMap;
use std::io::Read;

use super::rows::{
    Warnings, field_count, for_each_row, parse_finite, parse_modality, push_marker, push_segment,
};
use super::{CsvError, LONG_HEADER, LONG_MARKER, LONG_SEGMENT, MAX_ROWS};
use crate::format::{Imported, args};
use crate::recording::{Marker, Recording, Segment};
use crate::stream::{Stream, StreamKind, Timestamp};
use handscope_locale::{Arg, Localize, Message};

/// Reads a whole recording from one long table with the header `time_s,stream,channel,value`.
///
/// Each row holds one value of one sample: `stream` is `emg`, `exo` or `tracker` and `channel` one
/// of its channel names. The rows of one sample share `time_s` and `stream`, and a stream's samples
/// come in time order; rows of different streams may interleave. Rows with `stream` `segment` hold
/// a segment (`time_s` its start, `channel` its modality, `value` its end), rows with `stream`
/// `marker` a marker (`channel` its label, `value` empty). A sample that lacks a channel is skipped
/// with a warning at its first row; other rows are skipped as in [`read_stream_csv`] and
/// [`read_segments_csv`]. Errs when the header is wrong, when the input has more than
/// [`MAX_ROWS`] rows, or when neither a sample nor a segment nor a marker remains.
pub fn read_long_csv(reader: impl Read) -> Result<Imported, CsvError> {
    let mut table = LongTable::default();
    let mut warnings = for_each_row(reader, &LONG_HEADER, MAX_ROWS, |line, fields, warnings| {
        table.row(line, fields, warnings)
    })?;
    let mut recording = table.finish(&mut warnings);
    recording
        .streams
        .values_mut()
        .for_each(Stream::shrink_to_fit);
    if recording.streams.is_empty() && recording.segments.is_empty() && recording.markers.is_empty()
    {
        return Err(warnings.nothing_valid("samples, segments or markers"));
    }
    Ok(Imported {
        recording,
        warnings: warnings.finish(),
    })
}

/// What a long table has read so far.
#[derive(Default)]
struct LongTable {
    streams: BTreeMap<StreamKind, Assembler>,
    segments: Vec<Segment>,
    markers: Vec<Marker>,
}

impl LongTable {
    fn row(&mut self, line: u64, fields: &[&str], warnings: &mut Warnings) -> Result<(), Message> {
        let &[time, stream, channel, value] = fields else {
            return Err(field_count(fields.len(), &LONG_HEADER, false));
        };
        let time = parse_finite::<f64>(LONG_HEADER[0], time)?;
        match stream {
            LONG_SEGMENT => {
                let end = parse_finite(LONG_HEADER[3], value)?;
                let modality = parse_modality(LONG_HEADER[2], channel)?;
                let segment = Segment {
                    start: time,
                    end,
                    modality,
                };
                push_segment(&mut self.segments, segment)
            }
            LONG_MARKER if value.is_empty() => push_marker(&mut self.markers, time, channel),
            LONG_MARKER => {
                Err(Message::new("error-import-marker-value").arg("value", args::debug(value)))
            }
            name => {
                let Some(kind) = StreamKind::from_name(name) else {
                    return Err(Message::new("error-import-long-stream")
                        .arg("name", args::debug(name))
                        .arg("segment", args::text(LONG_SEGMENT))
                        .arg("marker", args::text(LONG_MARKER)));
                };
                let Some(channel_idx) = kind.channels().iter().position(|&c| c == channel) else {
                    let channels = kind.channels().join(", ");
                    return Err(Message::new("error-import-long-channel")
                        .arg("channel", args::debug(channel))
                        .arg("kind", args::text(kind))
                        .arg("channels", Arg::Text(channels)));
                };
                let value = parse_finite::<f32>(LONG_HEADER[3], value)?;
                let assembler = self
                    .streams
                    .entry(kind)
                    .or_insert_with(|| Assembler::new(kind));
                assembler.add(line, time, channel_idx, value, warnings);
                Ok(())
            }
        }
    }

    /// The recording: every stream with at least one sample, the segments and the markers.
    fn finish(self, warnings: &mut Warnings) -> Recording {
        let streams = self
            .streams
            .into_iter()
            .filter_map(|(kind, mut assembler)| {
                assembler.flush(warnings);
                (!assembler.stream.is_empty()).then_some((kind, assembler.stream))
            })
            .collect();
        Recording {
            streams,
            segments: self.segments,
            markers: self.markers,
            ..Recording::default()
        }
    }
}

/// Builds one stream's samples from the rows of a long table.
struct Assembler {
    stream: Stream,
    pending: Option<PendingSample>,
}

/// A sample whose rows are still coming in.
struct PendingSample {
    line: u64,
    time: Timestamp,
    values: Vec<Option<f32>>,
}

impl Assembler {
    fn new(kind: StreamKind) -> Assembler {
        Assembler {
            stream: Stream::new(kind),
            pending: None,
        }
    }

    /// Adds one channel's value; a new time, or a channel the pending sample already has, starts
    /// the next sample (so samples with equal times stay apart).
    fn add(
        &mut self,
        line: u64,
        time: Timestamp,
        channel_idx: usize,
        value: f32,
        warnings: &mut Warnings,
    ) {
        let continues = self.pending.as_ref().is_some_and(|pending| {
            pending.time == time && pending.values.get(channel_idx).is_some_and(Option::is_none)
        });
        if !continues {
            self.flush(warnings);
            self.pending = Some(PendingSample {
                line,
                time,
                values: vec![None; self.stream.kind().n_channels()],
            });
        }
        if let Some(slot) = self
            .pending
            .as_mut()
            .and_then(|pending| pending.values.get_mut(channel_idx))
        {
            *slot = Some(value);
        }
    }

    /// Appends the pending sample to the stream, or warns why it cannot.
    fn flush(&mut self, warnings: &mut Warnings) {
        let Some(pending) = self.pending.take() else {
            return;
        };
        let kind = self.stream.kind();
        let values: Option<Vec<f32>> = pending.values.iter().copied().collect();
        let result = match values {
            Some(values) => self
                .stream
                .push(pending.time, &values)
                .map_err(|error| error.message()),
            None => {
                let missing: Vec<&str> = kind
                    .channels()
                    .iter()
                    .zip(&pending.values)
                    .filter(|(_, value)| value.is_none())
                    .map(|(&channel, _)| channel)
                    .collect();
                Err(Message::new("error-import-sample-lacks")
                    .arg("kind", args::text(kind))
                    .arg("time", args::float(pending.time))
                    .arg("channels", Arg::Text(missing.join(", "))))
            }
        };
        if let Err(message) = result {
            let message = Message::new("error-import-sample-dropped").arg("problem", message);
            warnings.push(pending.line, message);
        }
    }
}
