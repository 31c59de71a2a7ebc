//! Point-wise tension distribution (issue 3, item 5): tensions within limits
//! that balance an external wrench at one pose, `W·τ + w_ext = 0`.
//!
//! These are floating-point tools for one pose (commands, plots,
//! cross-checks); they never decide a box. Every result reports its
//! equilibrium residual and whether every tension is within its limits.

use super::{nominal_weight_wrench, pseudo_inverse, wrench_matrix, GUIDE_EPS};
use crate::robot::{Geometry, Pose, Robot};
use crate::solver::UnknownName;
use nalgebra::{DMatrix, DVector, Vector6};
use serde::Serialize;

/// How to choose among the tensions that balance the wrench.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TensionMethod {
    /// The minimum 2-norm solution `τ = −W⁺·w` (limits checked, not imposed).
    MinNorm,
    /// The improved closed-form method of Pott (2013): the solution nearest to
    /// the middle of the limits, cables that violate a limit being fixed at it
    /// one at a time and the rest recomputed.
    ClosedForm,
    /// Linear programming: minimise the sum of the tensions within the limits.
    LpSum,
    /// Linear programming: minimise the largest tension within the limits.
    LpMax,
}

impl TensionMethod {
    /// The method named `min-norm`, `closed-form`, `lp-sum` or `lp-max`.
    ///
    /// # Errors
    ///
    /// [`UnknownName`] for another name.
    pub fn from_name(name: &str) -> Result<TensionMethod, UnknownName> {
        match name {
            "min-norm" => Ok(TensionMethod::MinNorm),
            "closed-form" => Ok(TensionMethod::ClosedForm),
            "lp-sum" => Ok(TensionMethod::LpSum),
            "lp-max" => Ok(TensionMethod::LpMax),
            other => Err(UnknownName {
                what: "tension method",
                name: other.into(),
                known: "min-norm, closed-form, lp-sum or lp-max",
            }),
        }
    }
}

/// The tensions found at a pose, or why none were.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TensionDistribution {
    /// The method used.
    pub method: TensionMethod,
    /// Whether the tensions balance the wrench (residual below 1e-6 of its
    /// scale) with every tension within its limits.
    pub feasible: bool,
    /// Tensions (N), one per cable; empty when the method found none.
    pub tensions: Vec<f64>,
    /// Largest absolute entry of `W·τ + w_ext` (N or N·m).
    pub residual: f64,
    /// The external wrench balanced, `[f; m]` (N, N·m about Q, world frame).
    pub wrench: [f64; 6],
    /// Why the distribution is infeasible, if it is.
    pub message: Option<String>,
}

/// Tension limits `[τ_min, τ_max]` (N) of each cable: the robot's, midpoints
/// of their intervals; `[0, ∞)` where not given.
fn limits(robot: &Robot) -> (Vec<f64>, Vec<f64>) {
    let lo = robot
        .cables
        .iter()
        .map(|c| c.tension_min.map_or(0.0, |t| t.mid()))
        .collect();
    let hi = robot
        .cables
        .iter()
        .map(|c| c.tension_max.map_or(f64::INFINITY, |t| t.mid()))
        .collect();
    (lo, hi)
}

