//! Whether an equilibrium of the platform with catenary cables is stable
//! (issue 12, item 3), and the pose helpers that a forward solve reports
//! with it: angles brought to their principal ranges and the distance moved
//! from the start.
//!
//! The cables (elastic catenaries of fixed unstretched lengths) and gravity
//! are conservative: the platform's potential energy `U(x)` over the pose
//! `x = (position, roll, pitch, yaw)` has the residual wrench `r(x)` (force
//! and moment about Q on the platform, world frame) as its generalised force
//! through the twist map `J = diag(I, E)`, `ω = E·(roll′, pitch′, yaw′)`.
//! At an equilibrium (`r = 0`) its Hessian is therefore
//! `K = −Jᵀ·∂r/∂x`, symmetric; the equilibrium is stable when `K` is
//! positive definite. `∂r/∂x` is taken by central differences; `K` is
//! symmetrised and scaled by its diagonal (a congruence: the sign of its
//! eigenvalues does not change) so that the smallest eigenvalue compares
//! stiffnesses of different units. A floating-point diagnosis, not a proof.

use super::CableError;
use crate::interval::rotation_matrix_f64;
use crate::robot::Pose;
use nalgebra::{Matrix3, Matrix6, SymmetricEigen};

/// How an equilibrium responds to a small displacement.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stability {
    /// Every small displacement raises the energy: the platform returns.
    Stable,
    /// Some small displacement lowers it: the platform would leave.
    Unstable,
    /// Neither is clear at the differences' accuracy (a flat direction).
    Marginal,
}

impl Stability {
    /// `stable`, `unstable` or `marginal`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Stability::Stable => "stable",
            Stability::Unstable => "unstable",
            Stability::Marginal => "marginal",
        }
    }
}

/// The stability of an equilibrium and its softest direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StabilityReport {
    /// The verdict.
    pub stability: Stability,
    /// The smallest eigenvalue of the diagonally scaled stiffness
    /// (dimensionless; 1 when the pose coordinates are uncoupled).
    pub smallest_scaled_stiffness: f64,
}

/// Below this size the scaled eigenvalue is within the differences' noise.
const MARGIN: f64 = 1e-6;

/// The stability at `pose` of the equilibrium whose residual wrench is
/// `residual(pose)` (N, N·m about Q).
///
/// # Errors
///
/// The residual's own errors (a cable that cannot be solved near the pose).
pub fn stability(
    pose: Pose,
    residual: &dyn Fn(Pose) -> Result<[f64; 6], CableError>,
) -> Result<StabilityReport, CableError> {
    let mut jacobian = Matrix6::<f64>::zeros();
    for d in 0..6 {
        let h = if d < 3 { 1e-6 } else { 1e-7 };
        let (mut plus, mut minus) = (pose, pose);
        plus[d] += h;
        minus[d] -= h;
        let (rp, rm) = (residual(plus)?, residual(minus)?);
        for k in 0..6 {
            jacobian[(k, d)] = (rp[k] - rm[k]) / (2.0 * h);
        }
    }
    let e = angular_velocity_map([pose[3], pose[4], pose[5]]);
    let mut twist = Matrix6::<f64>::identity();
    twist.fixed_view_mut::<3, 3>(3, 3).copy_from(&e);
    let k = -(twist.transpose() * jacobian);
    let symmetric = 0.5 * (k + k.transpose());
    let scale: Vec<f64> = (0..6)
        .map(|i| 1.0 / symmetric[(i, i)].abs().max(f64::MIN_POSITIVE).sqrt())
        .collect();
    let scaled = Matrix6::from_fn(|i, j| symmetric[(i, j)] * scale[i] * scale[j]);
    let smallest = SymmetricEigen::new(scaled)
        .eigenvalues
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let stability = if !smallest.is_finite() {
        Stability::Marginal
    } else if smallest > MARGIN {
        Stability::Stable
    } else if smallest < -MARGIN {
        Stability::Unstable
    } else {
        Stability::Marginal
    };
    Ok(StabilityReport {
        stability,
        smallest_scaled_stiffness: smallest,
    })
}

/// `E` with `ω = E·(roll′, pitch′, yaw′)` for `R = Rz(yaw)·Ry(pitch)·Rx(roll)`:
/// the columns `Rz·Ry·x`, `Rz·y`, `z`.
fn angular_velocity_map([_, pitch, yaw]: [f64; 3]) -> Matrix3<f64> {
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    Matrix3::new(cy * cp, -sy, 0.0, sy * cp, cy, 0.0, -sp, 0.0, 1.0)
}

