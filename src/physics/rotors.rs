//! Rotor-level actuation: geometry, mixer and its inverse, command maps, motor lag and the
//! gyroscopic rotor speed.
//!
//! # Conventions
//!
//! - **Body frame FLU**: `x` forward, `y` left, `z` up, matching the paper's z-up world
//!   (eq. 1 puts the thrust along body `+z`). Moments are about these axes: `Mx > 0` rolls
//!   the left side up, `My > 0` pitches the nose *down* (positive `theta`, which tilts the
//!   thrust forward, eq. 1), `Mz > 0` yaws the nose to the left.
//! - **Arms** are numbered 1..4 counterclockwise seen from above, starting at the front for
//!   [`Layout::Plus`] (1 front, 2 left, 3 back, 4 right, arm `k` at azimuth `(k-1)*90°`)
//!   and at the front-left for [`Layout::X`] (1 front-left, 2 back-left, 3 back-right,
//!   4 front-right, arm `k` at azimuth `45° + (k-1)*90°`). Azimuth is measured from body
//!   `+x` towards `+y`; the rotor hub of arm `k` sits at `l*(cos a, sin a, 0)`.
//! - **Rotor order**: rotor `i` (1..4, the index of commands and speeds) sits on arm
//!   `order[i-1]`. The default is the identity. PX4's and ArduPilot's quad X (1 front-right,
//!   2 back-left, 3 front-left, 4 back-right) is `order = [4, 2, 1, 3]`.
//! - **Spin**: [`Spin::Ccw`] (sign `s = +1`) turns counterclockwise seen from above, i.e. its
//!   angular velocity is `+w * z_body`; [`Spin::Cw`] (`s = -1`) the other way. Rotor speeds
//!   `w_i >= 0` are magnitudes (rad/s).
//! - **Thrust and drag** (the paper's Table 1): `f_i = b*w_i^2` along `+z_body`; the air's
//!   drag torque on the rotor opposes its spin, and the motor that balances it pushes the
//!   airframe the other way, so rotor `i` applies the yaw moment `-s_i*d*w_i^2` to the body:
//!   a CCW rotor yaws the body clockwise (`Mz < 0`).
//! - **Gyroscopic speed** `omega_r = sum_i s_i*w_i` (rad/s): the rotors' angular momentum is
//!   `Jr*omega_r*z_body`, which gives the paper's eq. 6 signs (`-a2*dtheta*omega_r` in roll,
//!   `+a4*dphi*omega_r` in pitch; see [`super::rigid_body`]). With the default spins (rotors
//!   1 and 3 CCW, 2 and 4 CW) it is `w1 - w2 + w3 - w4`, the shared MODEL.md formula, and the
//!   yaw moment is `d*(-w1^2 + w2^2 - w3^2 + w4^2)`.

use nalgebra::Matrix4;

/// Where the four arms point: `+` (arms along the body axes) or `X` (arms at 45°).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Layout {
    /// Arms at 45°, 135°, 225°, 315° from body `+x` (front-left, back-left, back-right,
    /// front-right).
    X,
    /// Arms along `+x`, `+y`, `-x`, `-y` (front, left, back, right); Bouabdallah's OS4 and
    /// the paper's default.
    #[default]
    Plus,
}

impl Layout {
    /// Azimuth (rad) of arm `arm` (1..4), measured from body `+x` towards `+y`.
    pub fn arm_azimuth(self, arm: usize) -> f64 {
        let base = match self {
            Layout::Plus => 0.0,
            Layout::X => std::f64::consts::FRAC_PI_4,
        };
        base + (arm as f64 - 1.0) * std::f64::consts::FRAC_PI_2
    }
}

/// The direction a rotor turns, seen from above (from body `+z`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spin {
    /// Counterclockwise seen from above: angular velocity `+w*z_body`, sign `+1`; its drag
    /// yaws the body clockwise (`Mz < 0`).
    Ccw,
    /// Clockwise seen from above: angular velocity `-w*z_body`, sign `-1`; its drag yaws the
    /// body counterclockwise (`Mz > 0`).
    Cw,
}

impl Spin {
    /// The sign `s` of the rotor's angular velocity along body `+z`: `+1` (CCW) or `-1` (CW).
    pub fn sign(self) -> f64 {
        match self {
            Spin::Ccw => 1.0,
            Spin::Cw => -1.0,
        }
    }
}

/// The airframe's rotor geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorGeometry {
    /// `+` or `X`.
    pub layout: Layout,
    /// Distance from the centre of mass to each rotor hub (m); for `X` the hub sits at
    /// `l/sqrt(2)` along both body axes.
    pub arm_length: f64,
    /// `order[i]` is the arm (1..4, see the module docs) rotor `i+1` sits on; a permutation.
    pub order: [usize; 4],
    /// Spin direction of rotor `i+1`.
    pub spin: [Spin; 4],
}

impl Default for RotorGeometry {
    /// `+` layout, Table 1 arm length 0.225 m, rotor `i` on arm `i`, rotors 1 and 3 CCW,
    /// 2 and 4 CW (so `omega_r = w1 - w2 + w3 - w4`).
    fn default() -> Self {
        Self {
            layout: Layout::Plus,
            arm_length: 0.225,
            order: [1, 2, 3, 4],
            spin: [Spin::Ccw, Spin::Cw, Spin::Ccw, Spin::Cw],
        }
    }
}

impl RotorGeometry {
    /// Position of rotor `rotor` (1..4)'s hub in the body frame FLU, `(x, y)` (m).
    pub fn hub_position(&self, rotor: usize) -> (f64, f64) {
        let a = self.layout.arm_azimuth(self.order[rotor - 1]);
        (self.arm_length * a.cos(), self.arm_length * a.sin())
    }

