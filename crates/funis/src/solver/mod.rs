//! Branch-and-prune pavers and contractors (SPEC 2.2–2.5).

mod bisection;
mod constraint;
mod decide;
mod hc4;
mod partition;
mod pave;
mod paving;
mod settings;
mod shaving;
mod split;
mod stored;

pub use bisection::{choose_dimension, is_small, Bisection, Measure};
pub use constraint::{evaluate_unsplit, Constraint, UnknownName, Verdict};
pub use decide::{evaluate_batch, Outcome, Problem};
pub use hc4::{Expr, ExprBuilder, NodeId, Revision, MAX_NODES};
pub use partition::check_partition;
pub use pave::{
    pave, pave_resume, pave_resume_with, refine, Failure, Progress, RemoteEvaluator, FRONTIER,
};
pub use paving::{BoxTable, Counts, OutsideBox, Paving, PendingBox, Status, Volumes};
pub use settings::{PaveSettings, Traversal};
pub use shaving::shave;
pub use stored::{LeafStore, Leaves, StoredLeaves, StoredPart};
