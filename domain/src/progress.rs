//! A patient's progress over sessions: range of motion per open-close cycle, and time spent
//! stiff, neutral and compliant, per session and in date order.
//!
//! The figures come from frames: the estimated opening y_o (and the tracker's, where the session
//! has one) and the estimated compliance y_c. A cycle runs from one open hand to the next with a
//! closing in between; extremes count only when the opening moves by more than
//! [`ProgressConfig::cycle_threshold_rad`] (hysteresis), so sensor noise makes no cycles. A cycle's
//! range of motion is its most closed opening minus its most open one.

use std::fmt::Write as _;

use handscope_locale::{Arg, Locale};

use crate::recording::Recording;
use crate::session_date::is_calendar_date;
use crate::stream::StreamKind;
use crate::units::AngleUnit;

/// How figures are taken from frames.
#[derive(Clone, Debug, PartialEq)]
pub struct ProgressConfig {
    /// The change of opening, in rad, that makes a turn from opening to closing (or back).
    pub cycle_threshold_rad: f64,
    /// Compliance below this is stiff (the patient opposes).
    pub stiff_below: f64,
    /// Compliance above this is compliant (the patient helps); between the two is neutral.
    pub compliant_above: f64,
}

impl Default for ProgressConfig {
    fn default() -> ProgressConfig {
        ProgressConfig {
            cycle_threshold_rad: 0.2,
            stiff_below: -1.0 / 3.0,
            compliant_above: 1.0 / 3.0,
        }
    }
}

/// One session's frames, as the progress figures need them.
#[derive(Clone, Copy, Debug)]
pub struct SessionFrames<'a> {
    /// The session's identifier.
    pub session: &'a str,
    /// The session's date, `YYYY-MM-DD`.
    pub date: &'a str,
    /// Seconds per frame.
    pub frame_secs: f64,
    /// Estimated opening per frame, NaN where there is no estimate.
    pub opening: &'a [f32],
    /// The tracker's opening per frame, where the session has ground truth.
    pub true_opening: Option<&'a [f32]>,
    /// Estimated compliance per frame, NaN where there is no estimate.
    pub compliance: &'a [f32],
}

/// One session's figures.
#[derive(Clone, Debug, PartialEq)]
pub struct SessionProgress {
    /// The session's identifier.
    pub session: String,
    /// The session's date.
    pub date: String,
    /// Range of motion of each cycle of the estimated opening, in rad.
    pub rom_rad: Vec<f64>,
    /// The same from the tracker's opening, where present.
    pub true_rom_rad: Option<Vec<f64>>,
    /// Seconds with the estimated compliance stiff, neutral and compliant.
    pub stiff_secs: f64,
    /// Seconds neutral.
    pub neutral_secs: f64,
    /// Seconds compliant.
    pub compliant_secs: f64,
}

impl SessionProgress {
    /// The mean range of motion per cycle, if there was a cycle.
    pub fn mean_rom_rad(&self) -> Option<f64> {
        mean(&self.rom_rad)
    }

    /// The mean true range of motion per cycle, if there was ground truth and a cycle.
    pub fn mean_true_rom_rad(&self) -> Option<f64> {
        self.true_rom_rad.as_deref().and_then(mean)
    }

    /// Shares of the estimated time spent stiff, neutral and compliant, summing to 1 (all 0 when
    /// no frame has an estimate).
    pub fn shares(&self) -> [f64; 3] {
        let total = self.stiff_secs + self.neutral_secs + self.compliant_secs;
        if total <= 0.0 {
            return [0.0; 3];
        }
        [self.stiff_secs, self.neutral_secs, self.compliant_secs].map(|secs| secs / total)
    }
}

/// The figures of one session.
pub fn session_progress(frames: &SessionFrames<'_>, config: &ProgressConfig) -> SessionProgress {
    let (mut stiff, mut neutral, mut compliant) = (0usize, 0usize, 0usize);
    for &value in frames.compliance.iter().filter(|v| v.is_finite()) {
        let value = f64::from(value);
        if value < config.stiff_below {
            stiff += 1;
        } else if value > config.compliant_above {
            compliant += 1;
        } else {
            neutral += 1;
        }
    }
    SessionProgress {
        session: frames.session.to_owned(),
        date: frames.date.to_owned(),
        rom_rad: cycle_ranges(frames.opening, config.cycle_threshold_rad),
        true_rom_rad: frames
            .true_opening
            .map(|opening| cycle_ranges(opening, config.cycle_threshold_rad)),
        stiff_secs: stiff as f64 * frames.frame_secs,
        neutral_secs: neutral as f64 * frames.frame_secs,
        compliant_secs: compliant as f64 * frames.frame_secs,
    }
}

