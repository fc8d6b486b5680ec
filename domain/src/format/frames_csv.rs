//! The synchronised table for spreadsheets: one row per frame, one column per channel.
//!
//! Columns: `time_s`, the channels of every stream the frames have (in [`StreamKind`] order),
//! then `compliance`. A value that is missing (a gap, or no ground truth at that time) is an
//! empty cell, which spreadsheets and pandas read as missing.

use std::io::Write;

use crate::stream::StreamKind;
use crate::sync::Frames;

/// Writes `frames` as CSV; errors only if the writer does.
pub fn write_frames_csv(frames: &Frames, writer: impl Write) -> csv::Result<()> {
    let mut out = csv::Writer::from_writer(writer);
    let kinds: Vec<StreamKind> = frames.streams.keys().copied().collect();
    let mut header = vec!["time_s"];
    kinds.iter().for_each(|kind| header.extend(kind.channels()));
    header.push("compliance");
    out.write_record(&header)?;
    let mut row: Vec<String> = Vec::with_capacity(header.len());
    for frame_idx in 0..frames.n_frames {
        row.clear();
        row.push(format!("{:.6}", frames.time(frame_idx)));
        for (kind, values) in &frames.streams {
            let n = kind.n_channels();
            row.extend(
                values[frame_idx * n..(frame_idx + 1) * n]
                    .iter()
                    .map(|&value| cell(value)),
            );
        }
        row.push(cell(frames.compliance[frame_idx]));
        out.write_record(&row)?;
    }
    out.flush()?;
    Ok(())
}

fn cell(value: f32) -> String {
    if value.is_finite() {
        value.to_string()
    } else {
        String::new()
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;

    #[test]
    fn writes_one_row_per_frame_with_empty_cells_for_gaps() {
        let frames = Frames {
            start: 1.0,
            rate_hz: 50.0,
            n_frames: 2,
            times: vec![1.0, 1.02],
            streams: BTreeMap::from([
                (StreamKind::Exo, vec![0.5, 0.25, f32::NAN, f32::NAN]),
                (StreamKind::Tracker, vec![1.5, 1.25]),
            ]),
            compliance: vec![-1.0, f32::NAN],
            gaps: Vec::new(),
        };
        let mut out = Vec::new();
        write_frames_csv(&frames, &mut out).unwrap();
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "time_s,motor_position_rad,motor_current_a,opening_rad,compliance\n\
             1.000000,0.5,0.25,1.5,-1\n\
             1.020000,,,1.25,\n"
        );
    }
}
