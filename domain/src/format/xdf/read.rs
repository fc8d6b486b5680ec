//! Reading: the file's streams on the synchronised clock, mapped onto a recording, with modality
//! markers turned into segments.

use std::collections::BTreeMap;

use xdf::Values;

use super::XdfMapping;
use super::clock::{Clock, split_clock_offsets};
use super::{MODALITY_NONE, MODALITY_PREFIX, XdfError, XdfRule, XdfStreamInfo, XdfTarget};
use crate::format::{ImportWarning, Imported, Location, args};
use crate::recording::{Marker, Modality, Recording, Segment};
use crate::stream::{Stream, StreamKind, Timestamp};
use handscope_locale::{Localize, Message};

/// Lists the file's streams, in the order of their ids, with their synchronised time spans.
///
/// Errs when the bytes are not an XDF file the `xdf` crate can parse.
pub fn describe_xdf(bytes: &[u8]) -> Result<Vec<XdfStreamInfo>, XdfError> {
    let (streams, _) = parse(bytes)?;
    Ok(streams.into_iter().map(|stream| stream.info).collect())
}

/// Reads the streams `mapping` selects, on the synchronised clock, with the markers and segments.
///
/// Returns warnings for streams no rule matches, mapped streams without samples, samples that
/// cannot join their stream (no timestamp, not finite, a value the target cannot take), unknown
/// modality markers and a file cut short. Errs when the file cannot be parsed, when no stream
/// matches, or when a mapped stream does not fit its target: a wrong channel count, strings for
/// numbers, or two streams onto one.
pub fn read_xdf(bytes: &[u8], mapping: &XdfMapping) -> Result<Imported, XdfError> {
    let (streams, mut warnings) = parse(bytes)?;
    let mut recording = Recording::default();
    let mut sources: BTreeMap<StreamKind, String> = BTreeMap::new();
    let mut markers: Vec<(Marker, String)> = Vec::new();
    let mut n_mapped = 0;
    for stream in &streams {
        let label = stream.info.label();
        let Some(rule) = mapping.rule_for(&stream.info) else {
            let info = &stream.info;
            let message = Message::new("error-import-xdf-no-rule")
                .arg(
                    "type",
                    args::debug(info.stream_type.as_deref().unwrap_or("")),
                )
                .arg("n_channels", args::count(info.n_channels))
                .arg("format", args::text(info.format));
            warnings.push(warning(&label, message));
            continue;
        };
        n_mapped += 1;
        let channels = channels_of(rule, &stream.info)?;
        if let XdfTarget::Stream(kind) = rule.target
            && stream.info.format == "string"
        {
            return Err(XdfError::NotNumeric {
                stream: label,
                kind,
            });
        }
        if stream.n_untimed > 0 {
            let message = Message::new("error-import-xdf-untimed")
                .arg("count", args::count(stream.n_untimed));
            warnings.push(warning(&label, message));
        }
        if stream.samples.is_empty() {
            warnings.push(warning(
                &label,
                Message::new("error-import-xdf-no-samples").arg("target", args::text(rule.target)),
            ));
            continue;
        }
        let skipped = match rule.target {
            XdfTarget::Stream(kind) => {
                if let Some(first) = sources.get(&kind) {
                    return Err(XdfError::Ambiguous {
                        kind,
                        first: first.clone(),
                        second: label,
                    });
                }
                let (converted, skipped) = to_stream(kind, stream, &channels);
                if !converted.is_empty() {
                    sources.insert(kind, label.clone());
                    recording.streams.insert(kind, converted);
                }
                skipped
            }
            XdfTarget::Markers => to_markers(stream, &channels, &label, &mut markers),
        };
        if let Some(skipped) = skipped {
            warnings.push(warning(&label, skipped));
        }
    }
    if n_mapped == 0 {
        return Err(XdfError::NothingMapped {
            n_streams: streams.len(),
        });
    }
    markers.sort_by(|(a, _), (b, _)| a.time.total_cmp(&b.time));
    let stream_end = recording.time_span().map(|(_, end)| end);
    let marker_end = markers.last().map(|(marker, _)| marker.time);
    let end = match (stream_end, marker_end) {
        (Some(a), Some(b)) => Some(a.max(b)),
        (a, b) => a.or(b),
    };
    let (segments, plain) = split_modalities(markers, end, &mut warnings);
    recording.segments = segments;
    recording.markers = plain;
    Ok(Imported {
        recording,
        warnings,
    })
}

/// One XDF stream, its samples on the synchronised clock in time order.
struct SyncedStream {
    info: XdfStreamInfo,
    samples: Vec<(Timestamp, Values)>,
    n_untimed: usize,
}

