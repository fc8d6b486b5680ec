//! Where a device's connection was lost and came back: the gaps of a live session, kept as
//! markers for the recording (`armband: connection lost`, `armband: back`) and as time ranges
//! for the live chart's shading.

use std::ops::Range;

use crate::recording::Marker;
use crate::stream::{StreamKind, Timestamp};

/// The gaps of a live session, in the order they opened.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GapLog {
    gaps: Vec<Gap>,
    events: Vec<Marker>,
}

/// One device's connection lost from `from` until `to` (still lost while `None`).
#[derive(Clone, Debug, PartialEq)]
struct Gap {
    kind: StreamKind,
    from: Timestamp,
    to: Option<Timestamp>,
}

/// What a device is called in the markers.
fn device(kind: StreamKind) -> &'static str {
    match kind {
        StreamKind::Emg => "armband",
        StreamKind::Exo => "exoskeleton",
        StreamKind::Tracker => "hand tracker",
    }
}

impl GapLog {
    /// The device of `kind` lost its connection at `time`; a gap already open stays as it is.
    pub fn lost(&mut self, kind: StreamKind, time: Timestamp) {
        if self.open(kind).is_none() {
            self.gaps.push(Gap {
                kind,
                from: time,
                to: None,
            });
            self.events.push(Marker {
                time,
                label: format!("{}: connection lost", device(kind)),
            });
        }
    }

    /// The device of `kind` is back at `time`, ending its open gap, if it has one.
    pub fn back(&mut self, kind: StreamKind, time: Timestamp) {
        if let Some(gap) = self.open(kind) {
            gap.to = Some(time);
            self.events.push(Marker {
                time,
                label: format!("{}: back", device(kind)),
            });
        }
    }

    fn open(&mut self, kind: StreamKind) -> Option<&mut Gap> {
        self.gaps
            .iter_mut()
            .find(|gap| gap.kind == kind && gap.to.is_none())
    }

    /// Every loss and return as a marker, in time order.
    pub fn markers(&self) -> &[Marker] {
        &self.events
    }

    /// Each gap's time range; one still open ends at `now`.
    pub fn ranges(&self, now: Timestamp) -> Vec<Range<Timestamp>> {
        self.gaps
            .iter()
            .map(|gap| gap.from..gap.to.unwrap_or(now).max(gap.from))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_loss_and_a_return_make_one_gap_and_two_markers() {
        let mut log = GapLog::default();
        log.lost(StreamKind::Emg, 10.0);
        log.lost(StreamKind::Emg, 11.0);
        log.lost(StreamKind::Exo, 12.0);
        assert_eq!(log.ranges(15.0), [10.0..15.0, 12.0..15.0]);
        log.back(StreamKind::Emg, 16.0);
        log.back(StreamKind::Emg, 17.0);
        assert_eq!(log.ranges(20.0), [10.0..16.0, 12.0..20.0]);
        let labels: Vec<(f64, &str)> = log
            .markers()
            .iter()
            .map(|m| (m.time, m.label.as_str()))
            .collect();
        assert_eq!(
            labels,
            [
                (10.0, "armband: connection lost"),
                (12.0, "exoskeleton: connection lost"),
                (16.0, "armband: back")
            ]
        );
    }
}