    /// `Ok` when the arm length is positive and finite, `order` is a permutation of 1..4 and
    /// yaw is controllable; otherwise a message saying what is wrong.
    ///
    /// Thrust and the two tilting moments leave one direction of the four rotor thrusts
    /// free: `+1, -1, +1, -1` over arms 1..4. Yaw acts along it only when
    /// `s(arm 1) + s(arm 3) != s(arm 2) + s(arm 4)`; a balanced quadrotor has opposite arms
    /// spinning the same way and the two pairs spinning opposite ways.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.arm_length.is_finite() && self.arm_length > 0.0) {
            return Err(format!(
                "the arm length must be positive, not {}",
                self.arm_length
            ));
        }
        let mut seen = [false; 4];
        for &arm in &self.order {
            if !(1..=4).contains(&arm) || seen[arm - 1] {
                return Err(format!(
                    "the rotor order {:?} must list each arm 1..4 once",
                    self.order
                ));
            }
            seen[arm - 1] = true;
        }
        let mut spin_on_arm = [0.0; 4];
        for (rotor, &arm) in self.order.iter().enumerate() {
            spin_on_arm[arm - 1] = self.spin[rotor].sign();
        }
        if spin_on_arm[0] + spin_on_arm[2] == spin_on_arm[1] + spin_on_arm[3] {
            return Err(format!(
                "with spins {:?} on arms 1..4 the rotors cannot produce a yaw moment independently of thrust, roll and pitch; opposite arms must spin the same way",
                self.spin_by_arm()
            ));
        }
        Ok(())
    }

    fn spin_by_arm(&self) -> [Spin; 4] {
        let mut by_arm = [Spin::Ccw; 4];
        for (rotor, &arm) in self.order.iter().enumerate() {
            if (1..=4).contains(&arm) {
                by_arm[arm - 1] = self.spin[rotor];
            }
        }
        by_arm
    }

    /// The gyroscopic rotor speed `omega_r = sum_i s_i*w_i` (rad/s) for rotor speeds
    /// `w` (rad/s), signed by spin so that the rotors' angular momentum is
    /// `Jr*omega_r*z_body` (FLU).
    pub fn omega_r(&self, w: &[f64; 4]) -> f64 {
        (0..4).map(|i| self.spin[i].sign() * w[i]).sum()
    }
}

/// The paper's Table 1 rotor constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorCoefficients {
    /// Thrust factor `b` (N.s2/rad2): `f_i = b*w_i^2`.
    pub thrust: f64,
    /// Drag factor `d` (N.m.s2/rad2): the yaw drag torque of rotor `i` is `d*w_i^2`.
    pub drag: f64,
}

impl Default for RotorCoefficients {
    /// Table 1: `b = 3.13e-5 N.s2`, `d = 7.5e-7 N.m.s2`.
    fn default() -> Self {
        Self {
            thrust: 3.13e-5,
            drag: 7.5e-7,
        }
    }
}

impl RotorCoefficients {
    /// The drag-to-thrust ratio `d/b` (m): yaw moment per newton of rotor thrust.
    pub fn drag_per_thrust(&self) -> f64 {
        self.drag / self.thrust
    }
}

/// Collective thrust and body moments in the body frame FLU.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench {
    /// Collective thrust along body `+z` (N).
    pub thrust: f64,
    /// Roll moment about body `x` (N.m).
    pub mx: f64,
    /// Pitch moment about body `y` (N.m).
    pub my: f64,
    /// Yaw moment about body `z` (N.m).
    pub mz: f64,
}

impl Wrench {
    /// `[thrust, mx, my, mz]` (N, N.m, N.m, N.m).
    pub fn to_array(&self) -> [f64; 4] {
        [self.thrust, self.mx, self.my, self.mz]
    }

    /// From `[thrust, mx, my, mz]` (N, N.m, N.m, N.m).
    pub fn from_array(v: [f64; 4]) -> Self {
        Self {
            thrust: v[0],
            mx: v[1],
            my: v[2],
            mz: v[3],
        }
    }

    /// The paper's generalised inputs `[U1, U2, U3, U4] = [mx/l, my/l, mz/l, thrust]` (N)
    /// for arm length `l` (m): eq. 6 applies the moment `l*U`.
    pub fn to_generalized(&self, l: f64) -> [f64; 4] {
        [self.mx / l, self.my / l, self.mz / l, self.thrust]
    }

    /// The wrench of the paper's generalised inputs `u = [U1, U2, U3, U4]` (N) for arm
    /// length `l` (m): moments `l*U1, l*U2, l*U3`, thrust `U4`.
    pub fn from_generalized(u: &[f64; 4], l: f64) -> Self {
        Self {
            thrust: u[3],
            mx: l * u[0],
            my: l * u[1],
            mz: l * u[2],
        }
    }
}

/// The mixer (rotor thrusts -> wrench) and its exact inverse, the allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mixer {
    geometry: RotorGeometry,
    coefficients: RotorCoefficients,
    matrix: Matrix4<f64>,
    inverse: Matrix4<f64>,
}

/// The largest scale in `[fitting, 1]` for which `fits` holds, for a `fits` that holds on an
/// interval `[0, s*]` and at `fitting`: 1 if it fits, else bisected to 60 halvings.
fn largest_fitting(fitting: f64, fits: impl Fn(f64) -> bool) -> f64 {
    if fits(1.0) {
        return 1.0;
    }
    let (mut lo, mut hi) = (fitting, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if fits(mid) { lo = mid } else { hi = mid }
    }
    lo
}

/// How far (relative to the collective thrust) [`Mixer::allocate_within`] may move the
/// collective thrust to give a saturated yaw room. Without it a vehicle whose rotors sit at
/// the top (a heavy one, or one with sensor noise) has no yaw at all and its heading drifts
/// away; PX4's multirotor mixer allows 15 % "for some yaw response at maximum thrust".
/// Measured on the envelope's 2x-heavy vehicle (thrust to weight 1.25) at 1 ms: 15 % holds
/// the heading (noisy yaw RMS 3.6 rad -> 1.1e-3) but at inertia x3 costs the height (z
/// steady 0.66 m deterministic, 2.1 m with the floor at the weight); 5 % holds the heading
/// (yaw RMS 1.1e-3 noisy, peaks 1.4-2.6 rad -> 0.10 rad deterministic) and the height (z
/// peak 0.54-0.61 m after the onset, steady 3e-4 m, deterministic).
pub const YAW_THRUST_SHARE: f64 = 0.05;

