//! The Python binding of funis: `funis._core`. Newtypes around core types,
//! the error mapping and the module; no logic (each function converts its
//! arguments and calls one core function).

use funis::analysis::Analysis;
use funis::constraints::ConstraintSpec;
use funis::interval::{apply_named, Interval, IntervalBox};
use funis::job::{read_checkpoint, Job};
use funis::robot::{inverse_kinematics, Geometry, Robot};
use funis::solver::{BoxTable, PaveSettings, Progress};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// Maps every core error onto the exception hierarchy of `funis.errors`.
fn to_py_err(e: funis::Error) -> PyErr {
    let (class, details): (&str, Vec<(&str, String)>) = match &e {
        funis::Error::File(f) => match f {
            funis::io::FileError::Io { file, .. } => {
                ("InputFileError", vec![("file", file.display().to_string())])
            }
            funis::io::FileError::Syntax { file, line, .. } => (
                "InputFileError",
                vec![
                    ("file", file.display().to_string()),
                    ("line", line.to_string()),
                ],
            ),
            funis::io::FileError::Parameter { .. } => ("InvalidArgumentError", vec![]),
            funis::io::FileError::Invalid {
                file, line, key, ..
            } => (
                "InputFileError",
                vec![
                    ("file", file.display().to_string()),
                    ("line", line.to_string()),
                    ("key", key.clone()),
                ],
            ),
        },
        funis::Error::Analysis(funis::analysis::AnalysisError::Mesh(
            funis::collision::MeshError::Read { file, .. }
            | funis::collision::MeshError::Invalid { file, .. },
        ))
        | funis::Error::Mesh(
            funis::collision::MeshError::Read { file, .. }
            | funis::collision::MeshError::Invalid { file, .. },
        ) => ("InputFileError", vec![("file", file.clone())]),
        funis::Error::Analysis(_) => ("AnalysisError", vec![]),
        funis::Error::Checkpoint(_) | funis::Error::Mismatch(_) => ("CheckpointError", vec![]),
        funis::Error::Cable(funis::cable::CableError::NoConvergence(_)) => {
            ("ConvergenceError", vec![])
        }
        funis::Error::Cable(funis::cable::CableError::InvalidArgument(_))
        | funis::Error::Box(_)
        | funis::Error::UnknownName(_)
        | funis::Error::InvalidArgument(_) => ("InvalidArgumentError", vec![]),
    };
    let message = e.to_string();
    Python::attach(|py| {
        let build = || -> PyResult<PyErr> {
            let errors = py.import("funis.errors")?;
            let kwargs = PyDict::new(py);
            for (k, v) in details {
                kwargs.set_item(k, v)?;
            }
            let instance = errors
                .getattr(class)?
                .call((message.clone(),), Some(&kwargs))?;
            Ok(PyErr::from_value(instance))
        };
        build().unwrap_or_else(|err| err)
    })
}

fn core<T>(r: Result<T, impl Into<funis::Error>>) -> PyResult<T> {
    r.map_err(|e| to_py_err(e.into()))
}

fn to_json<T: serde::Serialize>(value: &T) -> PyResult<String> {
    serde_json::to_string(value)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}

/// Two `(n, 3)` arrays.
type PointArrays<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);

/// `lo`, `hi`, `status`, `constraint` of every box.
type BoxArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<i8>>,
    Bound<'py, PyArray1<i16>>,
);

/// A robot with its tolerances (see `funis.Robot`).
#[pyclass(name = "Robot", module = "funis._core", frozen)]
struct PyRobot(Robot);

