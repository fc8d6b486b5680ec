//! Unit tests of the XDF reader on the fixtures in `tests/data/xdf/` and of its clock and modality
//! helpers, and a round trip through [`write_xdf`].

use super::clock::Clock;
use super::read::split_modalities;
use super::*;
use crate::format::{ImportWarning, Imported, Location};
use crate::recording::{Marker, Modality, Segment};
use handscope_locale::Locale;

const MINIMAL: &[u8] = include_bytes!("../../../tests/data/xdf/minimal.xdf");
const CLOCK_RESETS: &[u8] = include_bytes!("../../../tests/data/xdf/clock_resets.xdf");
const EMPTY_STREAMS: &[u8] = include_bytes!("../../../tests/data/xdf/empty_streams.xdf");

fn name(name: &str) -> XdfSelector {
    XdfSelector::Name(name.to_owned())
}

fn mapping(rules: Vec<XdfRule>) -> XdfMapping {
    XdfMapping { rules }
}

fn assert_near(found: f64, expected: f64, tolerance: f64) {
    assert!(
        (found - expected).abs() <= tolerance,
        "{found} is not within {tolerance} of {expected}"
    );
}

/// Checks one stream of `describe_xdf` against a README table: id, name, type, channels,
/// format, nominal rate, samples, and the first and last synchronised time.
fn check_info(
    info: &XdfStreamInfo,
    (id, name, stream_type, n_channels, format): (u32, &str, &str, usize, &str),
    (rate_hz, n_samples): (Option<f64>, usize),
    span: Option<(f64, f64)>,
    tolerance: f64,
) {
    assert_eq!(info.id, id);
    assert_eq!(info.name.as_deref(), Some(name));
    assert_eq!(info.stream_type.as_deref(), Some(stream_type));
    assert_eq!(
        (info.n_channels, info.format),
        (n_channels, format),
        "{name}"
    );
    assert_eq!(
        (info.nominal_rate_hz, info.n_samples),
        (rate_hz, n_samples),
        "{name}"
    );
    match (info.time_span, span) {
        (Some((first, last)), Some((expected_first, expected_last))) => {
            assert_near(first, expected_first, tolerance);
            assert_near(last, expected_last, tolerance);
        }
        (found, expected) => assert_eq!(found, expected, "{name}"),
    }
}

fn warnings(imported: &Imported) -> Vec<String> {
    imported.warnings.iter().map(ToString::to_string).collect()
}

#[test]
fn describes_minimal_xdf() {
    let streams = describe_xdf(MINIMAL).unwrap();
    assert_eq!(streams.len(), 2);
    // The README's 5.1 to 5.9, plus the stream's clock offset of -0.1 s.
    let span = Some((5.1 - 0.1, 5.9 - 0.1));
    let info = (0, "SendDataC", "EEG", 3, "int16");
    check_info(&streams[0], info, (Some(10.0), 9), span, 1e-12);
    // No clock offsets: the README's times as they are.
    let info = (0x02C0_FFEE, "SendDataString", "StringMarker", 1, "string");
    check_info(&streams[1], info, (Some(10.0), 9), Some((5.1, 5.9)), 1e-12);
}

#[test]
fn maps_minimal_xdf_with_chosen_channels() {
    let rules = vec![
        XdfRule::new(name("SendDataC"), XdfTarget::Stream(StreamKind::Exo))
            .with_channels(vec![0, 2]),
        XdfRule::new(
            XdfSelector::Type("stringmarker".to_owned()),
            XdfTarget::Markers,
        ),
    ];
    let imported = read_xdf(MINIMAL, &mapping(rules)).unwrap();
    assert_eq!(warnings(&imported), [] as [&str; 0]);
    let exo = imported.recording.stream(StreamKind::Exo).unwrap();
    let table = [
        [192, 255, 238],
        [12, 22, 32],
        [13, 23, 33],
        [14, 24, 34],
        [15, 25, 35],
        [12, 22, 32],
        [13, 23, 33],
        [14, 24, 34],
        [15, 25, 35],
    ];
    for (i, row) in table.iter().enumerate() {
        assert_eq!(exo.sample(i).unwrap(), [row[0] as f32, row[2] as f32]);
        assert_near(exo.times()[i], 5.1 + 0.1 * i as f64 - 0.1, 1e-12);
    }
    let markers = &imported.recording.markers;
    let labels: Vec<&str> = markers.iter().map(|m| m.label.as_str()).collect();
    assert!(
        labels[0].starts_with("<?xml version=\"1.0\"?>"),
        "{}",
        labels[0]
    );
    assert_eq!(
        labels[1..],
        [
            "Hello", "World", "from", "LSL", "Hello", "World", "from", "LSL"
        ]
    );
    assert_near(markers[8].time, 5.9, 1e-12);
}

