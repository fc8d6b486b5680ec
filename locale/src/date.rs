//! A session's date written, and typed, the locale's way.
//!
//! Recordings keep a date as `YYYY-MM-DD` or a study's `day N` (domain's `Metadata::give`); this
//! writes them day first in Italian, French and German (`04/03/2026`, `04.03.2026`), ISO in
//! English (unambiguous across English-speaking clinics), and reads a date typed that way back.

use crate::{Locale, args};

impl Locale {
    /// How a date is written in this locale, for a field's hint: `YYYY-MM-DD`, `GG/MM/AAAA`, …
    pub fn date_pattern(self) -> String {
        self.t("date-pattern")
    }

    /// A stored date (`2026-03-04`, `day 3`, or any other text kept as given) for reading.
    pub fn date(self, stored: &str) -> String {
        if let Some(n) = stored
            .strip_prefix("day ")
            .and_then(|n| n.parse::<u32>().ok())
        {
            return self.t_args("date-study-day", &[("day", args::int(n))]);
        }
        let Some((year, month, day)) = iso_parts(stored) else {
            return stored.to_owned();
        };
        match self {
            Locale::En => stored.to_owned(),
            Locale::It | Locale::Fr => format!("{day:02}/{month:02}/{year}"),
            Locale::De => format!("{day:02}.{month:02}.{year}"),
        }
    }

    /// A date as typed in this locale (`4/3/2026` in Italian, `Tag 3` in German), in the stored
    /// form (`2026-03-04`, `day 3`); text it does not recognise comes back trimmed, for
    /// `Metadata::give` to accept or refuse with its message.
    pub fn stored_date(self, typed: &str) -> String {
        let typed = typed.trim();
        let day_word = self.t("date-study-day-word");
        if let Some(n) = typed
            .strip_prefix(day_word.as_str())
            .map(str::trim)
            .and_then(|n| n.parse::<u32>().ok())
        {
            return format!("day {n}");
        }
        if self != Locale::En {
            let parts: Vec<&str> = typed.split(['/', '.', '-']).collect();
            if let [day, month, year] = parts[..]
                && year.len() == 4
                && let (Ok(day), Ok(month), Ok(year)) = (
                    day.parse::<u32>(),
                    month.parse::<u32>(),
                    year.parse::<u32>(),
                )
            {
                return format!("{year:04}-{month:02}-{day:02}");
            }
        }
        typed.to_owned()
    }
}

fn iso_parts(text: &str) -> Option<(u32, u32, u32)> {
    let mut parts = text.splitn(3, '-');
    let year = parts.next().filter(|y| y.len() == 4)?.parse().ok()?;
    let month = parts.next().filter(|m| m.len() == 2)?.parse().ok()?;
    let day = parts.next().filter(|d| d.len() == 2)?.parse().ok()?;
    Some((year, month, day))
}
