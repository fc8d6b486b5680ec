use super::*;
use crate::format::{Imported, Location};
use crate::recording::Device;
use crate::recording::{Marker, Modality, Recording, Segment};
use crate::stream::Stream;

fn recording() -> Recording {
    let mut streams = std::collections::BTreeMap::new();
    for kind in StreamKind::ALL {
        let mut stream = Stream::new(kind);
        let period = 1.0 / kind.nominal_rate_hz();
        for sample_idx in 0..(5.0 / period) as usize {
            let values: Vec<f32> = (0..kind.n_channels())
                .map(|ch| (sample_idx * 7 + ch) as f32 * 0.1)
                .collect();
            stream
                .push(sample_idx as f64 * period + 0.000_123, &values)
                .unwrap();
        }
        streams.insert(kind, stream);
    }
    Recording {
        metadata: Metadata {
            patient: "p-017".into(),
            session: "day2".into(),
            date: "2026-12-01".into(),
            hand: Some(Hand::Left),
            devices: [(
                StreamKind::Emg,
                Device {
                    name: "Myo".into(),
                    firmware: "1.5.1970".into(),
                },
            )]
            .into(),
            notes: "ünïcode notes".into(),
        },
        streams,
        segments: vec![
            Segment {
                start: 0.0,
                end: 2.0,
                modality: Modality::Helping,
            },
            Segment {
                start: 2.0,
                end: 3.0,
                modality: Modality::Opposing,
            },
            Segment {
                start: 3.5,
                end: 4.9,
                modality: Modality::Passive,
            },
        ],
        markers: vec![Marker {
            time: 1.25,
            label: "cue: open".into(),
        }],
    }
}

fn bytes(recording: &Recording) -> Vec<u8> {
    write_recording(recording, Vec::new()).unwrap()
}

fn read(bytes: &[u8]) -> Result<Imported, NativeError> {
    read_recording(bytes, &Limits::default())
}

#[test]
fn round_trips_without_loss() {
    let original = recording();
    let imported = read(&bytes(&original)).unwrap();
    assert_eq!(imported.warnings, []);
    assert_eq!(imported.recording, original);
}

#[test]
fn a_crash_loses_at_most_the_last_second() {
    // Record 10 s of EMG and exoskeleton as a live session would, interleaved by time.
    let mut file = Vec::new();
    let mut writer = RecordingWriter::new(&mut file, &Metadata::default()).unwrap();
    let mut cut_points = Vec::new();
    for tick in 0..1000 {
        let time = tick as f64 * 0.01;
        if tick % 2 == 0 {
            writer
                .push_sample(StreamKind::Emg, time, &[tick as f32; 8])
                .unwrap();
        }
        if tick % 5 == 0 {
            writer
                .push_sample(StreamKind::Exo, time, &[0.5, 0.1])
                .unwrap();
        }
        cut_points.push(time);
    }
    drop(writer);
    // Cut the file anywhere after the first second, as a crash mid-write would.
    for cut in (400..file.len()).step_by(997) {
        let imported = read(&file[..cut]).unwrap();
        assert!(!imported.warnings.is_empty(), "a cut file must say so");
        let emg = imported
            .recording
            .stream(StreamKind::Emg)
            .expect("emg kept");
        let written_until = emg.time_span().unwrap().1;
        // What was on disk before the cut: every chunk is written by the time the next second starts.
        let bytes_before = cut as f64 / file.len() as f64 * 10.0;
        assert!(
            written_until + 2.0 >= bytes_before,
            "cut at {cut}: kept until {written_until} s"
        );
        assert!(emg.times().windows(2).all(|pair| pair[0] <= pair[1]));
    }
    // Without a cut, only the unwritten last second is missing, and the missing end chunk is reported.
    let imported = read(&file).unwrap();
    let kept = imported
        .recording
        .stream(StreamKind::Emg)
        .unwrap()
        .time_span()
        .unwrap()
        .1;
    assert!(kept >= 9.98 - FLUSH_INTERVAL_SECS, "kept until {kept} s");
    assert_eq!(
        imported.warnings[0].message.localize(Locale::En),
        "no end chunk: the recorder did not close the file"
    );
}

