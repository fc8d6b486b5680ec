//! Ground truth from a hand tracker's own file (docs/tracker.md): the opening degree, given as a
//! column or computed from OpenXR's finger joint rotations, then aligned with a recording by time
//! and refined by cross-correlation with the motor position ([`crate::clock`]).
//!
//! The opening degree is the mean flexion of the index, middle, ring and little fingers' three
//! joints each (no thumb): for each joint the rotation of the bone relative to its parent,
//! `q_rel = q_parent⁻¹ ⊗ q_child`, and its twist about the parent's x axis (the flexion axis in
//! OpenXR's joint spaces), `2·atan2(x, w)`. Its magnitude counts, so the result does not depend
//! on the handedness of the tracker's axes; the mean is clamped to [0, π/2].

use crate::format::args;
use handscope_locale::{Localize, Message};
use std::io::Read;

use crate::clock::{OffsetConfig, estimate_offset};
use crate::recording::Recording;
use crate::stream::{Stream, StreamKind, Timestamp};

/// The fingers whose joints make the opening degree, by OpenXR's names.
pub const FINGERS: [&str; 4] = ["index", "middle", "ring", "little"];
/// Each finger's bones from the hand outwards, by OpenXR's names: three joints between them.
pub const BONES: [&str; 4] = ["metacarpal", "proximal", "intermediate", "distal"];
/// The components of a bone's rotation, as the columns name them (`index_proximal_qw`, …).
pub const COMPONENTS: [&str; 4] = ["qw", "qx", "qy", "qz"];

/// Why a tracker file cannot give ground truth, or cannot be aligned.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TrackerError {
    /// The file is not CSV.
    Csv(String),
    /// There is no time column.
    NoTime,
    /// Neither the opening degree nor every joint rotation is there.
    NoOpening {
        /// The first joint column missing.
        missing: String,
    },
    /// No row could be read.
    NoRows {
        /// Rows skipped.
        rows: usize,
    },
    /// The recording has no motor position to align with.
    NoExo,
    /// The tracker's samples cannot be matched with the motor's.
    NoOverlap {
        /// The tracker file's span.
        tracker_secs: f64,
        /// The exoskeleton stream's span.
        exo_secs: f64,
    },
}

impl Localize for TrackerError {
    fn message(&self) -> Message {
        match self {
            TrackerError::Csv(reason) => {
                Message::with("error-tracker-csv", &[("reason", args::text(reason))])
            }
            TrackerError::NoTime => Message::new("error-tracker-no-time"),
            TrackerError::NoOpening { missing } => Message::with(
                "error-tracker-no-opening",
                &[("missing", args::text(missing))],
            ),
            TrackerError::NoRows { rows } => {
                Message::with("error-tracker-no-rows", &[("rows", args::count(*rows))])
            }
            TrackerError::NoExo => Message::new("error-tracker-no-exo"),
            TrackerError::NoOverlap {
                tracker_secs,
                exo_secs,
            } => Message::with(
                "error-tracker-no-overlap",
                &[
                    ("tracker_secs", args::fixed(*tracker_secs, 0)),
                    ("exo_secs", args::fixed(*exo_secs, 0)),
                ],
            ),
        }
    }
}

handscope_locale::english_display!(TrackerError);

/// Where a tracker file's opening degree came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OpeningSource {
    /// Its `opening_rad` column.
    Column,
    /// Computed from its finger joints' rotations.
    Joints,
}

/// A tracker file read: the opening degree on the tracker's own clock.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackerFile {
    /// The opening degree, rad, as a tracker stream with the file's times.
    pub stream: Stream,
    /// Where it came from.
    pub source: OpeningSource,
    /// Rows skipped: a value that is not a number, a time going back.
    pub skipped: usize,
}

/// How the tracker's times go onto the recording's clock.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment {
    /// Seconds to add to the tracker's times.
    pub offset_secs: f64,
    /// The correlation of opening and motor position at that offset; below about 0.5 the
    /// refinement means little.
    pub correlation: f64,
    /// Whether the two shared a clock (their times overlapped); otherwise their starts were put
    /// together before the refinement.
    pub same_clock: bool,
}

