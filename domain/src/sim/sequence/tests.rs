//! Tests of whole sequences: rates, ranges and the physical claims the simulator is built on,
//! checked on a small dataset simulated once.

use super::*;
use crate::sim::armband::mixing;
use crate::sim::dataset::{SessionKind, SimulatedSession};
use crate::sim::muscles::{FINGER_EXTENSOR, SUPERFICIAL_FLEXOR};
use crate::sim::testing::{mean, quantile, small_config, small_dataset, spread};
use crate::stream::N_EMG_CHANNELS;

fn channel(recording: &Recording, kind: StreamKind, channel_idx: usize) -> Vec<f64> {
    recording
        .stream(kind)
        .unwrap()
        .channel(channel_idx)
        .map(f64::from)
        .collect()
}

fn times(recording: &Recording, kind: StreamKind) -> &[f64] {
    recording.stream(kind).unwrap().times()
}

/// The day-one sequences of `modality`, users in order.
fn calibration(modality: Modality) -> impl Iterator<Item = &'static SimulatedSession> {
    small_dataset()
        .iter()
        .filter(move |s| s.kind == SessionKind::Calibration && s.modality == Some(modality))
}

/// The EMG envelope averaged over the pads, each weighted by its sensitivity to `source_idx`.
fn source_emg(session: &SimulatedSession, source_idx: usize) -> Vec<f64> {
    let config = small_config();
    let day_idx = usize::from(session.kind != SessionKind::Calibration);
    let matrix = mixing(
        &config.user(session.user_idx).emg,
        &config.session(session.user_idx, day_idx).armband,
    );
    let weights = matrix.map(|row| row[source_idx]);
    let total: f64 = weights.iter().sum();
    let emg = session.recording.stream(StreamKind::Emg).unwrap();
    (0..emg.len())
        .map(|i| {
            let sample = emg.sample(i).unwrap();
            sample
                .iter()
                .zip(&weights)
                .map(|(&v, w)| f64::from(v) * w)
                .sum::<f64>()
                / total
        })
        .collect()
}

/// Mean envelope per pad, normalised to sum 1: where on the forearm the activity shows.
fn emg_profile(recording: &Recording) -> [f64; N_EMG_CHANNELS] {
    let emg = recording.stream(StreamKind::Emg).unwrap();
    let means: [f64; N_EMG_CHANNELS] =
        std::array::from_fn(|c| mean(&emg.channel(c).map(f64::from).collect::<Vec<_>>()));
    let total: f64 = means.iter().sum();
    means.map(|m| m / total)
}

fn profile_distance(a: &Recording, b: &Recording) -> f64 {
    emg_profile(a)
        .iter()
        .zip(emg_profile(b))
        .map(|(x, y)| (x - y).abs())
        .sum()
}

/// Mean of `values` (sampled at `times`) where the cycle holds closed, after 0.5 s to settle.
fn during_closed_hold(times: &[f64], values: &[f64]) -> f64 {
    let held: Vec<f64> = times
        .iter()
        .zip(values)
        .filter(|&(&t, _)| (4.0..5.0).contains(&t.rem_euclid(10.0)))
        .map(|(_, &v)| v)
        .collect();
    mean(&held)
}