#[test]
fn mapping_errors_name_the_stream() {
    let check = |rule: XdfRule, message: &str| {
        let error = read_xdf(MINIMAL, &mapping(vec![rule])).unwrap_err();
        assert_eq!(error.to_string(), message);
    };
    let emg = XdfTarget::Stream(StreamKind::Emg);
    let tracker = XdfTarget::Stream(StreamKind::Tracker);
    check(
        XdfRule::new(name("SendDataC"), emg),
        "XDF stream \"SendDataC\" has 3 channels, expected 8 for emg",
    );
    check(
        XdfRule::new(name("SendDataC"), tracker).with_channels(vec![3]),
        "the mapping takes channel 3 of XDF stream \"SendDataC\", which has 3",
    );
    check(
        XdfRule::new(name("SendDataC"), tracker).with_channels(vec![0, 1]),
        "the mapping lists 2 channels of XDF stream \"SendDataC\", tracker takes 1",
    );
    check(
        XdfRule::new(name("SendDataString"), tracker),
        "XDF stream \"SendDataString\" holds strings, tracker needs numbers",
    );
    let error = read_xdf(MINIMAL, &XdfMapping::default()).unwrap_err();
    assert_eq!(
        error.to_string(),
        "none of the 2 XDF streams matches the mapping"
    );
    // The matching rule is the first: this one makes the EEG stream markers of its channel 1.
    let rules = vec![
        XdfRule::new(name("SendDataC"), XdfTarget::Markers).with_channels(vec![1]),
        XdfRule::new(XdfSelector::Type("EEG".to_owned()), emg),
    ];
    let imported = read_xdf(MINIMAL, &mapping(rules)).unwrap();
    let labels: Vec<&str> = imported
        .recording
        .markers
        .iter()
        .map(|m| m.label.as_str())
        .collect();
    assert_eq!(
        labels,
        ["255", "22", "23", "24", "25", "22", "23", "24", "25"]
    );
    assert_eq!(
        warnings(&imported),
        [
            "stream \"SendDataString\": no rule of the mapping matches type \"StringMarker\"; \
          skipped (1 channels of string)"
        ]
    );
}

#[test]
fn describes_and_maps_clock_resets_xdf() {
    let streams = describe_xdf(CLOCK_RESETS).unwrap();
    assert_eq!(streams.len(), 2);
    // The first and last time stamps plus the offsets of their clock epochs, -652340.284 s
    // before the reset and 1121.166 s after it (to the README's 3 decimals). The README's EEG
    // time stamps are evenly spaced, as pyxdf's dejittering makes them; we keep the file's own
    // stamps, the footer's first_timestamp and last_timestamp.
    let (before, after) = (-652_340.284, 1121.166);
    let markers = Some((653_153.212_188 + before, 259.653_828 + after));
    let info = (1, "MyMarkerStream", "Markers", 1, "string");
    check_info(&streams[0], info, (None, 175), markers, 1e-3);
    let eeg = Some((653_150.379_117 + before, 261.926_703_3 + after));
    let info = (2, "BioSemi", "EEG", 8, "float32");
    check_info(&streams[1], info, (Some(100.0), 27_815), eeg, 1e-3);

    let rules = vec![
        XdfRule::new(name("BioSemi"), XdfTarget::Stream(StreamKind::Emg)),
        XdfRule::new(XdfSelector::Type("Markers".to_owned()), XdfTarget::Markers),
    ];
    let imported = read_xdf(CLOCK_RESETS, &mapping(rules)).unwrap();
    assert_eq!(warnings(&imported), [] as [&str; 0]);
    let emg = imported.recording.stream(StreamKind::Emg).unwrap();
    assert_eq!(emg.len(), 27_815);
    assert!(emg.times().windows(2).all(|pair| pair[0] <= pair[1]));
    let first = [0.142, 0.463, 0.354, 0.220, 0.761, 0.323, 0.312, 0.861];
    let last = [0.873, 0.064, 0.684, 0.153, 0.306, 0.123, 0.711, 0.892];
    for (found, expected) in emg.sample(0).unwrap().iter().zip(first) {
        assert_near(f64::from(*found), expected, 5e-4);
    }
    for (found, expected) in emg.sample(emg.len() - 1).unwrap().iter().zip(last) {
        assert_near(f64::from(*found), expected, 5e-4);
    }
    let markers = &imported.recording.markers;
    assert_eq!(markers.len(), 175);
    let labels: Vec<&str> = markers.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(labels[..5], ["XXX", "Test", "Blah", "Test", "Test-1-2-3"]);
    assert_eq!(
        labels[170..],
        ["Test-1-2-3", "Testtest", "Test", "Test-1-2-3", "XXX"]
    );
    assert_near(markers[1].time, 653_156.001_700 + before, 1e-3);
    assert_near(markers[170].time, 255.326_187 + after, 1e-3);
}