impl Mixer {
    /// The mixer of `geometry` and `coefficients`; refused when the geometry does not
    /// validate ([`RotorGeometry::validate`]) or `b`, `d` are not positive and finite.
    pub fn new(geometry: RotorGeometry, coefficients: RotorCoefficients) -> Result<Self, String> {
        geometry.validate()?;
        let RotorCoefficients { thrust, drag } = coefficients;
        if !(thrust.is_finite() && thrust > 0.0 && drag.is_finite() && drag > 0.0) {
            return Err(format!(
                "the thrust and drag factors must be positive, not b = {thrust}, d = {drag}"
            ));
        }
        let k = coefficients.drag_per_thrust();
        let mut matrix = Matrix4::zeros();
        for i in 0..4 {
            let (x, y) = geometry.hub_position(i + 1);
            // r x f for f = (0, 0, f_i) at r = (x, y, 0) is (y*f_i, -x*f_i, 0).
            matrix[(0, i)] = 1.0;
            matrix[(1, i)] = y;
            matrix[(2, i)] = -x;
            matrix[(3, i)] = -geometry.spin[i].sign() * k;
        }
        // `validate` proved the matrix regular; the inverse is well conditioned for any
        // sensible arm length and d/b (its entries are 1/4, 1/(2l), 1/(4 d/b)).
        let inverse = matrix
            .try_inverse()
            .ok_or_else(|| "the allocation matrix is singular".to_string())?;
        Ok(Self {
            geometry,
            coefficients,
            matrix,
            inverse,
        })
    }

    /// The geometry this mixer was built from.
    pub fn geometry(&self) -> &RotorGeometry {
        &self.geometry
    }

    /// The coefficients this mixer was built from.
    pub fn coefficients(&self) -> &RotorCoefficients {
        &self.coefficients
    }

    /// The matrix `A` with `[T, Mx, My, Mz] = A * [f1, f2, f3, f4]` (rows N, N.m; columns N).
    pub fn matrix(&self) -> &Matrix4<f64> {
        &self.matrix
    }

    /// The wrench of rotor thrusts `f` (N), each along body `+z`; the drag torque of rotor
    /// `i` is `(d/b)*f_i`, so a thrust loss that scales `f_i` scales its drag with it.
    pub fn wrench_from_thrusts(&self, f: &[f64; 4]) -> Wrench {
        let v = self.matrix * nalgebra::Vector4::from_column_slice(f);
        Wrench::from_array([v[0], v[1], v[2], v[3]])
    }

    /// The wrench of rotor speeds `w` (rad/s): thrusts `b*w_i^2`.
    pub fn wrench_from_speeds(&self, w: &[f64; 4]) -> Wrench {
        self.wrench_from_thrusts(&self.thrusts_of_speeds(w))
    }

    /// Per body axis (roll, pitch, yaw), the largest moment (N.m) that moves no rotor's
    /// thrust by more than one newton: `1 / max_i |dF_i/dM|`.
    pub fn moment_per_thrust_margin(&self) -> [f64; 3] {
        std::array::from_fn(|axis| {
            let most = (0..4)
                .map(|i| self.inverse[(i, axis + 1)].abs())
                .fold(0.0, f64::max);
            if most > 0.0 {
                1.0 / most
            } else {
                f64::INFINITY
            }
        })
    }

    /// Rotor thrusts `b*w_i^2` (N) of rotor speeds `w` (rad/s).
    pub fn thrusts_of_speeds(&self, w: &[f64; 4]) -> [f64; 4] {
        w.map(|w| self.coefficients.thrust * w * w)
    }

    /// The exact inverse of [`Mixer::wrench_from_thrusts`]: the rotor thrusts (N) that
    /// produce `wrench`. No limit is applied; a thrust may come out negative, which no
    /// fixed-pitch rotor can produce.
    pub fn thrusts_for(&self, wrench: &Wrench) -> [f64; 4] {
        let v = self.inverse * nalgebra::Vector4::from(wrench.to_array());
        [v[0], v[1], v[2], v[3]]
    }

    /// The rotor thrusts closest to `wrench` that lie within `[f_min, f_max]` (N), with the
    /// priority of PX4's allocator: roll and pitch first (their moment scaled down together,
    /// keeping its direction, only as far as no collective thrust could fit it), then the
    /// collective thrust (moved as little as possible into the range that leaves that moment
    /// whole: a saturated climb gives way to attitude control), then yaw (scaled down in what
    /// is left, for which the collective thrust may move by up to [`YAW_THRUST_SHARE`] of
    /// it). Returns the thrusts and the wrench they produce: the command that is actually
    /// applied.
    pub fn allocate_within(&self, wrench: &Wrench, f_min: f64, f_max: f64) -> ([f64; 4], Wrench) {
        let column = |k: usize| -> [f64; 4] { std::array::from_fn(|i| self.inverse[(i, k)]) };
        let (per_thrust, per_mx, per_my, per_mz) = (column(0), column(1), column(2), column(3));
        let tilt: [f64; 4] = std::array::from_fn(|i| per_mx[i] * wrench.mx + per_my[i] * wrench.my);
        // The collective thrusts that keep every rotor within its limits with `scale` of
        // the tilt moment: an interval, empty when the tilt alone spans more than the range.
        let thrust_range = |scale: f64| -> (f64, f64) {
            let (mut low, mut high) = (f64::NEG_INFINITY, f64::INFINITY);
            for i in 0..4 {
                let a = per_thrust[i];
                if a > 0.0 {
                    low = low.max((f_min - scale * tilt[i]) / a);
                    high = high.min((f_max - scale * tilt[i]) / a);
                }
            }
            (low, high)
        };
        let fits = |scale: f64| {
            let (low, high) = thrust_range(scale);
            low <= high
        };
        // The feasible scales form an interval [0, s*] (the constraints are linear in scale
        // and thrust, and scale 0 fits): bisect for s*.
        let s = largest_fitting(0.0, fits);
        let (low, high) = thrust_range(s);
        let thrust = wrench.thrust.clamp(low.min(high), high.max(low));
        let with_tilt: [f64; 4] = std::array::from_fn(|i| per_thrust[i] * thrust + s * tilt[i]);
        // The largest scale in [0, 1] of `direction` that keeps `base + scale*direction`
        // within the limits.
        let largest_scale = |base: &[f64; 4], direction: &[f64; 4]| -> f64 {
            let mut scale: f64 = 1.0;
            for i in 0..4 {
                let g = direction[i];
                if g > 0.0 {
                    scale = scale.min((f_max - base[i]) / g);
                } else if g < 0.0 {
                    scale = scale.min((f_min - base[i]) / g);
                }
            }
            scale.max(0.0)
        };
        let yaw: [f64; 4] = std::array::from_fn(|i| per_mz[i] * wrench.mz);
        let y = largest_scale(&with_tilt, &yaw);
        if y >= 1.0 {
            let thrusts: [f64; 4] =
                std::array::from_fn(|i| (with_tilt[i] + y * yaw[i]).clamp(f_min, f_max));
            return (thrusts, self.wrench_from_thrusts(&thrusts));
        }
        // Yaw saturates: it may move the collective thrust by up to YAW_THRUST_SHARE of it
        // (within the range that keeps the tilt), as far as that gives it more room. The
        // thrusts `t` at which `y` of the yaw fits form an interval and the feasible `y` an
        // interval [0, y*] (linear constraints): bisect for y*, then take the thrust in its
        // interval closest to the one wanted.
        let reach = YAW_THRUST_SHARE * thrust.abs();
        let (t_low, t_high) = (
            (thrust - reach).max(low.min(high)),
            (thrust + reach).min(high.max(low)),
        );
        let thrusts_for_yaw = |y: f64| -> (f64, f64) {
            let (mut lo, mut hi) = (t_low, t_high);
            for i in 0..4 {
                let a = per_thrust[i];
                if a > 0.0 {
                    let base = s * tilt[i] + y * yaw[i];
                    lo = lo.max((f_min - base) / a);
                    hi = hi.min((f_max - base) / a);
                }
            }
            (lo, hi)
        };
        let yaw_fits = |y: f64| {
            let (lo, hi) = thrusts_for_yaw(y);
            lo <= hi
        };
        let y = largest_fitting(y, yaw_fits);
        let (lo, hi) = thrusts_for_yaw(y);
        let thrust = if lo <= hi {
            thrust.clamp(lo, hi)
        } else {
            thrust
        };
        let thrusts: [f64; 4] = std::array::from_fn(|i| {
            (per_thrust[i] * thrust + s * tilt[i] + y * yaw[i]).clamp(f_min, f_max)
        });
        (thrusts, self.wrench_from_thrusts(&thrusts))
    }

