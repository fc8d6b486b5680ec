//! Reading `.hsrec` chunk by chunk, keeping everything before a torn or corrupt chunk.

use std::io::{self, Read};

use super::{
    HEADER_BYTES, Limits, MAGIC, MAX_CHUNK_BYTES, MetadataJson, NO_MODALITY, NativeError, TAG_END,
    TAG_MARKER, TAG_METADATA, TAG_MODALITY, TAG_SAMPLES, VERSION, modality_from_code,
};
use crate::format::{ImportWarning, Imported, Location, args};
use crate::recording::{Marker, Modality, Segment};
use crate::stream::{Stream, StreamKind, Timestamp};
use handscope_locale::{Localize, Message};

/// The id of the warning that a file has no end chunk (a recording still being written, or cut).
pub const NO_END: &str = "error-import-no-end";

/// Reads a recording, chunk by chunk, from `reader`.
///
/// A torn last chunk (the recorder stopped mid-write), a missing end chunk and samples that fail
/// their stream's checks are warnings: everything else in the file is kept. Wrong magic bytes or
/// version, a corrupt chunk with data after it, or more samples than `limits` allow are errors.
pub fn read_recording(reader: impl Read, limits: &Limits) -> Result<Imported, NativeError> {
    let mut reader = ChunkReader { reader, offset: 0 };
    let mut header = [0u8; HEADER_BYTES];
    let n_read = reader.fill(&mut header)?;
    if n_read < 8 || header[..8] != MAGIC {
        return Err(NativeError::NotARecording {
            found: header[..n_read.min(8)].to_vec(),
        });
    }
    let version = u16::from_le_bytes([header[8], header[9]]);
    if n_read < HEADER_BYTES || version != VERSION {
        return Err(NativeError::Version { found: version });
    }
    let mut state = ReadState::new(*limits);
    loop {
        let offset = reader.offset;
        match reader.next_chunk()? {
            Chunk::Eof => {
                state.warn(Location::Byte(offset), Message::new(NO_END));
                break;
            }
            Chunk::Torn(problem) => {
                state.warn(
                    Location::Byte(offset),
                    Message::new("error-import-torn").arg("problem", problem),
                );
                break;
            }
            Chunk::Whole { tag: TAG_END, .. } => break,
            Chunk::Whole { tag, payload } => state.apply(offset, tag, &payload)?,
        }
    }
    Ok(state.finish())
}

enum Chunk {
    Whole { tag: u8, payload: Vec<u8> },
    Torn(Message),
    Eof,
}

struct ChunkReader<R> {
    reader: R,
    offset: u64,
}

impl<R: Read> ChunkReader<R> {
    /// Reads as much of `buf` as the input has; returns how much that was.
    fn fill(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let mut filled = 0;
        while filled < buf.len() {
            match self.reader.read(&mut buf[filled..]) {
                Ok(0) => break,
                Ok(n) => filled += n,
                Err(error) if error.kind() == io::ErrorKind::Interrupted => {}
                Err(error) => return Err(error),
            }
        }
        self.offset += filled as u64;
        Ok(filled)
    }

    fn next_chunk(&mut self) -> Result<Chunk, NativeError> {
        let start = self.offset;
        let mut head = [0u8; 5];
        match self.fill(&mut head)? {
            0 => return Ok(Chunk::Eof),
            5 => {}
            n => {
                return Ok(Chunk::Torn(
                    Message::new("error-import-header-cut").arg("n", args::count(n)),
                ));
            }
        }
        let len = u32::from_le_bytes([head[1], head[2], head[3], head[4]]);
        if len > MAX_CHUNK_BYTES {
            return Err(NativeError::Corrupt {
                offset: start,
                problem: Message::new("error-import-chunk-too-long")
                    .arg("len", args::int(len))
                    .arg("limit", args::int(MAX_CHUNK_BYTES)),
            });
        }
        // Read through `take` so a lying length allocates only what the input really has.
        let mut payload = Vec::new();
        (&mut self.reader)
            .take(u64::from(len) + 4)
            .read_to_end(&mut payload)?;
        self.offset += payload.len() as u64;
        if payload.len() < len as usize + 4 {
            return Ok(Chunk::Torn(
                Message::new("error-import-chunk-cut")
                    .arg("n", args::count(payload.len()))
                    .arg("len", args::int(u64::from(len) + 4)),
            ));
        }
        let crc_bytes = payload.split_off(len as usize);
        let stored = u32::from_le_bytes([crc_bytes[0], crc_bytes[1], crc_bytes[2], crc_bytes[3]]);
        let mut hasher = crc32fast::Hasher::new();
        hasher.update(&head);
        hasher.update(&payload);
        if hasher.finalize() != stored {
            // A torn write at the very end is expected after a crash; in the middle it is damage.
            let mut probe = [0u8; 1];
            return match self.reader.read(&mut probe)? {
                0 => Ok(Chunk::Torn(Message::new("error-import-last-checksum"))),
                _ => Err(NativeError::Corrupt {
                    offset: start,
                    problem: Message::new("error-import-checksum"),
                }),
            };
        }
        Ok(Chunk::Whole {
            tag: head[0],
            payload,
        })
    }
}

struct ReadState {
    limits: Limits,
    imported: Imported,
    n_samples: usize,
    modality_changes: Vec<(Timestamp, Option<Modality>)>,
}

impl ReadState {
    fn new(limits: Limits) -> ReadState {
        ReadState {
            limits,
            imported: Imported::default(),
            n_samples: 0,
            modality_changes: Vec::new(),
        }
    }