/// Sorts sessions by date (numbered days by their number, `crate::session_date`), then by
/// session identifier.
pub fn in_date_order(sessions: &mut [SessionProgress]) {
    sessions.sort_by(|a, b| {
        crate::session_date::compare(&a.date, &b.date).then_with(|| a.session.cmp(&b.session))
    });
}

/// The figures of `recording` (from the file `name`) given a model's estimates over it: frame
/// `times` and `[y_o, y_c]` per frame. The session is the recording's, or the file's name when the
/// recording names none; the tracker's opening, where present, gives the true range of motion.
pub fn estimated_session(
    name: &str,
    recording: &Recording,
    times: &[f64],
    values: &[[f32; 2]],
    config: &ProgressConfig,
) -> SessionProgress {
    let metadata = &recording.metadata;
    let opening: Vec<f32> = values.iter().map(|v| v[0]).collect();
    let compliance: Vec<f32> = values.iter().map(|v| v[1]).collect();
    let truth: Option<Vec<f32>> = recording
        .stream(StreamKind::Tracker)
        .filter(|s| !s.is_empty())
        .map(|s| s.channel(0).collect());
    // Paced frames are not evenly spaced: each frame stands for the mean spacing.
    let frame_secs = match times {
        [first, .., last] => (last - first) / (times.len() - 1) as f64,
        _ => 0.0,
    };
    let session = if metadata.session.is_empty() {
        name
    } else {
        metadata.session.as_str()
    };
    session_progress(
        &SessionFrames {
            session,
            date: &metadata.date,
            frame_secs,
            opening: &opening,
            true_opening: truth.as_deref(),
            compliance: &compliance,
        },
        config,
    )
}

/// Keeps the sessions dated from `from` to `to` (inclusive, `YYYY-MM-DD`; an empty bound is
/// open) and puts them in date order. A session without a calendar date (none given, or a
/// study's `day N`) is kept whatever the bounds: calendar dates say nothing about it, and a
/// filter that hid it would hide it silently ([`kept_undated`] counts them for the page to say).
pub fn between_dates(
    mut sessions: Vec<SessionProgress>,
    from: &str,
    to: &str,
) -> Vec<SessionProgress> {
    sessions.retain(|s| {
        let date = s.date.as_str();
        !is_calendar_date(date)
            || ((from.is_empty() || date >= from) && (to.is_empty() || date <= to))
    });
    in_date_order(&mut sessions);
    sessions
}

/// How many of `sessions` have no calendar date, and so are listed whatever the date filter.
pub fn kept_undated(sessions: &[SessionProgress]) -> usize {
    sessions
        .iter()
        .filter(|s| !is_calendar_date(&s.date))
        .count()
}

/// How far the estimated mean range of motion may be from the tracker's before the report flags
/// it: 15°. Assumed: wider than the 5–10° by which goniometer readings of finger joints differ
/// between testers, so that a flag means the model, not the measurement, is off.
pub const ROM_DISAGREEMENT_RAD: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// A session's figures as the report's table shows them, every number formatted.
#[derive(Clone, Debug, PartialEq)]
pub struct SessionRow {
    /// Cycles counted.
    pub cycles: usize,
    /// Estimated mean range of motion per cycle, in the unit asked for, or "—".
    pub mean_rom: String,
    /// Narrowest to widest cycle, `low–high`, or "—".
    pub rom_spread: String,
    /// Every cycle's range, space-separated (the cell's hover text).
    pub rom_per_cycle: String,
    /// The tracker's mean range of motion (the truth), or "no tracker".
    pub mean_true_rom: String,
    /// Whether the estimate agrees with the tracker's: `None` without a tracker, else the words,
    /// with `true` where they differ by more than [`ROM_DISAGREEMENT_RAD`].
    pub agreement: Option<(String, bool)>,
    /// Shares of time stiff, neutral and compliant, as whole percentages.
    pub shares: [String; 3],
}

