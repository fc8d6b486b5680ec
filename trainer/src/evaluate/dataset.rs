//! Which part of the paper's protocol each recording plays, read from the recordings themselves.
//!
//! - **Patient:** the recording's pseudonym (`metadata.patient`).
//! - **Sequence or online run:** a recording whose modality segments all have one modality is a
//!   sequence of that modality; one that switches modality is an online run.
//! - **Calibration day:** the earliest date among a patient's sequences (`YYYY-MM-DD`, or `day N`
//!   by its number: `handscope_domain::session_date`). Sequences of later dates are the later-day
//!   test set ("another day" in the paper).
//! - **Order:** within a patient, recordings sort by date, then name, which is the recording order
//!   of the simulator's files and of any naming that numbers sessions.
//!
//! Recordings without ground truth (a tracker stream and modality segments) or without frames
//! are left out with the reason, so a directory of mixed files can be evaluated as it is.

use std::collections::BTreeMap;

use handscope_domain::recording::Modality;
use handscope_domain::session_date;
use handscope_domain::sync::SyncConfig;
use handscope_locale::{Localize, Message, args};

use crate::pipeline::{Framed, NamedRecording, has_ground_truth};

/// The part a recording plays in the evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Role {
    /// A sequence of one modality on the patient's first day: training and cross-validation.
    Calibration(Modality),
    /// A sequence of one modality on a later day: tests models trained on the first day.
    LaterDay(Modality),
    /// A recording that switches modality: the online run.
    Online,
}

/// One recording prepared for the evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalRecording {
    /// Its frames, name and patient.
    pub framed: Framed,
    /// Its session date as recorded (may be empty).
    pub date: String,
    /// Its part in the protocol.
    pub role: Role,
}

/// A patient's recordings by role, as indices into [`EvalDataset::recordings`] in order.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Patient {
    /// The pseudonym.
    pub id: String,
    /// First-day sequences.
    pub calibration: Vec<usize>,
    /// Later-day sequences.
    pub later_day: Vec<usize>,
    /// Online runs.
    pub online: Vec<usize>,
}

/// A recording that takes no part, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct LeftOut {
    /// The recording's name.
    pub name: String,
    /// Why it was left out.
    pub reason: Message,
}

/// Recordings sorted into patients and roles.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalDataset {
    /// Every recording that takes part.
    pub recordings: Vec<EvalRecording>,
    /// The patients, sorted by pseudonym.
    pub patients: Vec<Patient>,
    /// Recordings that take no part, with the reason.
    pub left_out: Vec<LeftOut>,
}

impl EvalDataset {
    /// Sorts `recordings` into patients and roles, synchronising each at `sync`'s rate.
    pub fn new(recordings: &[NamedRecording], sync: &SyncConfig) -> EvalDataset {
        let mut left_out = Vec::new();
        let mut candidates = Vec::new();
        for named in recordings {
            if !has_ground_truth(&named.recording) {
                left_out.push(LeftOut {
                    name: named.name.clone(),
                    reason: Message::new("error-eval-no-truth"),
                });
                continue;
            }
            match Framed::new(named, sync) {
                Ok(framed) => candidates.push((named, framed)),
                Err(error) => left_out.push(LeftOut {
                    name: named.name.clone(),
                    reason: error.message(),
                }),
            }
        }
        candidates.sort_by(|(a, _), (b, _)| {
            let (a_meta, b_meta) = (&a.recording.metadata, &b.recording.metadata);
            a_meta
                .patient
                .cmp(&b_meta.patient)
                .then_with(|| session_date::compare(&a_meta.date, &b_meta.date))
                .then_with(|| a.name.cmp(&b.name))
        });
        let first_days = first_days(&candidates);
        let mut patients: BTreeMap<String, Patient> = BTreeMap::new();
        let mut prepared = Vec::with_capacity(candidates.len());
        for (named, framed) in candidates {
            let metadata = &named.recording.metadata;
            let modalities: Vec<Modality> = {
                let mut modalities: Vec<Modality> = named
                    .recording
                    .segments
                    .iter()
                    .map(|s| s.modality)
                    .collect();
                modalities.sort();
                modalities.dedup();
                modalities
            };
            let role = match modalities.as_slice() {
                [modality] if first_days.get(&metadata.patient) == Some(&metadata.date) => {
                    Role::Calibration(*modality)
                }
                [modality] => Role::LaterDay(*modality),
                _ => Role::Online,
            };
            let patient = patients
                .entry(metadata.patient.clone())
                .or_insert_with(|| Patient {
                    id: metadata.patient.clone(),
                    ..Patient::default()
                });
            let idx = prepared.len();
            match role {
                Role::Calibration(_) => patient.calibration.push(idx),
                Role::LaterDay(_) => patient.later_day.push(idx),
                Role::Online => patient.online.push(idx),
            }
            prepared.push(EvalRecording {
                framed,
                date: metadata.date.clone(),
                role,
            });
        }
        EvalDataset {
            recordings: prepared,
            patients: patients.into_values().collect(),
            left_out,
        }
    }