#[test]
fn a_truncated_recordings_reason_reads_in_each_language() {
    use handscope_locale::{Locale, Localize};

    let file = bytes(&recording());
    // Without its end chunk (9 bytes) and the last 10 bytes of the chunk before it.
    let imported = read(&file[..file.len() - 19]).unwrap();
    let torn = imported.warnings.last().unwrap();
    let Location::Byte(offset) = torn.location else {
        panic!("{torn}")
    };
    let english = torn.to_string();
    assert_eq!(english, torn.localize(Locale::En));
    assert!(
        english.starts_with(&format!("byte {offset}: chunk cut after ")),
        "{english}"
    );
    assert!(
        english.ends_with(" bytes; the recording ends before it"),
        "{english}"
    );
    let german = torn.localize(Locale::De);
    assert!(
        german.starts_with(&format!(
            "Byte {}: Block nach ",
            Locale::De.number(offset as f64, 0)
        )),
        "{german}"
    );
    assert!(
        german.ends_with(" Bytes abgeschnitten; die Aufzeichnung endet davor"),
        "{german}"
    );
    let no_end = read(&file[..file.len() - 9]).unwrap().warnings[0].localize(Locale::De);
    assert!(
        no_end.ends_with(": kein Endblock: das Aufnahmeprogramm hat die Datei nicht geschlossen"),
        "{no_end}"
    );
}

#[test]
fn names_what_is_wrong_with_a_bad_file() {
    let good = bytes(&recording());
    let check = |bytes: &[u8], expected: &str| {
        let error = read(bytes).unwrap_err().to_string();
        assert!(error.contains(expected), "{error:?} lacks {expected:?}");
    };
    check(b"time_s,emg_1\n0,1\n", "not a Handscope recording");
    let mut version = good.clone();
    version[8] = 9;
    check(
        &version,
        "recording format version 9, this version of Handscope reads version 1",
    );
    let mut flipped = good.clone();
    flipped[40] ^= 0xff;
    check(&flipped, "fails its checksum");
    let mut huge = good[..HEADER_BYTES].to_vec();
    huge.extend_from_slice(&[TAG_SAMPLES, 0xff, 0xff, 0xff, 0x7f]);
    check(&huge, "byte 16: chunk claims 2147483647 bytes");
    let error = read_recording(&good[..], &Limits { max_samples: 100 })
        .unwrap_err()
        .to_string();
    assert!(
        error.ends_with("more than 100 samples, the limit for one recording"),
        "{error}"
    );
}

#[test]
fn bad_samples_are_skipped_with_their_offset_and_the_rest_kept() {
    let mut file = Vec::new();
    let mut writer = RecordingWriter::new(&mut file, &Metadata::default()).unwrap();
    writer
        .push_sample(StreamKind::Exo, 0.0, &[1.0, 2.0])
        .unwrap();
    assert!(matches!(
        writer.push_sample(StreamKind::Exo, 0.1, &[f32::NAN, 2.0]),
        Err(WriteError::Sample(_))
    ));
    assert!(matches!(
        writer.push_sample(StreamKind::Exo, -1.0, &[1.0, 2.0]),
        Err(WriteError::Sample(_))
    ));
    writer
        .push_sample(StreamKind::Exo, 0.05, &[3.0, 4.0])
        .unwrap();
    writer.finish().unwrap();
    // The file ends with the chunk of the second sample (5 head + 22 payload + 4 checksum bytes)
    // and the end chunk (9 bytes). Smuggle a NaN into the sample's current and fix the checksum,
    // so only the sample is wrong.
    let payload_end = file.len() - 9 - 4;
    let chunk_start = payload_end - 22 - 5;
    file[payload_end - 4..payload_end].copy_from_slice(&f32::NAN.to_le_bytes());
    let crc = crc32fast::hash(&file[chunk_start..payload_end]);
    file[payload_end..payload_end + 4].copy_from_slice(&crc.to_le_bytes());
    let imported = read(&file).unwrap();
    assert_eq!(
        imported.recording.stream(StreamKind::Exo).unwrap().times(),
        [0.0]
    );
    assert_eq!(imported.warnings.len(), 1);
    assert_eq!(
        imported.warnings[0].to_string(),
        format!(
            "byte {chunk_start}: sample skipped: exo sample at 0.05 s has a non-finite motor_current_a"
        )
    );
}

#[test]
fn open_segment_of_a_crashed_session_ends_at_the_last_sample() {
    let mut file = Vec::new();
    let mut writer = RecordingWriter::new(&mut file, &Metadata::default()).unwrap();
    writer.push_modality(0.5, Some(Modality::Opposing)).unwrap();
    writer
        .push_sample(StreamKind::Exo, 0.0, &[1.0, 2.0])
        .unwrap();
    writer
        .push_sample(StreamKind::Exo, 3.0, &[1.0, 2.0])
        .unwrap();
    drop(writer);
    let imported = read(&file).unwrap();
    assert_eq!(
        imported.recording.segments,
        [Segment {
            start: 0.5,
            end: 3.0,
            modality: Modality::Opposing
        }]
    );
}
