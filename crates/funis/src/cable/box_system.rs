//! The equilibrium of the platform over a pose box as a linear system in
//! `x = (T*, s) ≥ 0` with interval columns (the module documentation of
//! `weak_configurations`), and the polytope of its solutions (Oettli–Prager),
//! whose `T*` bounds verified LPs give.

use super::CableError;
use crate::interval::{IVec3, Interval};
use crate::robot::{orientation, position, CableModel, Robot};
use crate::statics::{
    star_column, verified_lower_bound, weight_wrench_enclosure, BoxFrame, WeightTerm,
};
use nalgebra::DMatrix;

/// One cable's data over the box.
pub(crate) struct BoxCable {
    pub span: Interval,
    pub rise: Interval,
    pub chord: Interval,
    pub weight_per_length: Interval,
    pub stiffness: Option<Interval>,
    pub max_length: f64,
    pub min_tension: f64,
    pub max_tension: f64,
}

impl BoxCable {
    /// `[0, w·length_max]`: the cable's weight, and the first bound of `s`.
    pub(crate) fn weight_range(&self) -> Interval {
        Interval::new(
            0.0,
            (self.weight_per_length * Interval::point(self.max_length)).hi(),
        )
    }
}

/// The linear system of the module documentation, as `G·x ≤ h`.
pub(crate) struct Polytope {
    pub(crate) g: DMatrix<f64>,
    pub(crate) h: Vec<f64>,
    m: usize,
}

impl Polytope {
    /// Rigorous bounds of every `T*_i` within `limits` (`T*` then `s`), or
    /// `None` when the polytope is proven empty.
    pub(crate) fn enclose(&self, limits: &[(f64, f64)]) -> Option<Vec<Interval>> {
        if !consistent(limits) {
            return None;
        }
        let n = limits.len();
        let mut out = Vec::with_capacity(self.m);
        for i in 0..self.m {
            let mut c = vec![0.0; n];
            c[i] = 1.0;
            let lo = verified_lower_bound(&self.g, &self.h, limits, &c).max(limits[i].0);
            c[i] = -1.0;
            let hi = (-verified_lower_bound(&self.g, &self.h, limits, &c)).min(limits[i].1);
            if lo > hi {
                return None;
            }
            out.push(Interval::new(lo, hi));
        }
        Some(out)
    }
}

/// Each cable's data over the box, `qb[i]` its attachment point rotated
/// over the box and `q` the position box.
fn box_cables(robot: &Robot, q: IVec3, qb: &[IVec3]) -> Result<Vec<BoxCable>, CableError> {
    let gv = robot.gravity;
    let along_z = gv[0].lo() == 0.0 && gv[0].hi() == 0.0 && gv[1].lo() == 0.0 && gv[1].hi() == 0.0;
    if !along_z || gv[2].hi() >= 0.0 {
        return Err(CableError::InvalidArgument(format!(
            "the catenary model needs gravity along −z, found {gv:?}"
        )));
    }
    let g = -gv[2];
    Ok(robot
        .cables
        .iter()
        .zip(qb)
        .map(|(c, qb)| {
            let d = q + *qb - c.exit_point;
            let span = (d[0].sqr() + d[1].sqr()).sqrt();
            let max_tension = c
                .tension_max
                .or(c.breaking_load)
                .map_or(f64::INFINITY, Interval::hi);
            BoxCable {
                span,
                rise: d[2],
                chord: d.norm_squared().sqrt(),
                weight_per_length: match robot.cable_model {
                    CableModel::Elastic => Interval::ZERO,
                    _ => c.linear_mass.map_or(Interval::ZERO, |mu| mu * g),
                },
                stiffness: c.axial_stiffness,
                max_length: c.length_max.hi(),
                min_tension: c.tension_min.map_or(0.0, |t| t.lo().max(0.0)),
                max_tension,
            }
        })
        .collect())
}

