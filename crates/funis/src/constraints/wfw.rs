//! The wrench-feasible workspace WFW(T, W) (thesis 5.2.4, eq. 5.6): the poses
//! at which every wrench of a box `W` applied to the platform, plus its
//! weight, is balanced by tensions within `[τ_min, τ_max]`, where a taut
//! heavy cable also needs `τ ≥ μ0·g·ρ` (SPEC 4.3).
//!
//! In the star form (`T_i = τ_i / ‖A_iB_i‖`, [`star_wrench_matrix`]) the
//! cable-weight bound is simply `T_i ≥ μ0·g`, and the tension limits become
//! `τ_min/ρ ≤ T_i ≤ τ_max/ρ`; over a box the length ρ is enclosed, and the
//! limits used are the narrowest ones (for proofs of *inside*) or the widest
//! ones (for proofs of *outside*) over the box. For a fixed pose the balanced
//! wrenches form a convex set, so it suffices to check the vertices of `W`.
//!
//! * **centred check of the whole wrench box** (first, six cables): from the
//!   unique tensions `T̂` at the centre of the box, the correction `d` that balances
//!   every pose, parameter value and wrench of the box is enclosed from the
//!   mean-value form of the residual (`crate::statics::BoxFrame::centred_residual`,
//!   derivatives in the pose and every tolerance); `T̂ + [d]` within the
//!   narrowest limits proves the box inside. Where it is too wide, the same
//!   check runs per vertex of `W`;
//! * **six cables**: the tensions are unique, so their centred enclosure
//!   decides both ways: one tension beyond its widest limits, at the vertex of
//!   `W` that pushes it furthest, proves the box outside. On the thesis6 jobs
//!   (surveyed and with the thesis's tolerances, boxes of 0.05–0.8 m) the
//!   older tests below decided no further box with six cables, at 2–3× the
//!   time, so they run for redundant robots only;
//! * **feasible everywhere** (more than six cables) — with fewer than 2⁶
//!   vertices, each vertex on its own: float tensions at the centre (moved
//!   affinely with the wrench from the centre's, else a float LP with the
//!   largest margin inside the limits); six pivoted columns are solved for
//!   with the others fixed at `T̂_N` ([`enclose_solutions`]) and by the
//!   centred form; enclosures within the narrowest limits prove a solution
//!   for every pose and parameter value of the box. Otherwise, or if that
//!   fails, Rohn's 2⁶ vertex systems of `[W*]·T = −[w_weight] − W`
//!   ([`strongly_feasible`]) decide for the whole wrench box at once (exact
//!   for the interval system);
//! * **a box's last chance** (at ε, [`Constraint::evaluate_last`]): the 2⁶
//!   vertices one by one as above, and for a vertex these do not prove, the
//!   non-basic tensions affine in the pose, fitted at the box's centre and
//!   its 2⁶ corners ([`sloped_check`]). On CoGiRo's wfw job this decides
//!   the 0.05 % of the volume Rohn's systems left undetermined (the job
//!   becomes valid);
//! * **infeasible everywhere** — a float LP finds `y` maximising
//!   `y·b − Σ_i max(T_min,i·(y·c_i), T_max,i·(y·c_i))`; a positive value of this
//!   quantity, evaluated over the box in interval arithmetic with the widest
//!   limits, proves that no tensions within the limits balance that vertex
//!   (bounded-variable Farkas lemma), so the box is outside.
//!
//! The box is inside if every vertex is feasible everywhere, outside if one
//! vertex is infeasible everywhere. A cheap necessary test runs first: the
//! wrench box must lie within the interval enclosure of the balanceable
//! wrenches (thesis 5.5.4). The control-solution test (eq. 5.18) is not
//! used: as written it asks for *some* matrix of the box to balance each
//! wrench, which proves nothing for every pose. The tolerance-solution test
//! (eq. 5.19–5.20) is not implemented: it decides only when the whole box of
//! admissible tensions maps inside the wrench box for every matrix, i.e.
//! when the task asks for more than the cables can ever produce. Every test is
//! sufficient only.