/// The same orientation with pitch in `[−π/2, π/2]` and roll and yaw in
/// `(−π, π]`: `(roll, pitch, yaw)` and `(roll + π, π − pitch, yaw + π)` give
/// the same rotation.
#[must_use]
pub fn principal_angles(pose: Pose) -> Pose {
    use std::f64::consts::{PI, TAU};
    let wrap = |a: f64| {
        let b = a.rem_euclid(TAU);
        if b > PI {
            b - TAU
        } else {
            b
        }
    };
    let (mut roll, mut pitch, mut yaw) = (pose[3], wrap(pose[4]), pose[5]);
    if pitch.abs() > PI / 2.0 {
        pitch = wrap(PI - pitch);
        roll += PI;
        yaw += PI;
    }
    [pose[0], pose[1], pose[2], wrap(roll), pitch, wrap(yaw)]
}

/// How far `to` lies from `from`: the distance between their positions (m)
/// and the angle of the rotation between their orientations (rad, in
/// `[0, π]`).
#[must_use]
pub fn pose_distance(from: Pose, to: Pose) -> [f64; 2] {
    let (a, b) = (
        rotation_matrix_f64([from[3], from[4], from[5]]),
        rotation_matrix_f64([to[3], to[4], to[5]]),
    );
    // trace(Aᵀ·B) = 1 + 2·cos θ.
    let trace: f64 = (0..3)
        .map(|i| (0..3).map(|k| a[k][i] * b[k][i]).sum::<f64>())
        .sum();
    let angle = (0.5 * (trace - 1.0)).clamp(-1.0, 1.0).acos();
    let moved = (0..3)
        .map(|k| (to[k] - from[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    [moved, angle]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn principal_angles_keep_the_rotation() {
        for pose in [
            [0.0, 0.0, 0.0, 0.1, 2.0, -0.3],
            [0.0, 0.0, 0.0, 7.0, -2.5, 4.0],
            [0.0, 0.0, 0.0, -3.1, 1.5, 3.2],
        ] {
            let p = principal_angles(pose);
            assert!(p[4].abs() <= std::f64::consts::FRAC_PI_2);
            assert!(p[3].abs() <= std::f64::consts::PI && p[5].abs() <= std::f64::consts::PI);
            assert!(pose_distance(pose, p)[1] < 1e-7, "{pose:?} → {p:?}");
        }
        let d = pose_distance([0.0; 6], [3.0, 4.0, 0.0, 0.0, 0.0, 0.5]);
        assert!((d[0] - 5.0).abs() < 1e-15 && (d[1] - 0.5).abs() < 1e-12);
    }

    /// A platform of weight 10 N hanging from a spring of 100 N/m (stable),
    /// and the same standing on a compressed spring (unstable: it buckles
    /// sideways), the orientation held by torsion springs.
    #[test]
    fn a_pendulum_and_an_inverted_one() {
        let residual = |up: bool| {
            move |x: Pose| -> Result<[f64; 6], CableError> {
                let (anchor, rest) = if up { (-1.0, 1.1) } else { (1.0, 0.9) };
                // Spring from the platform origin to (0, 0, anchor).
                let d = [-x[0], -x[1], anchor - x[2]];
                let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                let t = 100.0 * (l - rest);
                let f = [t * d[0] / l, t * d[1] / l, t * d[2] / l - 10.0];
                // Weight at the centre of mass (0, 0, −0.1) in the platform frame.
                let r = rotation_matrix_f64([x[3], x[4], x[5]]);
                let c = [0, 1, 2].map(|i| -0.1 * r[i][2]);
                let m = [c[1] * -10.0, -c[0] * -10.0, 0.0];
                // A torsion spring about every axis keeps the orientation.
                Ok([f[0], f[1], f[2], m[0] - x[3], m[1] - x[4], -x[5]])
            }
        };
        let s = stability([0.0; 6], &residual(false)).unwrap();
        assert_eq!(s.stability, Stability::Stable, "{s:?}");
        let s = stability([0.0; 6], &residual(true)).unwrap();
        assert_eq!(s.stability, Stability::Unstable, "{s:?}");
    }
}
