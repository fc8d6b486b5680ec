//! Writing `.hsrec`: a whole recording, or one appended to while it is being made.

use std::io::{self, Write};

use super::{
    FLUSH_INTERVAL_SECS, HEADER_BYTES, MAGIC, MAX_CHUNK_BYTES, NO_MODALITY, TAG_END, TAG_MARKER,
    TAG_METADATA, TAG_MODALITY, TAG_SAMPLES, VERSION, WriteError, metadata_json, modality_code,
    stream_index,
};
use crate::recording::{Marker, Metadata, Modality, Recording, Segment};
use crate::stream::{StreamKind, Timestamp, check_sample};

/// Appends a recording to a writer while it is being made.
///
/// Samples are buffered per stream and written as one chunk per stream whenever a second of
/// sample time has passed since the last write ([`FLUSH_INTERVAL_SECS`]), then the writer is
/// flushed; markers and modality changes are written at once.
pub struct RecordingWriter<W: Write> {
    writer: W,
    buffers: [Vec<u8>; 3],
    counts: [u32; 3],
    last_times: [Option<Timestamp>; 3],
    last_flush: Option<Timestamp>,
}

impl<W: Write> RecordingWriter<W> {
    /// Writes the file header and `metadata`.
    pub fn new(mut writer: W, metadata: &Metadata) -> io::Result<RecordingWriter<W>> {
        let mut header = [0u8; HEADER_BYTES];
        header[..8].copy_from_slice(&MAGIC);
        header[8..10].copy_from_slice(&VERSION.to_le_bytes());
        writer.write_all(&header)?;
        write_chunk(&mut writer, TAG_METADATA, &metadata_json(metadata))?;
        Ok(RecordingWriter {
            writer,
            buffers: Default::default(),
            counts: [0; 3],
            last_times: [None; 3],
            last_flush: None,
        })
    }

    /// Buffers one sample; refuses a wrong channel count, a time before the stream's previous
    /// one, or a NaN or infinite number, and then writes nothing.
    pub fn push_sample(
        &mut self,
        kind: StreamKind,
        time: Timestamp,
        values: &[f32],
    ) -> Result<(), WriteError> {
        let idx = stream_index(kind);
        check_sample(kind, self.last_times[idx], time, values)?;
        let buffer = &mut self.buffers[idx];
        buffer.extend_from_slice(&time.to_le_bytes());
        values
            .iter()
            .for_each(|value| buffer.extend_from_slice(&value.to_le_bytes()));
        self.counts[idx] += 1;
        self.last_times[idx] = Some(time);
        let due = self
            .last_flush
            .is_none_or(|last| time - last >= FLUSH_INTERVAL_SECS);
        if due {
            self.flush()?;
            self.last_flush = Some(time);
        }
        Ok(())
    }

    /// Writes the start of a modality segment at `time`, or with `None` the end of labelling.
    pub fn push_modality(&mut self, time: Timestamp, modality: Option<Modality>) -> io::Result<()> {
        let mut payload = time.to_le_bytes().to_vec();
        payload.push(modality.map_or(NO_MODALITY, modality_code));
        write_chunk(&mut self.writer, TAG_MODALITY, &payload)
    }

    /// Writes a marker.
    pub fn push_marker(&mut self, marker: &Marker) -> io::Result<()> {
        let mut payload = marker.time.to_le_bytes().to_vec();
        payload.extend_from_slice(marker.label.as_bytes());
        write_chunk(&mut self.writer, TAG_MARKER, &payload)
    }

    /// Writes updated metadata (for example edited notes); the last one in a file wins.
    pub fn push_metadata(&mut self, metadata: &Metadata) -> io::Result<()> {
        write_chunk(&mut self.writer, TAG_METADATA, &metadata_json(metadata))
    }

    /// Writes every buffered sample and flushes the writer.
    pub fn flush(&mut self) -> io::Result<()> {
        for kind in StreamKind::ALL {
            let idx = stream_index(kind);
            if self.counts[idx] == 0 {
                continue;
            }
            let mut payload = Vec::with_capacity(6 + self.buffers[idx].len());
            payload.push(idx as u8);
            payload.push(kind.n_channels() as u8);
            payload.extend_from_slice(&self.counts[idx].to_le_bytes());
            payload.append(&mut self.buffers[idx]);
            write_chunk(&mut self.writer, TAG_SAMPLES, &payload)?;
            self.counts[idx] = 0;
        }
        self.writer.flush()
    }

    /// The writer, for taking what was written so far (a live recording hands its bytes out
    /// in parts).
    pub fn get_mut(&mut self) -> &mut W {
        &mut self.writer
    }

    /// Writes what is buffered and the end chunk, and returns the writer.
    pub fn finish(mut self) -> io::Result<W> {
        self.flush()?;
        write_chunk(&mut self.writer, TAG_END, &[])?;
        self.writer.flush()?;
        Ok(self.writer)
    }
}

/// The end chunk's bytes, which close a file: appended to a copy of a file still being written,
/// they make it a finished file as of now.
pub fn end_chunk() -> Vec<u8> {
    let mut bytes = Vec::new();
    // Writing to a Vec cannot fail.
    write_chunk(&mut bytes, TAG_END, &[]).ok();
    bytes
}

/// Writes a whole recording.
pub fn write_recording<W: Write>(recording: &Recording, writer: W) -> Result<W, WriteError> {
    let mut out = RecordingWriter::new(writer, &recording.metadata)?;
    for (time, modality) in segments_as_changes(&recording.segments) {
        out.push_modality(time, modality)?;
    }
    for marker in &recording.markers {
        out.push_marker(marker)?;
    }
    for stream in recording.streams.values() {
        for (sample_idx, &time) in stream.times().iter().enumerate() {
            let values = stream.sample(sample_idx).unwrap_or_default();
            out.push_sample(stream.kind(), time, values)?;
        }
        out.flush()?;
    }
    Ok(out.finish()?)
}

/// Segments as modality changes: each segment's start, and its end where the next does not begin.
fn segments_as_changes(segments: &[Segment]) -> Vec<(Timestamp, Option<Modality>)> {
    let mut changes = Vec::new();
    for (idx, segment) in segments.iter().enumerate() {
        changes.push((segment.start, Some(segment.modality)));
        if segments
            .get(idx + 1)
            .is_none_or(|next| next.start != segment.end)
        {
            changes.push((segment.end, None));
        }
    }
    changes
}

fn write_chunk(writer: &mut impl Write, tag: u8, payload: &[u8]) -> io::Result<()> {
    let len = u32::try_from(payload.len())
        .ok()
        .filter(|&len| len <= MAX_CHUNK_BYTES)
        .ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidInput,
                "chunk larger than the format's limit",
            )
        })?;
    let mut head = [0u8; 5];
    head[0] = tag;
    head[1..].copy_from_slice(&len.to_le_bytes());
    let mut hasher = crc32fast::Hasher::new();
    hasher.update(&head);
    hasher.update(payload);
    writer.write_all(&head)?;
    writer.write_all(payload)?;
    writer.write_all(&hasher.finalize().to_le_bytes())
}