#[pymethods]
impl PyRobot {
    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.0.name.clone()
    }

    /// Number of cables.
    #[getter]
    fn n_cables(&self) -> usize {
        self.0.n_cables()
    }

    /// The cable model: `"segment"`, `"elastic"` or `"catenary"`.
    #[getter]
    fn cable_model(&self) -> &'static str {
        match self.0.cable_model {
            funis::robot::CableModel::Segment => "segment",
            funis::robot::CableModel::Elastic => "elastic",
            funis::robot::CableModel::Catenary => "catenary",
        }
    }

    /// The same robot with another cable model.
    fn with_cable_model(&self, name: &str) -> PyResult<PyRobot> {
        let model = match name {
            "segment" => funis::robot::CableModel::Segment,
            "elastic" => funis::robot::CableModel::Elastic,
            "catenary" => funis::robot::CableModel::Catenary,
            other => {
                return core(Err(funis::Error::InvalidArgument(format!(
                "unknown cable model {other:?}: expected \"segment\", \"elastic\" or \"catenary\""
            ))))
            }
        };
        let mut robot = self.0.clone();
        robot.cable_model = model;
        Ok(PyRobot(robot))
    }

    /// The resolved robot as JSON (every parameter `[lo, hi]`, SI units).
    fn to_json(&self) -> PyResult<String> {
        to_json(&self.0)
    }

    /// Nominal exit points (world frame) and platform points (platform
    /// frame), `(n_cables, 3)` arrays in m.
    fn nominal_points<'py>(&self, py: Python<'py>) -> PyResult<PointArrays<'py>> {
        let g = Geometry::nominal(&self.0);
        Ok((array2(py, &g.exit_points)?, array2(py, &g.platform_points)?))
    }

    /// Point-wise inverse kinematics with the nominal geometry at
    /// `pose = (x, y, z, roll, pitch, yaw)` (m, rad).
    fn inverse_kinematics<'py>(
        &self,
        py: Python<'py>,
        pose: [f64; 6],
    ) -> PyResult<Bound<'py, PyDict>> {
        let ik = inverse_kinematics(&Geometry::nominal(&self.0), pose);
        let d = PyDict::new(py);
        d.set_item("attachment_points", array2(py, &ik.attachment_points)?)?;
        d.set_item("chords", array2(py, &ik.chords)?)?;
        d.set_item("lengths", PyArray1::from_vec(py, ik.lengths))?;
        d.set_item("unit_vectors", array2(py, &ik.unit_vectors)?)?;
        Ok(d)
    }

    /// The exact inverse geometrico-static problem with elastic catenary
    /// cables at `pose` (m, rad) under the weight plus `applied`.
    fn catenary_inverse<'py>(
        &self,
        py: Python<'py>,
        pose: [f64; 6],
        applied: [f64; 6],
    ) -> PyResult<Bound<'py, PyDict>> {
        let state = py.detach(|| funis::cable::inverse_geometrico_static(&self.0, pose, applied));
        static_state_dict(py, &self.0, &core(state)?)
    }

    /// The exact forward geometrico-static problem: the equilibrium pose
    /// with unstretched lengths `lengths` (m), by Newton from `start`.
    fn catenary_forward<'py>(
        &self,
        py: Python<'py>,
        lengths: Vec<f64>,
        start: [f64; 6],
        applied: [f64; 6],
    ) -> PyResult<Bound<'py, PyDict>> {
        let state = py
            .detach(|| funis::cable::forward_geometrico_static(&self.0, &lengths, start, applied));
        static_state_dict(py, &self.0, &core(state)?)
    }

    /// The inverse geometrico-static model over the pose box `[lo, hi]` (m,
    /// rad) with elastic catenary cables under the weight plus an applied
    /// wrench in `[applied_lo, applied_hi]`: the weak cable configurations
    /// and their enclosures, as JSON (intervals as `[lo, hi]`).
    fn catenary_box_model(
        &self,
        py: Python<'_>,
        lo: [f64; 6],
        hi: [f64; 6],
        applied_lo: [f64; 6],
        applied_hi: [f64; 6],
    ) -> PyResult<String> {
        let region = core(IntervalBox::from_bounds(&lo, &hi))?;
        let applied = core(
            (0..6)
                .map(|k| {
                    Interval::try_new(applied_lo[k], applied_hi[k]).ok_or_else(|| {
                        funis::Error::InvalidArgument(format!(
                            "applied wrench component {k}: [{}, {}] is not an interval",
                            applied_lo[k], applied_hi[k]
                        ))
                    })
                })
                .collect::<Result<Vec<_>, _>>(),
        )?;
        let applied: [Interval; 6] = std::array::from_fn(|k| applied[k]);
        let model =
            py.detach(|| funis::cable::inverse_model_over_box(&self.0, &region.0, &applied));
        to_json(&core(model)?)
    }

    /// Point-wise tension distribution at `pose` (m, rad) balancing the
    /// platform's weight plus `applied` (N, N·m about Q), as JSON.
    fn tension_distribution(
        &self,
        pose: [f64; 6],
        applied: [f64; 6],
        method: &str,
    ) -> PyResult<String> {
        let method = core(funis::statics::TensionMethod::from_name(method))?;
        to_json(&funis::statics::tension_distribution(
            &self.0, pose, applied, method,
        ))
    }
}

