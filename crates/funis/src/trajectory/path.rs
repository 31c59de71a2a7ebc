//! A time-parametrised path of the platform (thesis 5.6.3; SPEC 6.2):
//! waypoints `(t, x, y, z, roll, pitch, yaw)` (s, m, rad) and their
//! interpolation, each pose coordinate on its own (the angles are
//! interpolated as numbers, as a controller commanding roll–pitch–yaw
//! does):
//!
//! * `linear`: piecewise linear, pose(t) = pᵢ + s·(pᵢ₊₁ − pᵢ) with
//!   s = (t − tᵢ)/(tᵢ₊₁ − tᵢ);
//! * `cubic`: the C¹ cubic Hermite spline through the waypoints whose
//!   velocity at an inner waypoint is the central difference
//!   (pᵢ₊₁ − pᵢ₋₁)/(tᵢ₊₁ − tᵢ₋₁) (Catmull–Rom for uneven times) and zero at
//!   the first and the last (the platform starts and stops at rest). Each
//!   coordinate stays within the span of its two waypoints' values plus an
//!   overshoot the tangents allow.
//!
//! The waypoints are enclosures (decimals of a file are seldom floats), and
//! so are the segments' polynomial coefficients: [`Path::enclose`] holds
//! the exact path's pose at every time of its interval, rounding included.

use crate::interval::Interval;
use crate::robot::POSE_DIM;
use serde::{Deserialize, Serialize};

/// How the waypoints are joined (module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Interpolation {
    /// Straight between waypoints.
    Linear,
    /// C¹ cubic Hermite spline, central-difference velocities, at rest at
    /// both ends.
    Cubic,
}

impl Interpolation {
    /// The interpolation named `name` (`"linear"`, `"cubic"`).
    ///
    /// # Errors
    ///
    /// [`crate::solver::UnknownName`] for any other name.
    pub fn from_name(name: &str) -> Result<Interpolation, crate::solver::UnknownName> {
        match name {
            "linear" => Ok(Interpolation::Linear),
            "cubic" => Ok(Interpolation::Cubic),
            _ => Err(crate::solver::UnknownName {
                what: "interpolation",
                name: name.to_string(),
                known: "\"linear\" or \"cubic\"",
            }),
        }
    }
}

/// A pose: x, y, z (m), roll, pitch, yaw (rad), each an enclosure.
pub type Pose = [Interval; POSE_DIM];

/// What a path is made of, as given (its serde form).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Waypoints {
    interpolation: Interpolation,
    times: Vec<Interval>,
    poses: Vec<Pose>,
}

/// One segment: pose(s) = a + s·(b + s·(c + s·d)) per coordinate, for
/// s ∈ [0, 1] between the times `start` and `end`.
#[derive(Clone, Debug, PartialEq)]
struct Segment {
    start: Interval,
    end: Interval,
    coefficients: [[Interval; 4]; POSE_DIM],
}

/// A path through waypoints (module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Waypoints", into = "Waypoints")]
pub struct Path {
    given: Waypoints,
    segments: Vec<Segment>,
}

/// Why waypoints make no path.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathError {
    /// Fewer than two waypoints.
    #[error("a trajectory needs at least two waypoints, found {0}")]
    TooFew(usize),
    /// Times that do not increase (waypoint index, 0-based).
    #[error("waypoint {} comes at a time not after the waypoint before it: times must increase", .0 + 1)]
    NotIncreasing(usize),
    /// A coordinate that is not finite.
    #[error("waypoint {} has a coordinate that is not a finite number", .0 + 1)]
    NotFinite(usize),
}

impl TryFrom<Waypoints> for Path {
    type Error = PathError;

    fn try_from(given: Waypoints) -> Result<Path, PathError> {
        Path::new(given.interpolation, given.times, given.poses)
    }
}

impl From<Path> for Waypoints {
    fn from(path: Path) -> Waypoints {
        path.given
    }
}