#[test]
fn describes_and_maps_empty_streams_xdf() {
    let streams = describe_xdf(EMPTY_STREAMS).unwrap();
    let ids: Vec<u32> = streams.iter().map(|s| s.id).collect();
    assert_eq!(ids, [1, 2, 3, 4]);
    // Offsets are about -2e-5 s here.
    let ctrl = Some((91_725.014_004, 91_725.014_004));
    check_info(
        &streams[0],
        (1, "ctrl", "control", 1, "string"),
        (None, 1),
        ctrl,
        1e-4,
    );
    let info = (
        2,
        "Empty marker stream: test stream 0 counter",
        "data",
        1,
        "string",
    );
    check_info(&streams[1], info, (None, 0), None, 0.0);
    let info = (
        3,
        "Empty data stream: test stream 0 counter",
        "data",
        1,
        "float32",
    );
    check_info(&streams[2], info, (Some(1.0), 0), None, 0.0);
    let data = Some((91_725.213_948, 91_734.213_948));
    let info = (4, "Data stream: test stream 0 counter", "data", 1, "int32");
    check_info(&streams[3], info, (Some(1.0), 10), data, 1e-4);
    assert_eq!(streams[2].channel_labels, ["ch:00"]);
    assert_eq!(streams[0].channel_labels, [] as [&str; 0]);

    let tracker = XdfTarget::Stream(StreamKind::Tracker);
    let rules = vec![
        XdfRule::new(name("Empty data stream: test stream 0 counter"), tracker),
        XdfRule::new(name("Data stream: test stream 0 counter"), tracker),
        XdfRule::new(name("ctrl"), XdfTarget::Markers),
    ];
    let imported = read_xdf(EMPTY_STREAMS, &mapping(rules)).unwrap();
    assert_eq!(
        warnings(&imported),
        [
            "stream \"Empty marker stream: test stream 0 counter\": no rule of the mapping \
             matches type \"data\"; skipped (1 channels of string)",
            "stream \"Empty data stream: test stream 0 counter\": has no samples; no tracker",
        ]
    );
    let counter = imported.recording.stream(StreamKind::Tracker).unwrap();
    let values: Vec<f32> = (0..10).map(|i| i as f32).collect();
    assert_eq!(counter.values(), values);
    assert_near(counter.times()[0], 91_725.213_948, 1e-4);
    let markers = &imported.recording.markers;
    assert_eq!(markers.len(), 1);
    assert_eq!(markers[0].label, "{\"state\": 2}");
}

#[test]
fn a_cut_short_file_loads_what_it_has() {
    let imported = read_xdf(
        &EMPTY_STREAMS[..5000],
        &mapping(vec![XdfRule::new(
            name("Data stream: test stream 0 counter"),
            XdfTarget::Stream(StreamKind::Tracker),
        )]),
    );
    let imported = imported.unwrap();
    let cut: Vec<&ImportWarning> = imported
        .warnings
        .iter()
        .filter(|w| matches!(w.location, Location::Byte(_)))
        .collect();
    assert_eq!(cut.len(), 1, "{:?}", imported.warnings);
    assert!(
        cut[0]
            .message
            .localize(Locale::En)
            .starts_with("the chunk here is cut short"),
        "{}",
        cut[0]
    );
    assert_eq!(
        read_xdf(b"PK\x03\x04", &XdfMapping::default()),
        Err(XdfError::NotXdf)
    );
    assert!(matches!(describe_xdf(b"XDF:"), Err(XdfError::Parse { .. })));
}