impl SessionProgress {
    /// The session as a row of the report's table, angles in `angles`, words and numbers in
    /// `locale`.
    pub fn row(&self, angles: AngleUnit, locale: Locale) -> SessionRow {
        let format = |rad| angles.format(locale, rad);
        let mean = |v: Option<f64>| v.map_or("—".to_owned(), format);
        let low = self.rom_rad.iter().copied().reduce(f64::min);
        let high = self.rom_rad.iter().copied().reduce(f64::max);
        let agreement =
            self.mean_rom_rad()
                .zip(self.mean_true_rom_rad())
                .map(|(estimate, truth)| {
                    let gap = estimate - truth;
                    let far = gap.abs() > ROM_DISAGREEMENT_RAD;
                    let side = if gap > 0.0 { "above" } else { "below" };
                    let words = if far {
                        let args = [("gap", Arg::from(format(gap.abs()))), ("side", side.into())];
                        locale.t_args("chart-rom-far", &args)
                    } else {
                        let limit = Arg::from(format(ROM_DISAGREEMENT_RAD));
                        locale.t_args("chart-rom-within", &[("limit", limit)])
                    };
                    (words, far)
                });
        SessionRow {
            cycles: self.rom_rad.len(),
            mean_rom: mean(self.mean_rom_rad()),
            rom_spread: match (low, high) {
                (Some(low), Some(high)) => {
                    format!("{}–{}", format(low), format(high))
                }
                _ => "—".to_owned(),
            },
            rom_per_cycle: self
                .rom_rad
                .iter()
                .map(|&r| format(r))
                .collect::<Vec<_>>()
                .join(" "),
            mean_true_rom: self
                .mean_true_rom_rad()
                .map_or_else(|| locale.t("chart-no-tracker"), format),
            agreement,
            shares: self.shares().map(|share| locale.percent(share)),
        }
    }
}

/// The per-session figures as CSV, one row per session in the order given:
/// `date,session,cycles,mean_rom_rad,mean_true_rom_rad,stiff_s,neutral_s,compliant_s`;
/// absent figures are empty.
pub fn progress_csv(sessions: &[SessionProgress]) -> String {
    let mut csv = String::from(
        "date,session,cycles,mean_rom_rad,mean_true_rom_rad,stiff_s,neutral_s,compliant_s\n",
    );
    let cell = |value: Option<f64>| value.map_or(String::new(), |v| format!("{v:.4}"));
    for s in sessions {
        let session = if s.session.contains([',', '"', '\n']) {
            format!("\"{}\"", s.session.replace('"', "\"\""))
        } else {
            s.session.clone()
        };
        writeln!(
            csv,
            "{},{session},{},{},{},{:.2},{:.2},{:.2}",
            s.date,
            s.rom_rad.len(),
            cell(s.mean_rom_rad()),
            cell(s.mean_true_rom_rad()),
            s.stiff_secs,
            s.neutral_secs,
            s.compliant_secs
        )
        .ok();
    }
    csv
}

