//! A job's decided boxes in Parquet files (issue 17, item 1): when a paving
//! holds more than the job's `boxes_in_memory` decided boxes, they leave
//! memory as one more *part*, `boxes/part-NNNNNN.parquet` in the output
//! folder, and the checkpoint lists the parts with their SHA-256 instead of
//! holding their boxes (it is rewritten with the pending boxes alone: the
//! parts are appended, never rewritten). A part is also written when
//! `checkpoint_every_s` has passed since the last, so that checkpoints stay
//! small.
//!
//! Parquet because it is columnar, compressed and read without funis by
//! pyarrow, pandas (`pd.read_parquet("boxes")`), polars and DuckDB, lazily
//! (a part, a row group or some columns at a time). Its columns: `lo_k`,
//! `hi_k` (f64, the bounds of dimension k: x, y, z in m, roll, pitch, yaw
//! in rad, then the job's extra dimensions), `status` (int8: 0 outside,
//! 1 inside, 2 undetermined, as [`crate::solver::BoxTable`]), `constraint`
//! (int16: the violated constraint of an outside box, −1 otherwise),
//! `proven` (uint64: the constraints proven on an undetermined box, one bit
//! each) and `next_dim` (uint32: its next round-robin dimension). Bounds are
//! written with the byte-stream-split encoding and zstd: a box of six
//! dimensions takes about a fifth of its JSON.

use crate::interval::{Interval, IntervalBox};
use crate::solver::{BoxTable, LeafStore, Leaves, OutsideBox, Paving, PendingBox, StoredPart};
use parquet::basic::{Compression, Encoding, ZstdLevel};
use parquet::column::reader::{ColumnReader, ColumnReaderImpl};
use parquet::data_type::{DataType, DoubleType, Int32Type, Int64Type};
use parquet::errors::ParquetError;
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::{parser::parse_message_type, types::ColumnPath};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Instant;

/// Decided boxes a job keeps in memory by default before it writes them to
/// a part: about 250 MB.
pub const DEFAULT_BOXES_IN_MEMORY: u64 = 1 << 20;

/// The folder of a job's parts, in its output folder.
pub const PARTS_DIR: &str = "boxes";

// The status codes of the paving's box tables (and of NumPy results).
const STATUS_OUTSIDE: i32 = BoxTable::OUTSIDE as i32;
const STATUS_INSIDE: i32 = BoxTable::INSIDE as i32;
const STATUS_UNDETERMINED: i32 = BoxTable::UNDETERMINED as i32;

/// The name of the part that follows `n` parts.
fn part_name(n: usize) -> String {
    format!("part-{n:06}.parquet")
}

fn column_names(dim: usize) -> Vec<String> {
    let bounds = ["lo", "hi"]
        .iter()
        .flat_map(|side| (0..dim).map(move |k| format!("{side}_{k}")));
    bounds
        .chain(["status", "constraint", "proven", "next_dim"].map(String::from))
        .collect()
}

fn schema(dim: usize) -> String {
    let mut s = String::from("message boxes {");
    for name in &column_names(dim)[..2 * dim] {
        s += &format!(" REQUIRED DOUBLE {name};");
    }
    s + " REQUIRED INT32 status (INTEGER(8,true));"
        + " REQUIRED INT32 constraint (INTEGER(16,true));"
        + " REQUIRED INT64 proven (INTEGER(64,false));"
        + " REQUIRED INT32 next_dim (INTEGER(32,false)); }"
}

/// Every box of `leaves` with its status, in the order of the rows.
fn rows(leaves: &Leaves) -> impl Iterator<Item = (&IntervalBox, i32)> {
    let inside = leaves.inside.iter().map(|b| (b, STATUS_INSIDE));
    let outside = leaves.outside.iter().map(|b| (&b.region, STATUS_OUTSIDE));
    let open = leaves.undetermined.iter();
    inside
        .chain(outside)
        .chain(open.map(|b| (&b.region, STATUS_UNDETERMINED)))
}

