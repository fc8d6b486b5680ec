//! LSL's clock offsets: taken out of the file before the `xdf` crate parses it, split into epochs
//! at clock resets, and interpolated to put each sample on the synchronised clock.

use std::collections::BTreeMap;

use super::XdfError;
use crate::format::{ImportWarning, Location, args};
use handscope_locale::Message;

/// The file without its clock offset chunks, the offsets of each stream in file order, and
/// warnings about a broken end.
pub(super) struct SplitFile {
    pub(super) kept: Vec<u8>,
    pub(super) offsets: BTreeMap<u32, Vec<(f64, f64)>>,
    pub(super) warnings: Vec<ImportWarning>,
}

pub(super) const MAGIC: &[u8] = b"XDF:";
pub(super) const CLOCK_OFFSET_TAG: u16 = 4;

/// Walks the file's chunks (a 1-, 4- or 8-byte length, then a 2-byte tag and the content) and
/// takes the clock offsets out; stops with a warning at a chunk whose length does not fit.
pub(super) fn split_clock_offsets(bytes: &[u8]) -> Result<SplitFile, XdfError> {
    let Some(mut rest) = bytes.strip_prefix(MAGIC) else {
        return Err(XdfError::NotXdf);
    };
    let mut split = SplitFile {
        kept: Vec::with_capacity(bytes.len()),
        offsets: BTreeMap::new(),
        warnings: Vec::new(),
    };
    split.kept.extend_from_slice(MAGIC);
    while !rest.is_empty() {
        let offset = (bytes.len() - rest.len()) as u64;
        let Some((chunk, content, after)) = next_chunk(rest) else {
            split.warnings.push(ImportWarning {
                location: Location::Byte(offset),
                message: Message::new("error-import-xdf-cut").arg("bytes", args::count(rest.len())),
            });
            break;
        };
        let tag = content
            .first_chunk::<2>()
            .map(|tag| u16::from_le_bytes(*tag));
        if tag == Some(CLOCK_OFFSET_TAG) {
            match clock_offset(content) {
                Some((stream_id, offset)) => {
                    split.offsets.entry(stream_id).or_default().push(offset)
                }
                None => split.warnings.push(ImportWarning {
                    location: Location::Byte(offset),
                    message: Message::new("error-import-xdf-clock-short"),
                }),
            }
        } else {
            split.kept.extend_from_slice(chunk);
        }
        rest = after;
    }
    Ok(split)
}

/// The first chunk of `bytes`, its content (tag and all) and the bytes after it.
fn next_chunk(bytes: &[u8]) -> Option<(&[u8], &[u8], &[u8])> {
    let (&n_length_bytes, after) = bytes.split_first()?;
    let (length, after) = match n_length_bytes {
        1 => after
            .split_first()
            .map(|(&length, after)| (u64::from(length), after))?,
        4 => after
            .split_first_chunk::<4>()
            .map(|(length, after)| (u64::from(u32::from_le_bytes(*length)), after))?,
        8 => after
            .split_first_chunk::<8>()
            .map(|(length, after)| (u64::from_le_bytes(*length), after))?,
        _ => return None,
    };
    let header_len = bytes.len() - after.len();
    let total = header_len.checked_add(usize::try_from(length).ok()?)?;
    let chunk = bytes.get(..total)?;
    Some((chunk, chunk.get(header_len..)?, bytes.get(total..)?))
}

/// A clock offset chunk's stream id, collection time and offset value.
fn clock_offset(content: &[u8]) -> Option<(u32, (f64, f64))> {
    let (_tag, rest) = content.split_first_chunk::<2>()?;
    let (stream_id, rest) = rest.split_first_chunk::<4>()?;
    let (time, rest) = rest.split_first_chunk::<8>()?;
    let (value, _) = rest.split_first_chunk::<8>()?;
    let offset = (f64::from_le_bytes(*time), f64::from_le_bytes(*value));
    Some((u32::from_le_bytes(*stream_id), offset))
}

/// A stream's clock offsets, split into epochs at each clock reset.
pub(super) struct Clock {
    /// (collection time, offset) pairs; times never decrease within an epoch.
    epochs: Vec<Vec<(f64, f64)>>,
}

impl Clock {
    pub(super) fn new(offsets: &[(f64, f64)]) -> Clock {
        let mut epochs: Vec<Vec<(f64, f64)>> = Vec::new();
        let finite = offsets
            .iter()
            .filter(|(time, value)| time.is_finite() && value.is_finite());
        for &(time, value) in finite {
            match epochs.last_mut() {
                Some(epoch) if epoch.last().is_some_and(|&(previous, _)| time >= previous) => {
                    epoch.push((time, value));
                }
                _ => epochs.push(vec![(time, value)]),
            }
        }
        Clock { epochs }
    }

    /// The synchronised time of a sample stamped `time` on the stream's own clock.
    pub(super) fn correct(&self, time: f64) -> f64 {
        let distance = |epoch: &Vec<(f64, f64)>| match (epoch.first(), epoch.last()) {
            (Some(&(first, _)), Some(&(last, _))) => (first - time).max(time - last).max(0.0),
            _ => f64::INFINITY,
        };
        let nearest = self
            .epochs
            .iter()
            .min_by(|a, b| distance(a).total_cmp(&distance(b)));
        nearest.map_or(time, |epoch| time + interpolate(epoch, time))
    }
}

/// The offset at `time`: linear between the measurements around it, constant beyond them.
fn interpolate(epoch: &[(f64, f64)], time: f64) -> f64 {
    let after = epoch.partition_point(|&(collected, _)| collected <= time);
    let before = after.checked_sub(1).and_then(|i| epoch.get(i));
    match (before, epoch.get(after)) {
        (Some(&(t0, v0)), Some(&(t1, v1))) if t1 > t0 => v0 + (v1 - v0) * (time - t0) / (t1 - t0),
        (Some(&(_, value)), _) | (None, Some(&(_, value))) => value,
        (None, None) => 0.0,
    }
}