use crate::interval::Interval;
use crate::robot::Robot;
use crate::solver::{Constraint, Verdict};
use crate::statics::{
    bounded_farkas, centred_solution, centred_tensions, certificate_dot, column_dot, column_length,
    first_unproven_vertex, fitting_poses, is_point_mass, newton_guess, nominal_star_matrix,
    nominal_weight_wrench, pseudo_inverse, sloped_check, square_solution, tension_margin,
    verify_centred_within, verify_interior_within, weight_dot, BoxFrame, BoxStatics, PointSystem,
    ResidualOf, SlopedScale, WeightTerm, BASIS_WEIGHTS, GUIDE_EPS,
};
use nalgebra::DMatrix;
use std::cell::OnceCell;

/// The largest margin (N/m of star tension) a sloped guess seeks: beyond,
/// no check gains.
const MAX_MARGIN: f64 = 1e6;

/// `(lo, hi)` limits of each `T_i`.
type Limits = Vec<(f64, f64)>;

/// WFW over pose boxes (see the module documentation).
pub struct WrenchFeasible {
    robot: Robot,
    wrench: [Interval; 6],
    cable_weight: Vec<Interval>,
    /// A point mass asked to balance applied moments (see
    /// [`WrenchFeasible::new`]): outside everywhere.
    unbalanced_moments: bool,
}

impl WrenchFeasible {
    /// WFW of `robot` for the applied wrench box `wrench` (N and N·m about
    /// the platform origin, world frame), the platform's weight included.
    /// Tension limits default to `[0, ∞)` where the robot gives none.
    ///
    /// The cables of a point mass (every platform point exactly its origin)
    /// exert no moment at any pose, so its moment rows read `weight moment +
    /// applied moment = 0`: a moment component of the wrench box of non-zero
    /// width, or a non-zero one with the centre of mass at the origin (no
    /// weight moment), is balanced at no pose — every box is outside.
    #[must_use]
    pub fn new(robot: &Robot, wrench: [Interval; 6]) -> WrenchFeasible {
        let centred_mass = robot
            .platform
            .centre_of_mass
            .0
            .iter()
            .all(|x| *x == Interval::ZERO);
        let unbalanced_moments = is_point_mass(robot)
            && wrench[3..]
                .iter()
                .any(|w| w.lo() < w.hi() || (centred_mass && *w != Interval::ZERO));
        let g = robot.gravity.norm_squared().sqrt();
        let cable_weight = robot
            .cables
            .iter()
            .map(|c| c.linear_mass.map_or(Interval::ZERO, |mu| mu * g))
            .collect();
        WrenchFeasible {
            robot: robot.clone(),
            wrench,
            cable_weight,
            unbalanced_moments,
        }
    }

    /// The limits of `T_i`: `(narrowest, widest)` over the box, each as
    /// `(lo, hi)` floats (∞ for no upper limit).
    fn limits(&self, columns: &[[Interval; 6]]) -> (Limits, Limits) {
        let mut narrow = Vec::new();
        let mut wide = Vec::new();
        for ((c, cable), weight) in columns
            .iter()
            .zip(&self.robot.cables)
            .zip(&self.cable_weight)
        {
            let length = column_length(c);
            let tmin = cable
                .tension_min
                .unwrap_or(Interval::ZERO)
                .max(Interval::ZERO)
                / length;
            let (n_hi, w_hi) = match cable.tension_max {
                Some(t) => {
                    let q = t / length;
                    (q.lo(), q.hi())
                }
                None => (f64::INFINITY, f64::INFINITY),
            };
            narrow.push((tmin.hi().max(weight.hi()), n_hi));
            wide.push((tmin.lo().max(weight.lo()).max(0.0), w_hi));
        }
        (narrow, wide)
    }