/// The Parquet file of `leaves` (boxes of `dim` dimensions), one row group.
///
/// # Errors
///
/// Parquet's, if it cannot encode them.
pub fn encode_part(leaves: &Leaves, dim: usize) -> Result<Vec<u8>, ParquetError> {
    let schema = Arc::new(parse_message_type(&schema(dim))?);
    let mut props = WriterProperties::builder()
        .set_compression(Compression::ZSTD(ZstdLevel::try_new(1)?))
        // No min / max per page or column: they would double the cost of
        // writing, and parts are read whole.
        .set_statistics_enabled(EnabledStatistics::None)
        .set_created_by(format!("funis {}", env!("CARGO_PKG_VERSION")));
    for name in &column_names(dim)[..2 * dim] {
        let path = ColumnPath::from(name.as_str());
        props = props
            .set_column_dictionary_enabled(path.clone(), false)
            .set_column_encoding(path, Encoding::BYTE_STREAM_SPLIT);
    }
    let mut buffer = Vec::new();
    let mut writer = SerializedFileWriter::new(&mut buffer, schema, Arc::new(props.build()))?;
    let mut group = writer.next_row_group()?;
    let mut column = 0;
    while let Some(mut out) = group.next_column()? {
        if column < 2 * dim {
            let (k, upper) = (column % dim, column >= dim);
            let values: Vec<f64> = rows(leaves)
                .map(|(b, _)| if upper { b.0[k].hi() } else { b.0[k].lo() })
                .collect();
            out.typed::<DoubleType>().write_batch(&values, None, None)?;
        } else if column == 2 * dim + 2 {
            let open = leaves.undetermined.iter().map(|b| b.proven as i64);
            let values: Vec<i64> =
                std::iter::repeat_n(0, leaves.inside.len() + leaves.outside.len())
                    .chain(open)
                    .collect();
            out.typed::<Int64Type>().write_batch(&values, None, None)?;
        } else {
            let values: Vec<i32> = match column - 2 * dim {
                0 => rows(leaves).map(|(_, s)| s).collect(),
                1 => {
                    let outside = leaves.outside.iter();
                    let index = outside.map(|b| i32::try_from(b.constraint).unwrap_or(i32::MAX));
                    std::iter::repeat_n(-1, leaves.inside.len())
                        .chain(index)
                        .chain(std::iter::repeat_n(-1, leaves.undetermined.len()))
                        .collect()
                }
                _ => {
                    let open = leaves.undetermined.iter().map(|b| b.next_dim as i32);
                    std::iter::repeat_n(0, leaves.inside.len() + leaves.outside.len())
                        .chain(open)
                        .collect()
                }
            };
            out.typed::<Int32Type>().write_batch(&values, None, None)?;
        }
        out.close()?;
        column += 1;
    }
    group.close()?;
    writer.close()?;
    Ok(buffer)
}

fn read_column<T: DataType>(
    reader: &mut ColumnReaderImpl<T>,
    rows: usize,
    out: &mut Vec<T::T>,
) -> Result<(), String> {
    let target = out.len() + rows;
    while out.len() < target {
        let (records, _, _) = reader
            .read_records(target - out.len(), None, None, out)
            .map_err(|e| e.to_string())?;
        if records == 0 {
            return Err("a column ends early".into());
        }
    }
    Ok(())
}

