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
//!   their enclosure): if the enclosure of the solutions lies within `[T*]`,
//!   the map `T* ↦ solution(s(T*))` sends `[T*]` into itself and Brouwer's
//!   theorem gives an equilibrium at every pose, parameter value and wrench
//!   of the box; its tensions at B are enclosed and checked against the
//!   limits.
//!
//! Both tests are sufficient only. Fewer than six cables are never inside.

use crate::cable::{enclose_cable, proven_empty, BoxCable, BoxSystem, CableEnclosure, CableRole};
use crate::interval::Interval;
use crate::robot::Robot;
use crate::solver::{Constraint, Verdict};
use crate::statics::{centred_solution, enclose_solutions_hbr, pivoted_columns, IMatrix};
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

    fn outside(&self, region: &[Interval]) -> bool {
        let centre = self.wrench.map(|w| Interval::point(w.mid()));
        let Ok(system) = BoxSystem::new(&self.robot, region, &centre) else {
            return false;
        };
        let open = vec![CableRole::Undetermined; system.cables.len()];
        proven_empty(&system.polytope, &system.cables, &open, self.tension_floor)
    }

    fn inside(&self, region: &[Interval]) -> bool {
        let Ok(system) = BoxSystem::new(&self.robot, region, &self.wrench) else {
            return false;
        };
        let m = system.cables.len();
        if m < 6 {
            return false;
        }
        let Some(cables) = candidate(&system).and_then(|t| taut_equilibrium(&system, t)) else {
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
        // The existence proof is the cheaper test.
        if self.inside(region) {
            Verdict::Inside
        } else if self.outside(region) {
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
/// at every pose, parameter value and wrench of the box, or `None`.
fn taut_equilibrium(system: &BoxSystem, mut t: Vec<Interval>) -> Option<Vec<CableEnclosure>> {
    let m = system.cables.len();
    let mid = DMatrix::from_fn(6, m, |k, i| system.columns[i][k].mid());
    let order = pivoted_columns(&mid);
    let (basic, nonbasic) = order.split_at(6);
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
        let a_b: Vec<&[Interval]> = basic.iter().map(|&i| &system.columns[i][..]).collect();
        let solutions = enclose_solutions_hbr(&IMatrix::from_columns(6, &a_b), &rhs)?;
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