/// Range of motion of each open-close-open cycle of `opening` (0 open, π/2 closed): the turning
/// points are found with hysteresis `threshold`, and each cycle runs from one most-open turning
/// point to the next; its range is the most closed value between them minus the more open of
/// its two ends. NaN values are skipped.
pub fn cycle_ranges(opening: &[f32], threshold: f64) -> Vec<f64> {
    let turns = turning_points(opening, threshold);
    let mut ranges = Vec::new();
    // Turns alternate; a cycle is (open, closed, open).
    for window in turns.windows(3) {
        if let [Turn::Open(a), Turn::Closed(peak), Turn::Open(b)] = *window {
            ranges.push(peak - a.min(b));
        }
    }
    ranges
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Turn {
    /// A most-open point (a minimum of y_o).
    Open(f64),
    /// A most-closed point (a maximum of y_o).
    Closed(f64),
}

/// Alternating extremes that differ from their neighbours by more than `threshold`.
fn turning_points(values: &[f32], threshold: f64) -> Vec<Turn> {
    let mut turns = Vec::new();
    let mut values = values
        .iter()
        .map(|&v| f64::from(v))
        .filter(|v| v.is_finite());
    let Some(first) = values.next() else {
        return turns;
    };
    let (mut low, mut high) = (first, first);
    // None until the first move beyond the threshold says which way the signal goes.
    let mut rising: Option<bool> = None;
    for value in values {
        match rising {
            None => {
                low = low.min(value);
                high = high.max(value);
                if value - low > threshold {
                    turns.push(Turn::Open(low));
                    rising = Some(true);
                    high = value;
                } else if high - value > threshold {
                    turns.push(Turn::Closed(high));
                    rising = Some(false);
                    low = value;
                }
            }
            Some(true) => {
                if value > high {
                    high = value;
                } else if high - value > threshold {
                    turns.push(Turn::Closed(high));
                    rising = Some(false);
                    low = value;
                }
            }
            Some(false) => {
                if value < low {
                    low = value;
                } else if value - low > threshold {
                    turns.push(Turn::Open(low));
                    rising = Some(true);
                    high = value;
                }
            }
        }
    }
    // The last extreme counts once the signal has turned towards it.
    match rising {
        Some(true) => turns.push(Turn::Closed(high)),
        Some(false) => turns.push(Turn::Open(low)),
        None => {}
    }
    turns
}

fn mean(values: &[f64]) -> Option<f64> {
    (!values.is_empty()).then(|| values.iter().sum::<f64>() / values.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn session(date: &str, name: &str, rom_rad: Vec<f64>) -> SessionProgress {
        SessionProgress {
            session: name.to_owned(),
            date: date.to_owned(),
            rom_rad,
            true_rom_rad: None,
            stiff_secs: 1.0,
            neutral_secs: 2.0,
            compliant_secs: 1.0,
        }
    }

    #[test]
    fn between_dates_keeps_the_bounds_and_sorts() {
        let all = vec![
            session("2026-03-02", "b", vec![]),
            session("2026-03-01", "a", vec![]),
            session("2026-04-01", "c", vec![]),
        ];
        let names = |sessions: Vec<SessionProgress>| {
            sessions.into_iter().map(|s| s.session).collect::<Vec<_>>()
        };
        assert_eq!(names(between_dates(all.clone(), "", "")), ["a", "b", "c"]);
        assert_eq!(
            names(between_dates(all.clone(), "2026-03-02", "")),
            ["b", "c"]
        );
        assert_eq!(
            names(between_dates(all.clone(), "2026-03-01", "2026-03-02")),
            ["a", "b"]
        );
        // Undated and numbered-day sessions stay, whatever the bounds, and are counted.
        let mut more = all;
        more.push(session("", "undated", vec![]));
        more.push(session("day 3", "day", vec![]));
        let kept = between_dates(more, "2026-03-02", "2026-03-31");
        assert_eq!(names(kept.clone()), ["b", "day", "undated"]);
        assert_eq!(kept_undated(&kept), 2);
    }

    #[test]
    fn a_row_formats_every_figure() {
        let row =
            session("2026-03-01", "a", vec![1.2, 0.8, 1.0]).row(AngleUnit::Radians, Locale::En);
        assert_eq!(row.cycles, 3);
        assert_eq!(row.mean_rom, "1.000 rad");
        assert_eq!(row.rom_spread, "0.800 rad–1.200 rad");
        assert_eq!(row.rom_per_cycle, "1.200 rad 0.800 rad 1.000 rad");
        assert_eq!(row.mean_true_rom, "no tracker");
        assert_eq!(row.agreement, None);
        assert_eq!(row.shares, ["25%", "50%", "25%"].map(String::from));
        let empty = session("2026-03-01", "a", vec![]).row(AngleUnit::Degrees, Locale::En);
        assert_eq!(
            (empty.mean_rom.as_str(), empty.rom_spread.as_str()),
            ("—", "—")
        );
    }

    #[test]
    fn an_estimate_far_from_the_trackers_range_is_flagged() {
        let mut close = session("2026-03-01", "a", vec![1.0]);
        close.true_rom_rad = Some(vec![1.0 + 0.2]);
        let row = close.row(AngleUnit::Degrees, Locale::En);
        assert_eq!(row.mean_rom, "57.3°");
        assert_eq!(row.mean_true_rom, "68.8°");
        assert_eq!(row.agreement, Some(("within 15.0°".to_owned(), false)));
        let mut far = close.clone();
        far.true_rom_rad = Some(vec![0.5]);
        assert_eq!(
            far.row(AngleUnit::Degrees, Locale::En).agreement,
            Some(("estimate 28.6° above the tracker's".to_owned(), true))
        );
        let (words, _) = far.row(AngleUnit::Degrees, Locale::Fr).agreement.unwrap();
        assert!(words.contains("28,6°"), "{words}");
    }

    #[test]
    fn an_estimated_session_takes_its_name_and_frame_rate() {
        let mut recording = Recording::default();
        recording.metadata.date = "2026-03-01".to_owned();
        // Paced frames: unevenly spaced, 20 ms apart on average.
        let times = [0.0, 0.011, 0.04, 0.06];
        let values = [[0.0, 1.0], [1.0, 0.0], [1.4, 0.0], [0.0, -1.0]];
        let s = estimated_session(
            "a.hsrec",
            &recording,
            &times,
            &values,
            &ProgressConfig::default(),
        );
        assert_eq!(
            (s.session.as_str(), s.date.as_str()),
            ("a.hsrec", "2026-03-01")
        );
        assert_eq!(s.true_rom_rad, None);
        assert!((s.stiff_secs + s.neutral_secs + s.compliant_secs - 0.08).abs() < 1e-9);
        recording.metadata.session = "day 1".to_owned();
        let s = estimated_session(
            "a.hsrec",
            &recording,
            &times,
            &values,
            &ProgressConfig::default(),
        );
        assert_eq!(s.session, "day 1");
    }

    #[test]
    fn a_cycle_runs_open_closed_open_and_noise_makes_none() {
        // Two cycles: 0.1 → 1.2 → 0.2 → 1.0 → 0.3, with wiggles smaller than the threshold.
        let opening = [
            0.1, 0.15, 0.12, 0.6, 1.2, 1.1, 1.15, 0.7, 0.2, 0.25, 0.6, 1.0, 0.9, 0.3,
        ];
        let ranges = cycle_ranges(&opening.map(|v: f64| v as f32), 0.2);
        assert_eq!(ranges.len(), 2, "{ranges:?}");
        // Cycle 1: peak 1.2 minus the more open end min(0.1, 0.2) = 1.1.
        assert!((ranges[0] - 1.1).abs() < 1e-6, "{ranges:?}");
        // Cycle 2: 1.0 minus min(0.2, 0.3) = 0.8.
        assert!((ranges[1] - 0.8).abs() < 1e-6, "{ranges:?}");
        let noise = [0.5f32, 0.55, 0.45, 0.6, 0.5, f32::NAN, 0.52];
        assert!(cycle_ranges(&noise, 0.2).is_empty());
    }

    #[test]
    fn time_is_split_by_compliance_and_sessions_sort_by_date() {
        let opening = [0.0f32, 1.0, 0.0, 1.0, 0.0];
        let compliance = [-1.0f32, -0.5, 0.0, 0.2, 0.9, f32::NAN];
        let frames = SessionFrames {
            session: "b",
            date: "2026-03-02",
            frame_secs: 0.02,
            opening: &opening,
            true_opening: Some(&[0.0, 1.2, 0.0]),
            compliance: &compliance,
        };
        let config = ProgressConfig::default();
        let later = session_progress(&frames, &config);
        assert_eq!(later.rom_rad, [1.0, 1.0]);
        assert_eq!(later.true_rom_rad.as_deref().map(<[f64]>::len), Some(1));
        assert!((later.mean_true_rom_rad().unwrap() - 1.2).abs() < 1e-6);
        // Stiff: -1, -0.5; neutral: 0, 0.2; compliant: 0.9; the NaN frame counts nowhere.
        assert!((later.stiff_secs - 0.04).abs() < 1e-12);
        assert!((later.neutral_secs - 0.04).abs() < 1e-12);
        assert!((later.compliant_secs - 0.02).abs() < 1e-12);
        let shares = later.shares();
        assert!((shares[0] - 0.4).abs() < 1e-12 && (shares[2] - 0.2).abs() < 1e-12);

        let earlier = session_progress(
            &SessionFrames {
                session: "a",
                date: "2026-03-01",
                true_opening: None,
                ..frames
            },
            &config,
        );
        let mut sessions = vec![later, earlier];
        in_date_order(&mut sessions);
        assert_eq!(sessions[0].session, "a");
        assert_eq!(
            progress_csv(&sessions),
            "date,session,cycles,mean_rom_rad,mean_true_rom_rad,stiff_s,neutral_s,compliant_s\n\
             2026-03-01,a,2,1.0000,,0.04,0.04,0.02\n\
             2026-03-02,b,2,1.0000,1.2000,0.04,0.04,0.02\n"
        );
    }
}
