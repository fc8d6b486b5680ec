//! The exoskeleton's motor: a geared DC motor under a position controller, with torque and speed
//! limits, an encoder that quantises its angle, and a current sensor that sees the load.
//!
//! Every quantity is at the output shaft, after the gearbox, where the tendon spool sits. The
//! firmware's controller runs at the physics rate on the quantised encoder angle: a PID on the
//! position error with velocity feed-forward, its integral frozen while the torque saturates. The
//! available torque falls linearly with speed (a DC motor's torque–speed line), which makes the
//! no-load speed the motor's speed limit. The current is the electromagnetic torque over the torque
//! constant, so it follows the load; the sensor reads its magnitude (a low-side shunt on an
//! H-bridge does not see the direction), low-pass filtered, noisy and quantised.

use std::f64::consts::TAU;

/// The motor, its controller and its sensors.
#[derive(Clone, Debug, PartialEq)]
pub struct MotorParams {
    /// Inertia of rotor, gearbox and spool at the output shaft, kg·m². Range 1e-3–5e-3.
    pub inertia_kg_m2: f64,
    /// Stall torque at the output shaft, N·m: the most the motor gives at zero speed.
    /// Range 0.5–1.5.
    pub stall_torque_nm: f64,
    /// No-load speed at the output shaft, rad/s: the available torque reaches zero at this speed.
    /// Range 3–8.
    pub no_load_speed_rad_s: f64,
    /// Output torque per ampere (torque constant × gear ratio × gearbox efficiency), N·m/A.
    /// Range 0.5–1.5.
    pub torque_constant_nm_per_a: f64,
    /// Coulomb friction of the gearbox, N·m. Range 0.02–0.08.
    pub coulomb_friction_nm: f64,
    /// Viscous friction of the gearbox, N·m·s/rad. Range 0.005–0.02.
    pub viscous_friction_nm_s_per_rad: f64,
    /// Proportional gain of the position controller, N·m/rad. Range 4–20.
    pub kp_nm_per_rad: f64,
    /// Integral gain of the position controller, N·m/(rad·s). Range 0–50.
    pub ki_nm_per_rad_s: f64,
    /// Gain on the velocity error (target speed minus estimated speed), N·m·s/rad. Range 0.1–0.4.
    pub kd_nm_s_per_rad: f64,
    /// Time constant of the controller's speed estimate (the filtered difference of encoder
    /// readings), s. Range 0.002–0.02.
    pub speed_filter_secs: f64,
    /// Encoder counts per output revolution. Default 4096 (a 12-bit magnetic encoder, 1.5 mrad a
    /// count). Range 1024–16384.
    pub encoder_counts_per_rev: u32,
    /// Time constant of the current sensor's low-pass filter, s. Range 0.001–0.02.
    pub current_filter_secs: f64,
    /// Standard deviation of the current reading's noise, A. Range 0–0.03.
    pub current_noise_a: f64,
    /// Resolution of the current reading, A. Range 0.001–0.01.
    pub current_lsb_a: f64,
    /// Play of the gearbox between the encoder (on the motor) and the tendon spool, at the output,
    /// rad. Default 0.05 (about 3°, usual for a small spur or planetary gearbox). Range 0.02–0.10.
    pub backlash_rad: f64,
}

impl Default for MotorParams {
    fn default() -> MotorParams {
        MotorParams {
            inertia_kg_m2: 2e-3,
            stall_torque_nm: 0.8,
            no_load_speed_rad_s: 4.0,
            torque_constant_nm_per_a: 0.9,
            coulomb_friction_nm: 0.04,
            viscous_friction_nm_s_per_rad: 0.01,
            kp_nm_per_rad: 8.0,
            ki_nm_per_rad_s: 20.0,
            kd_nm_s_per_rad: 0.2,
            speed_filter_secs: 0.01,
            encoder_counts_per_rev: 4096,
            current_filter_secs: 0.005,
            current_noise_a: 0.012,
            current_lsb_a: 0.005,
            backlash_rad: 0.05,
        }
    }
}

/// Speed below which Coulomb friction fades smoothly to zero, rad/s (keeps the integration stable).
const FRICTION_SMOOTHING_RAD_S: f64 = 0.05;