    /// The rotor speeds (rad/s) `sqrt(f_i/b)` of [`Mixer::thrusts_for`]; a negative thrust
    /// gives speed 0 (so the wrench is then not met).
    pub fn speeds_for(&self, wrench: &Wrench) -> [f64; 4] {
        self.thrusts_for(wrench)
            .map(|f| (f.max(0.0) / self.coefficients.thrust).sqrt())
    }
}

/// How a rotor command is read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CommandKind {
    /// Rotor thrust (N); the target speed is `sqrt(f/b)`.
    #[default]
    Thrust,
    /// Rotor speed (rad/s).
    RotorSpeed,
    /// Normalised throttle in [0, 1], linear in rotor speed: `w = w_min + u*(w_max - w_min)`.
    Throttle,
    /// PWM pulse width (µs) in `[pwm_min, pwm_max]`, linear in rotor speed:
    /// `w = w_min + u*(w_max - w_min)` with `u = (pwm - pwm_min)/(pwm_max - pwm_min)`.
    PwmLinearInSpeed,
    /// PWM pulse width (µs), linear in thrust: `f = f_min + u*(f_max - f_min)` with
    /// `f_min = b*w_min^2`, `f_max = b*w_max^2`, `u` as for [`CommandKind::PwmLinearInSpeed`];
    /// `w = sqrt(f/b)`.
    PwmLinearInThrust,
}

/// The map from a rotor command to the rotor's target speed, and back.
///
/// Every command is first clamped to its range (thrust to `[b*w_min^2, b*w_max^2]`, speed
/// to `[w_min, w_max]`, throttle to [0, 1], PWM to `[pwm_min, pwm_max]`), so the target speed
/// always lies within the rotor speed limits. A NaN command gives a NaN speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CommandMap {
    /// How the command is read.
    pub kind: CommandKind,
    /// PWM pulse width of zero throttle (µs).
    pub pwm_min: f64,
    /// PWM pulse width of full throttle (µs).
    pub pwm_max: f64,
    /// Lowest rotor speed (rad/s), reached at zero throttle.
    pub w_min: f64,
    /// Highest rotor speed (rad/s), reached at full throttle.
    pub w_max: f64,
    /// Thrust factor `b` (N.s2/rad2), as in [`RotorCoefficients::thrust`].
    pub thrust_factor: f64,
}

impl Default for CommandMap {
    /// Thrust commands; PWM 1000..2000 µs; speeds 0..300 rad/s (the paper gives no limit:
    /// 300 rad/s is 2.8 N per rotor with Table 1's `b`, a thrust-to-weight ratio of 6.4 for
    /// the 0.18 kg airframe, whose hover speed is 118.8 rad/s).
    fn default() -> Self {
        Self {
            kind: CommandKind::Thrust,
            pwm_min: 1000.0,
            pwm_max: 2000.0,
            w_min: 0.0,
            w_max: 300.0,
            thrust_factor: RotorCoefficients::default().thrust,
        }
    }
}

impl CommandMap {
    /// `Ok` when `0 <= w_min < w_max`, `pwm_min < pwm_max` and `b > 0`, all finite.
    pub fn validate(&self) -> Result<(), String> {
        let finite = [
            self.pwm_min,
            self.pwm_max,
            self.w_min,
            self.w_max,
            self.thrust_factor,
        ]
        .iter()
        .all(|v| v.is_finite());
        if !finite
            || self.w_min < 0.0
            || self.w_min >= self.w_max
            || self.pwm_min >= self.pwm_max
            || self.thrust_factor <= 0.0
        {
            return Err(format!(
                "the command map needs 0 <= w_min < w_max, pwm_min < pwm_max and b > 0, all finite; got w = [{}, {}] rad/s, pwm = [{}, {}] µs, b = {}",
                self.w_min, self.w_max, self.pwm_min, self.pwm_max, self.thrust_factor
            ));
        }
        Ok(())
    }

    fn clamp_speed(&self, w: f64) -> f64 {
        w.clamp(self.w_min, self.w_max)
    }

    fn pwm_fraction(&self, pwm: f64) -> f64 {
        ((pwm - self.pwm_min) / (self.pwm_max - self.pwm_min)).clamp(0.0, 1.0)
    }

    fn speed_fraction(&self, u: f64) -> f64 {
        self.w_min + u * (self.w_max - self.w_min)
    }

