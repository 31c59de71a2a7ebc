//! Text inputs (TOML with positions for errors, decimals as sound
//! enclosures) and robot files. Job files, above the analysis, are
//! `crate::job`'s.

mod digest;
mod numbers;
mod robot_file;
mod toml_reader;

pub use digest::sha256_hex;
pub use numbers::decimal_enclosure;
pub(crate) use robot_file::{cable_model_problem, parse_cable_model};
pub use robot_file::{parse_robot, read_robot, CABLE_KEYS};
pub use toml_reader::{degree, Document, FileError, Table, Value};