/// The fields of an equilibrium with catenary cables, as arrays.
fn static_state_dict<'py>(
    py: Python<'py>,
    robot: &Robot,
    state: &funis::cable::StaticState,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let cables = &state.cables;
    let column = |f: &dyn Fn(&funis::cable::CableState) -> f64| {
        PyArray1::from_vec(py, cables.iter().map(f).collect())
    };
    d.set_item("pose", state.pose.to_vec())?;
    d.set_item("residual", state.residual)?;
    d.set_item("iterations", state.iterations)?;
    d.set_item(
        "unstretched_lengths",
        column(&|c| c.catenary.unstretched_length),
    )?;
    d.set_item("horizontal_b", column(&|c| c.catenary.force.horizontal))?;
    d.set_item("vertical_b", column(&|c| c.catenary.force.vertical))?;
    d.set_item("tension_a", column(&|c| c.catenary.tension(0.0)))?;
    d.set_item(
        "tension_b",
        column(&|c| c.catenary.tension(c.catenary.unstretched_length)),
    )?;
    d.set_item("max_sag", column(&|c| c.catenary.max_sag(0.0, 1.0)))?;
    d.set_item(
        "max_distance_to_chord",
        column(&|c| c.catenary.max_distance_to_chord()),
    )?;
    d.set_item(
        "weight_per_length",
        column(&|c| c.catenary.properties.weight_per_length),
    )?;
    d.set_item(
        "axial_stiffness",
        column(&|c| c.catenary.properties.axial_stiffness),
    )?;
    let rows = |f: &dyn Fn(&funis::cable::CableState) -> [f64; 3]| -> Vec<[f64; 3]> {
        cables.iter().map(f).collect()
    };
    d.set_item(
        "force_on_platform",
        array2(py, &rows(&|c| c.force_on_platform()))?,
    )?;
    d.set_item(
        "force_on_frame",
        array2(py, &rows(&|c| c.force_on_frame()))?,
    )?;
    d.set_item(
        "horizontal_directions",
        array2(py, &rows(&|c| c.horizontal_direction))?,
    )?;
    d.set_item(
        "exit_points",
        array2(py, &Geometry::nominal(robot).exit_points)?,
    )?;
    let status: Vec<&str> = cables
        .iter()
        .map(|c| match c.status {
            funis::cable::CableRole::Taut => "taut",
            _ => "slack",
        })
        .collect();
    d.set_item("status", status)?;
    let stability = match state.stability.stability {
        funis::cable::Stability::Stable => "stable",
        funis::cable::Stability::Unstable => "unstable",
        funis::cable::Stability::Marginal => "marginal",
    };
    d.set_item("stability", stability)?;
    d.set_item(
        "smallest_scaled_stiffness",
        state.stability.smallest_scaled_stiffness,
    )?;
    d.set_item("moved_from_start", state.moved_from_start)?;
    Ok(d)
}

fn array2<'py>(py: Python<'py>, rows: &[[f64; 3]]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([rows.len(), 3])
}

/// An analysis job (see `funis.Job`).
#[pyclass(name = "Job", module = "funis._core", frozen)]
struct PyJob(Job);

#[pymethods]
impl PyJob {
    /// The job's name.
    #[getter]
    fn name(&self) -> String {
        self.0.name.clone()
    }

    /// The robot.
    #[getter]
    fn robot(&self) -> PyRobot {
        PyRobot(self.0.task.robot.clone())
    }

    /// The output folder.
    #[getter]
    fn output_dir(&self) -> PathBuf {
        self.0.output_dir.clone()
    }

    /// The checkpoint file written during the run.
    #[getter]
    fn checkpoint(&self) -> Option<PathBuf> {
        self.0.checkpoint.clone()
    }

    /// The job as JSON.
    fn to_json(&self) -> PyResult<String> {
        to_json(&self.0)
    }

