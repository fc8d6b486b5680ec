//! A recording while it is made: the samples the live streams gain, the markers a therapist
//! sets and the modality being asked for, written as `.hsrec` as they come.
//!
//! [`LiveRecorder::take_part`] hands out what was written since the last call, which the page
//! stores at once (every half second) and which the recorder then forgets, so a two-hour
//! recording does not grow the page's memory, and a reload, a crash or a closed tab loses at
//! most the samples of the last part. The parts in order, with [`LiveRecorder::finish`]'s last
//! one, are the finished `.hsrec` file; the parts of an unfinished recording are one without its
//! end chunk, which [`recover`] reads back into a finished file. Nothing here reads a clock: the
//! caller passes the session time.

use std::collections::BTreeMap;
use std::io;

use crate::format::ImportWarning;
use crate::format::native::{
    Limits, NO_END, NativeError, RecordingWriter, WriteError, read_recording, write_recording,
};
use crate::recording::{Marker, Metadata, Modality, Recording};
use crate::stream::{Stream, StreamKind, Timestamp};
use handscope_locale::Localize;

/// A recording being made.
pub struct LiveRecorder {
    /// Writes into the bytes not yet handed out as a part.
    writer: RecordingWriter<Vec<u8>>,
    /// The next part's number.
    next_part: u32,
    started: Timestamp,
    /// Per stream, the time of the last sample recorded.
    recorded_until: BTreeMap<StreamKind, Timestamp>,
    samples: u64,
    modality: Option<Modality>,
    markers: Vec<Marker>,
}

/// What a recording holds so far, for the page.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RecorderSummary {
    /// Samples recorded, over all streams.
    pub samples: u64,
    /// Seconds from the start to the last sample recorded.
    pub secs: f64,
    /// The last sample's time, on the session clock.
    pub until: Option<Timestamp>,
    /// The modality being asked for.
    pub modality: Option<Modality>,
    /// Markers set.
    pub markers: usize,
}

/// A stretch of the file to store: part `seq` of the recording, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// The part's number, from 0.
    pub seq: u32,
    /// Its bytes.
    pub bytes: Vec<u8>,
}

impl LiveRecorder {
    /// Starts a recording at `started` (session time): samples from then on are recorded.
    pub fn start(metadata: &Metadata, started: Timestamp) -> LiveRecorder {
        LiveRecorder {
            // Writing to a Vec cannot fail.
            writer: RecordingWriter::new(Vec::new(), metadata)
                .unwrap_or_else(|_| unreachable!("writing to a Vec")),
            next_part: 0,
            started,
            recorded_until: BTreeMap::new(),
            samples: 0,
            modality: None,
            markers: Vec::new(),
        }
    }

    /// Records the samples `stream` gained since the last call: those after the last one
    /// recorded of its kind (and not before the start). A stream replaced by a new one, after a
    /// new connection, is followed on by time. Returns how many were recorded.
    ///
    /// Errors on a sample the format refuses (never one a live ingest stored).
    pub fn record(&mut self, stream: &Stream) -> Result<usize, WriteError> {
        let kind = stream.kind();
        let times = stream.times();
        let from = match self.recorded_until.get(&kind) {
            Some(&until) => times.partition_point(|&time| time <= until),
            None => times.partition_point(|&time| time < self.started),
        };
        for (sample_idx, &time) in times.iter().enumerate().skip(from) {
            let values = stream.sample(sample_idx).unwrap_or_default();
            self.writer.push_sample(kind, time, values)?;
            self.recorded_until.insert(kind, time);
        }
        let added = times.len() - from;
        self.samples += added as u64;
        Ok(added)
    }

    /// Starts a segment of `modality` at `time`, or with `None` ends labelling.
    pub fn set_modality(&mut self, time: Timestamp, modality: Option<Modality>) {
        if modality != self.modality {
            // Writing to a Vec cannot fail.
            self.writer.push_modality(time, modality).ok();
            self.modality = modality;
        }
    }

    /// Sets a marker.
    pub fn mark(&mut self, marker: Marker) {
        self.writer.push_marker(&marker).ok();
        self.markers.push(marker);
    }

    /// Writes new metadata (a device connected while recording): the last one in the file wins.
    pub fn set_metadata(&mut self, metadata: &Metadata) {
        self.writer.push_metadata(metadata).ok();
    }

    /// When the recording started, on the session clock.
    pub fn started(&self) -> Timestamp {
        self.started
    }

    /// The markers set so far.
    pub fn markers(&self) -> &[Marker] {
        &self.markers
    }