/// The boxes of a Parquet file written by [`encode_part`] for boxes of
/// `dim` dimensions.
///
/// # Errors
///
/// What is wrong with the file: not Parquet, other columns, a bound that is
/// not an interval, an unknown status.
pub fn decode_part(bytes: Vec<u8>, dim: usize) -> Result<Leaves, String> {
    let reader = SerializedFileReader::new(bytes::Bytes::from(bytes)).map_err(|e| e.to_string())?;
    let names = column_names(dim);
    let fields = reader
        .metadata()
        .file_metadata()
        .schema_descr()
        .columns()
        .to_vec();
    if fields
        .iter()
        .map(|c| c.name())
        .ne(names.iter().map(String::as_str))
    {
        return Err(format!(
            "its columns are not those of boxes of {dim} dimensions"
        ));
    }
    let mut bounds: Vec<Vec<f64>> = vec![Vec::new(); 2 * dim];
    let (mut ints, mut proven): (Vec<Vec<i32>>, Vec<i64>) = (vec![Vec::new(); 3], Vec::new());
    for g in 0..reader.num_row_groups() {
        let group = reader.get_row_group(g).map_err(|e| e.to_string())?;
        let n = usize::try_from(group.metadata().num_rows()).map_err(|e| e.to_string())?;
        for c in 0..names.len() {
            match group.get_column_reader(c).map_err(|e| e.to_string())? {
                ColumnReader::DoubleColumnReader(mut r) if c < 2 * dim => {
                    read_column(&mut r, n, &mut bounds[c])?;
                }
                ColumnReader::Int64ColumnReader(mut r) if c == 2 * dim + 2 => {
                    read_column(&mut r, n, &mut proven)?;
                }
                ColumnReader::Int32ColumnReader(mut r) if c >= 2 * dim => {
                    let k = if c == 2 * dim + 3 { 2 } else { c - 2 * dim };
                    read_column(&mut r, n, &mut ints[k])?;
                }
                _ => return Err(format!("column {} has the wrong type", names[c])),
            }
        }
    }
    let mut leaves = Leaves::default();
    for row in 0..ints[0].len() {
        let sides: Option<Vec<Interval>> = (0..dim)
            .map(|k| Interval::try_new(bounds[k][row], bounds[dim + k][row]))
            .collect();
        let region = IntervalBox(sides.ok_or(format!("row {row} is not a box"))?);
        match ints[0][row] {
            STATUS_INSIDE => leaves.inside.push(region),
            STATUS_OUTSIDE => leaves.outside.push(OutsideBox {
                region,
                constraint: usize::try_from(ints[1][row]).map_err(|e| e.to_string())?,
            }),
            STATUS_UNDETERMINED => leaves.undetermined.push(PendingBox {
                region,
                proven: proven[row] as u64,
                next_dim: u32::try_from(ints[2][row]).map_err(|e| e.to_string())?,
            }),
            s => return Err(format!("row {row} has the unknown status {s}")),
        }
    }
    Ok(leaves)
}

/// A job's parts: where the paver's decided boxes go when they exceed
/// `boxes_in_memory` (and, once one part is written, at least every
/// `every_s` seconds, so that a checkpoint lists them). A part is encoded
/// and written on a thread of its own while the paver goes on; one part at
/// a time (the next waits for it), so that at most twice `boxes_in_memory`
/// boxes are in memory.
pub struct PartStore {
    dir: PathBuf,
    dim: usize,
    boxes_in_memory: u64,
    every_s: f64,
    last: Instant,
    writing: Option<(String, JoinHandle<Result<String, String>>)>,
    waited_s: f64,
}

impl PartStore {
    /// The parts of a paving of `dim` dimensions, in `dir`.
    #[must_use]
    pub fn new(dir: PathBuf, dim: usize, boxes_in_memory: u64, every_s: f64) -> PartStore {
        PartStore {
            dir,
            dim,
            boxes_in_memory: boxes_in_memory.max(1),
            every_s,
            last: Instant::now(),
            writing: None,
            waited_s: 0.0,
        }
    }

    /// Seconds the run waited for parts to be written so far.
    #[must_use]
    pub fn waited_s(&self) -> f64 {
        self.waited_s
    }

    /// Makes the folder hold exactly the parts of `paving`: the others
    /// (an earlier run's, or parts written after its checkpoint by a run
    /// that was stopped) are removed, and every listed part is read and
    /// checked against its digest (the bytes funis wrote, whose counts it
    /// recorded as it wrote them).
    ///
    /// # Errors
    ///
    /// A listed part that is missing, damaged or not the one listed, or a
    /// file that cannot be removed.
    pub fn adopt(&self, paving: &Paving) -> Result<(), String> {
        let listed = paving.stored.parts.len();
        if let Ok(entries) = std::fs::read_dir(&self.dir) {
            for entry in entries.flatten() {
                let name = entry.file_name().to_string_lossy().into_owned();
                let index = name
                    .strip_prefix("part-")
                    .and_then(|n| n.strip_suffix(".parquet"))
                    .and_then(|n| n.parse::<usize>().ok());
                if index.is_some_and(|k| k >= listed) || name.starts_with(".part-") {
                    std::fs::remove_file(entry.path())
                        .map_err(|e| format!("{}: {e}", entry.path().display()))?;
                }
            }
        }
        for part in &paving.stored.parts {
            self.read_checked(part)?;
        }
        Ok(())
    }

