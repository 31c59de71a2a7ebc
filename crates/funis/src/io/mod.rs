//! Robot and job files (TOML), with precise validation errors.

mod job_file;
mod numbers;
mod robot_file;
mod toml_reader;

pub use job_file::{parse_job, read_job};
pub use numbers::decimal_enclosure;
pub use robot_file::{parse_robot, read_robot};
pub use toml_reader::{Document, FileError};