#[test]
fn clock_offsets_interpolate_within_an_epoch_and_epochs_split_at_resets() {
    let check = |offsets: &[(f64, f64)], times: &[(f64, f64)]| {
        let clock = Clock::new(offsets);
        for &(time, expected) in times {
            assert_eq!(clock.correct(time), expected, "{time} with {offsets:?}");
        }
    };
    check(&[], &[(3.0, 3.0)]);
    check(
        &[(10.0, -1.0), (20.0, -3.0)],
        &[(0.0, -1.0), (15.0, 13.0), (25.0, 22.0)],
    );
    check(&[(10.0, -1.0), (10.0, -3.0)], &[(10.0, 7.0), (11.0, 8.0)]);
    // A reset: the clock restarts near 0 with another offset.
    let reset = [(100.0, -50.0), (110.0, -50.0), (5.0, 200.0), (15.0, 200.0)];
    check(
        &reset,
        &[(105.0, 55.0), (0.0, 200.0), (50.0, 250.0), (70.0, 20.0)],
    );
    check(&[(f64::NAN, 1.0), (1.0, f64::INFINITY)], &[(2.0, 2.0)]);
}

#[test]
fn modality_markers_become_segments() {
    let markers = |list: &[(f64, &str)]| -> Vec<(Marker, String)> {
        let marker = |&(time, label): &(f64, &str)| Marker {
            time,
            label: label.to_owned(),
        };
        list.iter()
            .map(|m| (marker(m), "cues".to_owned()))
            .collect()
    };
    let input = markers(&[
        (0.0, "modality:passive"),
        (1.0, "go"),
        (10.0, "modality: Helping"),
        (20.0, "modality:none"),
        (25.0, "modality:resting"),
        (30.0, "modality:opposing"),
    ]);
    let mut warnings = Vec::new();
    let (segments, plain) = split_modalities(input, Some(40.0), &mut warnings);
    let segment = |start, end, modality| Segment {
        start,
        end,
        modality,
    };
    assert_eq!(
        segments,
        [
            segment(0.0, 10.0, Modality::Passive),
            segment(10.0, 20.0, Modality::Helping),
            segment(30.0, 40.0, Modality::Opposing),
        ]
    );
    let labels: Vec<&str> = plain.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(labels, ["go", "modality:resting"]);
    let warnings: Vec<String> = warnings.iter().map(ToString::to_string).collect();
    assert_eq!(
        warnings,
        [
            "stream \"cues\": marker \"modality:resting\" at 25 s names no modality (helping, \
          passive, opposing, none)"
        ]
    );
    let mut warnings = Vec::new();
    let (segments, _) = split_modalities(
        markers(&[(5.0, "modality:passive")]),
        Some(5.0),
        &mut warnings,
    );
    assert_eq!(segments, []);
    assert_eq!(
        warnings[0].to_string(),
        "stream \"cues\": the passive segment at 5 s has no duration; dropped"
    );
}

#[test]
fn a_simulated_recording_round_trips_through_write_xdf() {
    use crate::recording::Recording;
    use crate::sim::{SimConfig, simulate_sequence};

    let config = SimConfig::default();
    let segment = |start, end, modality| Segment {
        start,
        end,
        modality,
    };
    // Back to back, then a gap: the writer closes a segment only where the next does not start.
    let plan = [
        segment(0.0, 4.0, Modality::Helping),
        segment(4.0, 8.0, Modality::Passive),
        segment(9.0, 12.0, Modality::Opposing),
    ];
    let mut recording: Recording =
        simulate_sequence(&config.user(0), &config.session(0, 0), &plan, 12.0, 3);
    recording.markers = [(1.5, "grip"), (1.5, "cue, open"), (10.0, "rest")]
        .map(|(time, label)| Marker {
            time,
            label: label.to_owned(),
        })
        .to_vec();
    assert_eq!(recording.streams.len(), StreamKind::ALL.len());
    let mut file = Vec::new();
    write_xdf(&recording, &mut file).unwrap();
    let imported = read_xdf(&file, &XdfMapping::default()).unwrap();
    assert_eq!(warnings(&imported), [] as [&str; 0]);
    let read = imported.recording;
    assert_eq!(read.streams, recording.streams);
    assert_eq!(read.segments, recording.segments);
    assert_eq!(read.markers, recording.markers);

    let streams = describe_xdf(&file).unwrap();
    let emg = &streams[0];
    assert_eq!(
        (emg.name.as_deref(), emg.stream_type.as_deref()),
        (Some("emg"), Some("EMG"))
    );
    assert_eq!(emg.channel_labels, StreamKind::Emg.channels());
    assert_eq!(emg.nominal_rate_hz, Some(StreamKind::Emg.nominal_rate_hz()));
    let markers = &streams[3];
    assert_eq!(
        (markers.id, markers.format, markers.nominal_rate_hz),
        (4, "string", None)
    );
}
