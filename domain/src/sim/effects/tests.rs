//! Each effect shown in the signals: the same user, session and seed simulated with only that
//! effect on and with none, so every difference is the effect's.

use super::*;
use crate::recording::{Modality, Recording, Segment};
use crate::sim::dataset::SimConfig;
use crate::sim::fatigue::Fatigue;
use crate::sim::params::{SessionParams, UserParams};
use crate::sim::sequence::run_sequence;
use crate::sim::testing::{mean, quantile, spread, standard_deviation};
use crate::stream::{N_EMG_CHANNELS, StreamKind};

const SECS: f64 = 60.0;

#[test]
fn every_name_switches_its_own_field() {
    for name in Effects::names() {
        let off = Effects::all().without(name).unwrap();
        assert_ne!(off, Effects::all(), "{name}");
        let mut back = off;
        *back.switch_mut(name).unwrap() = true;
        assert_eq!(back, Effects::all(), "{name}");
    }
    let mut none = Effects::all();
    for name in Effects::names() {
        none = none.without(name).unwrap();
    }
    assert_eq!(none, Effects::none());
    let error = Effects::all().without("sweating").unwrap_err();
    assert!(
        error
            .to_string()
            .contains("\"sweating\" is not a simulator effect")
    );
}

/// Only the effect `name` on.
fn only(name: &str) -> Effects {
    let mut effects = Effects::none();
    *effects.switch_mut(name).unwrap() = true;
    effects
}

/// A sequence of the default dataset's first user on day one, `user` and `session` edited.
struct Case {
    user: UserParams,
    session: SessionParams,
    modality: Modality,
}

impl Case {
    fn new(modality: Modality) -> Case {
        let config = SimConfig::default();
        Case {
            user: config.user(0),
            session: config.session(0, 0),
            modality,
        }
    }

    /// The sequence with `effects`, and the fatigue it ends with.
    fn run(&self, effects: Effects) -> (Recording, Fatigue) {
        let session = SessionParams {
            effects,
            ..self.session.clone()
        };
        let plan = [Segment {
            start: 0.0,
            end: SECS,
            modality: self.modality,
        }];
        run_sequence(&self.user, &session, &plan, SECS, 5)
    }

    /// The sequence with only `name` on and with nothing on.
    fn on_and_off(&self, name: &str) -> (Recording, Recording) {
        (self.run(only(name)).0, self.run(Effects::none()).0)
    }
}

/// A stream's samples: time and values.
fn samples(recording: &Recording, kind: StreamKind) -> Vec<(f64, Vec<f64>)> {
    let stream = recording.stream(kind).unwrap();
    (0..stream.len())
        .map(|i| {
            let values = stream.sample(i).unwrap().iter().map(|&v| f64::from(v));
            (stream.times()[i], values.collect())
        })
        .collect()
}

/// Where the cycle (10 s) is at `time`: closing, closed, opening or open.
fn phase(time: f64) -> &'static str {
    match time.rem_euclid(10.0) {
        t if t < 3.5 => "closing",
        t if t < 5.0 => "closed",
        t if t < 8.5 => "opening",
        _ => "open",
    }
}

/// Each pad's mean envelope over the samples `keep` selects by time.
fn pad_means(recording: &Recording, keep: impl Fn(f64) -> bool) -> [f64; N_EMG_CHANNELS] {
    let kept: Vec<_> = samples(recording, StreamKind::Emg)
        .into_iter()
        .filter(|(time, _)| keep(*time))
        .collect();
    std::array::from_fn(|pad| mean(&kept.iter().map(|(_, v)| v[pad]).collect::<Vec<_>>()))
}

/// The mean envelope over every pad and sample `keep` selects.
fn emg_mean(recording: &Recording, keep: impl Fn(f64) -> bool) -> f64 {
    mean(&pad_means(recording, keep))
}

/// The largest ratio of `on`'s to `off`'s mean envelope on a pad, over the cycle's `wanted`
/// phase.
fn largest_pad_ratio_in(on: &Recording, off: &Recording, wanted: &str) -> f64 {
    let (on, off) = (
        pad_means(on, |t| phase(t) == wanted),
        pad_means(off, |t| phase(t) == wanted),
    );
    on.iter().zip(off).map(|(a, b)| a / b).fold(0.0, f64::max)
}