    /// A copy with other settings: ε (`eps_position` m, `eps_orientation`
    /// rad), box and time budgets, traversal, output folder.
    #[pyo3(signature = (eps_position=None, eps_orientation=None, max_boxes=None, max_time_s=None, traversal=None, output_dir=None))]
    fn with_settings(
        &self,
        eps_position: Option<f64>,
        eps_orientation: Option<f64>,
        max_boxes: Option<u64>,
        max_time_s: Option<f64>,
        traversal: Option<&str>,
        output_dir: Option<PathBuf>,
    ) -> PyResult<PyJob> {
        let traversal = traversal.map(parse_traversal).transpose()?;
        Ok(PyJob(Job::with_settings(
            &self.0,
            eps_position,
            eps_orientation,
            max_boxes,
            max_time_s,
            traversal,
            output_dir,
        )))
    }
}

fn parse_traversal(name: &str) -> PyResult<funis::solver::Traversal> {
    core(funis::solver::Traversal::from_name(name))
}

/// The result of an analysis or a paving (see `funis.Analysis`).
#[pyclass(name = "Analysis", module = "funis._core", frozen)]
struct PyAnalysis(Analysis);

#[pymethods]
impl PyAnalysis {
    /// The analysis as JSON: verdict, witness, status, counts, volumes, time
    /// and constraint names (not the boxes: see `boxes`).
    fn summary_json(&self) -> PyResult<String> {
        to_json(&self.0.summary())
    }

    /// Every box: `(lo, hi, status, constraint)`, with `lo`, `hi` of shape
    /// `(n, dim)`; status 1 inside, 0 outside, 2 undetermined, 3 pending;
    /// `constraint` the violated constraint of outside boxes (−1 otherwise).
    fn boxes<'py>(&self, py: Python<'py>) -> PyResult<BoxArrays<'py>> {
        let BoxTable {
            dim,
            lo,
            hi,
            status,
            constraint,
        } = self.0.paving.box_table();
        let n = status.len();
        Ok((
            PyArray1::from_vec(py, lo).reshape([n, dim])?,
            PyArray1::from_vec(py, hi).reshape([n, dim])?,
            PyArray1::from_vec(py, status),
            PyArray1::from_vec(py, constraint),
        ))
    }
}

/// Runs `f` without the GIL on a pool of `threads` threads (0: all cores),
/// calling the Python `progress(evaluated, fraction_done, inside, outside,
/// undetermined) -> bool` after every batch. The calling (main) thread stays
/// out of the pool and checks for Ctrl-C every 50 ms: Python runs signal
/// handlers on the main thread only. An interruption stops the run cleanly
/// (status `interrupted`, checkpoint written) instead of raising.
fn run_parallel<T: Send>(
    py: Python<'_>,
    threads: usize,
    progress: Option<Py<PyAny>>,
    f: impl FnOnce(&mut dyn FnMut(&Progress) -> bool) -> T + Send,
) -> PyResult<T> {
    use std::sync::atomic::{AtomicBool, Ordering};
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    let stop = AtomicBool::new(false);
    let mut callback_error: Option<PyErr> = None;
    let result = py.detach(|| {
        std::thread::scope(|scope| {
            let worker = scope.spawn(|| {
                pool.install(|| {
                    let mut callback = |p: &Progress| -> bool {
                        if stop.load(Ordering::Relaxed) {
                            return false;
                        }
                        let Some(cb) = &progress else { return true };
                        Python::attach(|py| {
                            match cb.call1(
                                py,
                                (
                                    p.evaluated,
                                    p.fraction_done,
                                    p.inside,
                                    p.outside,
                                    p.undetermined,
                                ),
                            ) {
                                Ok(v) => v.extract::<bool>(py).unwrap_or(true),
                                Err(e) => {
                                    callback_error = Some(e);
                                    false
                                }
                            }
                        })
                    };
                    f(&mut callback)
                })
            });
            while !worker.is_finished() {
                std::thread::sleep(std::time::Duration::from_millis(50));
                if Python::attach(|py| py.check_signals().is_err()) {
                    stop.store(true, Ordering::Relaxed);
                }
            }
            worker.join().expect("the paver thread panicked")
        })
    });
    match callback_error {
        Some(e) => Err(e),
        None => Ok(result),
    }
}