/// Tensions at `pose` (m, rad) balancing the platform's weight plus an
/// applied wrench `applied` (N, N·m about Q, world frame) on the nominal
/// geometry, by `method`.
#[must_use]
pub fn tension_distribution(
    robot: &Robot,
    pose: Pose,
    applied: [f64; 6],
    method: TensionMethod,
) -> TensionDistribution {
    let g = Geometry::nominal(robot);
    let w = wrench_matrix(&g, pose);
    let wrench = nominal_weight_wrench(robot, pose) + Vector6::from_column_slice(&applied);
    let (lo, hi) = limits(robot);
    let target = -DVector::from_column_slice(wrench.as_slice());
    let found = match method {
        TensionMethod::MinNorm => {
            min_norm(&w, &target).ok_or("the wrench matrix has no pseudo-inverse".to_string())
        }
        TensionMethod::ClosedForm => closed_form(&w, &target, &lo, &hi),
        TensionMethod::LpSum | TensionMethod::LpMax => {
            linear_program(&w, &target, &lo, &hi, method == TensionMethod::LpMax)
        }
    };
    let wrench_array: [f64; 6] = std::array::from_fn(|k| wrench[k]);
    match found {
        Ok(tau) => {
            let r = &w * &tau - &target;
            let residual = r.amax();
            let scale = 1.0 + target.amax();
            let within = tau
                .iter()
                .zip(&lo)
                .zip(&hi)
                .all(|((t, l), h)| *l - 1e-9 * scale <= *t && *t <= *h + 1e-9 * scale);
            let balanced = residual <= 1e-6 * scale;
            let message = match (balanced, within) {
                (true, true) => None,
                (false, _) => Some(format!(
                    "no tensions balance the wrench (residual {residual:.3e})"
                )),
                (true, false) => Some(describe_violations(&tau, &lo, &hi)),
            };
            TensionDistribution {
                method,
                feasible: balanced && within,
                tensions: tau.iter().copied().collect(),
                residual,
                wrench: wrench_array,
                message,
            }
        }
        Err(message) => TensionDistribution {
            method,
            feasible: false,
            tensions: Vec::new(),
            residual: f64::NAN,
            wrench: wrench_array,
            message: Some(message),
        },
    }
}

fn describe_violations(tau: &DVector<f64>, lo: &[f64], hi: &[f64]) -> String {
    let bad: Vec<String> = tau
        .iter()
        .enumerate()
        .filter(|(i, t)| **t < lo[*i] || **t > hi[*i])
        .map(|(i, t)| format!("cable {} at {t:.3} N outside [{}, {}]", i + 1, lo[i], hi[i]))
        .collect();
    format!("tension limits violated: {}", bad.join("; "))
}

fn min_norm(w: &DMatrix<f64>, target: &DVector<f64>) -> Option<DVector<f64>> {
    let pinv = pseudo_inverse(w.clone(), GUIDE_EPS)?;
    Some(pinv * target)
}

/// Pott's improved closed-form method: τ = τ_m + W⁺(t − W·τ_m) with τ_m the
/// middle of the limits; while some tension leaves its limits, the worst cable
/// is fixed at the limit it crossed and the others are recomputed, as long as
/// at least as many free cables as wrench rows remain.
fn closed_form(
    w: &DMatrix<f64>,
    target: &DVector<f64>,
    lo: &[f64],
    hi: &[f64],
) -> Result<DVector<f64>, String> {
    let m = w.ncols();
    let mut fixed: Vec<Option<f64>> = vec![None; m];
    loop {
        let free: Vec<usize> = (0..m).filter(|&i| fixed[i].is_none()).collect();
        if free.len() < w.nrows() {
            return Err(format!(
                "closed-form method: only {} cables left free after fixing the others at their limits",
                free.len()
            ));
        }
        let mut rhs = target.clone();
        for (i, f) in fixed.iter().enumerate() {
            if let Some(t) = f {
                rhs -= w.column(i) * *t;
            }
        }
        let wf = w.select_columns(free.iter());
        let middle = DVector::from_iterator(
            free.len(),
            free.iter().map(|&i| {
                if hi[i].is_finite() {
                    0.5 * (lo[i] + hi[i])
                } else {
                    lo[i]
                }
            }),
        );
        let pinv = pseudo_inverse(wf.clone(), GUIDE_EPS)
            .ok_or("closed-form method: the free cables' wrench matrix has no pseudo-inverse")?;
        let tau_free = &middle + pinv * (&rhs - &wf * &middle);
        let worst = free
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                (
                    i,
                    (lo[i] - tau_free[k]).max(tau_free[k] - hi[i]),
                    tau_free[k],
                )
            })
            .filter(|(_, v, _)| *v > 0.0)
            .max_by(|a, b| a.1.total_cmp(&b.1));
        match worst {
            None => {
                let mut tau = DVector::zeros(m);
                for (k, &i) in free.iter().enumerate() {
                    tau[i] = tau_free[k];
                }
                for (i, f) in fixed.iter().enumerate() {
                    if let Some(t) = f {
                        tau[i] = *t;
                    }
                }
                return Ok(tau);
            }
            Some((i, _, t)) => fixed[i] = Some(if t < lo[i] { lo[i] } else { hi[i] }),
        }
    }
}