/// The motor's state.
#[derive(Clone, Debug)]
pub(crate) struct Motor {
    angle_rad: f64,
    speed_rad_s: f64,
    integral_nm: f64,
    speed_estimate_rad_s: f64,
    last_encoder_rad: f64,
    torque_nm: f64,
    current_filtered_a: f64,
}

impl Motor {
    /// A motor at rest at `angle_rad`.
    pub(crate) fn new(params: &MotorParams, angle_rad: f64) -> Motor {
        let mut motor = Motor {
            angle_rad,
            speed_rad_s: 0.0,
            integral_nm: 0.0,
            speed_estimate_rad_s: 0.0,
            last_encoder_rad: 0.0,
            torque_nm: 0.0,
            current_filtered_a: 0.0,
        };
        motor.last_encoder_rad = motor.encoder_rad(params);
        motor
    }

    /// The true output angle, rad.
    pub(crate) fn angle_rad(&self) -> f64 {
        self.angle_rad
    }

    /// The true output speed, rad/s.
    pub(crate) fn speed_rad_s(&self) -> f64 {
        self.speed_rad_s
    }

    /// The encoder's reading: the angle quantised to whole counts, rad.
    pub(crate) fn encoder_rad(&self, params: &MotorParams) -> f64 {
        let lsb = TAU / f64::from(params.encoder_counts_per_rev.max(1));
        (self.angle_rad / lsb).floor() * lsb
    }

    /// The filtered magnitude of the motor current, A, before the sensor's noise and quantisation.
    pub(crate) fn current_a(&self) -> f64 {
        self.current_filtered_a
    }

    /// One control and physics step of `dt_secs` towards `target` (angle rad, speed rad/s) against
    /// `load_nm`, the tendons' torque on the spool (positive resists closing).
    pub(crate) fn step(
        &mut self,
        params: &MotorParams,
        target: (f64, f64),
        load_nm: f64,
        dt_secs: f64,
    ) {
        let measured = self.encoder_rad(params);
        let raw_speed = (measured - self.last_encoder_rad) / dt_secs;
        self.last_encoder_rad = measured;
        self.speed_estimate_rad_s += (raw_speed - self.speed_estimate_rad_s) * dt_secs
            / (params.speed_filter_secs + dt_secs);
        let error = target.0 - measured;
        let wanted = params.kp_nm_per_rad * error
            + self.integral_nm
            + params.kd_nm_s_per_rad * (target.1 - self.speed_estimate_rad_s);
        let torque = limit_torque(params, wanted, self.speed_rad_s);
        if torque == wanted {
            let bound = params.stall_torque_nm;
            self.integral_nm =
                (self.integral_nm + params.ki_nm_per_rad_s * error * dt_secs).clamp(-bound, bound);
        }
        self.torque_nm = torque;
        let coulomb =
            params.coulomb_friction_nm * (self.speed_rad_s / FRICTION_SMOOTHING_RAD_S).tanh();
        // Viscous friction is integrated implicitly; the rest explicitly (semi-implicit Euler).
        let inertia = params.inertia_kg_m2;
        self.speed_rad_s = (inertia * self.speed_rad_s + (torque - coulomb - load_nm) * dt_secs)
            / (inertia + params.viscous_friction_nm_s_per_rad * dt_secs);
        self.angle_rad += self.speed_rad_s * dt_secs;
        let current = (torque / params.torque_constant_nm_per_a).abs();
        self.current_filtered_a +=
            (current - self.current_filtered_a) * dt_secs / (params.current_filter_secs + dt_secs);
    }
}

/// The current reading for a filtered current, an offset and a standard normal draw, A.
pub(crate) fn read_current(params: &MotorParams, current_a: f64, offset_a: f64, noise: f64) -> f64 {
    let value = (current_a + offset_a + params.current_noise_a * noise).max(0.0);
    let lsb = params.current_lsb_a.max(f64::MIN_POSITIVE);
    (value / lsb).round() * lsb
}

/// The torque the motor can give towards `wanted` at `speed_rad_s`: the stall torque at rest,
/// falling to zero at the no-load speed when driving; the full stall torque when braking.
fn limit_torque(params: &MotorParams, wanted: f64, speed_rad_s: f64) -> f64 {
    let available = if wanted * speed_rad_s > 0.0 {
        params.stall_torque_nm * (1.0 - speed_rad_s.abs() / params.no_load_speed_rad_s).max(0.0)
    } else {
        params.stall_torque_nm
    };
    wanted.clamp(-available, available)
}