    /// The cheap necessary test (thesis 5.5.4): every applied wrench lies in
    /// the enclosure of the balanceable ones, `−[w_weight] − Σ_i [c_i]·[lo_i,
    /// hi_i]` (widest limits), component by component. If a component of the
    /// wrench box sticks out, the wrenches there are balanced at no pose of
    /// the box.
    fn within_reach(
        &self,
        columns: &[[Interval; 6]],
        weight: &[Interval; 6],
        wide: &[(f64, f64)],
    ) -> bool {
        // A cable whose widest limits are empty (its weight or tension_min
        // above its tension_max everywhere in the box) balances nothing.
        if wide.iter().any(|&(lo, hi)| lo > hi) {
            return false;
        }
        (0..6).all(|k| {
            let mut reach = -weight[k];
            for (c, &(lo, hi)) in columns.iter().zip(wide) {
                let range = if hi.is_finite() {
                    Interval::new(lo, hi)
                } else {
                    Interval::new(lo, f64::INFINITY)
                };
                if c[k] != Interval::ZERO {
                    reach -= c[k] * range;
                }
            }
            self.wrench[k].subset(reach)
        })
    }

    /// With six cables the tensions are unique: the box is outside if, for
    /// one wrench vertex, the centred enclosure of one tension lies beyond
    /// its widest limits. For each tension and bound, the vertex tried is the
    /// one that pushes that tension furthest (`T = −W⁻¹·(w_weight + w)` is
    /// linear in `w`), if the float tensions at the centre already cross it.
    fn unique_tensions_outside(
        &self,
        region: &[Interval],
        columns: &[[Interval; 6]],
        weight: &[Interval; 6],
        mid: &DMatrix<f64>,
        wide: &[(f64, f64)],
    ) -> bool {
        let Some(inverse) = mid.clone().try_inverse() else {
            return false;
        };
        for (k, &(lo, hi)) in wide.iter().enumerate() {
            for low in [true, false] {
                if !low && !hi.is_finite() {
                    continue;
                }
                // T_k decreases with w_j where (W⁻¹)_kj > 0.
                let vertex: [f64; 6] = std::array::from_fn(|j| {
                    if (inverse[(k, j)] > 0.0) == low {
                        self.wrench[j].hi()
                    } else {
                        self.wrench[j].lo()
                    }
                });
                let rhs: [Interval; 6] =
                    std::array::from_fn(|j| -(weight[j] + Interval::point(vertex[j])));
                let Some(t) = square_solution(mid, &rhs.map(Interval::mid)) else {
                    return false;
                };
                if (low && t[k] >= lo) || (!low && t[k] <= hi) {
                    continue;
                }
                let of = ResidualOf {
                    robot: &self.robot,
                    region,
                    weight: WeightTerm::Weight,
                    applied: vertex.map(Interval::point),
                };
                let beyond = |t: &[Interval]| t[k].hi() < lo || t[k].lo() > hi;
                if centred_tensions(&of, columns, &rhs, mid, &t, beyond).is_some_and(|t| beyond(&t))
                {
                    return true;
                }
            }
        }
        false
    }