/// Values of a stream averaged over bins of `bin_secs`, so two streams on different clocks can
/// be compared.
fn binned(times: &[f64], values: &[f64], bin_secs: f64, n_bins: usize) -> Vec<f64> {
    let mut sums = vec![(0.0, 0usize); n_bins];
    for (&t, &v) in times.iter().zip(values) {
        if let Some(bin) = sums.get_mut((t / bin_secs) as usize) {
            bin.0 += v;
            bin.1 += 1;
        }
    }
    sums.into_iter()
        .map(|(sum, n)| sum / n.max(1) as f64)
        .collect()
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let (ma, mb) = (mean(a), mean(b));
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

/// Per-modality figures of one user's first calibration sequence of each modality.
struct Figures {
    motor_range: f64,
    opening_range: f64,
    current_mean: f64,
    current_in_closed_hold: f64,
    extensor_mean: f64,
    flexor_mean: f64,
}

fn figures(session: &SimulatedSession) -> Figures {
    let r = &session.recording;
    let current = channel(r, StreamKind::Exo, 1);
    Figures {
        motor_range: spread(&channel(r, StreamKind::Exo, 0)),
        opening_range: spread(&channel(r, StreamKind::Tracker, 0)),
        current_mean: mean(&current),
        current_in_closed_hold: during_closed_hold(times(r, StreamKind::Exo), &current),
        extensor_mean: mean(&source_emg(session, FINGER_EXTENSOR)),
        flexor_mean: mean(&source_emg(session, SUPERFICIAL_FLEXOR)),
    }
}

/// Each user's figures for helping, passive and opposing.
fn per_user_figures() -> Vec<[Figures; 3]> {
    let first = |modality| calibration(modality).filter(|s| s.sequence_idx < 3);
    first(Modality::Helping)
        .zip(first(Modality::Passive))
        .zip(first(Modality::Opposing))
        .map(|((h, p), o)| [figures(h), figures(p), figures(o)])
        .collect()
}

#[test]
fn the_motor_moves_the_same_whatever_the_hand_does_and_the_hand_does_not() {
    for (user_idx, [helping, passive, opposing]) in per_user_figures().iter().enumerate() {
        eprintln!(
            "user {user_idx}: motor range {:.3} {:.3} {:.3} rad, opening range {:.3} {:.3} {:.3} rad",
            helping.motor_range,
            passive.motor_range,
            opposing.motor_range,
            helping.opening_range,
            passive.opening_range,
            opposing.opening_range,
        );
        // The target's 3 rad, reached in every modality.
        for figures in [helping, passive, opposing] {
            assert!(
                (figures.motor_range - 3.0).abs() < 0.03,
                "user {user_idx}: {}",
                figures.motor_range
            );
        }
        // The hand: full range when helping, less through the slack when passive, little when
        // opposing.
        assert!(helping.opening_range > 1.2, "user {user_idx}");
        assert!(
            passive.opening_range > 0.5 * helping.opening_range
                && passive.opening_range < 0.8 * helping.opening_range
        );
        assert!(
            opposing.opening_range < 0.4 * helping.opening_range,
            "user {user_idx}"
        );
    }
    // Not only the range: the motor's whole trajectory, binned to 0.25 s, is the same.
    let helping = calibration(Modality::Helping).next().unwrap();
    let opposing = calibration(Modality::Opposing).next().unwrap();
    let trajectory = |s: &SimulatedSession| {
        binned(
            times(&s.recording, StreamKind::Exo),
            &channel(&s.recording, StreamKind::Exo, 0),
            0.25,
            240,
        )
    };
    let (a, b) = (trajectory(helping), trajectory(opposing));
    let rms = (a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
    eprintln!("motor trajectory, helping vs opposing: RMS difference {rms:.4} rad");
    assert!(rms < 0.05, "rms {rms}");
}

#[test]
fn the_current_follows_the_load_but_says_little_about_compliance() {
    for (user_idx, [helping, passive, opposing]) in per_user_figures().iter().enumerate() {
        eprintln!(
            "user {user_idx}: current mean {:.3} {:.3} {:.3} A, in the closed hold {:.3} {:.3} {:.3} A",
            helping.current_mean,
            passive.current_mean,
            opposing.current_mean,
            helping.current_in_closed_hold,
            passive.current_in_closed_hold,
            opposing.current_in_closed_hold,
        );
        // Holding a resisting hand closed stretches the tendons: several times the current.
        assert!(
            opposing.current_in_closed_hold > 3.0 * passive.current_in_closed_hold,
            "user {user_idx}"
        );
        assert!(opposing.current_in_closed_hold > 0.04, "user {user_idx}");
        // Over a whole sequence friction dominates: opposing costs more, but not by much.
        let ratio = opposing.current_mean / passive.current_mean;
        assert!(ratio > 1.1 && ratio < 2.0, "user {user_idx}: ratio {ratio}");
        let ratio = helping.current_mean / passive.current_mean;
        assert!(ratio > 0.7 && ratio < 1.3, "user {user_idx}: ratio {ratio}");
    }
}

#[test]
fn emg_tells_the_modalities_apart_and_shows_co_contraction_when_opposing() {
    for (user_idx, [helping, passive, opposing]) in per_user_figures().iter().enumerate() {
        eprintln!(
            "user {user_idx}: extensor-weighted EMG {:.0} {:.0} {:.0}, flexor-weighted {:.0} {:.0} {:.0}",
            helping.extensor_mean,
            passive.extensor_mean,
            opposing.extensor_mean,
            helping.flexor_mean,
            passive.flexor_mean,
            opposing.flexor_mean,
        );
        // At rest: the electrodes' noise, tens of units.
        assert!(passive.extensor_mean > 20.0 && passive.extensor_mean < 80.0);
        // Co-contraction: flexors and extensors both well above rest.
        assert!(
            opposing.extensor_mean > 5.0 * passive.extensor_mean,
            "user {user_idx}"
        );
        assert!(
            opposing.flexor_mean > 3.0 * passive.flexor_mean,
            "user {user_idx}"
        );
        assert!(
            opposing.extensor_mean > 2.0 * helping.extensor_mean,
            "user {user_idx}"
        );
        assert!(
            helping.extensor_mean > 1.3 * passive.extensor_mean,
            "user {user_idx}"
        );
        assert!(
            helping.flexor_mean > 1.2 * passive.flexor_mean,
            "user {user_idx}"
        );
    }
    for modality in Modality::ALL {
        for session in calibration(modality).filter(|s| s.sequence_idx < 3) {
            let r = &session.recording;
            let bin = |kind, values: &[f64]| binned(times(r, kind), values, 0.25, 240);
            let opening = bin(StreamKind::Tracker, &channel(r, StreamKind::Tracker, 0));
            let flexor = bin(StreamKind::Emg, &source_emg(session, SUPERFICIAL_FLEXOR));
            let extensor = bin(StreamKind::Emg, &source_emg(session, FINGER_EXTENSOR));
            let (flexor, extensor) = (
                correlation(&flexor, &opening),
                correlation(&extensor, &opening),
            );
            eprintln!(
                "user {} {modality}: correlation with the opening: flexor {flexor:.2}, extensor {extensor:.2}",
                session.user_idx
            );
            match modality {
                // Helping: flexors close the hand, extensors open it.
                Modality::Helping => assert!(flexor > 0.3 && extensor < -0.5),
                Modality::Passive => assert!(flexor.abs() < 0.3 && extensor.abs() < 0.3),
                // Opposing: the extensors resist the closing.
                Modality::Opposing => assert!(extensor > 0.5),
            }
        }
    }
}

#[test]
fn a_second_day_moves_the_armband_and_users_differ() {
    for user_idx in 0..small_config().n_users {
        let of_user = |kind: SessionKind, sequence_idx: usize, user_idx: usize| {
            let found = small_dataset().iter().find(|s| {
                s.user_idx == user_idx && s.kind == kind && s.sequence_idx == sequence_idx
            });
            &found.unwrap().recording
        };
        // Helping and opposing, where the muscles work (at rest the profile is the electrodes' noise).
        for sequence_idx in [0, 2] {
            let first = of_user(SessionKind::Calibration, sequence_idx, user_idx);
            let repeat = of_user(SessionKind::Calibration, sequence_idx + 3, user_idx);
            let second_day = of_user(SessionKind::SecondDay, sequence_idx, user_idx);
            let other_user = of_user(
                SessionKind::Calibration,
                sequence_idx,
                (user_idx + 1) % small_config().n_users,
            );
            let within = profile_distance(first, repeat);
            let across_days = profile_distance(first, second_day);
            let across_users = profile_distance(first, other_user);
            eprintln!(
                "user {user_idx} sequence {sequence_idx}: EMG profile distance within a day {within:.3}, \
                 to the second day {across_days:.3}, to another user {across_users:.3}"
            );
            assert!(within < 0.03);
            assert!(across_days > 3.0 * within);
            assert!(across_users > across_days);
        }
    }
}

#[test]
fn streams_have_their_rates_with_jitter_and_gaps() {
    let (mut with_bursts, mut n_sequences) = (0, 0);
    for session in small_dataset()
        .iter()
        .filter(|s| s.kind == SessionKind::Calibration)
    {
        let r = &session.recording;
        let secs = 60.0;
        let emg = times(r, StreamKind::Emg);
        let exo = times(r, StreamKind::Exo);
        let tracker = times(r, StreamKind::Tracker);
        let received = |times: &[f64], rate: f64| times.len() as f64 / (rate * secs);
        let intervals = |times: &[f64]| times.windows(2).map(|w| w[1] - w[0]).collect::<Vec<_>>();
        // EMG: about 2.5 % of packets lost, some of them in bursts.
        assert!(
            (0.95..0.995).contains(&received(emg, 50.0)),
            "emg {}",
            received(emg, 50.0)
        );
        assert!((quantile(&intervals(emg), 0.5) - 0.02).abs() < 0.001);
        let lost = intervals(emg).into_iter().filter(|&dt| dt > 0.035).count();
        assert!(lost > 10, "{lost} gaps");
        with_bursts += usize::from(quantile(&intervals(emg), 1.0) > 0.05);
        n_sequences += 1;
        // The exoskeleton's serial line loses nothing.
        assert!((1199..=1200).contains(&exo.len()), "exo {}", exo.len());
        assert!((quantile(&intervals(exo), 0.5) - 0.05).abs() < 0.001);
        assert!(quantile(&intervals(exo), 1.0) < 0.0565);
        // The tracker: 90 Hz with losses of 0.1–0.6 s.
        assert!(
            (0.93..0.995).contains(&received(tracker, 90.0)),
            "tracker {}",
            received(tracker, 90.0)
        );
        assert!((quantile(&intervals(tracker), 0.5) - 1.0 / 90.0).abs() < 0.0005);
        assert!(quantile(&intervals(tracker), 1.0) > 0.1);
        // Jitter: intervals vary around the period.
        let emg_jitter = spread(
            &intervals(emg)
                .into_iter()
                .filter(|&dt| dt < 0.03)
                .collect::<Vec<_>>(),
        );
        assert!(
            emg_jitter > 0.004 && emg_jitter < 0.015,
            "emg jitter {emg_jitter}"
        );
        for times in [emg, exo, tracker] {
            assert!(times[0] >= 0.0 && times[times.len() - 1] < secs);
        }
    }
    // Bursts of lost packets (2 to 12) in most sequences.
    assert!(
        with_bursts * 10 > n_sequences * 8,
        "{with_bursts} of {n_sequences}"
    );
}

#[test]
fn values_stay_in_their_ranges() {
    for session in small_dataset() {
        let r = &session.recording;
        let opening = channel(r, StreamKind::Tracker, 0);
        assert!(
            opening
                .iter()
                .all(|v| (0.0..=std::f64::consts::FRAC_PI_2).contains(v))
        );
        let emg = r.stream(StreamKind::Emg).unwrap().values();
        assert!(
            emg.iter()
                .all(|&v| (0.0..=65535.0).contains(&v) && v.fract() == 0.0)
        );
        assert!(
            channel(r, StreamKind::Exo, 1)
                .iter()
                .all(|&a| (0.0..1.0).contains(&a))
        );
        assert!(
            channel(r, StreamKind::Exo, 0)
                .iter()
                .all(|&rad| (0.2..3.4).contains(&rad))
        );
    }
}

#[test]
fn the_online_run_switches_with_markers_and_the_user_follows() {
    let online = small_dataset()
        .iter()
        .find(|s| s.kind == SessionKind::Online)
        .unwrap();
    let r = &online.recording;
    let labels: Vec<(f64, &str)> = r
        .markers
        .iter()
        .map(|m| (m.time, m.label.as_str()))
        .collect();
    assert_eq!(
        labels,
        [(30.0, "switch to passive"), (60.0, "switch to opposing")]
    );
    assert_eq!(r.modality_at(45.0), Some(Modality::Passive));
    // The opening's range in each 30 s segment follows the modality.
    let t = times(r, StreamKind::Tracker);
    let opening = channel(r, StreamKind::Tracker, 0);
    let range_in = |start: f64| {
        let values: Vec<f64> = t
            .iter()
            .zip(&opening)
            .filter(|&(&t, _)| t >= start + 1.0 && t < start + 30.0)
            .map(|(_, &v)| v)
            .collect();
        spread(&values)
    };
    let (helping, passive, opposing) = (range_in(0.0), range_in(30.0), range_in(60.0));
    assert!(
        helping > passive && passive > opposing,
        "{helping} {passive} {opposing}"
    );
}

#[test]
fn a_plan_with_gaps_is_passive_in_them() {
    let plan = [
        Segment {
            start: 1.0,
            end: 2.0,
            modality: Modality::Opposing,
        },
        Segment {
            start: 3.0,
            end: 4.0,
            modality: Modality::Helping,
        },
    ];
    let mut cursor = PlanCursor::default();
    let modalities: Vec<Modality> = [0.0, 1.5, 2.5, 3.5, 4.5]
        .map(|t| cursor.modality_at(&plan, t))
        .into();
    assert_eq!(
        modalities,
        [
            Modality::Opposing,
            Modality::Opposing,
            Modality::Passive,
            Modality::Helping,
            Modality::Passive
        ]
    );
    assert_eq!(
        PlanCursor::default().modality_at(&[], 1.0),
        Modality::Passive
    );
}