fn linear_program(
    w: &DMatrix<f64>,
    target: &DVector<f64>,
    lo: &[f64],
    hi: &[f64],
    minimise_max: bool,
) -> Result<DVector<f64>, String> {
    use super::dense_lp::Problem;
    use minilp::{ComparisonOp, OptimizationDirection};
    let m = w.ncols();
    let mut problem = Problem::new(OptimizationDirection::Minimize);
    let vars: Vec<_> = (0..m)
        .map(|i| problem.add_var(if minimise_max { 0.0 } else { 1.0 }, (lo[i], hi[i])))
        .collect();
    let top = minimise_max.then(|| problem.add_var(1.0, (f64::NEG_INFINITY, f64::INFINITY)));
    for r in 0..w.nrows() {
        let row: Vec<_> = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (*v, w[(r, i)]))
            .collect();
        problem.add_constraint(row.as_slice(), ComparisonOp::Eq, target[r]);
    }
    if let Some(t) = top {
        for v in &vars {
            problem.add_constraint([(*v, 1.0), (t, -1.0)], ComparisonOp::Le, 0.0);
        }
    }
    let solution =
        super::guarded_lp::solve_or_say(&problem).map_err(|e| format!("linear program: {e}"))?;
    Ok(DVector::from_iterator(m, vars.iter().map(|v| solution[*v])))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::read_robot;

    fn ipanema() -> Robot {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/ipanema2/robot.toml");
        read_robot(&path).unwrap()
    }

    #[test]
    fn every_method_balances_the_weight_at_the_home_pose() {
        let robot = ipanema();
        for method in [
            TensionMethod::MinNorm,
            TensionMethod::ClosedForm,
            TensionMethod::LpSum,
            TensionMethod::LpMax,
        ] {
            let d = tension_distribution(&robot, [0.0, 0.0, 3.0, 0.0, 0.0, 0.0], [0.0; 6], method);
            assert!(d.residual < 1e-8, "{method:?}: {d:?}");
            if method != TensionMethod::MinNorm {
                assert!(d.feasible, "{method:?}: {d:?}");
                assert!(
                    d.tensions
                        .iter()
                        .all(|t| (-1e-9..=200.0 + 1e-9).contains(t)),
                    "{d:?}"
                );
            }
        }
        let sum = tension_distribution(
            &robot,
            [0.0, 0.0, 3.0, 0.0, 0.0, 0.0],
            [0.0; 6],
            TensionMethod::LpSum,
        );
        let cf = tension_distribution(
            &robot,
            [0.0, 0.0, 3.0, 0.0, 0.0, 0.0],
            [0.0; 6],
            TensionMethod::ClosedForm,
        );
        assert!(sum.tensions.iter().sum::<f64>() <= cf.tensions.iter().sum::<f64>() + 1e-6);
        let max = tension_distribution(
            &robot,
            [0.0, 0.0, 3.0, 0.0, 0.0, 0.0],
            [0.0; 6],
            TensionMethod::LpMax,
        );
        let largest = |d: &TensionDistribution| d.tensions.iter().copied().fold(0.0, f64::max);
        assert!(largest(&max) <= largest(&sum) + 1e-6);
    }

    #[test]
    fn infeasibility_is_reported() {
        let robot = ipanema();
        // 5 kN sideways: far beyond 8 cables of at most 200 N.
        for method in [
            TensionMethod::ClosedForm,
            TensionMethod::LpSum,
            TensionMethod::LpMax,
        ] {
            let d = tension_distribution(
                &robot,
                [0.0, 0.0, 3.0, 0.0, 0.0, 0.0],
                [5000.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                method,
            );
            assert!(!d.feasible, "{method:?}: {d:?}");
            assert!(d.message.is_some());
        }
    }
}
