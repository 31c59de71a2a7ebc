//! Centred (mean-value) enclosures of the equilibrium residual over a pose
//! box and every tolerance (issue 14, item 1).
//!
//! For float multipliers `T` (one per star column) the residual
//! `r(x) = Σ_i T_i·c_i(x) + w(x) + w_applied` vanishes where `T` balances the
//! platform (`w` the weight's wrench, or none). Enclosed naturally over a box,
//! the sum adds the widths of every column times `T_i` and loses every
//! cancellation between cables, which is what left most statics boxes
//! undetermined (the wrench matrix's entries taken as independent). Here it is
//! enclosed by the mean-value form
//!
//! `r(X) ⊂ r(x̂) + Σ_j [∂r/∂x_j](X)·(X_j − x̂_j)`
//!
//! in the pose *and* every uncertain parameter (exit and platform points,
//! mass, centre of mass, gravity), `x̂` the centre: `r(x̂)` is evaluated in
//! interval arithmetic at the point, and each derivative is summed over the
//! cables *before* it is enclosed, so that a rotation of the platform, which
//! moves every attachment point and the centre of mass together, is charged
//! once with its cancellations. The derivatives of the star column `c_i =
//! [A_i − Q − q_i; q_i × (A_i − Q)]`, `q_i = R·b_i`, are `[−e_k; −q_i × e_k]`
//! in the position, `[−s; s × (A_i − Q)]` with `s = (∂R/∂θ_k)·b_i` in an
//! angle, `[e_k; q_i × e_k]` in `A_i` and `[−R·e_k; (R·e_k) × (A_i − Q)]` in
//! `b_i`; those of the weight `[M·g; (R·G) × M·g]` follow the same pattern.
//!
//! The verified check built on it ([`crate::statics::verify_centred_within`])
//! solves `[W_B]·d = −[r]` for the correction `d` of the basic tensions: its
//! width scales with the residual's, small where the naive system's scales
//! with `|T|` times the columns' widths.

use super::icross;
use crate::interval::{FloatDots, IVec3, Interval, RotationBox};
use crate::robot::{orientation, position, Robot};
use std::cell::RefCell;

/// The weight term of a residual.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum WeightTerm {
    /// No weight (WCW).
    Absent,
    /// The platform's weight `[M·g; QG × M·g]` (SEW, WFW).
    Weight,
    /// The weight's unit-mass column `[g; QG × g]` times the last
    /// multiplier (SECW: the weight as one more cable).
    Column,
}

fn scaled(v: IVec3, k: Interval) -> IVec3 {
    IVec3(v.0.map(|x| x * k))
}

/// `X − x̂`, with `x̂` the float midpoint (an outward-rounded difference).
fn offset(x: Interval) -> Interval {
    x - Interval::point(x.mid())
}

/// `x̂`, the float midpoint, as a point interval.
fn centre_of(x: Interval) -> Interval {
    Interval::point(x.mid())
}

/// `t + slope·(X − x̂)` over the pose box `region` (its first six entries):
/// a multiplier affine in the pose, enclosed over the box.
pub(crate) fn affine_multiplier(t: f64, slope: &[f64; 6], region: &[Interval]) -> Interval {
    slope
        .iter()
        .zip(region)
        .fold(Interval::point(t), |acc, (&s, &x)| acc + offset(x).scale(s))
}

fn centre3(v: &IVec3) -> IVec3 {
    IVec3(v.0.map(centre_of))
}

/// The residual's enclosure under construction: `C·r`, each term
/// `C·g·Δx` added as it comes (`C` the preconditioner), so that the box of a
/// sum of first-order terms is taken after `C`, not before (no wrapping of the
/// terms' zonotope into a box that `C` would then inflate).
struct Accumulator<'a> {
    c: &'a [[f64; 6]; 6],
    sum: [Interval; 6],
}

