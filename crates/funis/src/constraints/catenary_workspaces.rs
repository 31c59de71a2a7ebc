//! The static equilibrium and wrench-feasible workspaces of a robot with
//! elastic catenary cables (SPEC 6.1 with SPEC 4.9; the robot's
//! `cable_model = "catenary"`), through the inverse model over pose boxes
//! ([`crate::cable::inverse_model_over_box`]).
//!
//! A pose is in the catenary **WFW** when, for every applied wrench of the
//! box `W` (plus the platform's weight), unstretched lengths of at most
//! `length_max` hold the platform there in equilibrium with every tension at
//! B within `[tension_min, tension_max]`; the catenary **SEW** is the same
//! with no applied wrench and no lower tension limit. On a pose box:
//!
//! * **outside** — with the applied wrench at the centre of `W`, the
//!   polytope of the inverse model, with every role open, `s_i ∈ [0,
//!   w·length_max]` and the tension limits imposed, is proven empty by one
//!   verified LP: no pose and parameter value of the box has an equilibrium
//!   within the limits for that wrench;
//! * **inside** — an existence proof. A candidate `[T*]` is taken around a
//!   float solution at the box's centre (with `s_i` at half the chord's
//!   weight); over it each cable's horizontal force is at least `H_lo > 0`. For a fixed pose, the catenary through A_i and B_i
//!   with horizontal force `H` is unique and continuous in `H`, and its
//!   length satisfies `L0 ≤ C/cos(w·L0/(2H))` (the triangle bound of the
//!   inverse model). If `L = length_max` violates that inequality at `H_lo`,
//!   it violates it for every `H ≥ H_lo`, so the length, which tends to at
//!   most C as `H → ∞`, never reaches it: `L0 < length_max`. With the
//!   vertical forces `s_i` then bounded over `[T*]`, six pivoted cables are
//!   solved for in interval arithmetic (the others fixed at the middle of
//!   their enclosure), preconditioned by `C ≈ mid(W_B)⁻¹` with the columns
//!   `C·c_i` in their mean-value forms, both directly and as `T̂_B + d` with
//!   `d` from the centred residual at the midpoints (the two enclosures
//!   intersected): if the enclosure of the solutions lies within `[T*]`,
//!   the map `T* ↦ solution(s(T*))` sends `[T*]` into itself and Brouwer's
//!   theorem gives an equilibrium at every pose, parameter value and wrench
//!   of the box; its tensions at B are enclosed and checked against the
//!   limits.
//!
//! Both tests are sufficient only. Fewer than six cables are never inside.

use crate::cable::{
    enclose_cable, proven_empty, shares_residual, BoxCable, BoxSystem, CableEnclosure, CableRole,
};
use crate::interval::Interval;
use crate::robot::Robot;
use crate::solver::{Constraint, Verdict};
use crate::statics::{
    centred_columns, centred_solution, pivoted_columns, times_rows, BoxFrame, IMatrix,
    PreparedMatrix,
};
use nalgebra::DMatrix;

/// The catenary SEW or WFW constraint (see the module documentation).
pub struct CatenaryWorkspace {
    robot: Robot,
    wrench: [Interval; 6],
    tension_floor: bool,
    name: &'static str,
}

impl CatenaryWorkspace {
    /// The catenary SEW: equilibria under the platform's weight with
    /// lengths at most `length_max` and tensions at most `tension_max`.
    #[must_use]
    pub fn static_equilibrium(robot: &Robot) -> CatenaryWorkspace {
        CatenaryWorkspace {
            robot: robot.clone(),
            wrench: [Interval::ZERO; 6],
            tension_floor: false,
            name: "sew",
        }
    }

    /// The catenary WFW for the applied wrench box `wrench` (N, N·m about
    /// the platform origin, world frame), tensions within `[tension_min,
    /// tension_max]`.
    #[must_use]
    pub fn wrench_feasible(robot: &Robot, wrench: [Interval; 6]) -> CatenaryWorkspace {
        CatenaryWorkspace {
            robot: robot.clone(),
            wrench,
            tension_floor: true,
            name: "wfw",
        }
    }

    /// `system` is the box's with the whole wrench box, reused where the
    /// wrench is a point (its centre).
    fn outside(&self, region: &[Interval], system: &BoxSystem) -> bool {
        let centre = self.wrench.map(|w| Interval::point(w.mid()));
        let own;
        let system = if centre == self.wrench {
            system
        } else {
            let Ok(s) = BoxSystem::new(&self.robot, region, &centre) else {
                return false;
            };
            own = s;
            &own
        };
        let open = vec![CableRole::Undetermined; system.cables.len()];
        proven_empty(&system.polytope, &system.cables, &open, self.tension_floor)
    }