/// Reads and validates a robot file.
#[pyfunction]
fn read_robot(path: PathBuf) -> PyResult<PyRobot> {
    core(funis::io::read_robot(&path)).map(PyRobot)
}

/// Reads and validates a job file (and its robot file).
#[pyfunction]
fn read_job(path: PathBuf) -> PyResult<PyJob> {
    core(funis::job::read_job(&path)).map(PyJob)
}

/// Runs a job's analysis; `resume` names a checkpoint to continue, `refine`
/// re-opens its undetermined boxes at the job's (smaller) ε.
#[pyfunction]
#[pyo3(signature = (job, resume=None, refine=false, threads=0, progress=None))]
fn run_analysis(
    py: Python<'_>,
    job: &PyJob,
    resume: Option<PathBuf>,
    refine: bool,
    threads: usize,
    progress: Option<Py<PyAny>>,
) -> PyResult<PyAnalysis> {
    let start = resume.map(|p| core(read_checkpoint(&p))).transpose()?;
    let job = &job.0;
    let out = run_parallel(py, threads, progress, |cb| job.run(start, refine, cb))?;
    core(out).map(PyAnalysis)
}

/// Paves `region` (`lo`, `hi` of the pose box, m and rad) for a robot and
/// constraints given as `(name, {param: value})`.
#[pyfunction]
#[pyo3(signature = (robot, constraints, lo, hi, eps, bisection="largest-first", traversal="exhaustive", max_boxes=None, max_time_s=None, checkpoint=None, threads=0, progress=None))]
#[allow(clippy::too_many_arguments)]
fn pave(
    py: Python<'_>,
    robot: &PyRobot,
    constraints: Vec<(String, Vec<(String, String)>)>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    eps: Vec<f64>,
    bisection: &str,
    traversal: &str,
    max_boxes: Option<u64>,
    max_time_s: Option<f64>,
    checkpoint: Option<PathBuf>,
    threads: usize,
    progress: Option<Py<PyAny>>,
) -> PyResult<PyAnalysis> {
    let specs = constraint_specs(&constraints)?;
    let region = core(IntervalBox::from_bounds(&lo, &hi))?;
    let mut settings = PaveSettings::new(eps);
    settings.bisection = core(funis::solver::Bisection::from_name(bisection))?;
    settings.traversal = parse_traversal(traversal)?;
    settings.max_boxes = max_boxes;
    settings.max_time_s = max_time_s;
    let mut job = Job::for_region(robot.0.clone(), specs, region, settings);
    job.checkpoint = checkpoint;
    let out = run_parallel(py, threads, progress, |cb| job.run(None, false, cb))?;
    core(out).map(PyAnalysis)
}

/// Constraints given from Python as `(name, [(parameter, value)])`.
/// Constraints given as `(kind, [(parameter, value in TOML syntax)])`,
/// read by the registry as job files are (mesh files relative to the
/// current folder).
fn constraint_specs(
    constraints: &[(String, Vec<(String, String)>)],
) -> PyResult<Vec<ConstraintSpec>> {
    let here = std::path::Path::new(".");
    core(
        constraints
            .iter()
            .map(|(kind, p)| ConstraintSpec::from_pairs(kind, p, here))
            .collect::<Result<Vec<_>, _>>(),
    )
}

/// The verdict at each pose of an `(n, 6)` array (m, rad) of the
/// conjunction of `constraints`: 1 inside, 0 outside, 2 undetermined.
#[pyfunction]
#[pyo3(signature = (robot, constraints, poses, threads=0))]
fn evaluate_poses<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    constraints: Vec<(String, Vec<(String, String)>)>,
    poses: numpy::PyReadonlyArray2<'py, f64>,
    threads: usize,
) -> PyResult<Bound<'py, PyArray1<i8>>> {
    let specs = constraint_specs(&constraints)?;
    verdict_codes(py, &robot.0, &specs, &poses, threads)
}