impl Accumulator<'_> {
    /// Adds `C·[force; moment]·k`.
    fn add(&mut self, force: IVec3, moment: IVec3, k: Interval) {
        let g = [
            force[0], force[1], force[2], moment[0], moment[1], moment[2],
        ];
        // A zero term adds nothing (exactly).
        if k == Interval::ZERO || g.iter().all(|x| *x == Interval::ZERO) {
            return;
        }
        let g = FloatDots::new(&g);
        for (row, out) in self.c.iter().zip(&mut self.sum) {
            if row.iter().all(|&x| x == 0.0) {
                continue;
            }
            *out += g.dot(row) * k;
        }
    }
}

/// A derivative under construction (force and moment parts).
#[derive(Clone, Copy)]
struct Derivative {
    force: IVec3,
    moment: IVec3,
}

const ZERO3: IVec3 = IVec3([Interval::ZERO; 3]);

fn unit(k: usize) -> IVec3 {
    let mut e = ZERO3;
    e[k] = Interval::ONE;
    e
}

/// A pose box (its first six entries) with what every residual over it
/// shares: the rotations over the box and at its centre, the position, and
/// `R·e_k` over the box (built once for several residuals of one box).
pub(crate) struct BoxFrame {
    region: [Interval; 6],
    rot: RotationBox,
    /// At the centre, where the angles vary (else `rot` itself).
    rot_centre: Option<RotationBox>,
    q: IVec3,
    q_hat: IVec3,
    turns: bool,
    rotated_units: [IVec3; 3],
    /// The platform points rotated so far ([`BoxFrame::rotated`]), by point:
    /// a box's residuals and columns rotate the same attachment points.
    rotated: RefCell<Vec<(IVec3, Rotated)>>,
}

/// What a frame's rotations make of a platform point `b` (an attachment
/// point or the centre of mass): `R·b` over the box, `R̂·b̂` at its centre
/// and, where the angles vary, `(∂R/∂θ_k)·b` over the box.
#[derive(Clone, Copy)]
struct Rotated {
    over: IVec3,
    centre: IVec3,
    derivatives: [IVec3; 3],
}

impl BoxFrame {
    pub(crate) fn new(region: &[Interval]) -> BoxFrame {
        let centre: [Interval; 6] = std::array::from_fn(|k| centre_of(region[k]));
        let rot = orientation(region);
        // Whether the angles vary at all (a fixed orientation has no angle
        // terms, and its rotations at the centre are those of the box).
        let turns = region[3..6].iter().any(|x| offset(*x) != Interval::ZERO);
        let rotated_units = [0, 1, 2].map(|k| rot.rotate(&unit(k)));
        BoxFrame {
            region: std::array::from_fn(|k| region[k]),
            rot_centre: turns.then(|| orientation(&centre)),
            rot,
            q: position(region),
            q_hat: position(&centre),
            turns,
            rotated_units,
            rotated: RefCell::new(Vec::new()),
        }
    }

    /// The rotations of the platform point `b` ([`Rotated`]), computed once
    /// per point and frame.
    fn rotated(&self, b: &IVec3) -> Rotated {
        if let Some((_, r)) = self.rotated.borrow().iter().find(|(k, _)| k == b) {
            return *r;
        }
        let rot_hat = self.rot_centre.as_ref().unwrap_or(&self.rot);
        let r = Rotated {
            over: self.rot.rotate(b),
            centre: rot_hat.rotate(&centre3(b)),
            derivatives: if self.turns {
                std::array::from_fn(|k| self.rot.derivative_rotate(k, b))
            } else {
                [ZERO3; 3]
            },
        };
        self.rotated.borrow_mut().push((*b, r));
        r
    }

