//! The hand: two finger pairs (index–middle and ring–little, as the exoskeleton's tendons couple
//! them), each a single degree of freedom, the mean flexion of its fingers' joints.
//!
//! A pair has inertia, tissue damping, a passive stiffness about the relaxed posture and soft end
//! stops that grow exponentially beyond the user's active range (the usual double-exponential form
//! of passive joint moments). The tendon's torque and the user's muscles act on it. The hand
//! tracker sees the individual joints: each finger's mean flexion is its pair's, scaled per finger,
//! and is split over MCP, PIP and DIP in proportion to the joints' ranges.

use std::f64::consts::FRAC_PI_2;

use super::random::{SimRng, uniform};

/// A user's hand: mechanics and range of motion.
#[derive(Clone, Debug, PartialEq)]
pub struct HandParams {
    /// Tendon travel per radian of mean finger flexion, m: how far the exoskeleton's tendon moves
    /// when the fingers flex by one radian; grows with hand size. Range 0.018–0.026.
    pub moment_arm_m: f64,
    /// Most open mean flexion the user reaches actively, rad. Range 0.0–0.15.
    pub open_limit_rad: f64,
    /// Mean flexion of the user's fist, rad. Range 0.85–0.97 of the mean of the joint ranges.
    pub closed_limit_rad: f64,
    /// Mean flexion of the relaxed hand, rad. Range 0.35–0.60.
    pub rest_posture_rad: f64,
    /// Passive stiffness of a relaxed finger pair about its rest posture, N·m/rad.
    /// Range 0.010–0.025.
    pub passive_stiffness_nm_per_rad: f64,
    /// Passive torque of the tissue at either active limit, N·m; it grows e-fold every
    /// `end_range_width_rad` beyond. Range 0.02–0.04.
    pub end_range_torque_nm: f64,
    /// Angle over which the end-range torque grows e-fold, rad. Range 0.06–0.10.
    pub end_range_width_rad: f64,
    /// Inertia of a finger pair with the exoskeleton's finger parts, kg·m². Range 1e-4–2e-4.
    pub inertia_kg_m2: f64,
    /// Viscous damping of a finger pair's tissue, N·m·s/rad. Range 0.005–0.015.
    pub damping_nm_s_per_rad: f64,
    /// Share of the muscles' torque that acts on the index–middle pair; the ring–little pair gets
    /// the rest. Range 0.50–0.60.
    pub index_middle_share: f64,
    /// Active flexion range of the MCP, PIP and DIP joints, rad. Ranges 80–95°, 95–110°, 70–90°
    /// (clinical norms: MCP 90°, PIP 100°, DIP 90°).
    pub joint_range_rad: [f64; 3],
    /// Each finger's flexion relative to its pair's (index, middle, ring, little). Range 0.92–1.08.
    pub finger_scale: [f64; 4],
    /// Flexion the fingers cannot open beyond, added to the open limit (a flexion contracture),
    /// rad. Range 0.0–0.30.
    pub contracture_rad: f64,
    /// How far short of the fist the user closes, rad. Range 0.0–0.35.
    pub fist_deficit_rad: f64,
}

impl HandParams {
    /// A hand drawn from the documented ranges.
    pub(crate) fn draw(rng: &mut SimRng) -> HandParams {
        let joint_range_rad = [
            uniform(rng, (80.0, 95.0)).to_radians(),
            uniform(rng, (95.0, 110.0)).to_radians(),
            uniform(rng, (70.0, 90.0)).to_radians(),
        ];
        let mean_range = joint_range_rad.iter().sum::<f64>() / 3.0;
        HandParams {
            moment_arm_m: uniform(rng, (0.018, 0.026)),
            open_limit_rad: uniform(rng, (0.0, 0.15)),
            closed_limit_rad: mean_range * uniform(rng, (0.85, 0.97)),
            rest_posture_rad: uniform(rng, (0.35, 0.60)),
            passive_stiffness_nm_per_rad: uniform(rng, (0.010, 0.025)),
            end_range_torque_nm: uniform(rng, (0.02, 0.04)),
            end_range_width_rad: uniform(rng, (0.06, 0.10)),
            inertia_kg_m2: uniform(rng, (1e-4, 2e-4)),
            damping_nm_s_per_rad: uniform(rng, (0.005, 0.015)),
            index_middle_share: uniform(rng, (0.50, 0.60)),
            joint_range_rad,
            finger_scale: [(); 4].map(|()| uniform(rng, (0.92, 1.08))),
            contracture_rad: uniform(rng, (0.0, 0.30)),
            fist_deficit_rad: uniform(rng, (0.0, 0.35)),
        }
    }

    /// This hand with its range of motion reduced by the contracture and the fist deficit; the
    /// relaxed posture stays inside the range.
    pub(crate) fn with_reduced_range(&self) -> HandParams {
        let open_limit_rad = self.open_limit_rad + self.contracture_rad;
        let closed_limit_rad = self.closed_limit_rad - self.fist_deficit_rad;
        HandParams {
            open_limit_rad,
            closed_limit_rad,
            rest_posture_rad: self
                .rest_posture_rad
                .clamp(open_limit_rad + 0.1, closed_limit_rad - 0.1),
            ..self.clone()
        }
    }

