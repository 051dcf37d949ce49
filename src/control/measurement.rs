//! The measurement stage: what a real vehicle's sensors give (a quaternion, body rates,
//! velocity in body axes) turned into eq. 6's state `[phi, dphi, theta, dtheta, psi, dpsi,
//! z, dz]`, in the axes of the measurement (the FMU flips NED/FRD to z up afterwards).
//!
//! ZYX Euler angles (nalgebra's) and the exact kinematics
//! ([`euler_rates_from_body_rates`], the plant's), valid in both frame conventions (each is
//! right-handed with the same axis order):
//!
//! ```text
//! dphi   = p + (q sin(phi) + r cos(phi)) tan(theta)
//! dtheta = q cos(phi) - r sin(phi)
//! dpsi   = (q sin(phi) + r cos(phi)) / cos(theta)
//! dz     = -sin(theta) u + sin(phi) cos(theta) v + cos(phi) cos(theta) w   (R's third row)
//! ```

use nalgebra::{Quaternion, Rotation3, UnitQuaternion, Vector3};

use super::modes::{AttitudeInput, RateInput, VelocityInput};
use crate::physics::rigid_body::euler_rates_from_body_rates;

/// The raw sensor inputs besides eq. 6's own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorInputs {
    /// Attitude quaternion `(w, x, y, z)`.
    pub quaternion: [f64; 4],
    /// Body rates `(p, q, r)` (rad/s).
    pub body_rate: [f64; 3],
    /// Velocity in body axes `(u, v, w)` (m/s).
    pub body_velocity: [f64; 3],
}

impl Default for SensorInputs {
    fn default() -> Self {
        Self {
            quaternion: [1.0, 0.0, 0.0, 0.0],
            body_rate: [0.0; 3],
            body_velocity: [0.0; 3],
        }
    }
}

/// Which inputs the measurement stage reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeasurementKinds {
    /// Attitude inputs.
    pub attitude: AttitudeInput,
    /// Angular-velocity inputs.
    pub rate: RateInput,
    /// Vertical-velocity inputs.
    pub velocity: VelocityInput,
}

impl Default for MeasurementKinds {
    fn default() -> Self {
        Self {
            attitude: AttitudeInput::Euler,
            rate: RateInput::EulerRates,
            velocity: VelocityInput::Vertical,
        }
    }
}

/// A quaternion's norm farther than this from 1 is not a sensor's attitude.
pub const QUATERNION_NORM_TOLERANCE: f64 = 0.05;

/// Below this `|cos(theta)|` body rates do not determine the Euler-angle rates (gimbal
/// lock at 90 degrees pitch).
pub const MIN_COS_PITCH: f64 = 1e-3;