/// The tracker's openings with their times.
fn openings(recording: &Recording) -> Vec<(f64, f64)> {
    samples(recording, StreamKind::Tracker)
        .into_iter()
        .map(|(time, values)| (time, values[0]))
        .collect()
}

/// The tracker's openings alone.
fn opening_values(recording: &Recording) -> Vec<f64> {
    openings(recording).into_iter().map(|(_, v)| v).collect()
}

#[test]
fn spasticity_fires_the_flexors_and_holds_the_hand_while_the_fingers_are_opened() {
    let mut case = Case::new(Modality::Passive);
    case.user.impairment.spasticity_drive_s_per_rad = 0.4;
    case.user.impairment.spasticity_threshold_rad_s = 0.2;
    let (on, off) = case.on_and_off("spasticity");
    let (opening, closing) = (
        largest_pad_ratio_in(&on, &off, "opening"),
        largest_pad_ratio_in(&on, &off, "closing"),
    );
    let held = mean_difference(&openings(&on), &openings(&off), |t, _| {
        phase(t) == "opening"
    });
    eprintln!(
        "spasticity: EMG on/off while opening {opening:.2}, closing {closing:.2}; \
         the hand more closed while opened by {held:.3} rad"
    );
    assert!(opening > 1.05, "{opening}");
    assert!(closing < 1.02, "{closing}");
    assert!(held > 0.03, "{held}");
}

/// The mean of `a − b` over the paired samples `keep` selects by time and `b`'s value.
fn mean_difference(a: &[(f64, f64)], b: &[(f64, f64)], keep: impl Fn(f64, f64) -> bool) -> f64 {
    let d: Vec<f64> = a
        .iter()
        .zip(b)
        .filter(|(_, (t, v))| keep(*t, *v))
        .map(|((_, x), (_, y))| x - y)
        .collect();
    mean(&d)
}

/// The envelope's power at `hz` relative to its variance, on the pad where it is largest.
fn relative_power_at(recording: &Recording, hz: f64) -> f64 {
    let emg = samples(recording, StreamKind::Emg);
    (0..N_EMG_CHANNELS)
        .map(|pad| {
            let values: Vec<f64> = emg.iter().map(|(_, v)| v[pad]).collect();
            let centre = mean(&values);
            let (mut re, mut im, mut var) = (0.0, 0.0, 0.0);
            for ((time, _), value) in emg.iter().zip(&values) {
                let x = value - centre;
                let angle = std::f64::consts::TAU * hz * time;
                re += x * angle.cos();
                im += x * angle.sin();
                var += x * x;
            }
            (re * re + im * im) / (var * values.len() as f64)
        })
        .fold(0.0, f64::max)
}

#[test]
fn tremor_shows_at_its_frequency() {
    let mut case = Case::new(Modality::Passive);
    case.user.impairment.tremor_drive = 0.03;
    case.user.impairment.tremor_hz = 6.0;
    let (on, off) = case.on_and_off("tremor");
    let (at_on, at_off) = (relative_power_at(&on, 6.0), relative_power_at(&off, 6.0));
    eprintln!("tremor: relative power at 6 Hz {at_on:.4} on, {at_off:.4} off");
    assert!(at_on > 5.0 * at_off, "{at_on} vs {at_off}");
}

#[test]
fn weakness_lets_an_opposing_hand_be_moved_and_co_activates_the_flexors_when_opening() {
    let mut case = Case::new(Modality::Opposing);
    case.user.impairment.strength_factor = 0.5;
    case.user.impairment.extension_coactivation = 0.3;
    let range = |r: &Recording| spread(&opening_values(r));
    let (on, off) = case.on_and_off("weakness");
    eprintln!(
        "weakness: opposing range {:.2} on, {:.2} off",
        range(&on),
        range(&off)
    );
    assert!(range(&on) > 1.2 * range(&off));
    case.modality = Modality::Helping;
    let (on, off) = case.on_and_off("weakness");
    let coactivation = largest_pad_ratio_in(&on, &off, "opening");
    eprintln!(
        "weakness: helping EMG on/off while opening (flexor co-activation) {coactivation:.2}"
    );
    assert!(coactivation > 1.2, "{coactivation}");
}

