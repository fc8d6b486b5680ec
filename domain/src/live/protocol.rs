//! The paper's calibration protocol, guided: which modality comes next, each sequence timed, 3 of
//! each in the paper's order (helping, passive, opposing, then again), each recorded on its own
//! so that the calibration finds them as its sequences. Nothing here reads a clock: the page
//! passes the session time.

use handscope_locale::Locale;

use crate::recording::Modality;
use crate::stream::Timestamp;

/// The paper's sequence length, in seconds.
pub const PAPER_SEQUENCE_SECS: f64 = 60.0;
/// The paper's sequences of each modality.
pub const PAPER_REPETITIONS: usize = 3;

/// A guided calibration under way.
#[derive(Clone, Debug, PartialEq)]
pub struct GuidedProtocol {
    sequence_secs: f64,
    order: Vec<Modality>,
    done: usize,
    running_since: Option<Timestamp>,
}

/// Where a guided calibration stands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProtocolStep {
    /// Sequence `idx` (from 0) of `modality` is next, for the therapist to start.
    Ready {
        /// The sequence's index.
        idx: usize,
        /// Its modality.
        modality: Modality,
    },
    /// Sequence `idx` is being recorded, `left_secs` to go.
    Running {
        /// The sequence's index.
        idx: usize,
        /// Its modality.
        modality: Modality,
        /// Seconds until it ends.
        left_secs: f64,
    },
    /// Every sequence is recorded.
    Finished,
}

impl GuidedProtocol {
    /// The paper's protocol: 3 sequences of each modality, 60 s each.
    pub fn paper() -> GuidedProtocol {
        GuidedProtocol::new(PAPER_SEQUENCE_SECS, PAPER_REPETITIONS)
    }

    /// `repetitions` sequences of each modality, `sequence_secs` each (at least 1 s), in the
    /// paper's order.
    pub fn new(sequence_secs: f64, repetitions: usize) -> GuidedProtocol {
        GuidedProtocol {
            sequence_secs: sequence_secs.max(1.0),
            order: (0..repetitions).flat_map(|_| Modality::ALL).collect(),
            done: 0,
            running_since: None,
        }
    }

    /// Sequences in all.
    pub fn len(&self) -> usize {
        self.order.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.order.is_empty()
    }

    /// Seconds of each sequence.
    pub fn sequence_secs(&self) -> f64 {
        self.sequence_secs
    }

    /// Where it stands at `now`.
    pub fn step(&self, now: Timestamp) -> ProtocolStep {
        let Some(&modality) = self.order.get(self.done) else {
            return ProtocolStep::Finished;
        };
        match self.running_since {
            Some(since) => ProtocolStep::Running {
                idx: self.done,
                modality,
                left_secs: (since + self.sequence_secs - now).max(0.0),
            },
            None => ProtocolStep::Ready {
                idx: self.done,
                modality,
            },
        }
    }

    /// Starts the next sequence at `now` and returns its modality; `None` when one is running
    /// or all are done.
    pub fn start(&mut self, now: Timestamp) -> Option<Modality> {
        if self.running_since.is_some() {
            return None;
        }
        let modality = *self.order.get(self.done)?;
        self.running_since = Some(now);
        Some(modality)
    }

    /// Ends the running sequence if its time is up by `now`, and returns its index (once).
    pub fn end_if_due(&mut self, now: Timestamp) -> Option<usize> {
        let since = self.running_since?;
        if now < since + self.sequence_secs {
            return None;
        }
        self.running_since = None;
        self.done += 1;
        Some(self.done - 1)
    }

    /// Stops the running sequence early: it does not count, and is next again.
    pub fn abandon(&mut self) {
        self.running_since = None;
    }
}

/// What the therapist asks the patient to do in a sequence of `modality`, as a verb phrase in
/// `locale` ("help the exoskeleton: …").
pub fn instruction(modality: Modality, locale: Locale) -> String {
    locale.t(match modality {
        Modality::Helping => "live-instruction-helping",
        Modality::Passive => "live-instruction-passive",
        Modality::Opposing => "live-instruction-opposing",
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nine_timed_sequences_in_the_papers_order() {
        let mut protocol = GuidedProtocol::paper();
        assert_eq!(protocol.len(), 9);
        let mut seen = Vec::new();
        let mut now = 10.0;
        while let ProtocolStep::Ready { idx, modality } = protocol.step(now) {
            assert_eq!(protocol.start(now), Some(modality));
            assert_eq!(protocol.start(now), None, "one at a time");
            assert_eq!(
                protocol.step(now + 15.0),
                ProtocolStep::Running {
                    idx,
                    modality,
                    left_secs: 45.0
                }
            );
            assert_eq!(protocol.end_if_due(now + 59.0), None);
            assert_eq!(protocol.end_if_due(now + 60.0), Some(idx));
            assert_eq!(protocol.end_if_due(now + 61.0), None, "once");
            seen.push(modality);
            now += 90.0;
        }
        assert_eq!(protocol.step(now), ProtocolStep::Finished);
        assert_eq!(&seen[..3], Modality::ALL);
        assert_eq!(seen.iter().filter(|&&m| m == Modality::Opposing).count(), 3);

        // A sequence stopped early is next again.
        let mut short = GuidedProtocol::new(5.0, 1);
        short.start(0.0);
        short.abandon();
        assert_eq!(
            short.step(1.0),
            ProtocolStep::Ready {
                idx: 0,
                modality: Modality::Helping
            }
        );
    }
}
