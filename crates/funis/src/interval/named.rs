//! Interval operations by name, for cross-checks against external oracles
//! (the Python test suite checks them against MPFR) and conformance vectors.

use super::Interval;

/// The names accepted by [`apply_named`], with their arities.
pub const OPERATIONS: [(&str, usize); 26] = [
    ("neg", 1),
    ("add", 2),
    ("sub", 2),
    ("mul", 2),
    ("div", 2),
    ("sqr", 1),
    ("sqrt", 1),
    ("recip", 1),
    ("abs", 1),
    ("exp", 1),
    ("log", 1),
    ("sin", 1),
    ("cos", 1),
    ("tan", 1),
    ("asin", 1),
    ("acos", 1),
    ("atan", 1),
    ("atan2", 2),
    ("sinh", 1),
    ("cosh", 1),
    ("tanh", 1),
    ("asinh", 1),
    ("acosh", 1),
    ("pow", 2),
    ("pown", 2),
    ("min", 2),
];

/// Applies the interval operation `op` (IEEE 1788 names: `log` is the natural
/// logarithm, `atan2(y, x)`, `pown(x, n)` with an integer `n` given as the
/// degenerate interval `[n, n]`). `None` for an unknown name, a wrong number
/// of arguments or a non-integer `n`.
#[must_use]
pub fn apply_named(op: &str, args: &[Interval]) -> Option<Interval> {
    Some(match (op, args) {
        ("neg", [x]) => -*x,
        ("add", [x, y]) => *x + *y,
        ("sub", [x, y]) => *x - *y,
        ("mul", [x, y]) => *x * *y,
        ("div", [x, y]) => *x / *y,
        ("sqr", [x]) => x.sqr(),
        ("sqrt", [x]) => x.sqrt(),
        ("recip", [x]) => x.recip(),
        ("abs", [x]) => x.abs(),
        ("exp", [x]) => x.exp(),
        ("log", [x]) => x.ln(),
        ("sin", [x]) => x.sin(),
        ("cos", [x]) => x.cos(),
        ("tan", [x]) => x.tan(),
        ("asin", [x]) => x.asin(),
        ("acos", [x]) => x.acos(),
        ("atan", [x]) => x.atan(),
        ("atan2", [y, x]) => y.atan2(*x),
        ("sinh", [x]) => x.sinh(),
        ("cosh", [x]) => x.cosh(),
        ("tanh", [x]) => x.tanh(),
        ("asinh", [x]) => x.asinh(),
        ("acosh", [x]) => x.acosh(),
        ("pow", [x, y]) => x.pow(*y),
        ("pown", [x, n]) => {
            let k = n.lo();
            if n.hi() != k || k.fract() != 0.0 || k.abs() > 1e6 {
                return None;
            }
            x.powi(k as i32)
        }
        ("min", [x, y]) => x.min(*y),
        _ => return None,
    })
}