/// Reads a tracker file: `time_s` and `opening_rad`, or `time_s` and the rotation of every
/// finger bone (`<finger>_<bone>_qw`, `_qx`, `_qy`, `_qz`, in any order, other columns
/// ignored). Rows that do not read are skipped and counted.
///
/// Errors when the file is not CSV, lacks the columns, or has no row that reads.
pub fn read_tracker_csv(reader: impl Read) -> Result<TrackerFile, TrackerError> {
    let mut csv = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .flexible(true)
        .from_reader(reader);
    let header = csv
        .headers()
        .map_err(|error| TrackerError::Csv(error.to_string()))?
        .clone();
    let column = |name: &str| header.iter().position(|field| field == name);
    let time = column("time_s").ok_or(TrackerError::NoTime)?;
    let (source, columns) = match column("opening_rad") {
        Some(opening) => (OpeningSource::Column, vec![opening]),
        None => {
            let mut columns = Vec::new();
            for name in joint_columns() {
                columns.push(column(&name).ok_or(TrackerError::NoOpening { missing: name })?);
            }
            (OpeningSource::Joints, columns)
        }
    };
    let mut stream = Stream::new(StreamKind::Tracker);
    let mut skipped = 0;
    let mut values = Vec::with_capacity(columns.len());
    for record in csv.records() {
        let Ok(record) = record else {
            skipped += 1;
            continue;
        };
        let number = |idx: usize| -> Option<f64> {
            record
                .get(idx)?
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
        };
        values.clear();
        values.extend(columns.iter().filter_map(|&idx| number(idx)));
        let (Some(t), true) = (number(time), values.len() == columns.len()) else {
            skipped += 1;
            continue;
        };
        let opening = match source {
            OpeningSource::Column => values[0],
            OpeningSource::Joints => opening_from_rotations(&values),
        };
        if stream.push(t, &[opening as f32]).is_err() {
            skipped += 1;
        }
    }
    if stream.is_empty() {
        return Err(TrackerError::NoRows { rows: skipped });
    }
    Ok(TrackerFile {
        stream,
        source,
        skipped,
    })
}

/// The joint columns in the order [`opening_from_rotations`] reads them: finger by finger, bone
/// by bone, `qw qx qy qz`.
pub fn joint_columns() -> Vec<String> {
    FINGERS
        .iter()
        .flat_map(|finger| {
            BONES.iter().flat_map(move |bone| {
                COMPONENTS
                    .iter()
                    .map(move |component| format!("{finger}_{bone}_{component}"))
            })
        })
        .collect()
}