/// Each constraint's verdict code at one pose of a job and which part of
/// it fails or is undecided: `[(name, code, culprit or None)]`.
#[pyfunction]
fn explain_job_pose(job: &PyJob, pose: [f64; 6]) -> PyResult<Vec<(String, i8, Option<String>)>> {
    let task = &job.0.task;
    let explained = core(funis::analysis::explain_pose(
        &task.robot,
        &task.constraints,
        pose,
    ))?;
    Ok(task
        .constraints
        .iter()
        .zip(explained)
        .map(|(c, (v, culprit))| (c.name().to_string(), verdict_code(v), culprit))
        .collect())
}

fn verdict_code(v: funis::solver::Verdict) -> i8 {
    match v {
        funis::solver::Verdict::Inside => BoxTable::INSIDE,
        funis::solver::Verdict::Outside => BoxTable::OUTSIDE,
        funis::solver::Verdict::Undetermined => BoxTable::UNDETERMINED,
    }
}

/// The same with a job's robot and constraints (meshes included).
#[pyfunction]
#[pyo3(signature = (job, poses, threads=0))]
fn evaluate_job_poses<'py>(
    py: Python<'py>,
    job: &PyJob,
    poses: numpy::PyReadonlyArray2<'py, f64>,
    threads: usize,
) -> PyResult<Bound<'py, PyArray1<i8>>> {
    verdict_codes(
        py,
        &job.0.task.robot,
        &job.0.task.constraints,
        &poses,
        threads,
    )
}

fn verdict_codes<'py>(
    py: Python<'py>,
    robot: &Robot,
    specs: &[ConstraintSpec],
    poses: &numpy::PyReadonlyArray2<'py, f64>,
    threads: usize,
) -> PyResult<Bound<'py, PyArray1<i8>>> {
    let array = poses.as_array();
    if array.ncols() != 6 {
        return Err(to_py_err(funis::Error::InvalidArgument(format!(
            "poses must be an (n, 6) array, got {} columns",
            array.ncols()
        ))));
    }
    let rows: Vec<[f64; 6]> = array
        .rows()
        .into_iter()
        .map(|r| std::array::from_fn(|k| r[k]))
        .collect();
    let verdicts = run_parallel(py, threads, None, |_| {
        funis::analysis::evaluate_poses(robot, specs, &rows)
    })?
    .map_err(|e| to_py_err(e.into()))?;
    let codes = verdicts.into_iter().map(verdict_code).collect();
    Ok(PyArray1::from_vec(py, codes))
}

type CatenaryArrays<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
);

/// Elastic catenaries, one per entry of the equal-length arrays (chord
/// `dx ≥ 0`, `dz`, unstretched length, axial stiffness, weight per length):
/// the force on each cable at B `(H, V)`, its maximum sag (to the chord's
/// line), its largest distance to the chord segment, and whether the solve
/// succeeded. With `strict`, the first failure raises instead
/// (NaN otherwise).
#[pyfunction]
#[pyo3(signature = (dx, dz, unstretched_length, axial_stiffness, weight_per_length, strict))]
fn catenary_end_forces<'py>(
    py: Python<'py>,
    dx: numpy::PyReadonlyArray1<'py, f64>,
    dz: numpy::PyReadonlyArray1<'py, f64>,
    unstretched_length: numpy::PyReadonlyArray1<'py, f64>,
    axial_stiffness: numpy::PyReadonlyArray1<'py, f64>,
    weight_per_length: numpy::PyReadonlyArray1<'py, f64>,
    strict: bool,
) -> PyResult<CatenaryArrays<'py>> {
    let (dx, dz) = (dx.as_array(), dz.as_array());
    let (l0, ea, w) = (
        unstretched_length.as_array(),
        axial_stiffness.as_array(),
        weight_per_length.as_array(),
    );
    let n = dx.len();
    if [dz.len(), l0.len(), ea.len(), w.len()]
        .iter()
        .any(|&k| k != n)
    {
        return Err(to_py_err(funis::Error::InvalidArgument(
            "catenary inputs must have the same length".into(),
        )));
    }
    let (mut h, mut v, mut sag, mut distance, mut ok) = (
        vec![f64::NAN; n],
        vec![f64::NAN; n],
        vec![f64::NAN; n],
        vec![f64::NAN; n],
        vec![false; n],
    );
    for k in 0..n {
        let properties = funis::cable::CableProperties {
            weight_per_length: w[k],
            axial_stiffness: ea[k],
        };
        match funis::cable::solve_end_force(properties, [dx[k], dz[k]], l0[k]) {
            Ok((c, _)) => {
                h[k] = c.force.horizontal;
                v[k] = c.force.vertical;
                sag[k] = c.max_sag(0.0, 1.0);
                distance[k] = c.max_distance_to_chord();
                ok[k] = true;
            }
            Err(e) if strict => return Err(to_py_err(e.into())),
            Err(_) => {}
        }
    }
    Ok((
        PyArray1::from_vec(py, h),
        PyArray1::from_vec(py, v),
        PyArray1::from_vec(py, sag),
        PyArray1::from_vec(py, distance),
        PyArray1::from_vec(py, ok),
    ))
}