/// The equilibrium over a pose box as the linear system of the module
/// documentation: `A·x = b` with `x = (T*, s)`, its interval columns, and
/// the polytope of its solutions.
pub(crate) struct BoxSystem {
    pub cables: Vec<BoxCable>,
    /// Columns of `A`: the `T*_i` ones, then the `s_i` ones.
    pub columns: Vec<[Interval; 6]>,
    /// `b = −(w_weight + w_applied)`.
    pub rhs: Vec<Interval>,
    pub polytope: Polytope,
}

impl BoxSystem {
    pub(crate) fn new(
        robot: &Robot,
        region: &[Interval],
        applied: &[Interval; 6],
    ) -> Result<BoxSystem, CableError> {
        if region.len() < 6 {
            return Err(CableError::InvalidArgument(format!(
                "a pose box has 6 sides (x, y, z, roll, pitch, yaw), found {}",
                region.len()
            )));
        }
        // Each attachment point rotated once, for the chords, the star
        // columns (as `star_wrench_matrix` makes them) and the shares'.
        let rotations = orientation(region);
        let q = position(region);
        let qbs: Vec<IVec3> = robot
            .cables
            .iter()
            .map(|c| rotations.rotate(&c.platform_point))
            .collect();
        let cables = box_cables(robot, q, &qbs)?;
        let m = cables.len();
        let weight = weight_wrench_enclosure(robot, region);
        let mut columns: Vec<[Interval; 6]> = robot
            .cables
            .iter()
            .zip(&qbs)
            .map(|(c, qb)| star_column(&c.exit_point, q, qb))
            .collect();
        for qb in &qbs {
            columns.push([
                Interval::ZERO,
                Interval::ZERO,
                -Interval::ONE,
                -qb[1],
                qb[0],
                Interval::ZERO,
            ]);
        }
        let rhs: Vec<Interval> = (0..6).map(|k| -(weight[k] + applied[k])).collect();
        let polytope = Polytope {
            g: DMatrix::from_fn(12, 2 * m, |r, j| {
                if r < 6 {
                    columns[j][r].lo()
                } else {
                    -columns[j][r - 6].hi()
                }
            }),
            h: (0..12)
                .map(|r| if r < 6 { rhs[r].hi() } else { -rhs[r - 6].lo() })
                .collect(),
            m,
        };
        Ok(BoxSystem {
            cables,
            columns,
            rhs,
            polytope,
        })
    }
}

/// Whether every limit has `lo ≤ hi`.
pub(crate) fn consistent(limits: &[(f64, f64)]) -> bool {
    limits.iter().all(|l| l.0 <= l.1)
}

/// The mean-value enclosure over `frame`'s box of `C·(Σ_i t_i·c_i + Σ_i
/// ŝ_i·n_i + w_weight + w_applied)` (`crate::statics::BoxFrame::centred_residual`),
/// the vertical shares `ŝ` (N) taken as point weights at the attachment
/// points, merged into the platform's weight.
pub(crate) fn shares_residual(
    frame: &BoxFrame,
    robot: &Robot,
    s_hat: &[f64],
    t: &[f64],
    applied: &[Interval; 6],
    c: &[[f64; 6]; 6],
) -> [Interval; 6] {
    frame.centred_residual(
        &with_shares(robot, s_hat),
        t,
        &[],
        WeightTerm::Weight,
        applied,
        c,
    )
}

/// `robot` with the vertical shares `s` (N) as point weights at the
/// attachment points, merged into the platform's weight.
fn with_shares(robot: &Robot, s: &[f64]) -> Robot {
    let g = -robot.gravity[2];
    let masses: Vec<Interval> = s.iter().map(|&x| Interval::point(x) / g).collect();
    let p = &robot.platform;
    let total = masses.iter().fold(p.mass, |acc, &m| acc + m);
    let mut moment = IVec3(p.centre_of_mass.0.map(|x| x * p.mass));
    for (c, &m) in robot.cables.iter().zip(&masses) {
        for k in 0..3 {
            moment[k] += c.platform_point[k] * m;
        }
    }
    let mut out = robot.clone();
    out.platform.mass = total;
    out.platform.centre_of_mass = IVec3(moment.0.map(|x| x / total));
    out
}