    /// Whether each vertex of the applied wrench box (of `vertices`) is
    /// balanced over the box within the `narrow` limits. The float tensions
    /// tried for a vertex `v`: with more than six cables, first the centre's
    /// moved affinely with the wrench, `T̂(v) = T̂(ŵ) − M⁺·(v − ŵ)` (`M⁺` the
    /// midpoint matrix's pseudo-inverse; no LP per vertex) where they are
    /// within the limits ([`newton_guess`]), then the vertex's own
    /// ([`WrenchFeasible::vertex_guess`]); with `sloped` (a box's last
    /// chance) and more than six cables, then tensions affine in the pose
    /// ([`WrenchFeasible::vertex_sloped`]).
    fn every_vertex(
        &self,
        region: &[Interval],
        statics: &BoxStatics,
        narrow: &[(f64, f64)],
        vertices: &[[f64; 6]],
        sloped: bool,
    ) -> bool {
        let centre: [f64; 6] = std::array::from_fn(|k| self.wrench[k].mid());
        let redundant = statics.columns.len() > 6;
        let t_centre = redundant
            .then(|| self.vertex_guess(statics, narrow, &centre))
            .flatten();
        let inverse = t_centre
            .as_ref()
            .and_then(|_| pseudo_inverse(statics.mid.clone(), GUIDE_EPS));
        // T̂(v) is one Newton step from T̂(ŵ) on the vertex's system.
        let affine = |v: &[f64; 6]| {
            newton_guess(
                t_centre.as_deref()?,
                inverse.as_ref()?,
                &statics.mid,
                &self.vertex_rhs(statics, v),
                narrow,
            )
        };
        vertices.iter().all(|v| {
            affine(v).is_some_and(|t| self.vertex_proven(region, statics, narrow, v, &t))
                || self
                    .vertex_guess(statics, narrow, v)
                    .is_some_and(|t| self.vertex_proven(region, statics, narrow, v, &t))
                || (sloped && redundant && self.vertex_sloped(region, statics, narrow, v))
        })
    }

    /// Float tensions balancing the wrench vertex `v` at the box's centre
    /// (midpoint matrix) within the `narrow` limits: the unique ones with six
    /// cables, the LP's most centred ones with more.
    fn vertex_guess(
        &self,
        statics: &BoxStatics,
        narrow: &[(f64, f64)],
        v: &[f64; 6],
    ) -> Option<Vec<f64>> {
        let b = self.vertex_rhs(statics, v);
        if statics.columns.len() > 6 {
            centred_solution(&statics.mid, &b, narrow)
        } else {
            square_solution(&statics.mid, &b)
        }
    }

    /// The float right-hand side `−w_weight − v` of the wrench vertex `v` at
    /// the box's centre.
    fn vertex_rhs(&self, statics: &BoxStatics, v: &[f64; 6]) -> Vec<f64> {
        (0..6).map(|k| -(statics.weight[k].mid() + v[k])).collect()
    }

    /// The enclosure over the box of the right-hand side of the wrench
    /// vertex `v`: `−(w_weight + v)`.
    fn vertex_rhs_enclosure(statics: &BoxStatics, v: &[f64; 6]) -> [Interval; 6] {
        std::array::from_fn(|k| -(statics.weight[k] + Interval::point(v[k])))
    }

    /// Whether the wrench vertex `v` is balanced over the box within the
    /// `narrow` limits, by tensions proven from the float guess `t`: the
    /// Jansson check (more than six cables), then the centred one.
    fn vertex_proven(
        &self,
        region: &[Interval],
        statics: &BoxStatics,
        narrow: &[(f64, f64)],
        v: &[f64; 6],
        t: &[f64],
    ) -> bool {
        let rhs = Self::vertex_rhs_enclosure(statics, v);
        let BoxStatics { columns, mid, .. } = statics;
        let of = ResidualOf {
            robot: &self.robot,
            region,
            weight: WeightTerm::Weight,
            applied: v.map(Interval::point),
        };
        (columns.len() > 6 && verify_interior_within(columns, &rhs, mid, t, narrow))
            || verify_centred_within(&of, columns, &rhs, mid, t, narrow)
    }

    /// The float systems of the wrench vertex `v` at the centre and the
    /// corners of the box ([`fitting_poses`], every coordinate), every
    /// tolerance at its nominal value: `W(p)·T = −w_weight(p) − v`.
    fn corner_systems(&self, region: &[Interval], v: &[f64; 6]) -> Option<Vec<PointSystem>> {
        let poses = fitting_poses(region, 6)?;
        Some(
            poses
                .into_iter()
                .map(|pose| {
                    let weight = nominal_weight_wrench(&self.robot, pose);
                    PointSystem {
                        pose,
                        w: nominal_star_matrix(&self.robot, &pose),
                        b: (0..6).map(|k| -(weight[k] + v[k])).collect(),
                    }
                })
                .collect(),
        )
    }

