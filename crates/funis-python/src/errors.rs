//! One exhaustive mapping from the core's error onto the exception
//! hierarchy of `funis.errors`, and the serde-to-Python conversion of the
//! core's results (typed objects, not JSON text).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The `funis.errors` class and keyword arguments of a core error.
fn classify(e: &funis::Error) -> (&'static str, Vec<(&'static str, String)>) {
    use funis::collision::MeshError;
    use funis::io::FileError;
    let mesh_file = |m: &MeshError| match m {
        MeshError::Read { file, .. } | MeshError::Invalid { file, .. } => file.clone(),
    };
    match e {
        funis::Error::File(FileError::Io { file, .. }) => {
            ("InputFileError", vec![("file", file.display().to_string())])
        }
        funis::Error::File(FileError::Syntax { file, line, .. }) => (
            "InputFileError",
            vec![
                ("file", file.display().to_string()),
                ("line", line.to_string()),
            ],
        ),
        funis::Error::File(FileError::Invalid {
            file, line, key, ..
        }) => (
            "InputFileError",
            vec![
                ("file", file.display().to_string()),
                ("line", line.to_string()),
                ("key", key.clone()),
            ],
        ),
        funis::Error::File(FileError::Parameter { .. }) => ("InvalidArgumentError", vec![]),
        funis::Error::Mesh(m) | funis::Error::Analysis(funis::analysis::AnalysisError::Mesh(m)) => {
            ("InputFileError", vec![("file", mesh_file(m))])
        }
        funis::Error::Analysis(
            funis::analysis::AnalysisError::Eps { .. }
            | funis::analysis::AnalysisError::WorkspaceDimension { .. }
            | funis::analysis::AnalysisError::Workspace { .. },
        ) => ("InvalidArgumentError", vec![]),
        funis::Error::Analysis(funis::analysis::AnalysisError::Remote { .. })
        | funis::Error::Distributed(_) => ("DistributedError", vec![]),
        funis::Error::Checkpoint(_)
        | funis::Error::Mismatch(_)
        | funis::Error::Analysis(funis::analysis::AnalysisError::Stored { .. }) => {
            ("CheckpointError", vec![])
        }
        funis::Error::Cable(funis::cable::CableError::NoConvergence(_)) => {
            ("ConvergenceError", vec![])
        }
        funis::Error::Cable(funis::cable::CableError::InvalidArgument(_))
        | funis::Error::Box(_)
        | funis::Error::UnknownName(_)
        | funis::Error::InvalidArgument(_) => ("InvalidArgumentError", vec![]),
    }
}

/// The `funis.errors` exception of a core error.
pub fn to_py_err(e: funis::Error) -> PyErr {
    let (class, details) = classify(&e);
    raise_as(class, e.to_string(), details)
}

/// A failure of a distributed run's workers (the message says what).
pub fn distributed(message: String) -> PyErr {
    raise_as("DistributedError", message, vec![])
}

/// The `funis.errors` exception `class` with `message` and attributes.
fn raise_as(class: &str, message: String, details: Vec<(&'static str, String)>) -> PyErr {
    Python::attach(|py| {
        let build = || -> PyResult<PyErr> {
            let errors = py.import("funis.errors")?;
            let kwargs = PyDict::new(py);
            for (k, v) in details {
                kwargs.set_item(k, v)?;
            }
            let instance = errors.getattr(class)?.call((message,), Some(&kwargs))?;
            Ok(PyErr::from_value(instance))
        };
        build().unwrap_or_else(|err| err)
    })
}

/// A core result in Python.
pub fn core<T>(r: Result<T, impl Into<funis::Error>>) -> PyResult<T> {
    r.map_err(|e| to_py_err(e.into()))
}

/// An invalid argument (the message says which and why).
pub fn invalid(message: impl Into<String>) -> PyErr {
    to_py_err(funis::Error::InvalidArgument(message.into()))
}

/// A core value as Python objects (dicts, lists, numbers, strings, None),
/// through its serde form: what the core's file formats hold.
pub fn to_py<'py>(py: Python<'py>, value: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let json = serde_json::to_value(value)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    from_json(py, &json)
}

/// A JSON value as Python objects.
pub fn from_json<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match n.as_i64() {
            Some(i) => i.into_pyobject(py)?.into_any(),
            None => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(from_json(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, item) in map {
                dict.set_item(k, from_json(py, item)?)?;
            }
            dict.into_any()
        }
    })
}