    fn inside(&self, region: &[Interval], system: &BoxSystem) -> bool {
        let m = system.cables.len();
        if m < 6 {
            return false;
        }
        let Some(cables) = candidate(system)
            .and_then(|t| taut_equilibrium(&self.robot, region, &self.wrench, system, t))
        else {
            return false;
        };
        cables.iter().zip(&system.cables).all(|(e, c)| {
            let lo = if self.tension_floor {
                c.min_tension
            } else {
                0.0
            };
            e.end_tension.lo() >= lo && e.end_tension.hi() <= c.max_tension
        })
    }
}

impl Constraint for CatenaryWorkspace {
    fn name(&self) -> &str {
        self.name
    }

    fn cost(&self) -> u32 {
        50
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        let Ok(system) = BoxSystem::new(&self.robot, region, &self.wrench) else {
            return Verdict::Undetermined;
        };
        // The existence proof is the cheaper test.
        if self.inside(region, &system) {
            Verdict::Inside
        } else if self.outside(region, &system) {
            Verdict::Outside
        } else {
            Verdict::Undetermined
        }
    }
}

/// The candidate `[T*]` of the existence proof: ±20 % around a float
/// solution of the midpoint system with each `s_i` at half the cable's chord
/// weight (its value for a taut parabolic cable): the solution itself with
/// six cables, the one with the largest margin within `[w, τ_max/C]` with
/// more.
fn candidate(system: &BoxSystem) -> Option<Vec<Interval>> {
    let m = system.cables.len();
    let a = DMatrix::from_fn(6, m, |k, i| system.columns[i][k].mid());
    let b: Vec<f64> = (0..6)
        .map(|k| {
            system.rhs[k].mid()
                - system
                    .cables
                    .iter()
                    .enumerate()
                    .map(|(i, c)| {
                        system.columns[m + i][k].mid()
                            * 0.5
                            * c.weight_per_length.mid()
                            * c.chord.mid()
                    })
                    .sum::<f64>()
        })
        .collect();
    let t: Vec<f64> = if m == 6 {
        let t = a.lu().solve(&nalgebra::DVector::from_column_slice(&b))?;
        t.iter().copied().collect()
    } else {
        let limits: Vec<(f64, f64)> = system
            .cables
            .iter()
            .map(|c| (c.weight_per_length.hi(), c.max_tension / c.chord.hi()))
            .collect();
        centred_solution(&a, &b, &limits)?
    };
    t.iter()
        .map(|&x| (x > 0.0 && x.is_finite()).then(|| Interval::new(0.8 * x, 1.2 * x)))
        .collect()
}

/// ε-inflation steps of the existence proof.
const INFLATIONS: usize = 4;

/// The existence proof of the module documentation from the candidate
/// enclosure `t` of every `T*`: the enclosures of an equilibrium that exists
/// at every pose, parameter value and wrench of the box, or `None`. The
/// pivoted system is solved preconditioned by `C ≈ mid(W_B)⁻¹`, its columns
/// `C·c_i` by their mean-value forms (`crate::statics::centred_columns`),
/// which keep the correlations of each column's entries under the pose.
fn taut_equilibrium(
    robot: &Robot,
    region: &[Interval],
    applied: &[Interval; 6],
    system: &BoxSystem,
    mut t: Vec<Interval>,
) -> Option<Vec<CableEnclosure>> {
    let m = system.cables.len();
    let mid = DMatrix::from_fn(6, m, |k, i| system.columns[i][k].mid());
    let order = pivoted_columns(&mid);
    let (basic, nonbasic) = order.split_at(6);
    let inverse = DMatrix::from_fn(6, 6, |k, j| mid[(k, basic[j])]).try_inverse()?;
    let c: [[f64; 6]; 6] = std::array::from_fn(|k| std::array::from_fn(|j| inverse[(k, j)]));
    let times_c = |v: &[Interval; 6]| times_rows(&c, v);
    let naive: Vec<[Interval; 6]> = basic.iter().map(|&i| times_c(&system.columns[i])).collect();
    let frame = BoxFrame::new(region);
    let preconditioned = centred_columns(robot, &frame, &c, &naive, basic);
    let a_b: Vec<&[Interval]> = preconditioned.iter().map(|col| &col[..]).collect();
    let a_b = IMatrix::from_columns(6, &a_b);
    let a_b = PreparedMatrix::new(&a_b)?;
    for x in &mut t {
        *x = inflate(*x)?;
    }
    for &j in nonbasic {
        t[j] = Interval::point(t[j].mid());
    }
    for _ in 0..INFLATIONS {
        let mut rhs = system.rhs.clone();
        let mut bounds = Vec::with_capacity(m);
        for (i, c) in system.cables.iter().enumerate() {
            let (s, weight) = vertical_force(c, t[i])?;
            subtract(&mut rhs, &system.columns[m + i], s);
            bounds.push((s, weight));
        }
        for &j in nonbasic {
            subtract(&mut rhs, &system.columns[j], t[j]);
        }
        let rhs: [Interval; 6] = std::array::from_fn(|k| rhs[k]);
        let direct = a_b.solutions_hbr(&times_c(&rhs));
        let of = (robot, &frame, applied);
        let centred = centred_solutions(of, system, &t, &bounds, &c, basic, &a_b);
        let solutions: Vec<Interval> = match (direct, centred) {
            (Some(x), Some(y)) => x.iter().zip(&y).map(|(a, b)| a.intersect(*b)).collect(),
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => return None,
        };
        if solutions.iter().any(|x| x.is_empty()) {
            return None;
        }
        if solutions.iter().zip(basic).all(|(x, &i)| x.subset(t[i])) {
            let mut out: Vec<CableEnclosure> = Vec::with_capacity(m);
            for (i, c) in system.cables.iter().enumerate() {
                let ti = basic
                    .iter()
                    .position(|&b| b == i)
                    .map_or(t[i], |k| solutions[k]);
                let (s, weight) = bounds[i];
                out.push(enclose_cable(c, CableRole::Taut, ti, s, weight).0);
            }
            return Some(out);
        }
        for (x, &i) in solutions.iter().zip(basic) {
            t[i] = inflate(*x)?;
        }
    }
    None
}