/// The opening degree from the bones' rotations (`w, x, y, z` per bone, in the order of
/// [`joint_columns`], any common frame): the mean magnitude of each joint's flexion, clamped to
/// [0, π/2].
pub fn opening_from_rotations(rotations: &[f64]) -> f64 {
    let quaternion = |bone: usize| -> [f64; 4] {
        let q = &rotations[bone * 4..bone * 4 + 4];
        let norm = q
            .iter()
            .map(|v| v * v)
            .sum::<f64>()
            .sqrt()
            .max(f64::MIN_POSITIVE);
        [q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm]
    };
    let mut sum = 0.0;
    let mut n_joints = 0;
    for finger in 0..FINGERS.len() {
        for joint in 0..BONES.len() - 1 {
            let parent = quaternion(finger * BONES.len() + joint);
            let child = quaternion(finger * BONES.len() + joint + 1);
            let [w, x, _, _] = multiply(conjugate(parent), child);
            let twist = 2.0 * x.atan2(w);
            // The same rotation as its negative quaternion: fold into (-π, π].
            let twist = (twist + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            sum += twist.abs();
            n_joints += 1;
        }
    }
    (sum / f64::from(n_joints)).clamp(0.0, std::f64::consts::FRAC_PI_2)
}

fn conjugate([w, x, y, z]: [f64; 4]) -> [f64; 4] {
    [w, -x, -y, -z]
}

/// The Hamilton product `a ⊗ b`.
fn multiply([w1, x1, y1, z1]: [f64; 4], [w2, x2, y2, z2]: [f64; 4]) -> [f64; 4] {
    [
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ]
}

/// Aligns `tracker` with `recording`'s exoskeleton stream: on a shared clock when their times
/// overlap by half the tracker's span or more, otherwise with their starts together; then
/// refined by the lag at which the opening follows the motor position best (within 2 s). The
/// refinement also takes out the hand's own mechanical delay behind the motor, a few tens of
/// milliseconds, which the therapist can put back by correcting the offset.
///
/// Errors when the recording has no exoskeleton stream or the two do not overlap enough.
pub fn align(recording: &Recording, tracker: &Stream) -> Result<Alignment, TrackerError> {
    let exo = recording
        .stream(StreamKind::Exo)
        .filter(|stream| !stream.is_empty())
        .ok_or(TrackerError::NoExo)?;
    let (Some((exo_start, exo_end)), Some((tracker_start, tracker_end))) =
        (exo.time_span(), tracker.time_span())
    else {
        return Err(TrackerError::NoExo);
    };
    let overlap = exo_end.min(tracker_end) - exo_start.max(tracker_start);
    let same_clock = overlap >= 0.5 * (tracker_end - tracker_start);
    let coarse = if same_clock {
        0.0
    } else {
        exo_start - tracker_start
    };
    let moved = shifted(tracker, coarse);
    let no_overlap = TrackerError::NoOverlap {
        tracker_secs: tracker_end - tracker_start,
        exo_secs: exo_end - exo_start,
    };
    let refined = estimate_offset(exo, &moved, &OffsetConfig::default()).ok_or(no_overlap)?;
    Ok(Alignment {
        offset_secs: coarse - refined.offset_secs,
        correlation: refined.correlation,
        same_clock,
    })
}

/// `tracker` with `offset_secs` added to every time.
pub fn shifted(tracker: &Stream, offset_secs: f64) -> Stream {
    let mut out = Stream::with_capacity(tracker.kind(), tracker.len());
    for (idx, &time) in tracker.times().iter().enumerate() {
        let sample = tracker.sample(idx).unwrap_or_default();
        // Adding one offset keeps the order, so no sample is refused.
        out.push(time + offset_secs, sample).ok();
    }
    out
}

/// `recording` with `tracker` as its ground truth, moved onto its clock by `offset_secs`
/// (replacing a tracker stream it had).
pub fn with_tracker(recording: &Recording, tracker: &Stream, offset_secs: Timestamp) -> Recording {
    let mut out = recording.clone();
    out.streams
        .insert(StreamKind::Tracker, shifted(tracker, offset_secs));
    out
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;
    use std::fmt::Write as _;

    use super::*;
    use crate::recording::{Modality, Segment};
    use crate::sim::{SimConfig, simulate_sequence};

    /// A quaternion turning by `angle` about x.
    fn about_x(angle: f64) -> [f64; 4] {
        [(angle / 2.0).cos(), (angle / 2.0).sin(), 0.0, 0.0]
    }

    /// Each finger's bones in a common frame: the hand turned by `hand` (about z), each joint
    /// flexed by `flexion` about its parent's x axis.
    fn bones(hand: [f64; 4], flexion: f64) -> Vec<f64> {
        let mut out = Vec::new();
        for _ in FINGERS {
            let mut q = hand;
            for bone in 0..BONES.len() {
                if bone > 0 {
                    q = multiply(q, about_x(flexion));
                }
                out.extend_from_slice(&q);
            }
        }
        out
    }

    #[test]
    fn the_opening_is_the_mean_joint_flexion_whatever_the_hands_pose() {
        let turned = [0.8_f64.cos(), 0.0, 0.0, 0.8_f64.sin()];
        for flexion in [0.0, 0.3, 1.0, -0.2] {
            let opening = opening_from_rotations(&bones(turned, flexion));
            assert!(
                (opening - f64::abs(flexion)).abs() < 1e-9,
                "{flexion}: {opening}"
            );
        }
        // Beyond the range the mean is clamped.
        assert!((opening_from_rotations(&bones(turned, 2.0)) - FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn reads_the_opening_or_the_joints_and_says_what_is_missing() {
        let file =
            read_tracker_csv("time_s,opening_rad\n0,0.1\n0.011,x\n0.022,0.3\n".as_bytes()).unwrap();
        assert_eq!((file.source, file.skipped), (OpeningSource::Column, 1));
        assert_eq!(file.stream.values(), [0.1, 0.3]);

        let mut joints = format!("time_s,extra,{}\n", joint_columns().join(","));
        for (idx, flexion) in [0.2, 0.4].into_iter().enumerate() {
            let values: Vec<String> = bones(about_x(0.0), flexion)
                .iter()
                .map(f64::to_string)
                .collect();
            writeln!(
                joints,
                "{},ignored,{}",
                idx as f64 * 0.011,
                values.join(",")
            )
            .unwrap();
        }
        let file = read_tracker_csv(joints.as_bytes()).unwrap();
        assert_eq!(file.source, OpeningSource::Joints);
        assert!((f64::from(file.stream.values()[1]) - 0.4).abs() < 1e-6);

        let missing = read_tracker_csv("time_s,index_metacarpal_qw\n0,1\n".as_bytes()).unwrap_err();
        assert_eq!(
            missing,
            TrackerError::NoOpening {
                missing: "index_metacarpal_qx".to_owned()
            }
        );
        assert_eq!(
            read_tracker_csv("t,opening_rad\n".as_bytes()).unwrap_err(),
            TrackerError::NoTime
        );
        assert_eq!(
            read_tracker_csv("time_s,opening_rad\n0,nan\n".as_bytes()).unwrap_err(),
            TrackerError::NoRows { rows: 1 }
        );
    }

    #[test]
    fn a_tracker_on_another_clock_is_aligned_to_within_a_frame() {
        let config = SimConfig::default();
        let plan = [Segment {
            start: 0.0,
            end: 40.0,
            modality: Modality::Passive,
        }];
        let recording = simulate_sequence(&config.user(0), &config.session(0, 0), &plan, 40.0, 3);
        let tracker = recording.stream(StreamKind::Tracker).unwrap().clone();
        // On the recording's own clock the alignment finds only the hand's delay behind the motor.
        let own = align(&recording, &tracker).unwrap();
        assert!(own.same_clock && own.correlation > 0.5, "{own:?}");
        assert!(own.offset_secs.abs() < 0.3, "{own:?}");
        // Another clock, 1000.37 s ahead (no overlap): the same alignment to within a frame.
        let other = shifted(&tracker, 1000.37);
        let found = align(&recording, &other).unwrap();
        assert!(!found.same_clock);
        let error = found.offset_secs - (own.offset_secs - 1000.37);
        assert!(error.abs() <= 0.02, "off by {error} s: {found:?}");
        // The same clock but 0.73 s late: found too.
        let late = align(&recording, &shifted(&tracker, 0.73)).unwrap();
        assert!(late.same_clock);
        assert!(
            (late.offset_secs - (own.offset_secs - 0.73)).abs() <= 0.02,
            "{late:?}"
        );

        let aligned = with_tracker(&recording, &other, found.offset_secs);
        let moved = aligned.stream(StreamKind::Tracker).unwrap();
        assert!((moved.times()[0] - (tracker.times()[0] + own.offset_secs)).abs() <= 0.02);

        let mut no_exo = recording.clone();
        no_exo.streams.remove(&StreamKind::Exo);
        assert_eq!(align(&no_exo, &tracker).unwrap_err(), TrackerError::NoExo);
        let short = shifted(&tracker.window(&(0.0..3.0)), 500.0);
        assert!(matches!(
            align(&recording, &short).unwrap_err(),
            TrackerError::NoOverlap { .. }
        ));
    }
}