/// The profile `(x, z)` of one catenary at `n` equal steps of unstretched
/// arc length, given the force at B.
#[pyfunction]
fn catenary_profile<'py>(
    py: Python<'py>,
    horizontal: f64,
    vertical: f64,
    unstretched_length: f64,
    axial_stiffness: f64,
    weight_per_length: f64,
    n: usize,
) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
    let properties = funis::cable::CableProperties {
        weight_per_length,
        axial_stiffness,
    };
    let c =
        funis::cable::Catenary::with_force(properties, unstretched_length, horizontal, vertical);
    let points = c.profile(n);
    (
        PyArray1::from_vec(py, points.iter().map(|p| p[0]).collect()),
        PyArray1::from_vec(py, points.iter().map(|p| p[1]).collect()),
    )
}

/// The unstretched length giving a horizontal force or a tension at B (one
/// of them), and the force `(L0, H, V)`.
#[pyfunction]
#[pyo3(signature = (dx, dz, axial_stiffness, weight_per_length, horizontal_force=None, tension=None))]
fn catenary_length(
    dx: f64,
    dz: f64,
    axial_stiffness: f64,
    weight_per_length: f64,
    horizontal_force: Option<f64>,
    tension: Option<f64>,
) -> PyResult<(f64, f64, f64)> {
    let properties = funis::cable::CableProperties {
        weight_per_length,
        axial_stiffness,
    };
    let c = match (horizontal_force, tension) {
        (Some(h), None) => core(funis::cable::solve_length_for_horizontal_force(
            properties,
            [dx, dz],
            h,
        ))?,
        (None, Some(t)) => core(funis::cable::solve_length_for_tension(
            properties,
            [dx, dz],
            t,
        ))?,
        _ => {
            return Err(to_py_err(funis::Error::InvalidArgument(
                "give exactly one of horizontal_force and tension (N)".into(),
            )))
        }
    };
    Ok((c.unstretched_length, c.force.horizontal, c.force.vertical))
}

/// Applies an interval operation by name to `[lo, hi]` pairs (for
/// cross-checks against other interval libraries); `None` if unknown.
#[pyfunction]
fn interval_op(op: &str, args: Vec<(f64, f64)>) -> PyResult<Option<(f64, f64)>> {
    let args = args
        .into_iter()
        .map(|(lo, hi)| {
            Interval::try_new(lo, hi).ok_or_else(|| {
                pyo3::exceptions::PyValueError::new_err(format!("invalid interval [{lo}, {hi}]"))
            })
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(apply_named(op, &args).map(|r| {
        if r.is_empty() {
            (f64::INFINITY, f64::NEG_INFINITY)
        } else {
            (r.lo(), r.hi())
        }
    }))
}

/// The native module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRobot>()?;
    m.add_class::<PyJob>()?;
    m.add_class::<PyAnalysis>()?;
    m.add_function(wrap_pyfunction!(read_robot, m)?)?;
    m.add_function(wrap_pyfunction!(read_job, m)?)?;
    m.add_function(wrap_pyfunction!(run_analysis, m)?)?;
    m.add_function(wrap_pyfunction!(pave, m)?)?;
    m.add_function(wrap_pyfunction!(interval_op, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate_poses, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate_job_poses, m)?)?;
    m.add_function(wrap_pyfunction!(explain_job_pose, m)?)?;
    m.add_function(wrap_pyfunction!(catenary_end_forces, m)?)?;
    m.add_function(wrap_pyfunction!(catenary_profile, m)?)?;
    m.add_function(wrap_pyfunction!(catenary_length, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
