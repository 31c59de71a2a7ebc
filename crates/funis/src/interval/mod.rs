//! Interval arithmetic with outward rounding (SPEC 2.1).

mod arithmetic;
mod boxes;
mod elementary;
mod json;
mod named;
mod operators;
mod rotation;
mod vector;

pub use arithmetic::{down, up, Interval};
pub use boxes::{BoxError, IntervalBox};
pub use named::{apply_named, OPERATIONS};
pub use rotation::{rotate_box, rotation_matrix, rotation_matrix_f64, RotationBox};
pub use vector::{dot_of_points, float_dot, interval_dot, FloatDots, IMat3, IVec3};
