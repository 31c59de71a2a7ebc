//! Reading TOML files with the position of every value, so that errors name
//! the file, the line, the key and what is expected.

use super::numbers::decimal_enclosure;
use crate::interval::{IVec3, Interval};
use std::path::{Path, PathBuf};
use toml::de::{DeTable, DeValue};
use toml::Spanned;

/// An error in an input file (robot or job).
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {source}")]
    Io {
        /// The file.
        file: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The file is not valid TOML.
    #[error("{file}:{line}: TOML syntax error: {message}")]
    Syntax {
        /// The file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// What the parser said.
        message: String,
    },
    /// A value is missing, misspelled or invalid.
    #[error("{file}:{line}: `{key}`: {message}")]
    Invalid {
        /// The file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// Dotted key path, e.g. `cable[2].exit_point`.
        key: String,
        /// What is wrong and what is expected.
        message: String,
    },
    /// A parameter given outside a file (command line, Python) is invalid.
    #[error("{origin}: `{key}`: {message}")]
    Parameter {
        /// What gave it, e.g. `constraint inclination`.
        origin: String,
        /// The parameter.
        key: String,
        /// What is wrong and what is expected.
        message: String,
    },
}

/// A parsed TOML document and its source text (for line numbers).
pub struct Document {
    path: PathBuf,
    text: String,
}

impl Document {
    /// Reads `path`.
    pub fn read(path: &Path) -> Result<Document, FileError> {
        let text = std::fs::read_to_string(path).map_err(|source| FileError::Io {
            file: path.into(),
            source,
        })?;
        Ok(Document {
            path: path.into(),
            text,
        })
    }

    /// A document from text (for tests and in-memory robots).
    #[must_use]
    pub fn from_text(path: &Path, text: &str) -> Document {
        Document {
            path: path.into(),
            text: text.into(),
        }
    }

    /// The file's path.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    fn line_of(&self, offset: usize) -> usize {
        self.text[..offset.min(self.text.len())]
            .bytes()
            .filter(|&b| b == b'\n')
            .count()
            + 1
    }

    /// Parses the document and calls `f` with its root table.
    pub fn with_root<T>(
        &self,
        f: impl FnOnce(Table<'_>) -> Result<T, FileError>,
    ) -> Result<T, FileError> {
        let root = DeTable::parse(&self.text).map_err(|e| FileError::Syntax {
            file: self.path.clone(),
            line: e.span().map_or(1, |s| self.line_of(s.start)),
            message: e.message().trim().to_string(),
        })?;
        let span = root.span();
        f(Table {
            doc: self,
            table: root.get_ref(),
            key: "",
            offset: span.start,
        })
    }
}

/// A table of the document, with its dotted key path.
#[derive(Clone, Copy)]
pub struct Table<'a> {
    doc: &'a Document,
    table: &'a DeTable<'a>,
    key: &'a str,
    offset: usize,
}

/// A value of the document, with its key path and position.
pub struct Value<'a> {
    doc: &'a Document,
    value: &'a Spanned<DeValue<'a>>,
    key: String,
}

/// π/180 as an interval.
#[must_use]
pub fn degree() -> Interval {
    Interval::PI / Interval::point(180.0)
}

impl<'a> Table<'a> {
    /// An angle in radians from `key` (rad) or `key_deg` (degrees); at most
    /// one of them may be given.
    ///
    /// # Errors
    ///
    /// [`FileError`] if both are given or one is not an uncertain quantity.
    pub fn angle(&self, key: &str) -> Result<Option<Interval>, FileError> {
        let deg_key = format!("{key}_deg");
        match (self.get(key), self.get(&deg_key)) {
            (Some(_), Some(v)) => Err(v.error(format!(
                "give either `{key}` (rad) or `{deg_key}` (degrees), not both"
            ))),
            (Some(v), None) => Ok(Some(v.as_interval()?)),
            (None, Some(v)) => Ok(Some(v.as_interval()? * degree())),
            (None, None) => Ok(None),
        }
    }