/// The basic `T*` of the existence proof by the centred form: with `T̂` the
/// midpoints of `t` and `ŝ` those of the vertical forces' ranges `bounds`,
/// every solution is `T̂_B + d`, `W_B·d = −r`, where the residual
/// `r = Σ T̂_i·c_i + Σ s_i·n_i + w_weight + w_applied` is enclosed by the
/// mean-value form of `crate::statics` at `ŝ` (the shares as point weights
/// at the attachment points, merged into the platform's weight) plus
/// `C·Σ (s_i − ŝ_i)·n_i`; `of` is the robot, the pose box and the applied
/// wrench box, `a_b` is `C·[W_B]`. `None` where the system may be singular.
fn centred_solutions(
    (robot, frame, applied): (&Robot, &BoxFrame, &[Interval; 6]),
    system: &BoxSystem,
    t: &[Interval],
    bounds: &[(Interval, Interval)],
    c: &[[f64; 6]; 6],
    basic: &[usize],
    a_b: &PreparedMatrix<'_>,
) -> Option<Vec<Interval>> {
    let m = system.cables.len();
    let t_hat: Vec<f64> = t.iter().map(|x| x.mid()).collect();
    let s_hat: Vec<f64> = bounds.iter().map(|(s, _)| s.mid()).collect();
    let mut spread = [Interval::ZERO; 6];
    for (i, (s, _)) in bounds.iter().enumerate() {
        subtract(
            &mut spread,
            &system.columns[m + i],
            -(*s - Interval::point(s_hat[i])),
        );
    }
    let r = shares_residual(frame, robot, &s_hat, &t_hat, applied, c);
    let minus_r: Vec<Interval> = times_rows(c, &spread)
        .iter()
        .zip(&r)
        .map(|(a, b)| -(*a + *b))
        .collect();
    let d = a_b.solutions_hbr(&minus_r)?;
    Some(
        d.iter()
            .zip(basic)
            .map(|(di, &i)| Interval::point(t_hat[i]) + *di)
            .collect(),
    )
}

/// `rhs −= column·x`.
fn subtract(rhs: &mut [Interval], column: &[Interval; 6], x: Interval) {
    for (r, c) in rhs.iter_mut().zip(column) {
        *r -= *c * x;
    }
}

/// Widen `x` by a tenth of its width (and a little more), keeping it
/// positive; `None` if it reaches 0.
fn inflate(x: Interval) -> Option<Interval> {
    let d = 0.1 * x.width() + 1e-9 * x.mag();
    let lo = x.lo() - d;
    (lo > 0.0 && x.hi().is_finite()).then(|| Interval::new(lo, x.hi() + d))
}