/// The spool behind the gearbox's play: it stays put inside the play and is dragged along at its
/// edges; the tendons' load holds it against the edge it pulls towards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Spool {
    angle_rad: f64,
}

impl Spool {
    /// A spool at `angle_rad`, in the middle of the play.
    pub(crate) fn new(angle_rad: f64) -> Spool {
        Spool { angle_rad }
    }

    /// The spool's angle, rad.
    pub(crate) fn angle_rad(self) -> f64 {
        self.angle_rad
    }

    /// Moves the spool for the motor at `motor_rad`, with `play_rad` of backlash and the tendons
    /// pulling with `load_nm` (positive pulls towards opening, i.e. a lower angle).
    pub(crate) fn follow(&mut self, motor_rad: f64, play_rad: f64, load_nm: f64) {
        let half = play_rad / 2.0;
        if load_nm > 0.0 {
            self.angle_rad = motor_rad - half;
        } else if load_nm < 0.0 {
            self.angle_rad = motor_rad + half;
        } else {
            self.angle_rad = self.angle_rad.clamp(motor_rad - half, motor_rad + half);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(motor: &mut Motor, params: &MotorParams, target: f64, load: f64, secs: f64) -> f64 {
        let dt = 1e-3;
        let mut peak_speed: f64 = 0.0;
        for _ in 0..(secs / dt) as usize {
            motor.step(params, (target, 0.0), load, dt);
            peak_speed = peak_speed.max(motor.speed_rad_s().abs());
        }
        peak_speed
    }

    #[test]
    fn reaches_its_target_under_load_and_the_current_follows_the_load() {
        let params = MotorParams::default();
        let lsb = TAU / 4096.0;
        for load in [0.0, 0.1, 0.3] {
            let mut motor = Motor::new(&params, 0.3);
            run(&mut motor, &params, 0.31, load, 0.5);
            run(&mut motor, &params, 2.0, load, 3.0);
            assert!(
                (motor.angle_rad() - 2.0).abs() < 2.0 * lsb,
                "load {load}: {}",
                motor.angle_rad()
            );
            // At rest the motor holds the load: current = load / torque constant.
            let expected = load / params.torque_constant_nm_per_a;
            assert!(
                (motor.current_a() - expected).abs() < 0.02,
                "load {load}: {} A",
                motor.current_a()
            );
        }
    }

    #[test]
    fn speed_is_limited_by_the_torque_speed_line() {
        let params = MotorParams::default();
        let mut motor = Motor::new(&params, 0.0);
        let peak = run(&mut motor, &params, 20.0, 0.0, 3.0);
        assert!(
            peak < params.no_load_speed_rad_s && peak > 0.9 * params.no_load_speed_rad_s,
            "peak {peak}"
        );
    }

    #[test]
    fn the_spool_lags_the_motor_by_half_the_play_against_the_load() {
        let mut spool = Spool::new(1.0);
        spool.follow(1.02, 0.05, 0.0);
        assert_eq!(spool.angle_rad(), 1.0, "inside the play the spool stays");
        spool.follow(1.1, 0.05, 0.0);
        assert!(
            (spool.angle_rad() - 1.075).abs() < 1e-12,
            "dragged at the edge"
        );
        spool.follow(1.1, 0.05, 0.3);
        assert!(
            (spool.angle_rad() - 1.075).abs() < 1e-12,
            "a closing tendon pulls it back"
        );
        spool.follow(1.1, 0.05, -0.3);
        assert!(
            (spool.angle_rad() - 1.125).abs() < 1e-12,
            "an opening one pushes it ahead"
        );
    }

    #[test]
    fn the_encoder_and_the_current_reading_quantise() {
        let params = MotorParams::default();
        let motor = Motor::new(&params, 1.0);
        let counts = motor.encoder_rad(&params) / (TAU / 4096.0);
        assert!(
            (counts - counts.round()).abs() < 1e-9 && (counts - 651.0).abs() < 0.5,
            "{counts}"
        );
        assert_eq!(read_current(&params, 0.1234, 0.0, 0.0), 0.125);
        assert_eq!(read_current(&params, 0.0, -0.01, 0.0), 0.0);
    }
}
