//! The EMG armband: forearm muscle sources mixed into 8 pads, a raw 200 Hz signal, and the
//! rectified, smoothed envelope the armband streams at 50 Hz on its unsigned 16-bit scale.
//!
//! Each source's field on the skin falls off with the angle between pad and muscle (a Gaussian in
//! angle, plus a floor of volume-conducted crosstalk); where the muscles lie and how strongly each
//! shows through the skin is the user's (anatomy, subcutaneous fat), which is why EMG models do not
//! carry over between users. Where the armband sits (its rotation about the forearm) and how well
//! each dry electrode touches the skin (its gain) change every time it is put on.
//!
//! Surface EMG is modelled as zero-mean Gaussian noise whose standard deviation is set by the
//! activation: each raw sample of a pad is Gaussian with variance the sum of the sources' squared
//! amplitudes there plus the electrode noise, rounded and clipped to the Myo's signed 8-bit range.
//! The armband rectifies it, smooths it with a first-order low-pass and sends every fourth value in
//! a Bluetooth packet, some of which are lost, alone or in bursts.

use std::f64::consts::{PI, TAU};

use super::clock::{Clock, ClockParams};
use super::muscles::N_SOURCES;
use rand::{RngCore, SeedableRng};

use super::effects::Effects;
use super::random::{SimRng, chance, derive_seed, lognormal, normal, uniform};
use crate::stream::N_EMG_CHANNELS;

/// The armband as a device, the same for every user.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmbandParams {
    /// Rate of the armband's ADC, Hz. The Myo samples at 200.
    pub adc_rate_hz: f64,
    /// ADC samples per envelope packet: 4 turns 200 Hz into the 50 Hz stream.
    pub samples_per_packet: u32,
    /// Largest magnitude of a raw sample, counts: the Myo's raw samples are signed 8-bit.
    pub adc_limit_counts: f64,
    /// Time constant of the low-pass filter on the rectified signal, s. Range 0.02–0.08.
    pub envelope_secs: f64,
    /// Envelope units per count of smoothed rectified signal. Default 20, which puts a relaxed
    /// forearm at about 30–60 and a strong contraction at 1000–2500. Range 5–50.
    pub envelope_scale: f64,
    /// Probability that a packet is lost on its own. Range 0–0.05.
    pub drop_probability: f64,
    /// Probability per packet that a burst of losses starts. Range 0–0.01.
    pub burst_probability: f64,
    /// Longest burst, packets (each burst's length is uniform from 2 to this). Range 2–25.
    pub burst_packets_max: u32,
    /// The armband's clock and Bluetooth link.
    pub clock: ClockParams,
}

impl Default for ArmbandParams {
    fn default() -> ArmbandParams {
        ArmbandParams {
            adc_rate_hz: 200.0,
            samples_per_packet: 4,
            adc_limit_counts: 127.0,
            envelope_secs: 0.04,
            envelope_scale: 20.0,
            drop_probability: 0.01,
            burst_probability: 0.002,
            burst_packets_max: 12,
            clock: ClockParams {
                drift_ppm: 100.0,
                jitter_secs: 0.002,
            },
        }
    }
}

/// Where a user's forearm muscles lie under the armband and how strongly each shows.
///
/// Sources in order: finger extensor, wrist extensors, superficial flexor, deep flexor.
#[derive(Clone, Debug, PartialEq)]
pub struct EmgAnatomy {
    /// Where each source lies around the forearm, rad in the armband's frame (pad 1 at 0, pad `k`
    /// at `(k − 1)·π/4`) with the armband at its reference position. Nominal 0, −0.8, π, π − 0.6;
    /// each user shifts all by up to ±0.5 and each by up to ±0.2 more.
    pub source_angle_rad: [f64; N_SOURCES],
    /// Angular spread of each source's field (standard deviation of a Gaussian), rad.
    /// Ranges 0.5–0.7 for the superficial muscles, 0.7–0.9 for the deep flexor.
    pub source_width_rad: [f64; N_SOURCES],
    /// Raw amplitude at the source's centre at full activation (standard deviation, counts),
    /// under the reference fat layer. Ranges 50–80, 30–55, 50–80, 25–45.
    pub source_amplitude_counts: [f64; N_SOURCES],
    /// Fraction of each source's central amplitude that reaches every pad. Range 0.05–0.12.
    pub crosstalk: f64,
    /// Thickness of the subcutaneous fat over the forearm muscles, mm. Range 2–10; the reference
    /// the amplitudes, widths and crosstalk above are given for is 4 mm.
    pub fat_mm: f64,
}