#[test]
fn effort_habits_make_a_half_hearted_helper_and_opposer() {
    let mut case = Case::new(Modality::Helping);
    case.user.behaviour.helping_effort = 0.4;
    case.user.behaviour.opposing_effort = 0.5;
    let (on, off) = case.on_and_off("effort_habits");
    let (help_on, help_off) = (emg_mean(&on, |_| true), emg_mean(&off, |_| true));
    case.modality = Modality::Opposing;
    let (on, off) = case.on_and_off("effort_habits");
    let (oppose_on, oppose_off) = (emg_mean(&on, |_| true), emg_mean(&off, |_| true));
    eprintln!(
        "effort habits: helping EMG {help_on:.0} vs {help_off:.0}, opposing {oppose_on:.0} vs {oppose_off:.0}"
    );
    assert!(help_on < 0.85 * help_off);
    assert!(oppose_on < 0.75 * oppose_off);
}

#[test]
fn a_reduced_range_of_motion_narrows_what_a_helping_hand_covers() {
    let mut case = Case::new(Modality::Helping);
    case.user.anatomy.contracture_rad = 0.3;
    case.user.anatomy.fist_deficit_rad = 0.3;
    let (on, off) = case.on_and_off("range_of_motion");
    let ends = |r: &Recording| {
        let values = opening_values(r);
        (quantile(&values, 0.02), quantile(&values, 0.98))
    };
    let ((open_on, closed_on), (open_off, closed_off)) = (ends(&on), ends(&off));
    eprintln!("range of motion: {open_on:.2}–{closed_on:.2} on, {open_off:.2}–{closed_off:.2} off");
    assert!(open_on > open_off + 0.15);
    assert!(closed_on < closed_off - 0.15);
}

#[test]
fn a_thicker_fat_layer_weakens_and_blurs_the_emg() {
    let mut case = Case::new(Modality::Opposing);
    case.user.emg.fat_mm = 10.0;
    let (on, off) = case.on_and_off("fat_layer");
    let (means_on, means_off) = (pad_means(&on, |_| true), pad_means(&off, |_| true));
    let contrast = |m: [f64; N_EMG_CHANNELS]| {
        m.iter().copied().fold(0.0, f64::max) / m.iter().copied().fold(f64::MAX, f64::min)
    };
    let ratio = mean(&means_on) / mean(&means_off);
    eprintln!(
        "fat layer 10 mm: EMG ×{ratio:.2}, pad contrast {:.1} on, {:.1} off",
        contrast(means_on),
        contrast(means_off)
    );
    assert!(ratio < 0.5, "{ratio}");
    assert!(contrast(means_on) < 0.8 * contrast(means_off));
}

#[test]
fn fatigue_builds_up_takes_more_drive_and_slows_the_emg() {
    let case = Case::new(Modality::Opposing);
    let (_, tired) = case.run(only("fatigue"));
    eprintln!("fatigue after 60 s opposing: {tired:?}");
    assert!(tired.extensor > 0.02 && tired.flexor > 0.005, "{tired:?}");
    assert_eq!(case.run(Effects::none()).1, Fatigue::default());

    let mut case = Case::new(Modality::Helping);
    case.session.fatigue = Fatigue {
        flexor: 0.4,
        extensor: 0.4,
    };
    let (on, off) = case.on_and_off("fatigue");
    let ratio = emg_mean(&on, |_| true) / emg_mean(&off, |_| true);
    // The slower raw signal makes the envelope ripple a little more.
    case.modality = Modality::Passive;
    case.session.fatigue = Fatigue {
        flexor: 0.7,
        extensor: 0.7,
    };
    let (on, off) = case.on_and_off("fatigue");
    let ripple = |r: &Recording| {
        let emg = samples(r, StreamKind::Emg);
        let ripples: Vec<f64> = (0..N_EMG_CHANNELS)
            .map(|pad| {
                let values: Vec<f64> = emg.iter().map(|(_, v)| v[pad]).collect();
                standard_deviation(&values) / mean(&values)
            })
            .collect();
        mean(&ripples)
    };
    eprintln!(
        "fatigue 0.4: helping EMG ×{ratio:.2}; 0.7: resting ripple {:.3} on, {:.3} off",
        ripple(&on),
        ripple(&off)
    );
    assert!(ratio > 1.15, "{ratio}");
    assert!(ripple(&on) > 1.08 * ripple(&off));
}