    fn child_key(&self, key: &str) -> String {
        if self.key.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.key)
        }
    }

    /// An error about the table itself.
    pub fn error(&self, message: impl Into<String>) -> FileError {
        FileError::Invalid {
            file: self.doc.path.clone(),
            line: self.doc.line_of(self.offset),
            key: if self.key.is_empty() {
                "(top level)".into()
            } else {
                self.key.to_string()
            },
            message: message.into(),
        }
    }

    /// The value of `key`, if present.
    #[must_use]
    pub fn get(&self, key: &str) -> Option<Value<'a>> {
        self.table.get(key).map(|v| Value {
            doc: self.doc,
            value: v,
            key: self.child_key(key),
        })
    }

    /// The value of `key`, or an error saying what it must be.
    pub fn required(&self, key: &str, expected: &str) -> Result<Value<'a>, FileError> {
        self.get(key)
            .ok_or_else(|| self.error(format!("missing key `{key}`: expected {expected}")))
    }

    /// The string `name`, or the document's file name without its extension.
    pub fn name_or_file_stem(&self) -> Result<String, FileError> {
        match self.get("name") {
            Some(v) => Ok(v.as_str()?.to_string()),
            None => Ok(self
                .doc
                .path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()),
        }
    }

    /// Fails on any key not in `allowed` (catches misspellings).
    pub fn deny_unknown(&self, allowed: &[&str]) -> Result<(), FileError> {
        for (k, v) in self.table.iter() {
            if !allowed.contains(&k.get_ref().as_ref()) {
                return Err(FileError::Invalid {
                    file: self.doc.path.clone(),
                    line: self.doc.line_of(k.span().start.min(v.span().start)),
                    key: self.child_key(k.get_ref()),
                    message: format!("unknown key; allowed here: {}", allowed.join(", ")),
                });
            }
        }
        Ok(())
    }
}

impl<'a> Value<'a> {
    /// Three items `[a, b, c]`, each read by `item`; `what` names them in
    /// errors (e.g. `x, y, z (m)`).
    ///
    /// # Errors
    ///
    /// [`FileError`] if this is not an array of three such items.
    pub fn as_three<T>(
        &self,
        what: &str,
        item: impl Fn(&Value<'a>) -> Result<T, FileError>,
    ) -> Result<[T; 3], FileError> {
        let items = self.as_array()?;
        if items.len() != 3 {
            return Err(self.error(format!(
                "expected three values for {what}, found {}",
                items.len()
            )));
        }
        Ok([item(&items[0])?, item(&items[1])?, item(&items[2])?])
    }

    /// An error about this value.
    pub fn error(&self, message: impl Into<String>) -> FileError {
        FileError::Invalid {
            file: self.doc.path.clone(),
            line: self.doc.line_of(self.value.span().start),
            key: self.key.clone(),
            message: message.into(),
        }
    }

    /// The dotted key path of the value.
    #[must_use]
    pub fn key(&self) -> &str {
        &self.key
    }

    /// A sub-table.
    pub fn as_table(&'a self) -> Result<Table<'a>, FileError> {
        match self.value.get_ref() {
            DeValue::Table(t) => Ok(Table {
                doc: self.doc,
                table: t,
                key: &self.key,
                offset: self.value.span().start,
            }),
            other => Err(self.error(format!("expected a table, found {}", other.type_str()))),
        }
    }

    /// The elements of an array, with keys `key[i]`.
    pub fn as_array(&self) -> Result<Vec<Value<'a>>, FileError> {
        match self.value.get_ref() {
            DeValue::Array(items) => Ok(items
                .iter()
                .enumerate()
                .map(|(i, v)| Value {
                    doc: self.doc,
                    value: v,
                    key: format!("{}[{i}]", self.key),
                })
                .collect()),
            other => Err(self.error(format!("expected an array, found {}", other.type_str()))),
        }
    }

    /// A string.
    pub fn as_str(&self) -> Result<&'a str, FileError> {
        self.value.get_ref().as_str().ok_or_else(|| {
            self.error(format!(
                "expected a string, found {}",
                self.value.get_ref().type_str()
            ))
        })
    }

    /// A boolean.
    pub fn as_bool(&self) -> Result<bool, FileError> {
        self.value
            .get_ref()
            .as_bool()
            .ok_or_else(|| self.error("expected true or false"))
    }

    /// A non-negative integer.
    pub fn as_u64(&self) -> Result<u64, FileError> {
        match self.value.get_ref() {
            DeValue::Integer(i) => u64::from_str_radix(&i.as_str().replace('_', ""), i.radix())
                .map_err(|_| self.error("expected a non-negative integer")),
            other => Err(self.error(format!(
                "expected a non-negative integer, found {}",
                other.type_str()
            ))),
        }
    }

