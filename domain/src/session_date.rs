//! A session's date as recordings carry it: a calendar date `YYYY-MM-DD`, or `day N` where a
//! study only numbers its days (a folder layout `<patient>/day2/<sequence>/`, docs/csv.md).
//!
//! Dates are kept as the text the recording has, so nothing is lost on the way to a file; what
//! needs their order (the evaluation's first day, the Progress page's sessions) sorts by
//! [`SessionDate::parse`], under which `day 10` comes after `day 9`, not between `day 1` and
//! `day 2` as the text would.

use std::cmp::Ordering;

/// A session's date, read from its text.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum SessionDate<'a> {
    /// A calendar date, `YYYY-MM-DD`.
    Calendar {
        /// The year.
        year: u16,
        /// The month, 1–12.
        month: u8,
        /// The day of the month, 1–31 as the month has.
        day: u8,
    },
    /// The study's `n`-th day.
    Day(u32),
    /// No date, or one in another form: sorts last, by its text.
    Other(&'a str),
}

impl<'a> SessionDate<'a> {
    /// Reads `text`: `2026-03-01`, `day 3` (also `day3`, `Day_3`, `day-03`), or anything else.
    pub fn parse(text: &'a str) -> SessionDate<'a> {
        calendar(text)
            .or_else(|| day_number(text).map(SessionDate::Day))
            .unwrap_or(SessionDate::Other(text))
    }

    /// Whether the text was a calendar date or a numbered day.
    pub fn is_known(&self) -> bool {
        !matches!(self, SessionDate::Other(_))
    }

    /// The date as recordings write it: `YYYY-MM-DD`, `day N`, or the text as given.
    pub fn canonical(&self) -> String {
        match self {
            SessionDate::Calendar { year, month, day } => format!("{year:04}-{month:02}-{day:02}"),
            SessionDate::Day(n) => format!("day {n}"),
            SessionDate::Other(text) => (*text).to_owned(),
        }
    }
}

/// Orders two dates' texts as [`SessionDate`] does.
pub fn compare(a: &str, b: &str) -> Ordering {
    SessionDate::parse(a).cmp(&SessionDate::parse(b))
}

/// Whether `text` is a calendar date `YYYY-MM-DD` that exists (no 2026-02-30).
pub fn is_calendar_date(text: &str) -> bool {
    calendar(text).is_some()
}

fn calendar(text: &str) -> Option<SessionDate<'_>> {
    let bytes = text.as_bytes();
    if bytes.len() != 10 || bytes[4] != b'-' || bytes[7] != b'-' {
        return None;
    }
    let number = |range: std::ops::Range<usize>| -> Option<u16> {
        let part = &text[range];
        part.bytes()
            .all(|b| b.is_ascii_digit())
            .then(|| part.parse().ok())
            .flatten()
    };
    let (year, month, day) = (number(0..4)?, number(5..7)?, number(8..10)?);
    let leap = year.is_multiple_of(4) && (!year.is_multiple_of(100) || year.is_multiple_of(400));
    let days_in_month = match month {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        2 if leap => 29,
        2 => 28,
        _ => return None,
    };
    (1..=days_in_month)
        .contains(&day)
        .then_some(SessionDate::Calendar {
            year,
            month: month as u8,
            day: day as u8,
        })
}

/// `n` of `day n`, `dayn`, `day_n` or `day-n` in any case; `None` for anything else.
fn day_number(text: &str) -> Option<u32> {
    let rest = text
        .get(..3)?
        .eq_ignore_ascii_case("day")
        .then(|| &text[3..])?;
    let digits = rest.trim_start_matches([' ', '_', '-']);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    digits.parse().ok().filter(|&n| n > 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_calendar_dates_and_numbered_days() {
        assert_eq!(
            SessionDate::parse("2024-02-29"),
            SessionDate::Calendar {
                year: 2024,
                month: 2,
                day: 29
            }
        );
        for day in ["day 3", "day3", "Day_3", "DAY-03"] {
            assert_eq!(SessionDate::parse(day), SessionDate::Day(3), "{day}");
        }
        for other in [
            "",
            "2023-02-29",
            "2026-13-01",
            "2026-1-01",
            "day",
            "day 0",
            "days 2",
            "monday",
        ] {
            assert_eq!(
                SessionDate::parse(other),
                SessionDate::Other(other),
                "{other}"
            );
        }
        assert_eq!(SessionDate::parse("day-03").canonical(), "day 3");
    }

    #[test]
    fn days_sort_by_number_and_unknown_dates_last() {
        let mut dates = vec!["day 10", "", "day 9", "2026-03-01", "2025-12-31", "day 1"];
        dates.sort_by(|a, b| compare(a, b));
        assert_eq!(
            dates,
            ["2025-12-31", "2026-03-01", "day 1", "day 9", "day 10", ""]
        );
    }
}