    /// The share of the muscles' torque on pair `pair_idx` (0 index–middle, 1 ring–little).
    pub(crate) fn share(&self, pair_idx: usize) -> f64 {
        if pair_idx == 0 {
            self.index_middle_share
        } else {
            1.0 - self.index_middle_share
        }
    }
}

/// Exponent beyond which the end-range torque grows linearly rather than exponentially, so a
/// violent push cannot make the integration stiff.
const END_RANGE_MAX_EXPONENT: f64 = 4.0;

/// A finger pair's state: mean flexion (rad) and its rate (rad/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FingerPair {
    pub(crate) flexion_rad: f64,
    pub(crate) speed_rad_s: f64,
}

impl FingerPair {
    /// One semi-implicit Euler step of `dt_secs` under `torque_nm` from tendon and muscles.
    pub(crate) fn step(&mut self, params: &HandParams, torque_nm: f64, dt_secs: f64) {
        let total = torque_nm + passive_torque_nm(params, self.flexion_rad);
        let inertia = params.inertia_kg_m2;
        self.speed_rad_s = (inertia * self.speed_rad_s + total * dt_secs)
            / (inertia + params.damping_nm_s_per_rad * dt_secs);
        self.flexion_rad += self.speed_rad_s * dt_secs;
    }
}

/// The tissue's torque on a pair at `flexion_rad` (positive flexes), N·m.
pub(crate) fn passive_torque_nm(params: &HandParams, flexion_rad: f64) -> f64 {
    let width = params.end_range_width_rad.max(1e-3);
    let towards_flexion = end_range((params.open_limit_rad - flexion_rad) / width);
    let towards_extension = end_range((flexion_rad - params.closed_limit_rad) / width);
    -params.passive_stiffness_nm_per_rad * (flexion_rad - params.rest_posture_rad)
        + params.end_range_torque_nm * (towards_flexion - towards_extension)
}

/// `exp(x)`, continued as its tangent beyond `END_RANGE_MAX_EXPONENT`.
fn end_range(x: f64) -> f64 {
    if x <= END_RANGE_MAX_EXPONENT {
        x.exp()
    } else {
        END_RANGE_MAX_EXPONENT.exp() * (1.0 + x - END_RANGE_MAX_EXPONENT)
    }
}

/// The hand's opening degree y_o as a hand tracker defines it: the mean flexion of the MCP, PIP
/// and DIP joints of index, middle, ring and little finger, within [0, π/2].
pub(crate) fn opening_rad(params: &HandParams, pairs: &[FingerPair; 2]) -> f64 {
    let range_sum: f64 = params.joint_range_rad.iter().sum();
    let mut sum = 0.0;
    for (finger_idx, scale) in params.finger_scale.iter().enumerate() {
        let finger = pairs[finger_idx / 2].flexion_rad * scale;
        for &range in &params.joint_range_rad {
            // A joint flexes in proportion to its range; it can hyperextend a little, never past
            // its range.
            sum += (finger * 3.0 * range / range_sum).clamp(-0.3, range);
        }
    }
    (sum / 12.0).clamp(0.0, FRAC_PI_2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::random::rng;

    #[test]
    fn a_relaxed_pair_settles_at_the_rest_posture_and_stops_at_its_limits() {
        let params = HandParams::draw(&mut rng(1));
        let mut pair = FingerPair {
            flexion_rad: 1.0,
            speed_rad_s: 0.0,
        };
        for _ in 0..20_000 {
            pair.step(&params, 0.0, 1e-3);
        }
        // At rest where the tissue's torques balance: near the rest posture, pushed a little by the
        // end stops.
        assert!(
            passive_torque_nm(&params, pair.flexion_rad).abs() < 1e-5,
            "{pair:?}"
        );
        assert!(
            (pair.flexion_rad - params.rest_posture_rad).abs() < 0.08,
            "{pair:?}"
        );
        // A strong push (0.5 N·m, about a third of a user's flexor strength) ends just past the fist.
        for _ in 0..5_000 {
            pair.step(&params, 0.5, 1e-3);
        }
        let beyond = pair.flexion_rad - params.closed_limit_rad;
        assert!(beyond > 0.0 && beyond < 0.35, "beyond the fist by {beyond}");
    }

    #[test]
    fn the_opening_is_the_mean_joint_flexion() {
        let mut params = HandParams::draw(&mut rng(2));
        params.finger_scale = [1.0; 4];
        let at = |flexion: [f64; 2]| {
            opening_rad(
                &params,
                &flexion.map(|flexion_rad| FingerPair {
                    flexion_rad,
                    speed_rad_s: 0.0,
                }),
            )
        };
        assert!((at([0.8, 0.8]) - 0.8).abs() < 1e-12);
        assert!((at([0.6, 1.0]) - 0.8).abs() < 1e-12);
        assert_eq!(at([-0.2, -0.2]), 0.0);
        let fist = (params.joint_range_rad.iter().sum::<f64>() / 3.0).min(FRAC_PI_2);
        assert!((at([2.5, 2.5]) - fist).abs() < 1e-12);
    }
}