impl EmgAnatomy {
    /// An anatomy drawn from the documented ranges.
    pub(crate) fn draw(rng: &mut SimRng) -> EmgAnatomy {
        const NOMINAL_ANGLE: [f64; N_SOURCES] = [0.0, -0.8, PI, PI - 0.6];
        const WIDTH: [(f64, f64); N_SOURCES] = [(0.5, 0.7), (0.5, 0.7), (0.5, 0.7), (0.7, 0.9)];
        const AMPLITUDE: [(f64, f64); N_SOURCES] =
            [(50.0, 80.0), (30.0, 55.0), (50.0, 80.0), (25.0, 45.0)];
        let shift = uniform(rng, (-0.5, 0.5));
        EmgAnatomy {
            source_angle_rad: NOMINAL_ANGLE.map(|angle| angle + shift + uniform(rng, (-0.2, 0.2))),
            source_width_rad: WIDTH.map(|range| uniform(rng, range)),
            source_amplitude_counts: AMPLITUDE.map(|range| uniform(rng, range)),
            crosstalk: uniform(rng, (0.05, 0.12)),
            fat_mm: uniform(rng, (2.0, 10.0)),
        }
    }

    /// This anatomy under its own fat layer rather than the reference one: thicker fat lowers
    /// every source's amplitude (e-fold per 5 mm), widens its field (5 % per mm) and adds
    /// crosstalk (0.008 per mm), as volume conduction through a thicker layer does (Kuiken,
    /// Lowery and Stoykov, 2003; Nordander et al., 2003).
    pub(crate) fn under_fat(&self) -> EmgAnatomy {
        let extra_mm = self.fat_mm - REFERENCE_FAT_MM;
        let amplitude = (-extra_mm / 5.0).exp();
        EmgAnatomy {
            source_amplitude_counts: self.source_amplitude_counts.map(|a| a * amplitude),
            source_width_rad: self
                .source_width_rad
                .map(|width| width * (1.0 + 0.05 * extra_mm).max(0.5)),
            crosstalk: (self.crosstalk + 0.008 * extra_mm).max(0.01),
            ..self.clone()
        }
    }
}

/// The fat thickness the anatomy's amplitudes are given for, mm.
const REFERENCE_FAT_MM: f64 = 4.0;

/// How the armband sits in one session.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmbandPlacement {
    /// Rotation of the armband about the forearm from its reference position, rad (positive in
    /// the direction of increasing pad number). First session: within ±0.1 (the user aligns the
    /// marker); a later session: the previous one's ± 0.12–0.40.
    pub rotation_rad: f64,
    /// Gain of each pad's skin contact. First session: log-normal, σ 0.12; a later session: the
    /// previous gains times log-normal, σ 0.15.
    pub pad_gain: [f64; N_EMG_CHANNELS],
    /// Gain common to all pads (skin condition, tightness). Log-normal, σ 0.15, drawn anew each
    /// session.
    pub global_gain: f64,
    /// Electrode and amplifier noise, raw counts (standard deviation). Range 1.5–3.0.
    pub noise_counts: f64,
    /// How much each pad's gain rises as sweat builds up under the dry electrode, fraction.
    /// Per session 0.1–0.5, each pad that times log-normal σ 0.3.
    pub sweat_gain_rise: [f64; N_EMG_CHANNELS],
    /// Time constant of the rise, s from putting the armband on. Range 300–1200.
    pub sweat_secs: f64,
    /// Artefact each pad picks up per rad/s of finger motion (the muscles and tendons sliding
    /// under it), raw counts (standard deviation). Per session 1–4, each pad times log-normal σ 0.5.
    pub motion_counts_s_per_rad: [f64; N_EMG_CHANNELS],
    /// Cable and contact spikes, per minute over the whole armband. Range 0.5–4.
    pub spike_rate_per_min: f64,
    /// Times a pad loses skin contact, per minute over the whole armband. Range 0.05–0.5.
    pub lift_off_rate_per_min: f64,
    /// Mains interference at the skin, raw counts (amplitude), stronger on pads with poor
    /// contact. Range 0–3.
    pub hum_counts: f64,
}