    /// How the recordings were sorted, one line per patient: each day with its sequences by
    /// role and modality, and its online runs, e.g. `P01: 2025-03-03 calibration 4 helping,
    /// 4 passive, 4 opposing; 2025-03-12 later day 2 helping, 2 passive, 2 opposing, 1 online
    /// run`. Printed before the first fit, so that a misread layout shows at once.
    pub fn sorting(&self) -> Vec<String> {
        self.patients
            .iter()
            .map(|patient| {
                let mut days: Vec<(&str, BTreeMap<Role, usize>)> = Vec::new();
                let indices = patient
                    .calibration
                    .iter()
                    .chain(&patient.later_day)
                    .chain(&patient.online);
                for &idx in indices {
                    let recording = &self.recordings[idx];
                    let date = recording.date.as_str();
                    let day = match days.iter_mut().find(|(d, _)| *d == date) {
                        Some((_, roles)) => roles,
                        None => {
                            days.push((date, BTreeMap::new()));
                            &mut days.last_mut().expect("just pushed").1
                        }
                    };
                    *day.entry(recording.role).or_default() += 1;
                }
                days.sort_by(|a, b| session_date::compare(a.0, b.0));
                let days: Vec<String> = days
                    .iter()
                    .map(|(date, roles)| {
                        let date = if date.is_empty() { "(no date)" } else { date };
                        format!("{date} {}", describe_roles(roles))
                    })
                    .collect();
                format!("{}: {}", patient_label(&patient.id), days.join("; "))
            })
            .collect()
    }

    /// The modality of a sequence, `None` for an online run.
    pub fn modality(&self, recording_idx: usize) -> Option<Modality> {
        match self.recordings[recording_idx].role {
            Role::Calibration(modality) | Role::LaterDay(modality) => Some(modality),
            Role::Online => None,
        }
    }

    /// The cross-validation folds of a patient: fold `i` holds out the `i`-th, `(i + k)`-th, …
    /// calibration sequence of each modality, `k = min(n_folds, fewest sequences of a modality)`,
    /// so every fold tests each modality the patient has (the paper: 3 folds of one sequence per
    /// modality). Returns the held-out recordings of each fold.
    ///
    /// Errors, saying what is missing, when a modality has fewer than 2 calibration sequences
    /// or the patient has none.
    pub fn folds(&self, patient: &Patient, n_folds: usize) -> Result<Vec<Vec<usize>>, Message> {
        let mut by_modality: BTreeMap<Modality, Vec<usize>> = BTreeMap::new();
        for &idx in &patient.calibration {
            if let Some(modality) = self.modality(idx) {
                by_modality.entry(modality).or_default().push(idx);
            }
        }
        let fewest = by_modality.iter().min_by_key(|(_, indices)| indices.len());
        let Some((&modality, fewest)) = fewest else {
            return Err(Message::with(
                "error-eval-nothing-to-cross-validate",
                &[("patient", args::text(&patient.id))],
            ));
        };
        if fewest.len() < 2 {
            return Err(Message::with(
                "error-eval-too-few-sequences",
                &[
                    ("patient", args::text(&patient.id)),
                    ("count", args::count(fewest.len())),
                    ("modality", args::text(modality.name())),
                ],
            ));
        }
        let k = n_folds.min(fewest.len());
        Ok((0..k)
            .map(|fold_idx| {
                let mut held_out: Vec<usize> = by_modality
                    .values()
                    .flat_map(|indices| indices.iter().skip(fold_idx).step_by(k).copied())
                    .collect();
                held_out.sort_unstable();
                held_out
            })
            .collect())
    }
}

fn patient_label(id: &str) -> &str {
    if id.is_empty() { "(no pseudonym)" } else { id }
}

/// `calibration 4 helping, 4 passive, later day 2 opposing, 1 online run`: the roles of one day.
fn describe_roles(roles: &BTreeMap<Role, usize>) -> String {
    let mut parts = Vec::new();
    let mut previous_group = None;
    for (&role, &n) in roles {
        let (group, what) = match role {
            Role::Calibration(modality) => (Some("calibration"), modality.name()),
            Role::LaterDay(modality) => (Some("later day"), modality.name()),
            Role::Online if n == 1 => (None, "online run"),
            Role::Online => (None, "online runs"),
        };
        let prefix = match group {
            Some(name) if previous_group != group => format!("{name} "),
            _ => String::new(),
        };
        parts.push(format!("{prefix}{n} {what}"));
        previous_group = group;
    }
    parts.join(", ")
}

/// The earliest date among each patient's single-modality recordings.
fn first_days(candidates: &[(&NamedRecording, Framed)]) -> BTreeMap<String, String> {
    let mut first: BTreeMap<String, String> = BTreeMap::new();
    for (named, _) in candidates {
        let recording = &named.recording;
        let single = recording
            .segments
            .windows(2)
            .all(|pair| pair[0].modality == pair[1].modality);
        if !single {
            continue;
        }
        let date = &recording.metadata.date;
        first
            .entry(recording.metadata.patient.clone())
            .and_modify(|earliest| {
                if session_date::compare(date, earliest).is_lt() {
                    earliest.clone_from(date);
                }
            })
            .or_insert_with(|| date.clone());
    }
    first
}