    /// The mean-value enclosure of `C·(Σ_i T_i(x)·c_i(x) + weight(x) + w)` over
    /// the frame's pose box, every tolerance of `robot`
    /// and every wrench `w` of the box `applied` (module documentation), for a
    /// float preconditioner `C` (rows). `t` has one multiplier per cable, plus one
    /// for the weight's column with [`WeightTerm::Column`] (that one constant).
    /// The cables' multipliers are affine in the pose, `T_i(x) = t_i +
    /// slopes_i·(x − x̂)` (x̂ the box's centre; `slopes` empty: constant): the
    /// derivative of `T_i·c_i` in the pose coordinate `j` is then
    /// `slopes_ij·[c_i] + [T_i]·[∂c_i/∂x_j]`, summed over the cables before it is
    /// enclosed like the others.
    pub(crate) fn centred_residual(
        &self,
        robot: &Robot,
        t: &[f64],
        slopes: &[[f64; 6]],
        weight: WeightTerm,
        applied: &[Interval; 6],
        c: &[[f64; 6]; 6],
    ) -> [Interval; 6] {
        let BoxFrame {
            region,
            q,
            q_hat,
            turns,
            rotated_units,
            ..
        } = self;
        let (q, q_hat, turns) = (*q, *q_hat, *turns);
        let mut acc = Accumulator {
            c,
            sum: [Interval::ZERO; 6],
        };
        // The applied wrench (a box: every wrench of it), its centre and offset.
        for part in [centre_of, offset] {
            acc.add(
                IVec3(std::array::from_fn(|k| part(applied[k]))),
                IVec3(std::array::from_fn(|k| part(applied[k + 3]))),
                Interval::ONE,
            );
        }
        let mut angles = [Derivative {
            force: ZERO3,
            moment: ZERO3,
        }; 3];
        // The position's derivatives beyond `−T_sum·e_k` and `−(Σ_i T_i·q_i) × e_k`
        // (the slopes' terms).
        let mut positions = [Derivative {
            force: ZERO3,
            moment: ZERO3,
        }; 3];
        let (mut t_sum, mut qb_sum) = (Interval::ZERO, ZERO3);
        let mut centre_sum = Derivative {
            force: ZERO3,
            moment: ZERO3,
        };
        for (i, (cable, &t_hat)) in robot.cables.iter().zip(t).enumerate() {
            let slope = slopes.get(i).copied().unwrap_or([0.0; 6]);
            if t_hat == 0.0 && slope == [0.0; 6] {
                continue;
            }
            let ti_hat = Interval::point(t_hat);
            // At the centre (summed over the cables: point values, no
            // wrapping to avoid).
            let rotated = self.rotated(&cable.platform_point);
            let qb_hat = rotated.centre;
            let aq_hat = centre3(&cable.exit_point) - q_hat;
            centre_sum.force = centre_sum.force + scaled(aq_hat - qb_hat, ti_hat);
            centre_sum.moment = centre_sum.moment + scaled(icross(&qb_hat, &aq_hat), ti_hat);
            // First-order terms, derivatives over the box.
            let qb = rotated.over;
            let aq = cable.exit_point - q;
            let ti = affine_multiplier(t_hat, &slope, region);
            if slope != [0.0; 6] {
                let (force, moment) = (aq - qb, icross(&qb, &aq));
                for (j, &s) in slope.iter().enumerate() {
                    let d = if j < 3 {
                        &mut positions[j]
                    } else {
                        &mut angles[j - 3]
                    };
                    let s = Interval::point(s);
                    d.force = d.force + scaled(force, s);
                    d.moment = d.moment + scaled(moment, s);
                }
            }
            t_sum += ti;
            qb_sum = qb_sum + scaled(qb, ti);
            if turns {
                for (k, a) in angles.iter_mut().enumerate() {
                    let s = rotated.derivatives[k];
                    a.force = a.force - scaled(s, ti);
                    a.moment = a.moment + scaled(icross(&s, &aq), ti);
                }
            }
            for (k, re) in rotated_units.iter().enumerate() {
                let da = offset(cable.exit_point[k]);
                if da != Interval::ZERO {
                    let e = unit(k);
                    acc.add(scaled(e, ti), scaled(icross(&qb, &e), ti), da);
                }
                let db = offset(cable.platform_point[k]);
                if db != Interval::ZERO {
                    acc.add(-scaled(*re, ti), scaled(icross(re, &aq), ti), db);
                }
            }
        }
        acc.add(centre_sum.force, centre_sum.moment, Interval::ONE);
        for (k, d) in positions.iter().enumerate() {
            let e = unit(k);
            acc.add(
                d.force - scaled(e, t_sum),
                d.moment - icross(&qb_sum, &e),
                offset(q[k]),
            );
        }
        if weight != WeightTerm::Absent {
            let p = &robot.platform;
            let k = match weight {
                WeightTerm::Column => {
                    Interval::point(t.get(robot.n_cables()).copied().unwrap_or(0.0))
                }
                _ => p.mass,
            };
            let g_hat = centre3(&robot.gravity);
            let f_hat = scaled(g_hat, Interval::point(k.mid()));
            let centre_of_mass = self.rotated(&p.centre_of_mass);
            let qg_hat = centre_of_mass.centre;
            acc.add(f_hat, icross(&qg_hat, &f_hat), Interval::ONE);
            let f = scaled(robot.gravity, k);
            let qg = centre_of_mass.over;
            if turns {
                for (j, a) in angles.iter_mut().enumerate() {
                    let s = centre_of_mass.derivatives[j];
                    a.moment = a.moment + icross(&s, &f);
                }
            }
            // d/dk of k·g, then d/dG_j and d/dg_j.
            acc.add(robot.gravity, icross(&qg, &robot.gravity), offset(k));
            for (j, re) in rotated_units.iter().enumerate() {
                let e = unit(j);
                acc.add(ZERO3, icross(re, &f), offset(p.centre_of_mass[j]));
                let ke = scaled(e, k);
                acc.add(ke, icross(&qg, &ke), offset(robot.gravity[j]));
            }
        }
        for (a, &x) in angles.iter().zip(&region[3..6]) {
            acc.add(a.force, a.moment, offset(x));
        }
        acc.sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::rotation_matrix_f64;
    use crate::statics::{
        centred_columns, centred_tensions, pivoted_columns, sloped_tensions, star_wrench_matrix,
        times_rows, BoxStatics, ResidualOf,
    };
    use nalgebra::{DMatrix, DVector};
    use proptest::prelude::*;

    /// An example robot with tolerances on its exit points, platform points,
    /// mass, centre of mass and gravity (`scale[k]` times the nominal ones below, each
    /// 0, 1 % or 100 %: each term of an enclosure alone in some cases).
    fn robot(name: &str, scale: [usize; 5]) -> Robot {
        let scale = scale.map(|k| [0.0, 0.01, 1.0][k]);
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../../examples/{name}/robot.toml"));
        let mut robot = crate::io::read_robot(&path).unwrap();
        let widen = |v: &mut IVec3, r: f64| {
            *v = IVec3(v.0.map(|x| Interval::new(x.lo() - r, x.hi() + r)));
        };
        for c in &mut robot.cables {
            widen(&mut c.exit_point, 0.004 * scale[0]);
            widen(&mut c.platform_point, 0.002 * scale[1]);
        }
        robot.platform.mass = Interval::new(100.0 - 2.0 * scale[2], 100.0 + scale[2]);
        widen(&mut robot.platform.centre_of_mass, 0.01 * scale[3]);
        widen(&mut robot.gravity, 0.01 * scale[4]);
        robot
    }

    /// A float point of `x` at fraction `f` (clamped).
    fn at(x: Interval, f: f64) -> f64 {
        (x.lo() + f * (x.hi() - x.lo())).clamp(x.lo(), x.hi())
    }

    /// A deterministic sequence of fractions in [0, 1) (half of them 0 or 1:
    /// the vertices of the boxes, where enclosures are most often wrong).
    fn fractions(seed: &[f64]) -> impl FnMut() -> f64 {
        let mut state = seed.iter().sum::<f64>().fract();
        let mut n = 0u32;
        move || {
            state = (state * 997.0 + 0.123_456_7).fract();
            n += 1;
            if n % 2 == 0 {
                state.round()
            } else {
                state
            }
        }
    }

    /// At a point of the pose box and of the tolerances drawn from `u`: the
    /// pose, the float star matrix, the weight's wrench and its unit-mass
    /// column.
    fn point_statics(
        robot: &Robot,
        region: &[Interval],
        u: &mut impl FnMut() -> f64,
    ) -> ([f64; 6], DMatrix<f64>, [f64; 6], [f64; 6]) {
        let pose: [f64; 6] = std::array::from_fn(|k| at(region[k], u()));
        let r = rotation_matrix_f64([pose[3], pose[4], pose[5]]);
        let rot = |v: [f64; 3]| -> [f64; 3] {
            std::array::from_fn(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
        };
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let mut w = DMatrix::zeros(6, robot.n_cables());
        for (i, c) in robot.cables.iter().enumerate() {
            let a: [f64; 3] = std::array::from_fn(|k| at(c.exit_point[k], u()));
            let b: [f64; 3] = std::array::from_fn(|k| at(c.platform_point[k], u()));
            let qb = rot(b);
            let aq: [f64; 3] = std::array::from_fn(|k| a[k] - pose[k]);
            let m = cross(qb, aq);
            for k in 0..3 {
                w[(k, i)] = aq[k] - qb[k];
                w[(k + 3, i)] = m[k];
            }
        }
        let p = &robot.platform;
        let mass = at(p.mass, u());
        let qg = rot(std::array::from_fn(|k| at(p.centre_of_mass[k], u())));
        let g: [f64; 3] = std::array::from_fn(|k| at(robot.gravity[k], u()));
        let f = g.map(|x| mass * x);
        let (m, unit) = (cross(qg, f), cross(qg, g));
        (
            pose,
            w,
            [f[0], f[1], f[2], m[0], m[1], m[2]],
            [g[0], g[1], g[2], unit[0], unit[1], unit[2]],
        )
    }

    /// A pose box of `robot`'s example around a drawn centre, with half-widths
    /// `0.1·10^(−4·h)` (m, and 0.3 of that in rad): widths of several orders
    /// of magnitude, so that no term of an enclosure hides behind another.
    fn region_of(name: &str, c: [f64; 6], h: [f64; 6]) -> Vec<Interval> {
        let centre = if name == "thesis6" {
            [
                c[0] * 4.0,
                -1.25 + c[1],
                -21.0 + c[2] * 4.0,
                c[3] * 0.4,
                c[4] * 0.4,
                c[5] * 0.4,
            ]
        } else {
            [
                c[0] * 4.0,
                c[1] * 2.0,
                2.0 + c[2],
                c[3] * 0.4,
                c[4] * 0.4,
                c[5] * 0.4,
            ]
        };
        let half: [f64; 6] =
            std::array::from_fn(|k| 0.1 * 10f64.powf(-4.0 * h[k]) * if k < 3 { 1.0 } else { 0.3 });
        (0..6)
            .map(|k| Interval::new(centre[k] - half[k], centre[k] + half[k]))
            .collect()
    }

    fn contains(x: Interval, v: f64) -> bool {
        let slack = 1e-9 * (1.0 + v.abs());
        x.lo() - slack <= v && v <= x.hi() + slack
    }

    const APPLIED: [Interval; 6] = [
        Interval::ZERO,
        Interval::ZERO,
        Interval::ZERO,
        Interval::ZERO,
        Interval::ZERO,
        Interval::ZERO,
    ];

    fn applied_box() -> [Interval; 6] {
        std::array::from_fn(|k| Interval::new(-5.0 - k as f64, 5.0))
    }

    proptest! {
        /// `C·r(x)` at sampled poses, tolerances and applied wrenches lies in
        /// the centred enclosure (thesis6 and CoGiRo; the weight, no weight
        /// and the weight's column).
        #[test]
        fn centred_residual_encloses_sampled_points(
            c in prop::array::uniform6(-0.5f64..0.5), h in prop::array::uniform6(0.0f64..1.0),
            t in prop::array::uniform9(0.0f64..20.0), s in prop::array::uniform3(0.0f64..1.0),
            which in 0usize..6, tolerance in prop::array::uniform5(0usize..3), no_tension: bool,
            point_pose: bool, slope in prop::array::uniform6(-300.0f64..300.0), sloped: bool,
        ) {
            let name = if which % 2 == 0 { "thesis6" } else { "cogiro" };
            let robot = robot(name, tolerance);
            // A point pose leaves the tolerances' terms alone.
            let h = if point_pose { [f64::INFINITY; 6] } else { h };
            let t = t.map(|x| if no_tension { 0.0 } else { x });
            let weight = [WeightTerm::Weight, WeightTerm::Absent, WeightTerm::Column][which / 2];
            let region = region_of(name, c, h);
            let applied = applied_box();
            let m = robot.n_cables();
            let t = &t[..m + 1];
            let precondition: [[f64; 6]; 6] = std::array::from_fn(|i| {
                std::array::from_fn(|j| ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { 3.0 } else { 0.0 })
            });
            // Multipliers affine in the pose (cable i's slopes: `slope`
            // rotated by i), or constant.
            let slopes: Vec<[f64; 6]> = (0..m)
                .map(|i| std::array::from_fn(|j| if sloped { slope[(i + j) % 6] } else { 0.0 }))
                .collect();
            let enclosure = BoxFrame::new(&region).centred_residual(&robot, t, &slopes, weight, &applied, &precondition);
            let mut u = fractions(&s);
            for _ in 0..20 {
                let (pose, w, weight_wrench, column) = point_statics(&robot, &region, &mut u);
                let t_at: Vec<f64> = (0..m)
                    .map(|i| t[i] + (0..6).map(|j| slopes[i][j] * (pose[j] - region[j].mid())).sum::<f64>())
                    .collect();
                let mut r = &w * DVector::from_column_slice(&t_at);
                for k in 0..6 {
                    r[k] += at(applied[k], u()) + match weight {
                        WeightTerm::Weight => weight_wrench[k],
                        WeightTerm::Absent => 0.0,
                        WeightTerm::Column => t[m] * column[k],
                    };
                }
                for (i, row) in precondition.iter().enumerate() {
                    let cr: f64 = row.iter().zip(r.iter()).map(|(a, b)| a * b).sum();
                    prop_assert!(contains(enclosure[i], cr), "row {i}: {} vs {cr}", enclosure[i]);
                }
            }
        }

        /// `C·c_i(x)` at sampled poses and tolerances lies in the enclosure
        /// of [`centred_columns`], for every star column and the weight's
        /// unit-mass column (thesis6 and CoGiRo), and that enclosure is no
        /// wider than `C` times the natural column.
        #[test]
        fn centred_columns_hold_sampled_columns(
            c in prop::array::uniform6(-0.5f64..0.5), h in prop::array::uniform6(0.0f64..1.0),
            s in prop::array::uniform3(0.0f64..1.0), cogiro: bool,
            tolerance in prop::array::uniform5(0usize..3),
        ) {
            let name = if cogiro { "cogiro" } else { "thesis6" };
            let robot = robot(name, tolerance);
            let region = region_of(name, c, h);
            let precondition: [[f64; 6]; 6] = std::array::from_fn(|i| {
                std::array::from_fn(|j| ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { 3.0 } else { 0.0 })
            });
            let m = robot.n_cables();
            let mut columns = star_wrench_matrix(&robot, &region);
            let g = robot.gravity;
            let qg = orientation(&region).rotate(&robot.platform.centre_of_mass);
            let moment = icross(&qg, &g);
            columns.push([g[0], g[1], g[2], moment[0], moment[1], moment[2]]);
            let naive: Vec<[Interval; 6]> = columns.iter().map(|column| times_rows(&precondition, column)).collect();
            let indices: Vec<usize> = (0..columns.len()).collect();
            let enclosures = centred_columns(&robot, &BoxFrame::new(&region), &precondition, &naive, &indices);
            for (e, n) in enclosures.iter().zip(&naive) {
                for (a, b) in e.iter().zip(n) {
                    prop_assert!(a.width() <= b.width());
                }
            }
            let mut u = fractions(&s);
            for _ in 0..20 {
                let (_, w, _, unit) = point_statics(&robot, &region, &mut u);
                for (i, enclosure) in enclosures.iter().enumerate() {
                    let column: Vec<f64> = if i < m { w.column(i).iter().copied().collect() } else { unit.to_vec() };
                    for (k, row) in precondition.iter().enumerate() {
                        let v: f64 = row.iter().zip(&column).map(|(a, b)| a * b).sum();
                        prop_assert!(contains(enclosure[k], v), "column {i}, row {k}: {} vs {v}", enclosure[k]);
                    }
                }
            }
        }

        /// The tensions balancing sampled poses, tolerances and applied
        /// wrenches (the basic ones solved for, the others at `T̂_N`, or
        /// affine in the pose with random slopes) lie in the centred
        /// enclosure, with six cables (thesis6) and eight (CoGiRo).
        #[test]
        fn centred_tensions_enclose_sampled_solutions(
            c in prop::array::uniform6(-0.5f64..0.5), h in prop::array::uniform6(0.15f64..1.0),
            s in prop::array::uniform3(0.0f64..1.0), cogiro: bool, with_wrench: bool,
            tolerance in prop::array::uniform5(0usize..3),
            slope in prop::array::uniform6(-300.0f64..300.0), sloped: bool,
        ) {
            let name = if cogiro { "cogiro" } else { "thesis6" };
            let robot = robot(name, tolerance);
            let region = region_of(name, c, h);
            let applied = if with_wrench { applied_box() } else { APPLIED };
            let statics = BoxStatics::new(&robot, &region);
            let rhs: [Interval; 6] = std::array::from_fn(|k| -(statics.weight[k] + applied[k]));
            let rhs_mid = DVector::from_iterator(6, rhs.iter().map(|x| x.mid()));
            let t_hat: Vec<f64> = statics.mid.clone().svd(true, true).solve(&rhs_mid, 1e-12).unwrap().iter().copied().collect();
            let of = ResidualOf { robot: &robot, region: &region, weight: WeightTerm::Weight, applied };
            let order = pivoted_columns(&statics.mid);
            let (basic, nonbasic) = order.split_at(6);
            let mut slopes = vec![[0.0; 6]; t_hat.len()];
            if sloped {
                for (n, &i) in nonbasic.iter().enumerate() {
                    slopes[i] = std::array::from_fn(|j| slope[(j + n) % 6]);
                }
            }
            let enclosure = if sloped {
                sloped_tensions(&of, &statics.columns, &rhs, &order, &statics.mid, &t_hat, &slopes, |_| false)
            } else {
                centred_tensions(&of, &statics.columns, &rhs, &statics.mid, &t_hat, |_| false)
            };
            let Some(enclosure) = enclosure else {
                return Ok(());
            };
            let mut u = fractions(&s);
            for _ in 0..20 {
                let (pose, w, weight_wrench, _) = point_statics(&robot, &region, &mut u);
                let t_at: Vec<f64> = (0..t_hat.len())
                    .map(|i| t_hat[i] + (0..6).map(|j| slopes[i][j] * (pose[j] - region[j].mid())).sum::<f64>())
                    .collect();
                let mut b = DVector::from_fn(6, |k, _| -(weight_wrench[k] + at(applied[k], u())));
                for &i in nonbasic {
                    b -= w.column(i) * t_at[i];
                }
                let w_b = DMatrix::from_fn(6, 6, |k, j| w[(k, basic[j])]);
                let t_b = w_b.lu().solve(&b).unwrap();
                for (j, &i) in basic.iter().enumerate() {
                    prop_assert!(contains(enclosure[i], t_b[j]), "cable {i}: {} vs {}", enclosure[i], t_b[j]);
                }
                for &i in nonbasic {
                    prop_assert!(contains(enclosure[i], t_at[i]), "cable {i}: {} vs {}", enclosure[i], t_at[i]);
                }
            }
        }
    }
}