#[test]
fn sweat_raises_the_gain_the_longer_the_armband_is_worn() {
    let mut case = Case::new(Modality::Opposing);
    let fresh = emg_mean(&case.run(only("sweat")).0, |_| true);
    case.session.worn_secs = 1800.0;
    let (on, off) = case.on_and_off("sweat");
    let (soaked, dry) = (emg_mean(&on, |_| true), emg_mean(&off, |_| true));
    eprintln!("sweat: EMG {fresh:.0} fresh, {soaked:.0} after 30 min, {dry:.0} without sweat");
    assert!(soaked > 1.1 * fresh && soaked > 1.1 * dry);
    assert!((fresh - dry).abs() < 0.05 * dry);
}

#[test]
fn between_sequences_the_armband_slides_and_the_fitting_drifts() {
    let config = SimConfig::default();
    let user = config.user(0);
    let session = config.session(0, 0);
    let next = |effects: Effects| {
        SessionParams {
            effects,
            ..session.clone()
        }
        .next_sequence(120.0, 60.0, Fatigue::default(), &user, 9)
    };
    let still = next(Effects::none());
    assert_eq!(
        (still.armband.clone(), still.exo.clone()),
        (session.armband.clone(), session.exo.clone())
    );
    assert_eq!(still.worn_secs, 120.0);
    let slid = next(only("band_sliding"));
    assert_ne!(slid.armband.rotation_rad, session.armband.rotation_rad);
    assert_eq!(slid.exo, session.exo);
    let drifted = next(only("fitting_drift"));
    assert_ne!(drifted.exo.slack_close_m, session.exo.slack_close_m);
    assert_eq!(drifted.armband, session.armband);
}

#[test]
fn motion_artefacts_come_with_the_fingers_moving() {
    let case = Case::new(Modality::Passive);
    let (on, off) = case.on_and_off("motion_artefacts");
    let moving = |t: f64| matches!(phase(t), "closing" | "opening");
    let still = |t: f64| matches!(phase(t), "closed" | "open");
    let lift = |r: &Recording| emg_mean(r, moving) / emg_mean(r, still);
    eprintln!(
        "motion artefacts: EMG moving / still {:.2} on, {:.2} off",
        lift(&on),
        lift(&off)
    );
    assert!(lift(&on) > lift(&off) + 0.1);
}

/// Packets in which some pad is above `factor` times its median.
fn outlying_packets(recording: &Recording, factor: f64) -> Vec<f64> {
    let emg = samples(recording, StreamKind::Emg);
    let medians: [f64; N_EMG_CHANNELS] = std::array::from_fn(|pad| {
        quantile(&emg.iter().map(|(_, v)| v[pad]).collect::<Vec<_>>(), 0.5)
    });
    emg.iter()
        .filter(|(_, v)| v.iter().zip(medians).any(|(v, m)| *v > factor * m))
        .map(|(t, _)| *t)
        .collect()
}

#[test]
fn contact_spikes_saturate_a_pad_for_a_moment() {
    let mut case = Case::new(Modality::Passive);
    case.session.armband.spike_rate_per_min = 8.0;
    let (on, off) = case.on_and_off("contact_spikes");
    let (spiky, clean) = (outlying_packets(&on, 5.0), outlying_packets(&off, 5.0));
    eprintln!(
        "contact spikes: {} packets above 5× the median, {} without",
        spiky.len(),
        clean.len()
    );
    assert!(spiky.len() >= 4, "{spiky:?}");
    assert!(clean.is_empty(), "{clean:?}");
}

#[test]
fn a_lifted_pad_is_noise_for_a_second_or_two() {
    let mut case = Case::new(Modality::Passive);
    case.session.armband.lift_off_rate_per_min = 3.0;
    let (on, off) = case.on_and_off("lift_off");
    let outlying = outlying_packets(&on, 4.0);
    // A lift-off lasts 0.5–3 s: runs of outlying packets at least 0.4 s long.
    let mut longest = 0.0f64;
    let mut run_start = f64::NAN;
    for pair in outlying.windows(2) {
        if pair[1] - pair[0] < 0.1 {
            if run_start.is_nan() {
                run_start = pair[0];
            }
            longest = longest.max(pair[1] - run_start);
        } else {
            run_start = f64::NAN;
        }
    }
    eprintln!("lift-off: longest outlying run {longest:.2} s");
    assert!(longest > 0.4, "{longest}");
    assert!(outlying_packets(&off, 4.0).is_empty());
}