impl ArmbandPlacement {
    /// The placement of a first session.
    pub(crate) fn draw_first(rng: &mut SimRng) -> ArmbandPlacement {
        let rotation_rad = uniform(rng, (-0.1, 0.1));
        let pad_gain = [(); N_EMG_CHANNELS].map(|()| lognormal(rng, 0.12));
        ArmbandPlacement::with_contact(rotation_rad, pad_gain, rng)
    }

    /// A placement at `rotation_rad` with `pad_gain`, the rest of the contact drawn anew.
    fn with_contact(
        rotation_rad: f64,
        pad_gain: [f64; N_EMG_CHANNELS],
        rng: &mut SimRng,
    ) -> ArmbandPlacement {
        let global_gain = lognormal(rng, 0.15);
        let noise_counts = uniform(rng, (1.5, 3.0));
        let sweat = uniform(rng, (0.1, 0.5));
        let motion = uniform(rng, (1.0, 4.0));
        ArmbandPlacement {
            rotation_rad,
            pad_gain,
            global_gain,
            noise_counts,
            sweat_gain_rise: [(); N_EMG_CHANNELS].map(|()| sweat * lognormal(rng, 0.3)),
            sweat_secs: uniform(rng, (300.0, 1200.0)),
            motion_counts_s_per_rad: [(); N_EMG_CHANNELS].map(|()| motion * lognormal(rng, 0.5)),
            spike_rate_per_min: uniform(rng, (0.5, 4.0)),
            lift_off_rate_per_min: uniform(rng, (0.05, 0.5)),
            hum_counts: uniform(rng, (0.0, 3.0)),
        }
    }

    /// The placement after the armband slid a little between two sequences: rotated by a normal
    /// σ 0.04 rad (about 2°), each pad's contact gain times log-normal σ 0.05.
    pub(crate) fn slid(&self, rng: &mut SimRng) -> ArmbandPlacement {
        ArmbandPlacement {
            rotation_rad: self.rotation_rad + 0.04 * normal(rng),
            pad_gain: self.pad_gain.map(|gain| gain * lognormal(rng, 0.05)),
            ..self.clone()
        }
    }

    /// The placement when the armband is put on again after `self`.
    pub(crate) fn draw_later(&self, rng: &mut SimRng) -> ArmbandPlacement {
        let sign = if chance(rng, 0.5) { 1.0 } else { -1.0 };
        let rotation_rad = self.rotation_rad + sign * uniform(rng, (0.12, 0.40));
        let pad_gain = self.pad_gain.map(|gain| gain * lognormal(rng, 0.15));
        ArmbandPlacement::with_contact(rotation_rad, pad_gain, rng)
    }
}

/// Each pad's raw amplitude per unit activation of each source, counts.
pub(crate) fn mixing(
    anatomy: &EmgAnatomy,
    placement: &ArmbandPlacement,
) -> [[f64; N_SOURCES]; N_EMG_CHANNELS] {
    let mut matrix = [[0.0; N_SOURCES]; N_EMG_CHANNELS];
    for (pad_idx, row) in matrix.iter_mut().enumerate() {
        let pad_angle = pad_idx as f64 * TAU / N_EMG_CHANNELS as f64 + placement.rotation_rad;
        let gain = placement.pad_gain[pad_idx] * placement.global_gain;
        for (source_idx, weight) in row.iter_mut().enumerate() {
            let offset =
                (pad_angle - anatomy.source_angle_rad[source_idx] + PI).rem_euclid(TAU) - PI;
            let width = anatomy.source_width_rad[source_idx];
            let field = (-offset * offset / (2.0 * width * width)).exp() + anatomy.crosstalk;
            *weight = gain * anatomy.source_amplitude_counts[source_idx] * field;
        }
    }
    matrix
}

/// What a pad sees at a sample besides the muscles' activation.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Surroundings {
    /// Seconds since the armband was put on (sweat builds up).
    pub(crate) worn_secs: f64,
    /// Mean flexion speed of the fingers, rad/s (motion artefacts).
    pub(crate) finger_speed_rad_s: f64,
    /// How much fatigue has compressed the EMG's spectrum, 0 fresh (see `fatigue`).
    pub(crate) spectral_compression: f64,
}

