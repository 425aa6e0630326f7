//! The car model (eq. 1): a pose, the steering range and one explicit Euler step with the
//! walls of the field.

use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_4;

use super::geometry::{wrap_angle, Point, FIELD};

/// Integration step (s).
pub const DT: f64 = 0.1;
/// Distance between the axles of the car model (eq. 1).
pub const WHEELBASE: f64 = 0.3;
/// Largest steering angle.
pub const MAX_STEER: f64 = FRAC_PI_4;

/// A car's position and heading.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    pub pos: Point,
    /// World-frame heading in `(-pi, pi]`.
    pub heading: f64,
}

impl Pose {
    pub fn new(x: f64, y: f64, heading: f64) -> Pose {
        Pose {
            pos: Point::new(x, y),
            heading: wrap_angle(heading),
        }
    }
}

/// Clip a steering command to the action range; NaN steers straight.
#[inline]
pub fn clip_steer(theta: f64) -> f64 {
    if theta.is_nan() {
        0.0
    } else {
        theta.clamp(-MAX_STEER, MAX_STEER)
    }
}

/// Explicit Euler step of eq. 1, then the walls: position clamped, heading kept.
#[inline]
pub(super) fn move_car(p: &mut Pose, v: f64, steer: f64) {
    let (s, c) = libm::sincos(p.heading);
    (p.pos.x, p.pos.y, p.heading) =
        car_step(p.pos.x, p.pos.y, p.heading, v, steer, s, c, wrap_angle);
}

/// Eq. 1 for a car at `(x, y)` with heading `h` whose sine and cosine are `s` and `c`:
/// the new position and heading, the heading wrapped by `wrap` ([`wrap_angle`], or
/// [`wrap_angle_select`] in a loop over lanes: the same bits). The one place the motion's
/// arithmetic lives (the lane-parallel game of `deception::lanes` calls it too).
#[inline(always)]
pub fn car_step(
    x: f64,
    y: f64,
    h: f64,
    v: f64,
    steer: f64,
    s: f64,
    c: f64,
    wrap: impl Fn(f64) -> f64,
) -> (f64, f64, f64) {
    let theta = clip_steer(steer);
    (
        (x + v * c * DT).clamp(0.0, FIELD),
        (y + v * s * DT).clamp(0.0, FIELD),
        wrap(h + v * theta / WHEELBASE * DT),
    )
}