    fn thrust_range(&self) -> (f64, f64) {
        let b = self.thrust_factor;
        (b * self.w_min * self.w_min, b * self.w_max * self.w_max)
    }

    /// The target rotor speed (rad/s) of `command` (in the unit of [`CommandMap::kind`]),
    /// within `[w_min, w_max]`.
    pub fn target_speed(&self, command: f64) -> f64 {
        let b = self.thrust_factor;
        match self.kind {
            CommandKind::Thrust => self.clamp_speed((command.max(0.0) / b).sqrt()),
            CommandKind::RotorSpeed => self.clamp_speed(command),
            CommandKind::Throttle => self.speed_fraction(command.clamp(0.0, 1.0)),
            CommandKind::PwmLinearInSpeed => self.speed_fraction(self.pwm_fraction(command)),
            CommandKind::PwmLinearInThrust => {
                let (f_min, f_max) = self.thrust_range();
                let f = f_min + self.pwm_fraction(command) * (f_max - f_min);
                // sqrt can round just past the limits; keep the promise of the docs.
                self.clamp_speed((f / b).sqrt())
            }
        }
    }

    /// The command (in the unit of [`CommandMap::kind`]) whose target speed is `w`
    /// (rad/s), `w` clamped to `[w_min, w_max]` first: the inverse of
    /// [`CommandMap::target_speed`] within the limits.
    pub fn command_for_speed(&self, w: f64) -> f64 {
        let w = self.clamp_speed(w);
        let b = self.thrust_factor;
        let pwm = |u: f64| self.pwm_min + u * (self.pwm_max - self.pwm_min);
        let speed_fraction = (w - self.w_min) / (self.w_max - self.w_min);
        match self.kind {
            CommandKind::Thrust => b * w * w,
            CommandKind::RotorSpeed => w,
            CommandKind::Throttle => speed_fraction,
            CommandKind::PwmLinearInSpeed => pwm(speed_fraction),
            CommandKind::PwmLinearInThrust => {
                let (f_min, f_max) = self.thrust_range();
                pwm((b * w * w - f_min) / (f_max - f_min))
            }
        }
    }

    /// The command whose target thrust is `f` (N): [`CommandMap::command_for_speed`] of
    /// `sqrt(max(f, 0)/b)`, so a controller can command a desired rotor thrust.
    pub fn command_for_thrust(&self, f: f64) -> f64 {
        self.command_for_speed((f.max(0.0) / self.thrust_factor).sqrt())
    }
}

/// First-order motor lag `w' = (w_target - w)/tau`, with `tau = tau_up` while the rotor
/// speeds up (`w_target > w`) and `tau_down` while it slows down: ESC-driven motors brake
/// more slowly than they accelerate, as the rotor coasts against its drag.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motor {
    /// Time constant while speeding up (s); 0 = ideal motor (`w = w_target`).
    pub tau_up: f64,
    /// Time constant while slowing down (s); 0 = ideal motor.
    pub tau_down: f64,
}

impl Motor {
    /// `Ok` when both time constants are finite and not negative.
    pub fn validate(&self) -> Result<(), String> {
        let ok = |t: f64| t.is_finite() && t >= 0.0;
        if ok(self.tau_up) && ok(self.tau_down) {
            Ok(())
        } else {
            Err(format!(
                "motor time constants must be finite and >= 0, not up {} s, down {} s",
                self.tau_up, self.tau_down
            ))
        }
    }

    /// The time constant (s) in force at speed `w` (rad/s) with target `w_target` (rad/s).
    pub fn time_constant(&self, w: f64, w_target: f64) -> f64 {
        if w_target > w {
            self.tau_up
        } else {
            self.tau_down
        }
    }

    /// `dw/dt` (rad/s2) at speed `w` towards `w_target` (rad/s). Only for a time constant
    /// above zero: an ideal motor has no speed state (use [`Motor::advance`], which sets
    /// `w = w_target`); with a zero time constant this returns 0 at the target and an
    /// infinite rate elsewhere.
    pub fn derivative(&self, w: f64, w_target: f64) -> f64 {
        if w == w_target {
            return 0.0;
        }
        (w_target - w) / self.time_constant(w, w_target)
    }

    /// The speed (rad/s) after `dt` (s) with `w_target` held: the exact solution
    /// `w_target + (w - w_target)*exp(-dt/tau)`. The lag never overshoots, so the time
    /// constant chosen at the start holds over the whole interval.
    pub fn advance(&self, w: f64, w_target: f64, dt: f64) -> f64 {
        let tau = self.time_constant(w, w_target);
        if tau <= 0.0 {
            return w_target;
        }
        w_target + (w - w_target) * (-dt / tau).exp()
    }

    /// The target speed that takes a rotor from `w` to `w_next` in `dt` (> 0): the inverse
    /// of [`Motor::advance`] (unlimited; the caller clamps it to the speed range).
    pub fn target_reaching(&self, w: f64, w_next: f64, dt: f64) -> f64 {
        let tau = self.time_constant(w, w_next);
        if tau <= 0.0 {
            return w_next;
        }
        let decay = (-dt / tau).exp();
        (w_next - w * decay) / (1.0 - decay)
    }
}