    /// The literal text of a number, if the value is one.
    fn number_text(&self) -> Option<String> {
        match self.value.get_ref() {
            DeValue::Float(f) => Some(f.as_str().to_string()),
            DeValue::Integer(i) if i.radix() == 10 => Some(i.as_str().to_string()),
            _ => None,
        }
    }

    /// A number, enclosed soundly (see [`decimal_enclosure`]).
    pub fn as_number(&self) -> Result<Interval, FileError> {
        let text = self.number_text().ok_or_else(|| {
            self.error(format!(
                "expected a number, found {}",
                self.value.get_ref().type_str()
            ))
        })?;
        decimal_enclosure(&text)
            .ok_or_else(|| self.error(format!("`{text}` is not a finite number")))
    }

    /// A number known exactly enough for a setting (its nearest float).
    pub fn as_f64(&self) -> Result<f64, FileError> {
        self.as_number().map(Interval::mid)
    }

    /// A possibly uncertain quantity: a number, `[lo, hi]`, or a string
    /// `"value ± tol"` (also `"value +- tol"`).
    pub fn as_interval(&self) -> Result<Interval, FileError> {
        const EXPECTED: &str = "a number, [lo, hi] or \"value ± tolerance\"";
        match self.value.get_ref() {
            DeValue::Float(_) | DeValue::Integer(_) => self.as_number(),
            DeValue::Array(_) => {
                let items = self.as_array()?;
                if items.len() != 2 {
                    return Err(self.error(format!(
                        "expected {EXPECTED}; an interval array has two numbers [lo, hi], found {}",
                        items.len()
                    )));
                }
                let (lo, hi) = (items[0].as_number()?, items[1].as_number()?);
                if lo.mid() > hi.mid() {
                    return Err(self.error(format!(
                        "interval [{}, {}] has lo > hi",
                        lo.mid(),
                        hi.mid()
                    )));
                }
                Ok(lo.hull(hi))
            }
            DeValue::String(s) => {
                let parts: Vec<&str> = s.split(['±']).flat_map(|p| p.split("+-")).collect();
                let bad = || self.error(format!("expected {EXPECTED}, found \"{s}\""));
                match parts.as_slice() {
                    [v] => decimal_enclosure(v).ok_or_else(bad),
                    [v, t] => {
                        let v = decimal_enclosure(v).ok_or_else(bad)?;
                        let t = decimal_enclosure(t).ok_or_else(bad)?;
                        if t.lo() < 0.0 {
                            return Err(self.error(format!("negative tolerance in \"{s}\"")));
                        }
                        Ok(Interval::new((v - t).lo(), (v + t).hi()))
                    }
                    _ => Err(bad()),
                }
            }
            other => Err(self.error(format!("expected {EXPECTED}, found {}", other.type_str()))),
        }
    }

    /// An uncertain quantity that must lie within `[lo, hi]` (e.g. a mass ≥ 0).
    pub fn as_interval_within(&self, lo: f64, hi: f64, what: &str) -> Result<Interval, FileError> {
        let x = self.as_interval()?;
        if x.lo() < lo || x.hi() > hi {
            let range = if hi == f64::MAX {
                format!("be ≥ {lo:?}")
            } else {
                format!("lie in [{lo:?}, {hi:?}]")
            };
            return Err(self.error(format!("{what} must {range}, found {x}")));
        }
        Ok(x)
    }

    /// A 3-vector of uncertain coordinates `[x, y, z]`, each as in
    /// [`Value::as_interval`], widened by `tolerance` (±, on each coordinate).
    pub fn as_ivec3(&self, tolerance: Interval) -> Result<IVec3, FileError> {
        let items = self.as_array()?;
        if items.len() != 3 {
            return Err(self.error(format!(
                "expected three coordinates [x, y, z] (m), found {}",
                items.len()
            )));
        }
        let mut out = [Interval::ZERO; 3];
        for (o, item) in out.iter_mut().zip(&items) {
            let x = item.as_interval()?;
            *o = if tolerance == Interval::ZERO {
                x
            } else {
                Interval::new((x - tolerance).lo(), (x + tolerance).hi())
            };
        }
        Ok(IVec3(out))
    }
}