/// Noise of a pad that has lost skin contact (a floating input), raw counts (standard deviation).
const LIFTED_NOISE_COUNTS: f64 = 40.0;
/// Share of the muscles' signal a lifted pad still sees.
const LIFTED_GAIN: f64 = 0.05;
/// Mains frequency, Hz (Europe, where the paper's device comes from).
const MAINS_HZ: f64 = 50.0;

/// A pad that is, for a while, saturated by a spike or off the skin.
#[derive(Clone, Copy, Debug)]
struct Episode {
    pad_idx: usize,
    until_secs: f64,
    sign: f64,
}

/// A running armband.
#[derive(Clone, Debug)]
pub(crate) struct Armband {
    mixing: [[f64; N_SOURCES]; N_EMG_CHANNELS],
    placement: ArmbandPlacement,
    effects: Effects,
    noise_variance: f64,
    smoothing: f64,
    raw: [f64; N_EMG_CHANNELS],
    envelope: [f64; N_EMG_CHANNELS],
    samples_in_packet: u32,
    burst_left: u32,
    hum_phase_rad: f64,
    hum_counts: [f64; N_EMG_CHANNELS],
    spike: Option<Episode>,
    lift_off: Option<Episode>,
    clock: Clock,
    rng: SimRng,
    spike_rng: SimRng,
    lift_off_rng: SimRng,
}

impl Armband {
    /// An armband on `anatomy` placed as `placement`, drawing its noise from `rng`; `effects`
    /// says which of sweat, motion artefacts, spikes, lift-off, mains hum and fatigue's slower
    /// EMG it shows (the fat layer is in `anatomy` already).
    pub(crate) fn new(
        params: &ArmbandParams,
        anatomy: &EmgAnatomy,
        placement: &ArmbandPlacement,
        effects: Effects,
        mut rng: SimRng,
    ) -> Armband {
        let dt = 1.0 / params.adc_rate_hz;
        // Each effect draws from a stream of its own, so switching one off leaves the others'.
        let mut effect_rng = |part| SimRng::seed_from_u64(derive_seed(rng.next_u64(), &[part]));
        let spike_rng = effect_rng(1);
        let lift_off_rng = effect_rng(2);
        let hum_phase_rad = uniform(&mut effect_rng(3), (0.0, TAU));
        Armband {
            mixing: mixing(anatomy, placement),
            placement: placement.clone(),
            effects,
            noise_variance: placement.noise_counts * placement.noise_counts,
            smoothing: dt / (params.envelope_secs + dt),
            raw: [0.0; N_EMG_CHANNELS],
            envelope: [0.8 * placement.noise_counts; N_EMG_CHANNELS],
            samples_in_packet: 0,
            burst_left: 0,
            hum_phase_rad,
            // Poor contact picks up more: the hum's amplitude over each pad's contact gain.
            hum_counts: placement
                .pad_gain
                .map(|gain| placement.hum_counts / (gain * placement.global_gain).max(0.2)),
            spike: None,
            lift_off: None,
            clock: Clock::new(&params.clock, params.adc_rate_hz, &mut rng),
            rng,
            spike_rng,
            lift_off_rng,
        }
    }

    /// When the ADC takes its next sample, s.
    pub(crate) fn next_instant(&self) -> f64 {
        self.clock.next_instant()
    }