    /// The bytes of `part`, if they are those its record names.
    fn read_checked(&self, part: &StoredPart) -> Result<Vec<u8>, String> {
        let path = self.dir.join(&part.name);
        let at = |e: String| format!("{}: {e}", path.display());
        let bytes = std::fs::read(&path).map_err(|e| at(e.to_string()))?;
        if crate::io::sha256_hex(&bytes) != part.sha256 {
            return Err(at(
                "its contents are not those funis wrote (digest mismatch): \
                 run without --resume to start over"
                    .into(),
            ));
        }
        Ok(bytes)
    }
}

/// Encodes `leaves` and writes them to `path` atomically; their digest.
fn write_part(path: &Path, leaves: &Leaves, dim: usize) -> Result<String, String> {
    let at = |e: String| format!("{}: {e}", path.display());
    let bytes = encode_part(leaves, dim).map_err(|e| at(e.to_string()))?;
    super::write_atomically(path, &bytes).map_err(|e| at(e.to_string()))?;
    Ok(crate::io::sha256_hex(&bytes))
}

impl LeafStore for PartStore {
    fn due(&mut self, paving: &Paving) -> bool {
        let held = paving.leaves_held() as u64;
        held >= self.boxes_in_memory
            || (held > 0
                && !paving.stored.is_empty()
                && self.last.elapsed().as_secs_f64() >= self.every_s)
    }

    fn store(&mut self, paving: &Paving, leaves: Leaves) -> Result<StoredPart, String> {
        if self.writing.is_some() {
            return Err("a part is still being written: settle it first".into());
        }
        let name = part_name(paving.stored.parts.len());
        let part = StoredPart {
            name: name.clone(),
            inside: leaves.inside.len() as u64,
            outside: leaves.outside.len() as u64,
            undetermined: leaves.undetermined.len() as u64,
            sha256: String::new(),
        };
        let (path, dim) = (self.dir.join(&name), self.dim);
        let thread = std::thread::Builder::new()
            .name("funis-parts".into())
            .spawn(move || write_part(&path, &leaves, dim))
            .map_err(|e| format!("cannot start the thread that writes parts: {e}"))?;
        self.writing = Some((name, thread));
        self.last = Instant::now();
        Ok(part)
    }

    fn settle(&mut self, paving: &mut Paving, wait: bool) -> Result<(), String> {
        let finished = self.writing.as_ref().is_some_and(|(_, t)| t.is_finished());
        if !(finished || wait) {
            return Ok(());
        }
        let Some((name, thread)) = self.writing.take() else {
            return Ok(());
        };
        let t = Instant::now();
        let written = thread
            .join()
            .map_err(|_| format!("the thread writing {name} panicked"))?;
        self.waited_s += t.elapsed().as_secs_f64();
        let sha256 = written?;
        match paving.stored.parts.iter_mut().find(|p| p.name == name) {
            Some(part) => part.sha256 = sha256,
            None => return Err(format!("{name} is not a part of this paving")),
        }
        Ok(())
    }

    fn read(&self, part: &StoredPart) -> Result<Leaves, String> {
        let bytes = self.read_checked(part)?;
        let at = |e: String| format!("{}: {e}", self.dir.join(&part.name).display());
        let leaves = decode_part(bytes, self.dim).map_err(at)?;
        let counts = (
            leaves.inside.len(),
            leaves.outside.len(),
            leaves.undetermined.len(),
        );
        if counts
            != (
                part.inside as usize,
                part.outside as usize,
                part.undetermined as usize,
            )
        {
            return Err(at("its boxes are not those listed".into()));
        }
        Ok(leaves)
    }
}

/// The folder of the parts of a job whose output folder is `output_dir`.
#[must_use]
pub fn parts_dir(output_dir: &Path) -> PathBuf {
    output_dir.join(PARTS_DIR)
}