/// Eq. 6's state from the inputs that `kinds` names: `euler_state` holds the Euler-angle
/// inputs (`phi .. dz` as set), `sensors` the others. An error says why the inputs are not
/// a plausible measurement.
pub fn eq6_state(
    kinds: &MeasurementKinds,
    euler_state: &[f64; 8],
    sensors: &SensorInputs,
) -> Result<[f64; 8], String> {
    let mut x = *euler_state;
    if kinds.attitude == AttitudeInput::Quaternion {
        let [w, qx, qy, qz] = sensors.quaternion;
        let q = Quaternion::new(w, qx, qy, qz);
        let norm = q.norm();
        if !(norm.is_finite() && (norm - 1.0).abs() <= QUATERNION_NORM_TOLERANCE) {
            return Err(format!(
                "the attitude quaternion has norm {norm}, not 1 (within {QUATERNION_NORM_TOLERANCE})"
            ));
        }
        (x[0], x[2], x[4]) = UnitQuaternion::from_quaternion(q).euler_angles();
    }
    if kinds.rate == RateInput::BodyRates {
        if x[2].cos().abs() < MIN_COS_PITCH {
            return Err(format!(
                "pitch {} rad is too close to 90 degrees for Euler-angle rates from body rates",
                x[2]
            ));
        }
        let rates = euler_rates_from_body_rates(x[0], x[2], &Vector3::from(sensors.body_rate));
        (x[1], x[3], x[5]) = (rates[0], rates[1], rates[2]);
    }
    if kinds.velocity == VelocityInput::Body {
        let attitude = Rotation3::from_euler_angles(x[0], x[2], x[4]);
        x[7] = (attitude * Vector3::from(sensors.body_velocity)).z;
    }
    if x.iter().all(|v| v.is_finite()) {
        Ok(x)
    } else {
        Err("the measurement is not finite".to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: MeasurementKinds = MeasurementKinds {
        attitude: AttitudeInput::Quaternion,
        rate: RateInput::BodyRates,
        velocity: VelocityInput::Body,
    };

    fn sensors_of(
        phi: f64,
        theta: f64,
        psi: f64,
        omega: Vector3<f64>,
        v_body: Vector3<f64>,
    ) -> SensorInputs {
        let q = UnitQuaternion::from_euler_angles(phi, theta, psi);
        SensorInputs {
            quaternion: [q.w, q.i, q.j, q.k],
            body_rate: [omega.x, omega.y, omega.z],
            body_velocity: [v_body.x, v_body.y, v_body.z],
        }
    }

    #[test]
    fn the_quaternion_gives_nalgebras_euler_angles() {
        for &(phi, theta, psi) in &[(0.1, -0.4, 2.9), (-1.2, 1.1, -3.0), (0.0, 0.0, 0.0)] {
            let s = sensors_of(phi, theta, psi, Vector3::zeros(), Vector3::zeros());
            let x = eq6_state(&ALL, &[0.0; 8], &s).unwrap();
            assert!((x[0] - phi).abs() < 1e-12 && (x[2] - theta).abs() < 1e-12);
            assert!((x[4] - psi).abs() < 1e-12);
        }
    }

    #[test]
    fn body_rates_give_the_euler_angle_derivatives_of_the_rotation() {
        // Finite differences of the Euler angles of R(t) = R0 * exp(t [omega]x) (body
        // rates are in the body frame) against the kinematics.
        let (phi, theta, psi) = (0.3, -0.5, 1.0);
        let omega = Vector3::new(0.7, -0.2, 0.4);
        let r0 = UnitQuaternion::from_euler_angles(phi, theta, psi);
        let h = 1e-6;
        let angles = |t: f64| (r0 * UnitQuaternion::from_scaled_axis(omega * t)).euler_angles();
        let (a, b) = (angles(-h), angles(h));
        let numeric = [
            (b.0 - a.0) / (2.0 * h),
            (b.1 - a.1) / (2.0 * h),
            (b.2 - a.2) / (2.0 * h),
        ];
        let x = eq6_state(
            &ALL,
            &[0.0; 8],
            &sensors_of(phi, theta, psi, omega, Vector3::zeros()),
        )
        .unwrap();
        for (k, n) in [(1, numeric[0]), (3, numeric[1]), (5, numeric[2])] {
            assert!((x[k] - n).abs() < 1e-7, "{k}: {} vs {n}", x[k]);
        }
    }

    #[test]
    fn body_velocity_gives_the_world_vertical_velocity() {
        let (phi, theta, psi) = (0.2, 0.6, -2.0);
        let v_body = Vector3::new(1.0, -2.0, 0.5);
        let world = UnitQuaternion::from_euler_angles(phi, theta, psi) * v_body;
        let x = eq6_state(
            &ALL,
            &[0.0; 8],
            &sensors_of(phi, theta, psi, Vector3::zeros(), v_body),
        )
        .unwrap();
        assert!((x[7] - world.z).abs() < 1e-12);
    }

    #[test]
    fn implausible_inputs_are_refused_with_a_reason() {
        let s = SensorInputs {
            quaternion: [2.0, 0.0, 0.0, 0.0],
            ..SensorInputs::default()
        };
        assert!(eq6_state(&ALL, &[0.0; 8], &s).unwrap_err().contains("norm"));
        let s = sensors_of(
            0.0,
            std::f64::consts::FRAC_PI_2,
            0.0,
            Vector3::zeros(),
            Vector3::zeros(),
        );
        assert!(
            eq6_state(&ALL, &[0.0; 8], &s)
                .unwrap_err()
                .contains("90 degrees")
        );
        // The default kinds pass the Euler inputs through.
        let x = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8];
        assert_eq!(
            eq6_state(&MeasurementKinds::default(), &x, &SensorInputs::default()).unwrap(),
            x
        );
    }
}
