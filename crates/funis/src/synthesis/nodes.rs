//! Discrete designs (thesis 5.7.3): winches on a grid of connection nodes,
//! each known within its uncertainty box. The synthesis searches the
//! continuous hull; then every combination of nodes (one per discrete
//! variable) is decided from its box `N` (each node ± its tolerance; the
//! continuous variables over their ranges):
//!
//! * **valid** if `N`'s discrete part lies in a solution box (every design
//!   of that box, so of the node's uncertainty, is valid), or else if a
//!   synthesis of `N` alone (its continuous variables bisected, its discrete
//!   ones not: a node box is their minimal width) finds a solution;
//! * **invalid** if, with no continuous variable, `N` meets a rejected box
//!   (every design of which fails) or holds the failing design of a not
//!   certifiable one, or if the synthesis of `N` rejects all of it or finds
//!   a failing design in it: a design of the node's uncertainty box fails;
//! * **undetermined** otherwise.
//!
//! A node is valid with the continuous sub-box of its solution: the box
//! reported is a solution design box (discrete variables at the node's
//! uncertainty).

use super::decide::SynthesisTask;
use super::search::{synthesize_resume, Synthesis, SynthesisSettings};
use super::variables::{NodeResult, NodeStatus};
use super::SynthesisError;
use crate::interval::IntervalBox;

/// Combinations of nodes decided at most (beyond, the first ones only).
pub const MAX_COMBINATIONS: usize = 100_000;

/// The combinations of nodes of `problem`'s discrete variables, decided
/// (module documentation) from `synthesis`, a finished synthesis of it.
///
/// # Errors
///
/// [`SynthesisError`] as [`synthesize_resume`].
pub fn decide_nodes(
    problem: &SynthesisTask,
    settings: &SynthesisSettings,
    synthesis: &Synthesis,
) -> Result<Vec<NodeResult>, SynthesisError> {
    let discrete: Vec<usize> = (0..problem.variables.len())
        .filter(|&k| !problem.variables[k].nodes.is_empty())
        .collect();
    if discrete.is_empty() {
        return Ok(Vec::new());
    }
    let continuous = discrete.len() < problem.variables.len();
    let mut out = Vec::new();
    for combination in combinations(problem, &discrete).take(MAX_COMBINATIONS) {
        let mut region = synthesis.initial.clone();
        for (&k, &n) in discrete.iter().zip(&combination) {
            region.0[k] = problem.variables[k].node_box(n);
        }
        let values = discrete
            .iter()
            .zip(&combination)
            .map(|(&k, &n)| problem.variables[k].nodes[n])
            .collect();
        let within = |b: &IntervalBox| discrete.iter().all(|&k| region.0[k].subset(b.0[k]));
        let meets = |b: &IntervalBox| b.0.iter().zip(&region.0).all(|(x, y)| !x.disjoint(*y));
        let result = if let Some(s) = synthesis.solutions.iter().find(|s| within(s)) {
            let mut solution = s.clone();
            for &k in &discrete {
                solution.0[k] = region.0[k];
            }
            NodeResult {
                values,
                status: NodeStatus::Valid,
                solution: Some(solution),
            }
        } else if !continuous
            && (synthesis.rejected.iter().any(|r| meets(&r.region))
                || synthesis
                    .not_certifiable
                    .iter()
                    .any(|r| region.contains(&r.design)))
        {
            NodeResult {
                values,
                status: NodeStatus::Invalid,
                solution: None,
            }
        } else {
            alone(problem, settings, region, values)?
        };
        out.push(result);
    }
    Ok(out)
}

/// The node box decided by a synthesis of its own (one step: the last).
fn alone(
    problem: &SynthesisTask,
    settings: &SynthesisSettings,
    region: IntervalBox,
    values: Vec<f64>,
) -> Result<NodeResult, SynthesisError> {
    let one_step = SynthesisSettings {
        steps: 1,
        max_time_s: None,
        ..settings.clone()
    };
    let state = Synthesis::start(region.clone(), vec![region], &problem.task.region);
    let result = synthesize_resume(problem, &one_step, state, &mut |_| true)?;
    let v = result.volumes();
    let status = if !result.solutions.is_empty() {
        NodeStatus::Valid
    } else if v.undetermined == 0.0 {
        NodeStatus::Invalid
    } else {
        NodeStatus::Undetermined
    };
    Ok(NodeResult {
        values,
        status,
        solution: result.solutions.first().cloned(),
    })
}

/// Every combination of node indices of the `discrete` variables, the last
/// variable's fastest.
fn combinations<'a>(
    problem: &'a SynthesisTask,
    discrete: &'a [usize],
) -> impl Iterator<Item = Vec<usize>> + 'a {
    let counts: Vec<usize> = discrete
        .iter()
        .map(|&k| problem.variables[k].nodes.len())
        .collect();
    let total: usize = counts.iter().product();
    (0..total).map(move |mut code| {
        let mut out = vec![0; counts.len()];
        for (slot, &n) in out.iter_mut().zip(&counts).rev() {
            *slot = code % n;
            code /= n;
        }
        out
    })
}
