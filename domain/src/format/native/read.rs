//! Reading `.hsrec` chunk by chunk, keeping everything before a torn or corrupt chunk.

use std::io::{self, Read};

use super::{
    HEADER_BYTES, Limits, MAGIC, MAX_CHUNK_BYTES, MetadataJson, NO_MODALITY, NativeError, TAG_END,
    TAG_MARKER, TAG_METADATA, TAG_MODALITY, TAG_SAMPLES, VERSION, modality_from_code,
};
use crate::format::{ImportWarning, Imported, Location};
use crate::recording::{Marker, Modality, Segment};
use crate::stream::{Stream, StreamKind, Timestamp};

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
                state.warn(
                    Location::Byte(offset),
                    "no end chunk: the recorder did not close the file",
                );
                break;
            }
            Chunk::Torn(problem) => {
                state.warn(
                    Location::Byte(offset),
                    &format!("{problem}; the recording ends before it"),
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
    Torn(String),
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
                return Ok(Chunk::Torn(format!(
                    "chunk header cut after {n} of 5 bytes"
                )));
            }
        }
        let len = u32::from_le_bytes([head[1], head[2], head[3], head[4]]);
        if len > MAX_CHUNK_BYTES {
            return Err(NativeError::Corrupt {
                offset: start,
                problem: format!("chunk claims {len} bytes, more than the {MAX_CHUNK_BYTES} limit"),
            });
        }
        // Read through `take` so a lying length allocates only what the input really has.
        let mut payload = Vec::new();
        (&mut self.reader)
            .take(u64::from(len) + 4)
            .read_to_end(&mut payload)?;
        self.offset += payload.len() as u64;
        if payload.len() < len as usize + 4 {
            return Ok(Chunk::Torn(format!(
                "chunk cut after {} of {} bytes",
                payload.len(),
                len + 4
            )));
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
                0 => Ok(Chunk::Torn("last chunk fails its checksum".to_owned())),
                _ => Err(NativeError::Corrupt {
                    offset: start,
                    problem: "chunk fails its checksum".to_owned(),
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

    fn warn(&mut self, location: Location, message: &str) {
        self.imported.warnings.push(ImportWarning {
            location,
            message: message.to_owned(),
        });
    }

    fn apply(&mut self, offset: u64, tag: u8, payload: &[u8]) -> Result<(), NativeError> {
        let corrupt = |problem: &str| NativeError::Corrupt {
            offset,
            problem: problem.to_owned(),
        };
        match tag {
            TAG_METADATA => match serde_json::from_slice::<MetadataJson>(payload) {
                Ok(json) => self.imported.recording.metadata = json.into_metadata(),
                Err(error) => self.warn(
                    Location::Byte(offset),
                    &format!("metadata skipped: {error}"),
                ),
            },
            TAG_SAMPLES => self.apply_samples(offset, payload)?,
            TAG_MODALITY => {
                let (Some(time), Some(&code)) = (read_f64(payload, 0), payload.get(8)) else {
                    return Err(corrupt("modality chunk shorter than 9 bytes"));
                };
                let modality = modality_from_code(code);
                if modality.is_none() && code != NO_MODALITY {
                    self.warn(
                        Location::Byte(offset),
                        &format!("unknown modality code {code}: segment unlabelled"),
                    );
                }
                self.modality_changes.push((time, modality));
            }
            TAG_MARKER => {
                let Some(time) = read_f64(payload, 0) else {
                    return Err(corrupt("marker chunk shorter than 8 bytes"));
                };
                let label = String::from_utf8_lossy(&payload[8..]).into_owned();
                self.imported.recording.markers.push(Marker { time, label });
            }
            unknown => self.warn(
                Location::Byte(offset),
                &format!("unknown chunk tag {unknown} skipped"),
            ),
        }
        Ok(())
    }

    fn apply_samples(&mut self, offset: u64, payload: &[u8]) -> Result<(), NativeError> {
        let corrupt = |problem: String| NativeError::Corrupt { offset, problem };
        let (Some(&stream_code), Some(&n_channels), Some(count)) =
            (payload.first(), payload.get(1), payload.get(2..6))
        else {
            return Err(corrupt(
                "samples chunk shorter than its 6-byte head".to_owned(),
            ));
        };
        let Some(kind) = StreamKind::ALL.get(usize::from(stream_code)).copied() else {
            self.warn(
                Location::Byte(offset),
                &format!("samples of unknown stream {stream_code} skipped"),
            );
            return Ok(());
        };
        if usize::from(n_channels) != kind.n_channels() {
            return Err(corrupt(format!(
                "{kind} samples have {n_channels} channels, expected {}",
                kind.n_channels()
            )));
        }
        let n_samples = u32::from_le_bytes([count[0], count[1], count[2], count[3]]) as usize;
        let row_bytes = 8 + 4 * kind.n_channels();
        if payload.len() != 6 + n_samples * row_bytes {
            return Err(corrupt(format!(
                "{kind} chunk of {n_samples} samples has {} bytes",
                payload.len()
            )));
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
            self.warn(Location::Byte(offset), &format!("sample skipped: {error}"));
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