#[test]
fn mains_hum_raises_the_resting_baseline() {
    let mut case = Case::new(Modality::Passive);
    case.session.armband.hum_counts = 3.0;
    let (on, off) = case.on_and_off("mains_hum");
    let ratio = emg_mean(&on, |_| true) / emg_mean(&off, |_| true);
    eprintln!("mains hum 3 counts: resting EMG ×{ratio:.2}");
    assert!(ratio > 1.1, "{ratio}");
}

#[test]
fn backlash_leaves_a_passive_hand_less_closed() {
    // The spool sits against the side of the play the tendons pull towards: a passive hand,
    // pulled open by its tissue, loads the closing tendon, so the spool trails the motor by half
    // the play and the hand closes less.
    let mut case = Case::new(Modality::Passive);
    case.session.devices.motor.backlash_rad = 0.1;
    let (on, off) = case.on_and_off("backlash");
    let moving = |t: f64, _| matches!(phase(t), "closing" | "opening");
    let passive = mean_difference(&openings(&on), &openings(&off), moving);
    eprintln!("backlash 0.1 rad: passive opening on − off while moving {passive:.4} rad");
    assert!(passive < -0.002, "{passive}");
}

#[test]
fn the_gloves_play_narrows_a_passive_hands_range_and_eases_an_opposing_ones_load() {
    // The motor travels the same; more of it goes into the play before a tendon moves the hand
    // or stretches against it.
    let mut case = Case::new(Modality::Passive);
    case.session.exo.glove_play_m = [0.003, 0.003];
    let (on, off) = case.on_and_off("glove_play");
    let range = |recording: &Recording| spread(&opening_values(recording));
    let (range_on, range_off) = (range(&on), range(&off));
    case.modality = Modality::Opposing;
    let (on, off) = case.on_and_off("glove_play");
    let held_current = |recording: &Recording| {
        let currents: Vec<f64> = samples(recording, StreamKind::Exo)
            .into_iter()
            .filter(|(t, _)| phase(*t) == "closed")
            .map(|(_, values)| values[1])
            .collect();
        mean(&currents)
    };
    let (current_on, current_off) = (held_current(&on), held_current(&off));
    eprintln!(
        "glove play 3 mm: passive range {range_on:.2} rad against {range_off:.2}; opposing, the \
         current with the hand held closed {current_on:.3} A against {current_off:.3}"
    );
    assert!(range_on < range_off - 0.1, "{range_on} {range_off}");
    assert!(current_on < 0.9 * current_off, "{current_on} {current_off}");
}

#[test]
fn occlusion_hides_flexion_of_a_closed_hand_only() {
    let case = Case::new(Modality::Helping);
    let (on, off) = case.on_and_off("occlusion");
    let (on, off) = (openings(&on), openings(&off));
    let closed = mean_difference(&on, &off, |_, truth| truth > 1.1);
    let open = mean_difference(&on, &off, |_, truth| truth < 0.3);
    eprintln!("occlusion: reported − without, closed {closed:.3}, open {open:.3}");
    assert!(closed < -0.05, "{closed}");
    assert!(open.abs() < 0.015, "{open}");
}

#[test]
fn an_inconsistent_user_sometimes_does_not_do_what_was_asked() {
    let mut case = Case::new(Modality::Opposing);
    case.user.behaviour.astray_probability = 1.0;
    let (on, off) = case.on_and_off("inconsistency");
    // Every cycle after the first strays: the opposing user relaxes from 10 s on.
    let later = |t: f64| t >= 10.5;
    let relaxed = emg_mean(&on, later) / emg_mean(&off, later);
    let first = emg_mean(&on, |t| t < 10.0) / emg_mean(&off, |t| t < 10.0);
    case.modality = Modality::Passive;
    let (on, off) = case.on_and_off("inconsistency");
    let helped = emg_mean(&on, later) / emg_mean(&off, later);
    eprintln!(
        "inconsistency: opposing EMG on/off {first:.2} in the first cycle, {relaxed:.2} after; \
         passive {helped:.2}"
    );
    assert!((first - 1.0).abs() < 0.02, "{first}");
    assert!(relaxed < 0.5, "{relaxed}");
    assert!(helped > 1.1, "{helped}");
}