    /// Takes the ADC sample that is due with the sources at `activation`; returns the packet's
    /// timestamp and envelope when this sample completes a packet that reaches the host.
    pub(crate) fn sample(
        &mut self,
        params: &ArmbandParams,
        activation: &[f64; N_SOURCES],
        around: Surroundings,
    ) -> Option<(f64, [f32; N_EMG_CHANNELS])> {
        let instant = self.clock.next_instant();
        self.clock.advance();
        let limit = params.adc_limit_counts;
        let sample_secs = 1.0 / params.adc_rate_hz;
        self.update_episodes(instant, sample_secs);
        let effects = self.effects;
        let placement = &self.placement;
        let correlation = if effects.fatigue {
            around.spectral_compression
        } else {
            0.0
        };
        let innovation = (1.0 - correlation * correlation).sqrt();
        self.hum_phase_rad = (self.hum_phase_rad + TAU * MAINS_HZ * sample_secs) % TAU;
        // How far sweat has built up, the same for every pad.
        let soaked = 1.0 - (-around.worn_secs / placement.sweat_secs.max(1.0)).exp();
        for pad_idx in 0..N_EMG_CHANNELS {
            let row = &self.mixing[pad_idx];
            let lifted = self.lift_off.is_some_and(|lift| lift.pad_idx == pad_idx);
            let mut gain = if lifted { LIFTED_GAIN } else { 1.0 };
            if effects.sweat {
                gain *= 1.0 + placement.sweat_gain_rise[pad_idx] * soaked;
            }
            let mut variance = self.noise_variance;
            if lifted {
                variance += LIFTED_NOISE_COUNTS * LIFTED_NOISE_COUNTS;
            }
            for source_idx in 0..N_SOURCES {
                let amplitude = gain * row[source_idx] * activation[source_idx];
                variance += amplitude * amplitude;
            }
            if effects.motion_artefacts {
                let artefact =
                    placement.motion_counts_s_per_rad[pad_idx] * around.finger_speed_rad_s;
                variance += artefact * artefact;
            }
            // Fatigue slows the signal: a first-order autoregression keeps its variance and moves
            // its spectrum towards low frequencies.
            self.raw[pad_idx] = correlation * self.raw[pad_idx]
                + innovation * variance.sqrt() * normal(&mut self.rng);
            let mut value = self.raw[pad_idx];
            if effects.mains_hum {
                let phase = self.hum_phase_rad + pad_idx as f64 * 0.3;
                value += self.hum_counts[pad_idx] * phase.sin();
            }
            if let Some(spike) = self.spike.filter(|spike| spike.pad_idx == pad_idx) {
                value = spike.sign * limit;
            }
            let raw = value.round().clamp(-limit, limit);
            self.envelope[pad_idx] += (raw.abs() - self.envelope[pad_idx]) * self.smoothing;
        }
        self.samples_in_packet += 1;
        if self.samples_in_packet < params.samples_per_packet.max(1) {
            return None;
        }
        self.samples_in_packet = 0;
        if self.packet_lost(params) {
            return None;
        }
        let values = self.envelope.map(|envelope| {
            (envelope * params.envelope_scale)
                .round()
                .clamp(0.0, f64::from(u16::MAX)) as f32
        });
        Some((self.clock.stamp(instant, &mut self.rng), values))
    }

    /// Ends the spike and the lift-off that are over at `now` and starts new ones, each a
    /// Poisson process at its rate, for the effects that are on (each has its own random stream).
    fn update_episodes(&mut self, now: f64, sample_secs: f64) {
        let placement = &self.placement;
        let ongoing = |episode: Option<Episode>| episode.filter(|e| now < e.until_secs);
        if self.effects.contact_spikes {
            let rate = placement.spike_rate_per_min;
            let started = start_episode(&mut self.spike_rng, rate, (0.01, 0.06), now, sample_secs);
            self.spike = ongoing(self.spike).or(started);
        }
        if self.effects.lift_off {
            let rate = placement.lift_off_rate_per_min;
            let started = start_episode(&mut self.lift_off_rng, rate, (0.5, 3.0), now, sample_secs);
            self.lift_off = ongoing(self.lift_off).or(started);
        }
    }

    /// Whether the packet just completed is lost.
    fn packet_lost(&mut self, params: &ArmbandParams) -> bool {
        if self.burst_left > 0 {
            self.burst_left -= 1;
            return true;
        }
        if chance(&mut self.rng, params.burst_probability) {
            let longest = params.burst_packets_max.max(2);
            self.burst_left =
                (uniform(&mut self.rng, (2.0, f64::from(longest) + 1.0)) as u32).min(longest) - 1;
            return true;
        }
        chance(&mut self.rng, params.drop_probability)
    }
}