    /// What is recorded so far.
    pub fn summary(&self) -> RecorderSummary {
        let until = self.recorded_until.values().copied().reduce(f64::max);
        RecorderSummary {
            samples: self.samples,
            secs: until.map_or(0.0, |until| (until - self.started).max(0.0)),
            until,
            modality: self.modality,
            markers: self.markers.len(),
        }
    }

    /// Writes every sample recorded so far and hands out the bytes written since the last part,
    /// or `None` when there are none. The recorder keeps nothing of them.
    pub fn take_part(&mut self) -> Option<Part> {
        self.writer.flush().ok();
        let bytes = std::mem::take(self.writer.get_mut());
        (!bytes.is_empty()).then(|| self.part(bytes))
    }

    /// Stops at `time`: ends the open segment and returns the last part, which ends with the end
    /// chunk. The parts before it and it, in order, are the finished file.
    pub fn finish(mut self, time: Timestamp) -> io::Result<Part> {
        self.set_modality(time, None);
        let seq = self.next_part;
        let bytes = self.writer.finish()?;
        Ok(Part { seq, bytes })
    }

    fn part(&mut self, bytes: Vec<u8>) -> Part {
        let seq = self.next_part;
        self.next_part += 1;
        Part { seq, bytes }
    }
}

/// An unfinished recording read back from its parts.
#[derive(Debug)]
pub struct Recovered {
    /// The finished file, as a stopped recording would have written it.
    pub bytes: Vec<u8>,
    /// What was recovered.
    pub recording: Recording,
    /// What could not be, apart from the end chunk a recorder that was stopped writes.
    pub warnings: Vec<ImportWarning>,
}