/// For every catenary through the cable's chord with `T* ∈ t`: the range of
/// its vertical force `s` and of its weight `w·L0`, with `L0 < length_max`
/// proven (see the module documentation), or `None` if that fails.
fn vertical_force(c: &BoxCable, t: Interval) -> Option<(Interval, Interval)> {
    let h_lo = (t * c.span).lo();
    if h_lo <= 0.0 {
        return None;
    }
    let l_max = c.max_length;
    let half_turn = c.weight_per_length * Interval::point(l_max) / Interval::point(2.0 * h_lo);
    let forbidden = half_turn.hi() < std::f64::consts::FRAC_PI_2 * 0.99
        && (c.chord / half_turn.cos()).hi() < l_max;
    if !forbidden {
        return None;
    }
    let mut weight = c.weight_range();
    let mut s = weight;
    for _ in 0..3 {
        let (_, s_new, weight_new) = enclose_cable(c, CableRole::Taut, t, s, weight);
        s = s.intersect(s_new);
        weight = weight.intersect(weight_new);
        if s.is_empty() || weight.is_empty() {
            return None;
        }
    }
    Some((s, weight))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::inverse_geometrico_static;
    use crate::interval::IVec3;
    use crate::io::read_robot;

    /// The centred step of the existence proof holds the exact equilibria:
    /// at poses sampled in boxes of thesis6 as designed (six cables, all
    /// basic), the exact catenary solution's `T*` lies in its enclosure
    /// whenever its `T*` and vertical shares lie in the step's inputs.
    #[test]
    fn centred_solutions_hold_the_exact_equilibria() {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/thesis6/robot.toml");
        let mut robot = read_robot(&path).unwrap();
        let point = |v: &IVec3| IVec3(v.0.map(|x| Interval::point(x.mid())));
        for c in &mut robot.cables {
            c.exit_point = point(&c.exit_point);
            c.platform_point = point(&c.platform_point);
            c.axial_stiffness = Some(Interval::point(1.15e6));
            c.tension_max = Some(Interval::point(2000.0));
        }
        let centre = [-1.128, 0.046, -21.998, 0.011, 0.126, -0.003];
        let applied = [Interval::ZERO; 6];
        let mut checked = 0;
        for half in [0.002, 0.01, 0.05] {
            let region: Vec<Interval> = (0..6)
                .map(|k| {
                    let h = if k < 3 { half } else { half / 10.0 };
                    Interval::new(centre[k] - h, centre[k] + h)
                })
                .collect();
            let system = BoxSystem::new(&robot, &region, &applied).unwrap();
            let t = candidate(&system).unwrap();
            let bounds: Vec<(Interval, Interval)> = system
                .cables
                .iter()
                .zip(&t)
                .map(|(c, &ti)| vertical_force(c, ti).unwrap())
                .collect();
            let mid = DMatrix::from_fn(6, 6, |k, i| system.columns[i][k].mid());
            let inverse = mid.try_inverse().unwrap();
            let c: [[f64; 6]; 6] =
                std::array::from_fn(|k| std::array::from_fn(|j| inverse[(k, j)]));
            let basic: Vec<usize> = (0..6).collect();
            let naive: Vec<[Interval; 6]> =
                (0..6).map(|i| times_rows(&c, &system.columns[i])).collect();
            let frame = BoxFrame::new(&region);
            let a_b: Vec<[Interval; 6]> = centred_columns(&robot, &frame, &c, &naive, &basic);
            let a_b: Vec<&[Interval]> = a_b.iter().map(|col| &col[..]).collect();
            let a_b = IMatrix::from_columns(6, &a_b);
            let Some(a_b) = PreparedMatrix::new(&a_b) else {
                continue;
            };
            let of = (&robot, &frame, &applied);
            let Some(enclosure) = centred_solutions(of, &system, &t, &bounds, &c, &basic, &a_b)
            else {
                continue;
            };
            for k in 0..30 {
                let f = |j: usize| ((k * 7 + j * 3) % 11) as f64 / 10.0;
                let pose: [f64; 6] = std::array::from_fn(|j| {
                    region[j].lo() + f(j) * (region[j].hi() - region[j].lo())
                });
                let state = inverse_geometrico_static(&robot, pose, [0.0; 6]).unwrap();
                let at: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
                let here = BoxSystem::new(&robot, &at, &applied).unwrap();
                for i in 0..6 {
                    let force = state.cables[i].catenary.force;
                    let (span, rise) = (here.cables[i].span.mid(), here.cables[i].rise.mid());
                    let t_star = force.horizontal / span;
                    let s = force.vertical - t_star * rise;
                    if !(t[i].contains(t_star) && bounds[i].0.contains(s)) {
                        continue;
                    }
                    let slack = 1e-9 * t_star;
                    assert!(
                        enclosure[i].lo() - slack <= t_star && t_star <= enclosure[i].hi() + slack,
                        "cable {i} at {pose:?}: {t_star} outside {}",
                        enclosure[i]
                    );
                    checked += 1;
                }
            }
        }
        assert!(checked > 100, "{checked} checks");
    }
}