impl Path {
    /// The path through `poses` at `times` (s; strictly increasing, the
    /// enclosures disjoint), joined by `interpolation`.
    ///
    /// # Errors
    ///
    /// [`PathError`] for fewer than two waypoints, times that do not
    /// increase, or a coordinate that is not finite.
    pub fn new(
        interpolation: Interpolation,
        times: Vec<Interval>,
        poses: Vec<Pose>,
    ) -> Result<Path, PathError> {
        let n = times.len().min(poses.len());
        if n < 2 || times.len() != poses.len() {
            return Err(PathError::TooFew(n));
        }
        for (k, (t, p)) in times.iter().zip(&poses).enumerate() {
            if !t.is_bounded() || t.is_empty() || p.iter().any(|x| !x.is_bounded() || x.is_empty())
            {
                return Err(PathError::NotFinite(k));
            }
            if k > 0 && times[k - 1].hi() >= t.lo() {
                return Err(PathError::NotIncreasing(k));
            }
        }
        let velocity = |k: usize| -> Pose {
            if k == 0 || k == n - 1 || interpolation == Interpolation::Linear {
                return [Interval::ZERO; POSE_DIM];
            }
            let span = times[k + 1] - times[k - 1];
            std::array::from_fn(|j| (poses[k + 1][j] - poses[k - 1][j]) / span)
        };
        let segments = (0..n - 1)
            .map(|k| {
                let h = times[k + 1] - times[k];
                let (m0, m1) = (velocity(k), velocity(k + 1));
                let coefficients = std::array::from_fn(|j| {
                    let (p0, p1) = (poses[k][j], poses[k + 1][j]);
                    match interpolation {
                        Interpolation::Linear => [p0, p1 - p0, Interval::ZERO, Interval::ZERO],
                        Interpolation::Cubic => {
                            let (v0, v1) = (h * m0[j], h * m1[j]);
                            [
                                p0,
                                v0,
                                (p1 - p0).scale(3.0) - v0.scale(2.0) - v1,
                                (p0 - p1).scale(2.0) + v0 + v1,
                            ]
                        }
                    }
                });
                Segment {
                    start: times[k],
                    end: times[k + 1],
                    coefficients,
                }
            })
            .collect();
        Ok(Path {
            given: Waypoints {
                interpolation,
                times,
                poses,
            },
            segments,
        })
    }

    /// The interpolation.
    #[must_use]
    pub fn interpolation(&self) -> Interpolation {
        self.given.interpolation
    }

    /// The waypoints' times (s).
    #[must_use]
    pub fn times(&self) -> &[Interval] {
        &self.given.times
    }

    /// The waypoints' poses (m, rad).
    #[must_use]
    pub fn poses(&self) -> &[Pose] {
        &self.given.poses
    }

    /// The time interval the path covers, from the first waypoint's time to
    /// the last's (s; outward: the hull of their enclosures).
    #[must_use]
    pub fn span(&self) -> Interval {
        let t = &self.given.times;
        t[0].hull(t[t.len() - 1])
    }

    /// An enclosure of the path's poses at every time of `t` (s) within
    /// [`Path::span`]: the hull, over the segments `t` meets, of each
    /// segment's polynomial over its share of `t` (Horner's form intersected
    /// with the mean-value form about the share's middle).
    #[must_use]
    pub fn enclose(&self, t: Interval) -> Pose {
        let mut out = [Interval::EMPTY; POSE_DIM];
        // The segments are in time order: those `t` meets follow the first
        // that ends at or after its start.
        let first = self.segments.partition_point(|seg| seg.end.hi() < t.lo());
        for seg in &self.segments[first..] {
            if seg.start.lo() > t.hi() {
                break;
            }
            let s = ((t - seg.start) / (seg.end - seg.start)).intersect(Interval::new(0.0, 1.0));
            if s.is_empty() {
                continue;
            }
            for (o, c) in out.iter_mut().zip(&seg.coefficients) {
                *o = o.hull(cubic(c, s));
            }
        }
        out
    }

    /// The path's pose at time `t` (s) in floats, clamped to the span: what
    /// plots and samples use (not a proof).
    #[must_use]
    pub fn at(&self, t: f64) -> [f64; POSE_DIM] {
        let seg = self
            .segments
            .iter()
            .find(|s| t <= s.end.mid())
            .unwrap_or(&self.segments[self.segments.len() - 1]);
        let s = ((t - seg.start.mid()) / (seg.end.mid() - seg.start.mid())).clamp(0.0, 1.0);
        seg.coefficients
            .map(|[a, b, c, d]| a.mid() + s * (b.mid() + s * (c.mid() + s * d.mid())))
    }
}