/// Reads the parts of an unfinished recording, in order, into a finished file. A part that
/// was cut short by a crash loses only its own samples.
///
/// Errors when the parts are not the start of a recording.
pub fn recover(parts: &[Vec<u8>]) -> Result<Recovered, NativeError> {
    let bytes = parts.concat();
    let imported = read_recording(bytes.as_slice(), &Limits::default())?;
    let warnings = imported
        .warnings
        .into_iter()
        .filter(|warning| warning.message.id != NO_END)
        .collect();
    let bytes = write_recording(&imported.recording, Vec::new()).map_err(|error| match error {
        WriteError::Sample(error) => NativeError::Corrupt {
            offset: 0,
            problem: error.message(),
        },
        WriteError::Io(error) => NativeError::Io(error),
    })?;
    Ok(Recovered {
        bytes,
        recording: imported.recording,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::native::end_chunk;
    use crate::recording::Segment;

    fn streams_until(secs: f64) -> (Stream, Stream) {
        let mut emg = Stream::new(StreamKind::Emg);
        let mut exo = Stream::new(StreamKind::Exo);
        let mut time = 0.0;
        let mut idx = 0u32;
        while time <= secs {
            emg.push(time, &[idx as f32; 8]).unwrap();
            if idx.is_multiple_of(5) {
                exo.push(time, &[idx as f32 * 0.01, 0.2]).unwrap();
            }
            idx += 1;
            time = f64::from(idx) * 0.02;
        }
        (emg, exo)
    }

    fn prefix(stream: &Stream, until: Timestamp) -> Stream {
        let mut out = Stream::new(stream.kind());
        for (idx, &time) in stream.times().iter().enumerate() {
            if time <= until {
                out.push(time, stream.sample(idx).unwrap()).unwrap();
            }
        }
        out
    }

    /// Records 10 s of growing streams, taking a part every half second, with a segment and a
    /// marker; returns the parts, the finished file (the parts and the last one) and the streams.
    fn record_ten_seconds() -> (Vec<Vec<u8>>, Vec<u8>, Stream, Stream) {
        let (emg, exo) = streams_until(10.0);
        let mut recorder = LiveRecorder::start(&Metadata::default(), 2.0);
        let mut parts = Vec::new();
        for step in 1..=20 {
            let now = f64::from(step) * 0.5;
            if step == 6 {
                recorder.set_modality(now, Some(Modality::Helping));
                recorder.mark(Marker {
                    time: now,
                    label: "cue".to_owned(),
                });
            }
            recorder.record(&prefix(&emg, now)).unwrap();
            recorder.record(&prefix(&exo, now)).unwrap();
            if let Some(part) = recorder.take_part() {
                assert_eq!(part.seq as usize, parts.len());
                parts.push(part.bytes);
            }
        }
        let last = recorder.finish(10.0).unwrap();
        assert_eq!(last.seq as usize, parts.len());
        let finished = [parts.concat(), last.bytes].concat();
        (parts, finished, emg, exo)
    }

    #[test]
    fn records_what_the_streams_gain_after_the_start() {
        let (_, finished, emg, exo) = record_ten_seconds();
        let recording = read_recording(finished.as_slice(), &Limits::default())
            .unwrap()
            .recording;
        let recorded = recording.stream(StreamKind::Emg).unwrap();
        // From the start at 2 s to the end, each sample once, value for value.
        assert_eq!(recorded.times().first(), Some(&2.0));
        assert_eq!(
            recorded.len(),
            emg.times().iter().filter(|&&t| t >= 2.0).count()
        );
        let offset = emg.times().partition_point(|&t| t < 2.0);
        for idx in 0..recorded.len() {
            assert_eq!(recorded.sample(idx), emg.sample(idx + offset));
        }
        assert_eq!(
            recording.stream(StreamKind::Exo).unwrap().len(),
            exo.times().iter().filter(|&&t| t >= 2.0).count()
        );
        assert_eq!(
            recording.segments,
            [Segment {
                start: 3.0,
                end: 10.0,
                modality: Modality::Helping
            }]
        );
        assert_eq!(recording.markers[0].label, "cue");
    }

    #[test]
    fn the_parts_of_an_unfinished_recording_recover_all_but_the_last_part() {
        let (parts, finished, _, _) = record_ten_seconds();
        let whole = read_recording(finished.as_slice(), &Limits::default())
            .unwrap()
            .recording;
        // All parts stored: everything but the stop's end of the segment is back.
        let recovered = recover(&parts).unwrap();
        assert_eq!(recovered.warnings, []);
        assert_eq!(recovered.recording.streams, whole.streams);
        assert_eq!(recovered.recording.markers, whole.markers);
        // The tab closed before the last part was stored: only its half second is missing.
        let early = recover(&parts[..parts.len() - 1]).unwrap();
        let kept = early.recording.stream(StreamKind::Emg).unwrap();
        let until = kept.time_span().unwrap().1;
        assert!(until >= 10.0 - 0.5 - 0.02, "kept until {until} s");
        // The recovered file is finished: it reads back without a warning.
        let again = read_recording(early.bytes.as_slice(), &Limits::default()).unwrap();
        assert_eq!(again.warnings, []);
        assert_eq!(again.recording, early.recording);
    }

    #[test]
    fn a_part_cut_short_loses_only_itself_and_parts_that_are_not_a_recording_are_refused() {
        let (mut parts, _, _, _) = record_ten_seconds();
        let last = parts.len() - 1;
        let half = parts[last].len() / 2;
        parts[last].truncate(half);
        let recovered = recover(&parts).unwrap();
        assert_eq!(recovered.warnings.len(), 1, "{:?}", recovered.warnings);
        // 8 s of EMG at 50 Hz, less the half second of the cut part.
        let kept = recovered.recording.stream(StreamKind::Emg).unwrap().len();
        assert!((401 - 26..401).contains(&kept), "{kept} samples kept");
        let error = recover(&[b"not a recording".to_vec()]).unwrap_err();
        assert!(
            error.to_string().contains("not a Handscope recording"),
            "{error}"
        );
    }

    #[test]
    fn a_part_is_forgotten_once_taken_and_the_parts_so_far_with_an_end_chunk_are_a_finished_file() {
        let (emg, _) = streams_until(3.0);
        let mut recorder = LiveRecorder::start(&Metadata::default(), 0.0);
        recorder.record(&prefix(&emg, 1.0)).unwrap();
        let first = recorder.take_part().unwrap();
        assert_eq!(
            recorder.take_part(),
            None,
            "nothing new, nothing handed out"
        );
        let so_far = [first.bytes.clone(), end_chunk()].concat();
        let read = read_recording(so_far.as_slice(), &Limits::default()).unwrap();
        assert_eq!(read.warnings, []);
        assert_eq!(read.recording.stream(StreamKind::Emg).unwrap().len(), 51);
        assert_eq!(recorder.record(&emg).unwrap(), 100);
        assert_eq!(recorder.summary().samples, 151);
        assert!((recorder.summary().secs - 3.0).abs() < 1e-9);
        let second = recorder.take_part().unwrap();
        assert_eq!(second.seq, 1);
        let last = recorder.finish(3.0).unwrap();
        let whole = [first.bytes, second.bytes, last.bytes].concat();
        let read = read_recording(whole.as_slice(), &Limits::default()).unwrap();
        assert_eq!(read.warnings, []);
        assert_eq!(read.recording.stream(StreamKind::Emg).unwrap().len(), 151);
    }
}