    fn warn(&mut self, location: Location, message: Message) {
        self.imported
            .warnings
            .push(ImportWarning { location, message });
    }

    fn apply(&mut self, offset: u64, tag: u8, payload: &[u8]) -> Result<(), NativeError> {
        let corrupt = |id: &'static str| NativeError::Corrupt {
            offset,
            problem: Message::new(id),
        };
        match tag {
            TAG_METADATA => match serde_json::from_slice::<MetadataJson>(payload) {
                Ok(json) => self.imported.recording.metadata = json.into_metadata(),
                Err(error) => self.warn(
                    Location::Byte(offset),
                    Message::new("error-import-metadata-skipped").arg("reason", args::text(error)),
                ),
            },
            TAG_SAMPLES => self.apply_samples(offset, payload)?,
            TAG_MODALITY => {
                let (Some(time), Some(&code)) = (read_f64(payload, 0), payload.get(8)) else {
                    return Err(corrupt("error-import-modality-short"));
                };
                let modality = modality_from_code(code);
                if modality.is_none() && code != NO_MODALITY {
                    self.warn(
                        Location::Byte(offset),
                        Message::new("error-import-unknown-modality").arg("code", args::int(code)),
                    );
                }
                self.modality_changes.push((time, modality));
            }
            TAG_MARKER => {
                let Some(time) = read_f64(payload, 0) else {
                    return Err(corrupt("error-import-marker-short"));
                };
                let label = String::from_utf8_lossy(&payload[8..]).into_owned();
                self.imported.recording.markers.push(Marker { time, label });
            }
            unknown => self.warn(
                Location::Byte(offset),
                Message::new("error-import-unknown-tag").arg("tag", args::int(unknown)),
            ),
        }
        Ok(())
    }

    fn apply_samples(&mut self, offset: u64, payload: &[u8]) -> Result<(), NativeError> {
        let corrupt = |problem: Message| NativeError::Corrupt { offset, problem };
        let (Some(&stream_code), Some(&n_channels), Some(count)) =
            (payload.first(), payload.get(1), payload.get(2..6))
        else {
            return Err(corrupt(Message::new("error-import-samples-short")));
        };
        let Some(kind) = StreamKind::ALL.get(usize::from(stream_code)).copied() else {
            self.warn(
                Location::Byte(offset),
                Message::new("error-import-unknown-stream").arg("code", args::int(stream_code)),
            );
            return Ok(());
        };
        if usize::from(n_channels) != kind.n_channels() {
            return Err(corrupt(
                Message::new("error-import-channel-count")
                    .arg("kind", args::text(kind))
                    .arg("found", args::int(n_channels))
                    .arg("expected", args::count(kind.n_channels())),
            ));
        }
        let n_samples = u32::from_le_bytes([count[0], count[1], count[2], count[3]]) as usize;
        let row_bytes = 8 + 4 * kind.n_channels();
        if payload.len() != 6 + n_samples * row_bytes {
            return Err(corrupt(
                Message::new("error-import-samples-size")
                    .arg("kind", args::text(kind))
                    .arg("n_samples", args::count(n_samples))
                    .arg("bytes", args::count(payload.len())),
            ));
        }
        self.n_samples += n_samples;
        if self.n_samples > self.limits.max_samples {
            return Err(NativeError::TooLarge {
                offset,
                max_samples: self.limits.max_samples,
            });
        }
        let stream = self
            .imported
            .recording
            .streams
            .entry(kind)
            .or_insert_with(|| Stream::new(kind));
        let mut values = vec![0f32; kind.n_channels()];
        let mut rejected = Vec::new();
        for row in payload[6..].chunks_exact(row_bytes) {
            let time = read_f64(row, 0).unwrap_or(f64::NAN);
            for (channel, value) in values.iter_mut().enumerate() {
                *value = read_f32(row, 8 + 4 * channel).unwrap_or(f32::NAN);
            }
            if let Err(error) = stream.push(time, &values) {
                rejected.push(error);
            }
        }
        for error in rejected {
            self.warn(
                Location::Byte(offset),
                Message::new("error-import-sample-skipped").arg("error", error.message()),
            );
        }
        Ok(())
    }

    fn finish(mut self) -> Imported {
        let recording = &mut self.imported.recording;
        recording
            .streams
            .values_mut()
            .for_each(Stream::shrink_to_fit);
        let end = recording
            .streams
            .values()
            .filter_map(Stream::time_span)
            .map(|(_, end)| end)
            .reduce(f64::max);
        recording.segments = changes_as_segments(&self.modality_changes, end);
        recording.markers.sort_by(|a, b| a.time.total_cmp(&b.time));
        self.imported
    }
}

/// Modality changes as segments; an open last segment ends at `end` (the last sample).
fn changes_as_segments(
    changes: &[(Timestamp, Option<Modality>)],
    end: Option<Timestamp>,
) -> Vec<Segment> {
    let mut sorted = changes.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut segments = Vec::new();
    for (idx, &(start, modality)) in sorted.iter().enumerate() {
        let Some(modality) = modality else { continue };
        let Some(end) = sorted.get(idx + 1).map(|next| next.0).or(end) else {
            continue;
        };
        if end > start {
            segments.push(Segment {
                start,
                end,
                modality,
            });
        }
    }
    segments
}

fn read_f64(bytes: &[u8], at: usize) -> Option<f64> {
    Some(f64::from_le_bytes(bytes.get(at..at + 8)?.try_into().ok()?))
}

fn read_f32(bytes: &[u8], at: usize) -> Option<f32> {
    Some(f32::from_le_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}
