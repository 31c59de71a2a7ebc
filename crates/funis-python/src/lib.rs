//! The Python binding of funis: `funis._core`. Conversions only: each
//! function converts its arguments, calls the core, and converts the result
//! (arrays, typed objects, Python objects from the core's serde form) or
//! maps its error (`errors.rs`, one exhaustive mapping).

mod cable;
mod distributed;
mod errors;
mod job;
mod parallel;
mod robot;
mod synthesis;
mod trajectory;

use funis::solver::BoxTable;
use pyo3::prelude::*;

/// The native module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<robot::PyRobot>()?;
    m.add_class::<robot::PyEquilibrium>()?;
    m.add_class::<job::PyJob>()?;
    m.add_class::<job::PyAnalysis>()?;
    m.add_class::<distributed::PyWorker>()?;
    m.add_class::<distributed::PyDesignWorker>()?;
    m.add_function(wrap_pyfunction!(robot::read_robot, m)?)?;
    m.add_function(wrap_pyfunction!(robot::mesh_surface, m)?)?;
    m.add_function(wrap_pyfunction!(robot::robot_from_json, m)?)?;
    m.add_function(wrap_pyfunction!(job::read_job, m)?)?;
    m.add_function(wrap_pyfunction!(job::run_analysis, m)?)?;
    m.add_function(wrap_pyfunction!(job::pave, m)?)?;
    m.add_function(wrap_pyfunction!(job::interval_op, m)?)?;
    m.add_function(wrap_pyfunction!(job::evaluate_poses, m)?)?;
    m.add_function(wrap_pyfunction!(job::evaluate_job_poses, m)?)?;
    m.add_function(wrap_pyfunction!(job::explain_job_poses, m)?)?;
    m.add_function(wrap_pyfunction!(job::explain_poses, m)?)?;
    m.add_class::<synthesis::PySynthesisJob>()?;
    m.add_class::<synthesis::PySynthesis>()?;
    m.add_function(wrap_pyfunction!(synthesis::read_synthesis_job, m)?)?;
    m.add_function(wrap_pyfunction!(synthesis::run_synthesis, m)?)?;
    m.add_function(wrap_pyfunction!(synthesis::run_blame, m)?)?;
    m.add_class::<trajectory::PyTrajectoryJob>()?;
    m.add_class::<trajectory::PyTrajectoryCheck>()?;
    m.add_function(wrap_pyfunction!(trajectory::read_trajectory_job_file, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory::run_trajectory, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory::evaluate_trajectory_poses, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory::path_poses, m)?)?;
    m.add_function(wrap_pyfunction!(cable::catenary_end_forces, m)?)?;
    m.add_function(wrap_pyfunction!(cable::catenary_profile, m)?)?;
    m.add_function(wrap_pyfunction!(cable::catenary_length, m)?)?;
    m.add("INSIDE", BoxTable::INSIDE)?;
    m.add("OUTSIDE", BoxTable::OUTSIDE)?;
    m.add("UNDETERMINED", BoxTable::UNDETERMINED)?;
    m.add("PENDING", BoxTable::PENDING)?;
    m.add("NOT_CERTIFIABLE", synthesis::NOT_CERTIFIABLE)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