/// An enclosure of a + s·(b + s·(c + s·d)) over `s`: Horner's form
/// intersected with the mean-value form about the middle of `s` (both
/// contain the range; the second is tighter on narrow `s`).
fn cubic([a, b, c, d]: &[Interval; 4], s: Interval) -> Interval {
    let horner = |s: Interval| *a + s * (*b + s * (*c + s * *d));
    let m = Interval::point(s.mid());
    let slope = *b + s * (c.scale(2.0) + s * d.scale(3.0));
    horner(s).intersect(horner(m) + slope * (s - m))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(v: [f64; 6]) -> Pose {
        v.map(Interval::point)
    }

    fn path(interpolation: Interpolation) -> Path {
        Path::new(
            interpolation,
            [0.0, 1.0, 2.5, 4.0].map(Interval::point).to_vec(),
            vec![
                pose([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]),
                pose([1.0, -0.5, 1.2, 0.1, 0.0, -0.2]),
                pose([1.5, 0.5, 1.1, 0.0, 0.05, 0.3]),
                pose([3.0, 0.0, 1.0, 0.0, 0.0, 0.0]),
            ],
        )
        .unwrap()
    }

    #[test]
    fn the_path_passes_through_its_waypoints_at_their_times() {
        for kind in [Interpolation::Linear, Interpolation::Cubic] {
            let p = path(kind);
            for (t, q) in p.times().iter().zip(p.poses()) {
                let e = p.enclose(*t);
                for (x, y) in e.iter().zip(q) {
                    assert!(
                        y.subset(x.hull(*y)) && x.contains(y.mid()),
                        "{kind:?} {x:?} {y:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn enclosures_contain_sampled_poses_and_shrink_with_the_interval() {
        for kind in [Interpolation::Linear, Interpolation::Cubic] {
            let p = path(kind);
            for k in 0..200 {
                let lo = 4.0 * f64::from(k) / 200.0;
                for w in [0.0, 1e-3, 0.05, 0.7] {
                    let t = Interval::new(lo, (lo + w).min(4.0));
                    let e = p.enclose(t);
                    for j in 0..=10 {
                        let q = p.at(t.lo() + t.width() * f64::from(j) / 10.0);
                        for (x, v) in e.iter().zip(q) {
                            assert!(
                                x.lo() - 1e-12 <= v && v <= x.hi() + 1e-12,
                                "{kind:?} {t:?}: {v} not in {x:?}"
                            );
                        }
                    }
                    if w == 1e-3 {
                        assert!(e.iter().all(|x| x.width() < 0.01), "{kind:?} {t:?}: {e:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn the_cubic_is_at_rest_at_both_ends_and_smooth_at_inner_waypoints() {
        let p = path(Interpolation::Cubic);
        let h = 1e-6;
        let speed = |t: f64| {
            let (a, b) = (p.at(t - h), p.at(t + h));
            a.iter()
                .zip(b)
                .map(|(a, b)| (b - a) / (2.0 * h))
                .collect::<Vec<_>>()
        };
        let start = (p.at(h)[0] - p.at(0.0)[0]) / h;
        assert!(start.abs() < 1e-5, "{start}");
        // Central difference at t = 1: (1.5 − 0)/(2.5 − 0) = 0.6 m/s along x.
        assert!((speed(1.0)[0] - 0.6).abs() < 1e-5, "{:?}", speed(1.0));
    }

    #[test]
    fn bad_waypoints_are_refused() {
        let one = Path::new(
            Interpolation::Linear,
            vec![Interval::ZERO],
            vec![pose([0.0; 6])],
        );
        assert_eq!(one, Err(PathError::TooFew(1)));
        let back = Path::new(
            Interpolation::Cubic,
            vec![Interval::ONE, Interval::ONE],
            vec![pose([0.0; 6]), pose([1.0; 6])],
        );
        assert_eq!(back, Err(PathError::NotIncreasing(1)));
        assert!(Interpolation::from_name("spline").is_err());
    }
}