/// Per cycle (10 s), when the opening first crosses `level` in its closing phase, s from the
/// cycle's start; cycles in which it does not are left out.
fn closing_crossings(recording: &Recording, level: f64) -> Vec<f64> {
    let openings = openings(recording);
    let mut crossings = Vec::new();
    for cycle in 0..(SECS / 10.0) as usize {
        let start = cycle as f64 * 10.0;
        let crossing = openings
            .windows(2)
            .filter(|w| (start - 1.0..start + 6.0).contains(&w[1].0))
            .find(|w| w[0].1 < level && w[1].1 >= level)
            .map(|w| w[1].0 - start);
        crossings.extend(crossing);
    }
    crossings
}

#[test]
fn a_helping_users_timing_varies_from_cycle_to_cycle() {
    let mut case = Case::new(Modality::Helping);
    case.user.behaviour.timing_variability_secs = 0.3;
    let (on, off) = case.on_and_off("timing");
    // Mid-way between open and closed, where the hand moves fastest.
    let level = 0.75;
    let (on, off) = (
        closing_crossings(&on, level),
        closing_crossings(&off, level),
    );
    let (spread_on, spread_off) = (standard_deviation(&on), standard_deviation(&off));
    eprintln!(
        "timing: the hand passes {level} rad closing at {on:.2?} s into each cycle, against \
         {off:.2?}; spread {spread_on:.3} s against {spread_off:.3} s"
    );
    assert_eq!((on.len(), off.len()), (6, 6));
    assert!(spread_on > 0.12, "{spread_on}");
    assert!(spread_off < 0.05, "{spread_off}");
}

#[test]
fn tracker_jitter_wanders_by_its_size_and_time() {
    let case = Case::new(Modality::Helping);
    let (on, off) = case.on_and_off("tracker_jitter");
    let (on, off) = (openings(&on), openings(&off));
    let error: Vec<f64> = on
        .iter()
        .zip(&off)
        .filter(|(_, (_, truth))| (0.2..1.3).contains(truth))
        .map(|((_, a), (_, b))| a - b)
        .collect();
    let (centre, sd) = (mean(&error), standard_deviation(&error));
    // About the 0.07 rad of its parameter; frames 0.5 s apart (45 at 90 Hz) are still
    // correlated, e^(−0.5/0.8) ≈ 0.5.
    let lag = 45;
    let correlated = error
        .windows(lag + 1)
        .map(|w| (w[0] - centre) * (w[lag] - centre))
        .sum::<f64>()
        / ((error.len() - lag) as f64 * sd * sd);
    eprintln!("tracker jitter: error sd {sd:.3} rad, correlation at 0.5 s {correlated:.2}");
    assert!((0.05..0.09).contains(&sd), "{sd}");
    assert!((0.25..0.8).contains(&correlated), "{correlated}");
}

#[test]
fn tracker_latency_reports_the_pose_of_a_camera_frame_45_ms_back() {
    let case = Case::new(Modality::Helping);
    let (on, off) = case.on_and_off("tracker_latency");
    let (on, off) = (openings(&on), openings(&off));
    // The frame shift (11.1 ms each) that best aligns the late stream with the prompt one.
    let misfit = |lag: usize| {
        let d: Vec<f64> = on[lag..]
            .iter()
            .zip(&off)
            .map(|((_, a), (_, b))| (a - b).powi(2))
            .collect();
        mean(&d)
    };
    let best = (0..12)
        .min_by(|&a, &b| misfit(a).total_cmp(&misfit(b)))
        .unwrap();
    eprintln!(
        "tracker latency: best alignment {best} frames ({:.0} ms), misfit {:.5} there, {:.5} unshifted",
        best as f64 * 1000.0 / 90.0,
        misfit(best),
        misfit(0)
    );
    // 45 ms plus half a 33 ms camera frame on average: about 62 ms.
    assert!((5..=6).contains(&best), "{best}");
}