fn warning(stream: &str, message: Message) -> ImportWarning {
    ImportWarning {
        location: Location::Stream(stream.to_owned()),
        message,
    }
}

/// Parses the file and puts every stream on the synchronised clock.
fn parse(bytes: &[u8]) -> Result<(Vec<SyncedStream>, Vec<ImportWarning>), XdfError> {
    let split = split_clock_offsets(bytes)?;
    let file = xdf::XDFFile::from_bytes(&split.kept).map_err(|error| XdfError::Parse {
        reason: error.to_string(),
    })?;
    // The crate's stream type is not public, so its fields are read here, in a closure.
    let mut streams: Vec<SyncedStream> = file
        .streams
        .into_iter()
        .map(|stream| {
            let clock = Clock::new(split.offsets.get(&stream.id).map_or(&[], Vec::as_slice));
            let channel_labels = stream
                .header
                .get_child("desc")
                .and_then(|desc| desc.get_child("channels"))
                .map(|channels| {
                    let channels = channels
                        .children
                        .iter()
                        .filter_map(|node| node.as_element());
                    let channels = channels.filter(|channel| channel.name == "channel");
                    let labels = channels.map(|channel| channel.get_child("label")?.get_text());
                    let labels = labels.map(|label| label.unwrap_or_default().trim().to_owned());
                    labels.collect()
                })
                .unwrap_or_default();
            let n_samples = stream.samples.len();
            let mut samples: Vec<(Timestamp, Values)> = stream
                .samples
                .into_iter()
                .filter_map(|sample| Some((clock.correct(sample.timestamp?), sample.values)))
                .collect();
            samples.sort_by(|(a, _), (b, _)| a.total_cmp(b));
            let mut finite = samples
                .iter()
                .map(|(time, _)| *time)
                .filter(|time| time.is_finite());
            let first = finite.next();
            let time_span = first.map(|first| (first, finite.next_back().unwrap_or(first)));
            let info = XdfStreamInfo {
                id: stream.id,
                name: stream.name.map(|name| name.to_string()),
                stream_type: stream.r#type.map(|stream_type| stream_type.to_string()),
                n_channels: usize::try_from(stream.channel_count).unwrap_or(usize::MAX),
                channel_labels,
                format: format_name(stream.format),
                nominal_rate_hz: stream
                    .nominal_srate
                    .filter(|rate| rate.is_finite() && *rate > 0.0),
                n_samples,
                time_span,
            };
            let n_untimed = n_samples - samples.len();
            SyncedStream {
                info,
                samples,
                n_untimed,
            }
        })
        .collect();
    streams.sort_by_key(|stream| stream.info.id);
    Ok((streams, split.warnings))
}

fn format_name(format: xdf::Format) -> &'static str {
    match format {
        xdf::Format::Int8 => "int8",
        xdf::Format::Int16 => "int16",
        xdf::Format::Int32 => "int32",
        xdf::Format::Int64 => "int64",
        xdf::Format::Float32 => "float32",
        xdf::Format::Float64 => "double64",
        xdf::Format::String => "string",
    }
}

/// The XDF channel for each of the target's channels.
fn channels_of(rule: &XdfRule, info: &XdfStreamInfo) -> Result<Vec<usize>, XdfError> {
    let expected = rule.target.n_channels();
    let Some(channels) = &rule.channels else {
        if info.n_channels != expected {
            return Err(XdfError::ChannelCount {
                stream: info.label(),
                found: info.n_channels,
                expected,
                target: rule.target,
            });
        }
        return Ok((0..expected).collect());
    };
    if channels.len() != expected {
        return Err(XdfError::RuleChannelCount {
            stream: info.label(),
            found: channels.len(),
            expected,
            target: rule.target,
        });
    }
    if let Some(&channel) = channels.iter().find(|&&channel| channel >= info.n_channels) {
        return Err(XdfError::ChannelIndex {
            stream: info.label(),
            channel,
            n_channels: info.n_channels,
        });
    }
    Ok(channels.clone())
}