/// An episode that starts at `now` with probability `rate_per_min` per minute over one sample,
/// on a random pad, lasting a uniform time within `secs`, with a random sign.
fn start_episode(
    rng: &mut SimRng,
    rate_per_min: f64,
    secs: (f64, f64),
    now: f64,
    sample_secs: f64,
) -> Option<Episode> {
    if !chance(rng, rate_per_min / 60.0 * sample_secs) {
        return None;
    }
    let pad_idx = (uniform(rng, (0.0, N_EMG_CHANNELS as f64)) as usize).min(N_EMG_CHANNELS - 1);
    Some(Episode {
        pad_idx,
        until_secs: now + uniform(rng, secs),
        sign: if chance(rng, 0.5) { 1.0 } else { -1.0 },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::random::rng;

    fn placement(rotation_rad: f64) -> ArmbandPlacement {
        ArmbandPlacement {
            rotation_rad,
            pad_gain: [1.0; N_EMG_CHANNELS],
            global_gain: 1.0,
            noise_counts: 2.0,
            sweat_gain_rise: [0.3; N_EMG_CHANNELS],
            sweat_secs: 600.0,
            motion_counts_s_per_rad: [2.0; N_EMG_CHANNELS],
            spike_rate_per_min: 2.0,
            lift_off_rate_per_min: 0.2,
            hum_counts: 1.0,
        }
    }

    fn anatomy() -> EmgAnatomy {
        EmgAnatomy {
            source_angle_rad: [0.0, -0.8, PI, PI - 0.6],
            source_width_rad: [0.6; N_SOURCES],
            source_amplitude_counts: [60.0; N_SOURCES],
            crosstalk: 0.1,
            fat_mm: 4.0,
        }
    }

    /// Mean envelope per pad and the fraction of packets received over `n_samples` ADC samples.
    fn run(activation: [f64; N_SOURCES], n_samples: usize) -> ([f64; N_EMG_CHANNELS], f64) {
        let params = ArmbandParams::default();
        let mut armband = Armband::new(
            &params,
            &anatomy(),
            &placement(0.0),
            Effects::none(),
            rng(11),
        );
        let still = Surroundings {
            worn_secs: 0.0,
            finger_speed_rad_s: 0.0,
            spectral_compression: 0.0,
        };
        let mut sums = [0.0; N_EMG_CHANNELS];
        let mut packets = 0;
        for _ in 0..n_samples {
            if let Some((_, values)) = armband.sample(&params, &activation, still) {
                packets += 1;
                for (sum, value) in sums.iter_mut().zip(values) {
                    *sum += f64::from(value);
                }
            }
        }
        (
            sums.map(|sum| sum / f64::from(packets)),
            f64::from(packets) / (n_samples / 4) as f64,
        )
    }

    #[test]
    fn the_envelope_is_the_scaled_mean_rectified_signal() {
        // At rest only the electrode noise: E|x| = σ·√(2/π).
        let (rest, received) = run([0.0; N_SOURCES], 40_000);
        let expected = 20.0 * 2.0 * (2.0 / PI).sqrt();
        for value in rest {
            assert!(
                (value - expected).abs() < 0.1 * expected,
                "rest {value}, expected {expected}"
            );
        }
        // About 1 % lost alone and 0.2 % × 7 packets in bursts.
        assert!(received > 0.96 && received < 0.99, "received {received}");
        // The finger extensor at 30 %: its pad sees 0.3 · 60 · 1.1 counts.
        let (active, _) = run([0.3, 0.0, 0.0, 0.0], 40_000);
        let sigma = (19.8f64.powi(2) + 4.0).sqrt();
        let expected = 20.0 * sigma * (2.0 / PI).sqrt();
        assert!(
            (active[0] - expected).abs() < 0.05 * expected,
            "{} vs {expected}",
            active[0]
        );
        assert!(active[4] < 0.3 * active[0], "{active:?}");
    }

    #[test]
    fn rotating_the_armband_moves_the_sources_between_pads() {
        let at_reference = mixing(&anatomy(), &placement(0.0));
        let rotated = mixing(&anatomy(), &placement(TAU / 8.0));
        // The finger extensor lies under pad 1; a rotation by one pad brings pad 8 over it.
        assert!((at_reference[0][0] - rotated[7][0]).abs() < 1e-9);
        assert!(rotated[0][0] < 0.5 * at_reference[0][0]);
        let mut rng = rng(4);
        let first = ArmbandPlacement::draw_first(&mut rng);
        let later = first.draw_later(&mut rng);
        let turn = (later.rotation_rad - first.rotation_rad).abs();
        assert!((0.12..0.40).contains(&turn), "turn {turn}");
    }
}