    /// The centred check of the wrench vertex `v` with the non-basic
    /// tensions affine in the pose ([`sloped_check`]), fitted at the box's
    /// centre and corners ([`WrenchFeasible::corner_systems`]).
    fn vertex_sloped(
        &self,
        region: &[Interval],
        statics: &BoxStatics,
        narrow: &[(f64, f64)],
        v: &[f64; 6],
    ) -> bool {
        let rhs = Self::vertex_rhs_enclosure(statics, v);
        let Some(t_hat) = self.vertex_guess(statics, narrow, v) else {
            return false;
        };
        let Some(at) = self.corner_systems(region, v) else {
            return false;
        };
        let of = ResidualOf {
            robot: &self.robot,
            region,
            weight: WeightTerm::Weight,
            applied: v.map(Interval::point),
        };
        let scale = SlopedScale {
            limits: narrow,
            per_unit: &vec![1.0; narrow.len()],
            cap: narrow
                .iter()
                .map(|l| l.1 - l.0)
                .fold(f64::INFINITY, f64::min)
                .min(MAX_MARGIN),
            min_margin: 0.0,
            bases: &BASIS_WEIGHTS,
        };
        let within = |t: &[Interval]| {
            t.iter()
                .zip(narrow)
                .all(|(t, &(lo, hi))| lo < t.lo() && t.hi() < hi)
        };
        sloped_check(
            &of,
            &statics.columns,
            &rhs,
            &statics.mid,
            &t_hat,
            &at,
            &scale,
            within,
        )
    }

    /// The distinct vertices of the applied wrench box.
    fn vertices(&self) -> Vec<[f64; 6]> {
        let mut out: Vec<[f64; 6]> = vec![[0.0; 6]];
        for k in 0..6 {
            let (lo, hi) = (self.wrench[k].lo(), self.wrench[k].hi());
            let mut next = Vec::with_capacity(out.len() * 2);
            for v in &out {
                let mut a = *v;
                a[k] = lo;
                next.push(a);
                if hi != lo {
                    let mut b = *v;
                    b[k] = hi;
                    next.push(b);
                }
            }
            out = next;
        }
        out
    }
}

impl Constraint for WrenchFeasible {
    fn name(&self) -> &str {
        "wfw"
    }

    fn cost(&self) -> u32 {
        20
    }