/// The samples as a stream of `kind`, and what was skipped, if anything.
fn to_stream(
    kind: StreamKind,
    stream: &SyncedStream,
    channels: &[usize],
) -> (Stream, Option<Message>) {
    let mut converted = Stream::with_capacity(kind, stream.samples.len());
    let mut n_skipped = 0;
    let mut first_problem = None;
    for (time, sample) in &stream.samples {
        let picked = channels.iter().map(|&channel| number_at(sample, channel));
        let result = match picked.collect::<Option<Vec<f32>>>() {
            Some(values) => converted
                .push(*time, &values)
                .map_err(|error| error.message()),
            None => {
                Err(Message::new("error-import-xdf-lacks-channel").arg("time", args::float(*time)))
            }
        };
        if let Err(problem) = result {
            n_skipped += 1;
            first_problem.get_or_insert(problem);
        }
    }
    let skipped = first_problem.map(|first| {
        let n_samples = stream.samples.len();
        Message::new("error-import-xdf-samples-skipped")
            .arg("n_skipped", args::count(n_skipped))
            .arg("n_samples", args::count(n_samples))
            .arg("first", first)
    });
    (converted, skipped)
}

/// Collects the stream's labels into `markers`; returns what was skipped, if anything.
fn to_markers(
    stream: &SyncedStream,
    channels: &[usize],
    label: &str,
    markers: &mut Vec<(Marker, String)>,
) -> Option<Message> {
    let channel = channels.first().copied().unwrap_or(0);
    let mut n_skipped = 0;
    for (time, sample) in &stream.samples {
        match text_at(sample, channel) {
            Some(text) if time.is_finite() => {
                let marker = Marker {
                    time: *time,
                    label: text,
                };
                markers.push((marker, label.to_owned()));
            }
            _ => n_skipped += 1,
        }
    }
    (n_skipped > 0).then(|| {
        let n_samples = stream.samples.len();
        Message::new("error-import-xdf-markers-skipped")
            .arg("n_skipped", args::count(n_skipped))
            .arg("n_samples", args::count(n_samples))
    })
}

/// One channel's value as an `f32` (the nearest, for 32- and 64-bit numbers).
fn number_at(values: &Values, channel: usize) -> Option<f32> {
    match values {
        Values::Int8(v) => v.get(channel).map(|&x| f32::from(x)),
        Values::Int16(v) => v.get(channel).map(|&x| f32::from(x)),
        Values::Int32(v) => v.get(channel).map(|&x| x as f32),
        Values::Int64(v) => v.get(channel).map(|&x| x as f32),
        Values::Float32(v) => v.get(channel).copied(),
        Values::Float64(v) => v.get(channel).map(|&x| x as f32),
        Values::String(_) => None,
    }
}

/// One channel's value as a marker label: a string as it is, a number written out.
fn text_at(values: &Values, channel: usize) -> Option<String> {
    fn nth<T: ToString>(v: &[T], channel: usize) -> Option<String> {
        v.get(channel).map(ToString::to_string)
    }
    match values {
        Values::String(text) => (channel == 0).then(|| text.clone()),
        Values::Int8(v) => nth(v, channel),
        Values::Int16(v) => nth(v, channel),
        Values::Int32(v) => nth(v, channel),
        Values::Int64(v) => nth(v, channel),
        Values::Float32(v) => nth(v, channel),
        Values::Float64(v) => nth(v, channel),
    }
}

/// Turns modality markers (in time order) into segments; returns the segments and the other
/// markers.
pub(super) fn split_modalities(
    markers: Vec<(Marker, String)>,
    end: Option<Timestamp>,
    warnings: &mut Vec<ImportWarning>,
) -> (Vec<Segment>, Vec<Marker>) {
    let mut segments = Vec::new();
    let mut plain = Vec::new();
    let mut open: Option<(Timestamp, Modality, String)> = None;
    let mut close =
        |open: Option<(Timestamp, Modality, String)>, end: Timestamp, warnings: &mut Vec<_>| {
            let Some((start, modality, source)) = open else {
                return;
            };
            if end > start {
                segments.push(Segment {
                    start,
                    end,
                    modality,
                });
            } else {
                let message = Message::new("error-import-xdf-no-duration")
                    .arg("modality", args::text(modality))
                    .arg("start", args::float(start));
                warnings.push(warning(&source, message));
            }
        };
    for (marker, source) in markers {
        let Some(name) = marker.label.strip_prefix(MODALITY_PREFIX) else {
            plain.push(marker);
            continue;
        };
        let name = name.trim().to_ascii_lowercase();
        let next = match Modality::from_name(&name) {
            Some(modality) => Some(modality),
            None if name == MODALITY_NONE => None,
            None => {
                let message = Message::new("error-import-xdf-no-modality")
                    .arg("label", args::debug(&marker.label))
                    .arg("time", args::float(marker.time));
                warnings.push(warning(&source, message));
                plain.push(marker);
                continue;
            }
        };
        close(open.take(), marker.time, warnings);
        open = next.map(|modality| (marker.time, modality, source));
    }
    if let Some(end) = end {
        close(open, end, warnings);
    }
    (segments, plain)
}