/// The yaw reaction (N.m) of accelerating the rotors, `-Jr * d(omega_r)/dt` about body `z`
/// (FLU), for rotor inertia `jr` (kg.m2) and `omega_r_dot = sum_i s_i*w_i'` (rad/s2).
///
/// The motors' torque is the drag torque plus `Jr*w_i'`; the second part reacts on the
/// airframe too. Bouabdallah and the paper neglect it (it matters only with fast motor
/// transients); it is provided so a rotor-level plant with motor lag can add it.
pub fn rotor_acceleration_moment(jr: f64, omega_r_dot: f64) -> f64 {
    -jr * omega_r_dot
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_moment_per_thrust_margin_is_what_the_allocation_fits_at_that_margin() {
        // At a shared thrust `f0` with `margin` to both limits, each axis's moment
        // `margin * moment_per_thrust_margin` alone is allocated whole within `f0 +- margin`,
        // and 1 % more would move a rotor beyond it.
        for layout in [Layout::Plus, Layout::X] {
            let geometry = RotorGeometry {
                layout,
                ..RotorGeometry::default()
            };
            let mixer = Mixer::new(geometry, RotorCoefficients::default()).unwrap();
            let per_margin = mixer.moment_per_thrust_margin();
            let (f0, margin) = (0.5, 0.2);
            for axis in 0..3 {
                let mut moment = [0.0; 3];
                moment[axis] = margin * per_margin[axis];
                let wrench = Wrench {
                    thrust: 4.0 * f0,
                    mx: moment[0],
                    my: moment[1],
                    mz: moment[2],
                };
                let thrusts = mixer.thrusts_for(&wrench);
                let most = thrusts.iter().map(|f| (f - f0).abs()).fold(0.0, f64::max);
                assert!((most - margin).abs() < 1e-12, "{layout:?} {axis}: {most}");
                let (_, applied) = mixer.allocate_within(&wrench, f0 - margin, f0 + margin);
                let got = [applied.mx, applied.my, applied.mz][axis];
                assert!((got - moment[axis]).abs() < 1e-9 * moment[axis].abs());
                let more = Wrench {
                    mx: 1.01 * wrench.mx,
                    my: 1.01 * wrench.my,
                    mz: 1.01 * wrench.mz,
                    ..wrench
                };
                let over = mixer.thrusts_for(&more);
                assert!(over.iter().any(|f| (f - f0).abs() > margin));
            }
        }
    }

    #[test]
    fn the_allocation_within_limits_keeps_tilt_then_thrust_then_yaw() {
        for layout in [Layout::Plus, Layout::X] {
            let geometry = RotorGeometry {
                layout,
                ..RotorGeometry::default()
            };
            let mixer = Mixer::new(geometry, RotorCoefficients::default()).unwrap();
            let (f_min, f_max) = (0.0, 1.0);
            // Feasible: exact.
            let w = Wrench::from_array([2.0, 0.01, -0.02, 0.001]);
            let (f, applied) = mixer.allocate_within(&w, f_min, f_max);
            assert!(f.iter().all(|&x| (f_min..=f_max).contains(&x)));
            for (a, b) in applied.to_array().iter().zip(w.to_array()) {
                assert!((a - b).abs() < 1e-12, "{layout:?}: {a} vs {b}");
            }
            // Too much yaw: tilt kept, the thrust within YAW_THRUST_SHARE, yaw reduced.
            let w = Wrench::from_array([2.0, 0.01, -0.02, 0.5]);
            let (f, applied) = mixer.allocate_within(&w, f_min, f_max);
            assert!(
                f.iter()
                    .all(|&x| (f_min - 1e-12..=f_max + 1e-12).contains(&x))
            );
            assert!((applied.thrust - 2.0).abs() <= YAW_THRUST_SHARE * 2.0 + 1e-12);
            assert!((applied.mx - 0.01).abs() < 1e-12 && (applied.my + 0.02).abs() < 1e-12);
            assert!(applied.mz > 0.0 && applied.mz < 0.5);
            // Too much tilt: thrust kept, tilt scaled in its direction, no yaw left.
            let w = Wrench::from_array([2.0, 3.0, 1.0, 0.01]);
            let (_, applied) = mixer.allocate_within(&w, f_min, f_max);
            assert!((applied.thrust - 2.0).abs() < 1e-12);
            assert!(applied.mx > 0.0 && applied.mx < 3.0);
            assert!(
                (applied.mx / applied.my - 3.0).abs() < 1e-9,
                "direction kept"
            );
            // More thrust than four rotors give: the maximum, level.
            let w = Wrench::from_array([10.0, 0.0, 0.0, 0.0]);
            let (f, applied) = mixer.allocate_within(&w, f_min, f_max);
            assert!(f.iter().all(|&x| (x - f_max).abs() < 1e-12));
            assert!((applied.thrust - 4.0 * f_max).abs() < 1e-12);
            // Full thrust with a tilt moment: the tilt is kept whole, the thrust gives way
            // (as PX4's allocator does), yaw is what is left.
            let w = Wrench::from_array([4.0, 0.05, -0.03, 0.0]);
            let (f, applied) = mixer.allocate_within(&w, f_min, f_max);
            assert!(
                f.iter()
                    .all(|&x| (f_min - 1e-12..=f_max + 1e-12).contains(&x))
            );
            assert!((applied.mx - 0.05).abs() < 1e-12 && (applied.my + 0.03).abs() < 1e-12);
            assert!(
                applied.thrust < 4.0 && applied.thrust > 3.0,
                "{}",
                applied.thrust
            );
            // Full thrust with yaw wanted: yaw lowers the thrust by what it needs, at most
            // YAW_THRUST_SHARE of it, the tilt kept whole.
            let yaw_only = |mz: f64| {
                let w = Wrench::from_array([4.0, 0.0, 0.0, mz]);
                mixer.allocate_within(&w, f_min, f_max).1
            };
            let unit = mixer.thrusts_for(&Wrench::from_array([0.0, 0.0, 0.0, 1.0]));
            let per_unit = unit.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
            // A yaw moment that needs 0.02 N of room on its rotors: the thrust drops by
            // 4 x 0.02 (2 %, within the share), yaw whole.
            let mz = 0.02 / per_unit;
            let applied = yaw_only(mz);
            assert!(
                (applied.mz - mz).abs() < 1e-9,
                "{layout:?}: {} vs {mz}",
                applied.mz
            );
            assert!((applied.thrust - 3.92).abs() < 1e-9, "{}", applied.thrust);
            // Far more yaw than that: the thrust moves by the whole share and no more.
            let applied = yaw_only(100.0 * mz);
            assert!((applied.thrust - 4.0 * (1.0 - YAW_THRUST_SHARE)).abs() < 1e-9);
            assert!(applied.mz > mz && applied.mz < 100.0 * mz);
            assert!(applied.mx.abs() < 1e-12 && applied.my.abs() < 1e-12);
        }
    }

    /// A small deterministic generator for test cases (no dependency of its own).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
    }

    fn all_orders() -> Vec<[usize; 4]> {
        let mut out = Vec::new();
        for a in 1..=4 {
            for b in 1..=4 {
                for c in 1..=4 {
                    for d in 1..=4 {
                        let o = [a, b, c, d];
                        let mut s = o;
                        s.sort();
                        if s == [1, 2, 3, 4] {
                            out.push(o);
                        }
                    }
                }
            }
        }
        out
    }

    /// Spins that put the same spin on opposite arms for `order`, starting CCW or CW.
    fn balanced_spins(order: [usize; 4], arm1_ccw: bool) -> [Spin; 4] {
        order.map(|arm| {
            let odd_arm = arm % 2 == 1;
            if odd_arm == arm1_ccw {
                Spin::Ccw
            } else {
                Spin::Cw
            }
        })
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1.0)
    }

    #[test]
    fn hub_positions_follow_the_documented_numbering() {
        let plus = RotorGeometry::default();
        let l = plus.arm_length;
        let expect = [(l, 0.0), (0.0, l), (-l, 0.0), (0.0, -l)];
        for (rotor, (x, y)) in expect.iter().enumerate() {
            let (gx, gy) = plus.hub_position(rotor + 1);
            assert!(close(gx, *x, 1e-15) && close(gy, *y, 1e-15), "plus {rotor}");
        }
        let h = l / 2f64.sqrt();
        // PX4 quad X: 1 front-right, 2 back-left, 3 front-left, 4 back-right.
        let px4 = RotorGeometry {
            layout: Layout::X,
            order: [4, 2, 1, 3],
            ..plus
        };
        let expect = [(h, -h), (-h, h), (h, h), (-h, -h)];
        for (rotor, (x, y)) in expect.iter().enumerate() {
            let (gx, gy) = px4.hub_position(rotor + 1);
            assert!(close(gx, *x, 1e-15) && close(gy, *y, 1e-15), "x {rotor}");
        }
    }

    #[test]
    fn hover_thrusts_give_weight_and_no_moment() {
        let (m, g) = (0.18, 9.81);
        for layout in [Layout::Plus, Layout::X] {
            for order in all_orders() {
                let geometry = RotorGeometry {
                    layout,
                    order,
                    spin: balanced_spins(order, true),
                    ..RotorGeometry::default()
                };
                let mixer = Mixer::new(geometry, RotorCoefficients::default()).unwrap();
                let w = mixer.wrench_from_thrusts(&[m * g / 4.0; 4]);
                assert!(close(w.thrust, m * g, 1e-15));
                for mo in [w.mx, w.my, w.mz] {
                    assert!(mo.abs() < 1e-16, "{layout:?} {order:?}: {w:?}");
                }
            }
        }
    }

    #[test]
    fn moments_have_the_documented_signs() {
        let mixer = Mixer::new(RotorGeometry::default(), RotorCoefficients::default()).unwrap();
        let l = 0.225;
        // Plus: rotor 2 is left, rotor 1 front. Extra thrust on the left rolls the left up.
        let w = mixer.wrench_from_thrusts(&[0.0, 1.0, 0.0, 0.0]);
        assert!(close(w.mx, l, 1e-15) && w.my.abs() < 1e-16);
        // Extra thrust at the front lifts the nose: negative pitch moment (nose-down > 0).
        let w = mixer.wrench_from_thrusts(&[1.0, 0.0, 0.0, 0.0]);
        assert!(close(w.my, -l, 1e-15) && w.mx.abs() < 1e-16);
        // Rotor 1 turns CCW: its drag yaws the body clockwise.
        assert!(close(w.mz, -7.5e-7 / 3.13e-5, 1e-15));
    }

    #[test]
    fn allocation_inverts_the_mixer_for_every_layout_and_order() {
        let mut rng = Lcg(7);
        for layout in [Layout::Plus, Layout::X] {
            for order in all_orders() {
                for arm1_ccw in [true, false] {
                    let geometry = RotorGeometry {
                        layout,
                        arm_length: rng.range(0.05, 1.0),
                        order,
                        spin: balanced_spins(order, arm1_ccw),
                    };
                    let coefficients = RotorCoefficients {
                        thrust: rng.range(1e-6, 1e-4),
                        drag: rng.range(1e-8, 1e-6),
                    };
                    let mixer = Mixer::new(geometry, coefficients).unwrap();
                    for _ in 0..5 {
                        let f = [(); 4].map(|_| rng.range(-1.0, 5.0));
                        let back = mixer.thrusts_for(&mixer.wrench_from_thrusts(&f));
                        for i in 0..4 {
                            assert!(close(back[i], f[i], 1e-11), "{f:?} -> {back:?}");
                        }
                        let wrench = Wrench::from_array([(); 4].map(|_| rng.range(-1.0, 1.0)));
                        let again = mixer.wrench_from_thrusts(&mixer.thrusts_for(&wrench));
                        for (a, b) in again.to_array().iter().zip(wrench.to_array()) {
                            assert!(close(*a, b, 1e-11), "{wrench:?} -> {again:?}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn speeds_for_a_feasible_wrench_reproduce_it() {
        let mixer = Mixer::new(RotorGeometry::default(), RotorCoefficients::default()).unwrap();
        let wanted = Wrench {
            thrust: 1.8,
            mx: 0.01,
            my: -0.02,
            mz: 1e-4,
        };
        let w = mixer.speeds_for(&wanted);
        let got = mixer.wrench_from_speeds(&w);
        for (a, b) in got.to_array().iter().zip(wanted.to_array()) {
            assert!(close(*a, b, 1e-12), "{got:?}");
        }
    }

    #[test]
    fn opposite_speed_changes_on_the_spin_pairs_give_pure_yaw() {
        for layout in [Layout::Plus, Layout::X] {
            let geometry = RotorGeometry {
                layout,
                ..RotorGeometry::default()
            };
            let mixer = Mixer::new(geometry, RotorCoefficients::default()).unwrap();
            let hover = (0.18 * 9.81 / 4.0 / 3.13e-5f64).sqrt();
            let base = mixer.wrench_from_speeds(&[hover; 4]);
            // Speed the CW pair (2, 4) up and slow the CCW pair (1, 3) down so that the
            // thrust stays: (w+dw)^2 + (w-dw')^2 = 2 w^2.
            let up = hover + 5.0;
            let down = (2.0 * hover * hover - up * up).sqrt();
            let w = mixer.wrench_from_speeds(&[down, up, down, up]);
            assert!(close(w.thrust, base.thrust, 1e-14), "{w:?}");
            assert!(w.mx.abs() < 1e-15 && w.my.abs() < 1e-15, "{w:?}");
            let expected = 7.5e-7 * 2.0 * (up * up - down * down);
            assert!(w.mz > 0.0 && close(w.mz, expected, 1e-12), "{w:?}");
        }
    }

    #[test]
    fn generalized_inputs_round_trip() {
        let u = [0.1, -0.2, 0.3, 1.7];
        let w = Wrench::from_generalized(&u, 0.225);
        assert!(close(w.mx, 0.0225, 1e-15) && w.thrust == 1.7);
        let back = w.to_generalized(0.225);
        for i in 0..4 {
            assert!(close(back[i], u[i], 1e-15));
        }
    }

    #[test]
    fn invalid_geometries_are_refused() {
        let ok = RotorGeometry::default();
        assert!(ok.validate().is_ok());
        let adjacent_pairs = RotorGeometry {
            spin: [Spin::Ccw, Spin::Ccw, Spin::Cw, Spin::Cw],
            ..ok
        };
        assert!(adjacent_pairs.validate().is_err());
        assert!(Mixer::new(adjacent_pairs, RotorCoefficients::default()).is_err());
        let repeated = RotorGeometry {
            order: [1, 1, 3, 4],
            ..ok
        };
        assert!(repeated.validate().is_err());
        let zero_arm = RotorGeometry {
            arm_length: 0.0,
            ..ok
        };
        assert!(zero_arm.validate().is_err());
        let no_drag = RotorCoefficients {
            drag: 0.0,
            ..RotorCoefficients::default()
        };
        assert!(Mixer::new(ok, no_drag).is_err());
    }

    #[test]
    fn omega_r_is_signed_by_spin() {
        let g = RotorGeometry::default();
        assert_eq!(
            g.omega_r(&[100.0, 90.0, 80.0, 70.0]),
            100.0 - 90.0 + 80.0 - 70.0
        );
        let flipped = RotorGeometry {
            spin: [Spin::Cw, Spin::Ccw, Spin::Cw, Spin::Ccw],
            ..g
        };
        assert_eq!(flipped.omega_r(&[100.0, 90.0, 80.0, 70.0]), -20.0);
        assert_eq!(rotor_acceleration_moment(2.0, 3.0), -6.0);
    }

    fn maps() -> Vec<CommandMap> {
        [
            CommandKind::Thrust,
            CommandKind::RotorSpeed,
            CommandKind::Throttle,
            CommandKind::PwmLinearInSpeed,
            CommandKind::PwmLinearInThrust,
        ]
        .iter()
        .map(|&kind| CommandMap {
            kind,
            w_min: 50.0,
            w_max: 400.0,
            pwm_min: 1100.0,
            pwm_max: 1900.0,
            ..CommandMap::default()
        })
        .collect()
    }

    #[test]
    fn commands_round_trip_within_the_limits() {
        let mut rng = Lcg(11);
        for map in maps() {
            map.validate().unwrap();
            for _ in 0..200 {
                let w = rng.range(50.0, 400.0);
                let c = map.command_for_speed(w);
                assert!(close(map.target_speed(c), w, 1e-12), "{map:?} {w} {c}");
                let f = 3.13e-5 * w * w;
                assert!(close(map.command_for_thrust(f), c, 1e-12), "{map:?}");
            }
        }
    }

    #[test]
    fn command_maps_have_the_documented_shape() {
        let [thrust, speed, throttle, pwm_speed, pwm_thrust] = maps().try_into().unwrap();
        let b = 3.13e-5;
        // Thrust (N) -> sqrt(f/b), clamped.
        assert!(close(thrust.target_speed(b * 200.0 * 200.0), 200.0, 1e-14));
        assert_eq!(thrust.target_speed(-1.0), 50.0);
        assert_eq!(thrust.target_speed(1e3), 400.0);
        assert_eq!(speed.target_speed(10.0), 50.0);
        assert_eq!(speed.target_speed(123.0), 123.0);
        // Throttle and PWM-in-speed: linear in speed.
        assert_eq!(throttle.target_speed(0.5), 225.0);
        assert_eq!(throttle.target_speed(2.0), 400.0);
        assert_eq!(pwm_speed.target_speed(1500.0), 225.0);
        assert_eq!(pwm_speed.target_speed(900.0), 50.0);
        // PWM-in-thrust: the mid pulse gives the mean of the thrust limits.
        let w = pwm_thrust.target_speed(1500.0);
        let f_mid = 0.5 * b * (50.0f64.powi(2) + 400.0f64.powi(2));
        assert!(close(b * w * w, f_mid, 1e-14));
        assert_eq!(pwm_thrust.target_speed(2500.0), 400.0);
        let bad = CommandMap {
            w_max: 10.0,
            w_min: 20.0,
            ..CommandMap::default()
        };
        assert!(bad.validate().is_err());
    }

    /// RK4 on the motor ODE with small steps against the closed form.
    fn rk4_motor(motor: &Motor, w0: f64, target: f64, t_end: f64, steps: usize) -> f64 {
        let h = t_end / steps as f64;
        let mut w = w0;
        for _ in 0..steps {
            let k1 = motor.derivative(w, target);
            let k2 = motor.derivative(w + 0.5 * h * k1, target);
            let k3 = motor.derivative(w + 0.5 * h * k2, target);
            let k4 = motor.derivative(w + h * k3, target);
            w += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        w
    }

    #[test]
    fn motor_steps_follow_the_first_order_response() {
        let motor = Motor {
            tau_up: 0.02,
            tau_down: 0.05,
        };
        motor.validate().unwrap();
        for t in [0.005, 0.02, 0.1] {
            // Step up from 0 to 1: 1 - exp(-t/tau_up).
            let w = rk4_motor(&motor, 0.0, 1.0, t, 2000);
            let exact = 1.0 - (-t / 0.02f64).exp();
            assert!((w - exact).abs() < 1e-12, "{t}: {w} vs {exact}");
            assert!((motor.advance(0.0, 1.0, t) - exact).abs() < 1e-15);
            // Step down from 1 to 0: exp(-t/tau_down), the slower constant.
            let w = rk4_motor(&motor, 1.0, 0.0, t, 2000);
            let exact = (-t / 0.05f64).exp();
            assert!((w - exact).abs() < 1e-12, "{t}: {w} vs {exact}");
            assert!((motor.advance(1.0, 0.0, t) - exact).abs() < 1e-15);
        }
        assert_eq!(Motor::default().advance(3.0, 7.0, 1e-3), 7.0);
        assert!(
            Motor {
                tau_up: -1.0,
                tau_down: 0.0
            }
            .validate()
            .is_err()
        );
    }
}
