//! What a screen reader hears of the live estimates: the modality the compliance is nearest to,
//! when it changes and holds, and never more often than every few seconds. Fifty estimates a
//! second read out would drown everything else the page says; the numbers stay on the page.

use super::nearest_modality;
use crate::recording::Modality;
use crate::stream::Timestamp;

/// How long a new modality must hold before it is announced, in seconds: a compliance estimate
/// crossing a threshold and back is not news.
pub const HOLD_SECS: f64 = 1.0;
/// The least time between two announcements, in seconds.
pub const MIN_GAP_SECS: f64 = 5.0;

/// Decides, estimate by estimate, when the live compliance is worth announcing.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Announcer {
    /// The modality last announced.
    announced: Option<Modality>,
    /// A different modality seen since, and from when.
    candidate: Option<(Modality, Timestamp)>,
    /// When the last announcement was made.
    last_at: Option<Timestamp>,
}

impl Announcer {
    /// Takes the compliance estimate `y_c` at `time`; returns the modality it is nearest to
    /// when that is to be announced now (in words: [`Modality::label`]).
    pub fn update(&mut self, time: Timestamp, y_c: f32) -> Option<Modality> {
        if !y_c.is_finite() {
            return None;
        }
        let word = nearest_modality(y_c);
        if self.announced == Some(word) {
            self.candidate = None;
            return None;
        }
        let since = match self.candidate {
            Some((candidate, since)) if candidate == word => since,
            _ => {
                self.candidate = Some((word, time));
                time
            }
        };
        let held = time - since >= HOLD_SECS;
        let spaced = self.last_at.is_none_or(|last| time - last >= MIN_GAP_SECS);
        if !(held && spaced) {
            return None;
        }
        self.announced = Some(word);
        self.candidate = None;
        self.last_at = Some(time);
        Some(word)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Feeds `y_c` every 20 ms from `from` to `to` seconds; the announcements with their times.
    fn feed(announcer: &mut Announcer, from: f64, to: f64, y_c: f32) -> Vec<(f64, Modality)> {
        let mut said = Vec::new();
        let mut time = from;
        while time < to {
            if let Some(word) = announcer.update(time, y_c) {
                said.push((time, word));
            }
            time += 0.02;
        }
        said
    }

    #[test]
    fn a_modality_is_announced_once_it_holds_and_not_again_until_it_changes() {
        let mut announcer = Announcer::default();
        let said = feed(&mut announcer, 0.0, 10.0, 0.8);
        assert_eq!(said.len(), 1, "{said:?}");
        assert_eq!(said[0].1, Modality::Helping);
        assert!((said[0].0 - HOLD_SECS).abs() < 0.03, "{said:?}");
        // A dip into passive for half a second is not news.
        assert!(feed(&mut announcer, 10.0, 10.5, 0.0).is_empty());
        assert!(feed(&mut announcer, 10.5, 12.0, 0.8).is_empty());
        // Opposing for long is, a hold after it began.
        let said = feed(&mut announcer, 12.0, 20.0, -0.9);
        assert_eq!(said.len(), 1, "{said:?}");
        assert_eq!(said[0].1, Modality::Opposing);
        assert!((said[0].0 - 13.0).abs() < 0.03, "{said:?}");
        // A missing estimate says nothing and changes nothing.
        assert_eq!(announcer.update(21.0, f32::NAN), None);
    }

    #[test]
    fn announcements_are_spaced_however_fast_the_modality_changes() {
        let mut announcer = Announcer::default();
        let mut said = Vec::new();
        // A new modality every 1.5 s: each holds long enough, but they come too fast.
        for (idx, y_c) in [0.8, 0.0, -0.8, 0.8, 0.0, -0.8, 0.8, 0.0]
            .iter()
            .enumerate()
        {
            let from = idx as f64 * 1.5;
            said.extend(feed(&mut announcer, from, from + 1.5, *y_c));
        }
        let times: Vec<f64> = said.iter().map(|(t, _)| *t).collect();
        assert!(times.len() >= 2, "{said:?}");
        assert!(
            times
                .windows(2)
                .all(|pair| pair[1] - pair[0] >= MIN_GAP_SECS - 1e-9),
            "{said:?}"
        );
    }
}