    fn margin_unit(&self) -> Option<&'static str> {
        Some("N")
    }

    fn culprit(&self, _region: &[Interval]) -> Option<String> {
        self.unbalanced_moments.then(|| {
            "a point mass: its cables exert no moment, and the wrench box has moments".into()
        })
    }

    /// The smallest distance (N) to their limits of tensions proven to
    /// balance every wrench of the box (`crate::statics::tension_margin`):
    /// for the whole wrench box at once and, with fewer than 2⁶ vertices, the
    /// smallest over the vertices (at a fixed pose a wrench of the box is a
    /// convex combination of vertices, balanced by the same combination of
    /// their tensions, whose margin is at least the smallest).
    fn margin(&self, region: &[Interval]) -> Option<f64> {
        let m = self.robot.n_cables();
        let BoxStatics {
            columns,
            weight,
            mid,
        } = BoxStatics::new(&self.robot, region);
        let (narrow, _) = self.limits(&columns);
        if m < 6 || narrow.iter().any(|l| l.0 >= l.1) {
            return Some(0.0);
        }
        let margin_for = |applied: [Interval; 6]| {
            let rhs: [Interval; 6] = std::array::from_fn(|k| -(weight[k] + applied[k]));
            let of = ResidualOf {
                robot: &self.robot,
                region,
                weight: WeightTerm::Weight,
                applied,
            };
            tension_margin(Some(&of), m, &columns, &rhs, &mid, &narrow)
        };
        let whole = margin_for(self.wrench);
        let vertices = self.vertices();
        let per_vertex = if vertices.len() < 1 << 6 {
            vertices
                .iter()
                .map(|v| margin_for(v.map(Interval::point)))
                .fold(f64::INFINITY, f64::min)
        } else {
            0.0
        };
        Some(whole.max(per_vertex))
    }

    /// Every wrench vertex one by one where there are 2⁶ of them, too many
    /// for [`Constraint::evaluate`] (an LP each with more than six cables):
    /// on CoGiRo's wfw job, where Rohn's systems for the whole wrench box
    /// leave 0.05 % of the volume undetermined, that is 120 boxes at ε.
    fn evaluate_last(&self, region: &[Interval]) -> Verdict {
        let vertices = self.vertices();
        if self.unbalanced_moments || self.robot.n_cables() < 6 || vertices.len() < 1 << 6 {
            return Verdict::Undetermined;
        }
        let statics = BoxStatics::new(&self.robot, region);
        let (narrow, _) = self.limits(&statics.columns);
        if narrow.iter().any(|l| l.0 >= l.1) {
            return Verdict::Undetermined;
        }
        let inside = self.every_vertex(region, &statics, &narrow, &vertices, true);
        if inside {
            Verdict::Inside
        } else {
            Verdict::Undetermined
        }
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        if self.unbalanced_moments {
            return Verdict::Outside;
        }
        let m = self.robot.n_cables();
        let statics = BoxStatics::new(&self.robot, region);
        let BoxStatics {
            columns,
            weight,
            mid,
        } = &statics;
        let (narrow, wide) = self.limits(columns);
        if !self.within_reach(columns, weight, &wide) {
            return Verdict::Outside;
        }
        let vertices = self.vertices();
        let rhs_of = |vertex: &[f64; 6]| -> [Interval; 6] {
            std::array::from_fn(|k| -(weight[k] + Interval::point(vertex[k])))
        };
        let residual_of = |applied: [Interval; 6]| ResidualOf {
            robot: &self.robot,
            region,
            weight: WeightTerm::Weight,
            applied,
        };
        // The wrench vertex where an infeasibility certificate is looked for
        // first: the one of the first vertex system Rohn's test could not
        // prove (lower bounds of b = −w_weight − w ⇔ upper bounds of w), else
        // the centre of the box.
        let mut vertex: [f64; 6] = std::array::from_fn(|k| self.wrench[k].mid());
        if m >= 6 && narrow.iter().all(|l| l.0 < l.1) {
            if m == 6 {
                // The centred check of the whole wrench box at once, from
                // the unique tensions at the centre. (With more cables it
                // needs an LP per box and, on CoGiRo's wfw job, decided
                // nothing the tests below do not, at 1.25× the time.)
                let rhs_box: [Interval; 6] = std::array::from_fn(|k| -(weight[k] + self.wrench[k]));
                if square_solution(mid, &rhs_box.map(Interval::mid)).is_some_and(|t| {
                    let of = residual_of(self.wrench);
                    verify_centred_within(&of, columns, &rhs_box, mid, &t, &narrow)
                }) {
                    return Verdict::Inside;
                }
            }
            // Each vertex on its own, where they are few (else in the box's
            // last chance, `evaluate_last`).
            let per_vertex = vertices.len() < 1 << 6
                && self.every_vertex(region, &statics, &narrow, &vertices, false);
            if per_vertex {
                return Verdict::Inside;
            }
            if m == 6 {
                return if self.unique_tensions_outside(region, columns, weight, mid, &wide) {
                    Verdict::Outside
                } else {
                    Verdict::Undetermined
                };
            }
            // Rohn's vertex systems for the whole wrench box at once.
            let rhs_box: [Interval; 6] = std::array::from_fn(|k| -(weight[k] + self.wrench[k]));
            match first_unproven_vertex(columns, &rhs_box, &narrow) {
                None => return Verdict::Inside,
                Some(choice) => {
                    vertex = std::array::from_fn(|k| {
                        if choice[k] {
                            self.wrench[k].lo()
                        } else {
                            self.wrench[k].hi()
                        }
                    });
                }
            }
        }
        if m == 6 && self.unique_tensions_outside(region, columns, weight, mid, &wide) {
            return Verdict::Outside;
        }
        // Outside: a bounded Farkas vector y for one vertex, checked over the
        // box. The infeasibility margin max_y(y·b − Σ max(lo·z, hi·z)) is
        // convex in b, so its maximum over W is at a vertex: it is searched
        // by alternating the LP for y at a vertex and the vertex maximising
        // y·b for that y (a local search from two starts, the centre of W
        // and the vertex above; a few LPs instead of one per vertex).
        let centre: [f64; 6] = std::array::from_fn(|k| self.wrench[k].mid());
        // One frame (the box's rotations) for every centred dot product.
        let frame = OnceCell::new();
        for start in [vertex, centre] {
            let mut vertex = start;
            for _ in 0..4 {
                let rhs = rhs_of(&vertex);
                let Some(y) = bounded_farkas(mid, &rhs.map(Interval::mid), &wide) else {
                    break;
                };
                // y·b − Σ max over T_i ∈ [lo, hi] of z_i·T_i, over the box,
                // with b = −w_weight − w and each dot product enclosed by
                // the natural and the centred forms.
                let frame = frame.get_or_init(|| BoxFrame::new(region));
                let zs: Vec<Interval> = columns
                    .iter()
                    .enumerate()
                    .map(|(i, c)| column_dot(&self.robot, frame, &y, c, i))
                    .collect();
                let y_weight = weight_dot(&self.robot, frame, &y, weight);
                let gap_at = |vertex: &[f64; 6]| {
                    let mut gap = -y_weight - certificate_dot(&y, &vertex.map(Interval::point));
                    for (&z, &(lo, hi)) in zs.iter().zip(&wide) {
                        let term = if hi.is_finite() {
                            z * Interval::new(lo, hi)
                        } else if z.hi() <= 0.0 {
                            z * Interval::point(lo)
                        } else {
                            return false;
                        };
                        gap -= Interval::point(term.hi());
                    }
                    gap.lo() > 0.0
                };
                let next: [f64; 6] = std::array::from_fn(|k| {
                    if y[k] > 0.0 {
                        self.wrench[k].lo()
                    } else {
                        self.wrench[k].hi()
                    }
                });
                if gap_at(&vertex) || gap_at(&next) {
                    return Verdict::Outside;
                }
                if next == vertex {
                    break;
                }
                vertex = next;
            }
            if start == centre {
                break;
            }
        }
        Verdict::Undetermined
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_mass_balances_no_applied_moment() {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/point_mass/robot.toml");
        let robot = crate::io::read_robot(&path).unwrap();
        let mut region: Vec<Interval> = [2.0, 1.5, 1.5]
            .iter()
            .map(|&x| Interval::new(x - 0.05, x + 0.05))
            .chain([Interval::ZERO; 3])
            .collect();
        let mut wrench = [Interval::ZERO; 6];
        wrench[0] = Interval::new(-1.0, 1.0);
        assert_ne!(
            WrenchFeasible::new(&robot, wrench).evaluate(&mut region),
            Verdict::Outside
        );
        for moment in [Interval::new(-0.1, 0.1), Interval::point(0.1)] {
            wrench[4] = moment;
            let c = WrenchFeasible::new(&robot, wrench);
            assert_eq!(c.evaluate(&mut region), Verdict::Outside);
            assert!(c.culprit(&region).unwrap().contains("point mass"));
        }
    }
}
