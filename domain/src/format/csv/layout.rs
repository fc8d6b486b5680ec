//! Who and when, read from where a directory of per-stream files sits:
//! `<patient>/<date or day>/<sequence>/`, as studies commonly file their sessions (docs/csv.md).
//!
//! Only a path of that shape says anything: its last three parts are the patient, a date
//! (`2026-03-02`) or numbered day (`day2`, `Day_02`), and the sequence. A path whose second-last
//! part is neither says nothing, so `study/notes/seq1` is never read as patient `study`. What a
//! `session.csv` states always wins over the path.

use crate::recording::Metadata;
use crate::session_date::SessionDate;

/// What a directory's path says about its session.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PathFacts {
    /// The patient's folder name.
    pub patient: String,
    /// The date or day folder's name, as recordings write it (`2026-03-02`, `day 2`).
    pub date: String,
    /// The sequence's folder name.
    pub session: String,
}

impl PathFacts {
    /// Reads a `/`- or `\`-separated path of a directory; `None` when it does not end in
    /// `<patient>/<date or day>/<sequence>`.
    pub fn of(path: &str) -> Option<PathFacts> {
        let parts: Vec<&str> = path
            .split(['/', '\\'])
            .filter(|part| !part.is_empty() && *part != ".")
            .collect();
        let [.., patient, date, session] = parts[..] else {
            return None;
        };
        let date = SessionDate::parse(date);
        date.is_known().then(|| PathFacts {
            patient: patient.to_owned(),
            date: date.canonical(),
            session: session.to_owned(),
        })
    }

    /// Fills the fields of `metadata` that are empty with these facts; returns the names of the
    /// fields filled (`patient`, `date`, `session`), for the caller to say where they came from.
    pub fn fill(&self, metadata: &mut Metadata) -> Vec<&'static str> {
        let mut filled = Vec::new();
        for (name, field, value) in [
            ("patient", &mut metadata.patient, &self.patient),
            ("date", &mut metadata.date, &self.date),
            ("session", &mut metadata.session, &self.session),
        ] {
            if field.is_empty() {
                field.clone_from(value);
                filled.push(name);
            }
        }
        filled
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn facts(patient: &str, date: &str, session: &str) -> Option<PathFacts> {
        Some(PathFacts {
            patient: patient.to_owned(),
            date: date.to_owned(),
            session: session.to_owned(),
        })
    }

    #[test]
    fn reads_patient_date_or_day_and_sequence() {
        assert_eq!(
            PathFacts::of("/data/study/P03/2026-03-02/seq1"),
            facts("P03", "2026-03-02", "seq1")
        );
        assert_eq!(
            PathFacts::of("P03/Day_2/seq 4/"),
            facts("P03", "day 2", "seq 4")
        );
        assert_eq!(
            PathFacts::of(r"C:\study\P03\day10\opening"),
            facts("P03", "day 10", "opening")
        );
    }

    #[test]
    fn a_path_of_another_shape_says_nothing() {
        for path in [
            "",
            "seq1",
            "day1/seq1",
            "study/notes/seq1",
            "P03/2026-02-30/seq1",
        ] {
            assert_eq!(PathFacts::of(path), None, "{path}");
        }
    }

    #[test]
    fn fills_only_what_is_empty() {
        let mut metadata = Metadata {
            patient: "P07".to_owned(),
            ..Metadata::default()
        };
        let filled = PathFacts::of("P03/day1/seq2").unwrap().fill(&mut metadata);
        assert_eq!(filled, ["date", "session"]);
        assert_eq!(
            (
                metadata.patient.as_str(),
                metadata.date.as_str(),
                metadata.session.as_str()
            ),
            ("P07", "day 1", "seq2")
        );
    }
}
