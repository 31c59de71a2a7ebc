//! Intervals in JSON (issue 12): `[lo, hi]`, an unbounded end as the
//! string `"inf"` / `"-inf"` (JSON has no infinities), the empty set as
//! `null`.

use super::Interval;
use std::fmt;

/// One bound in JSON (issue 12): a number, or the string `"inf"` / `"-inf"`
/// (JSON has no infinities; serde_json would write `null` and lose the sign).
struct Bound(f64);

impl serde::Serialize for Bound {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            f64::INFINITY => s.serialize_str("inf"),
            f64::NEG_INFINITY => s.serialize_str("-inf"),
            x => s.serialize_f64(x),
        }
    }
}

impl<'de> serde::Deserialize<'de> for Bound {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Bound;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number, \"inf\" or \"-inf\"")
            }
            fn visit_f64<E>(self, x: f64) -> Result<Bound, E> {
                Ok(Bound(x))
            }
            #[allow(clippy::cast_precision_loss)]
            fn visit_i64<E>(self, x: i64) -> Result<Bound, E> {
                Ok(Bound(x as f64))
            }
            #[allow(clippy::cast_precision_loss)]
            fn visit_u64<E>(self, x: u64) -> Result<Bound, E> {
                Ok(Bound(x as f64))
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<Bound, E> {
                match s {
                    "inf" => Ok(Bound(f64::INFINITY)),
                    "-inf" => Ok(Bound(f64::NEG_INFINITY)),
                    _ => Err(E::invalid_value(serde::de::Unexpected::Str(s), &self)),
                }
            }
        }
        d.deserialize_any(Visitor)
    }
}

/// `[lo, hi]`, each bound a number or `"inf"` / `"-inf"`; the empty set is
/// `null`.
impl serde::Serialize for Interval {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if self.is_empty() {
            return s.serialize_none();
        }
        [Bound(self.lo()), Bound(self.hi())].serialize(s)
    }
}

impl<'de> serde::Deserialize<'de> for Interval {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let Some([Bound(lo), Bound(hi)]) = Option::<[Bound; 2]>::deserialize(d)? else {
            return Ok(Interval::EMPTY);
        };
        Interval::try_new(lo, hi).ok_or_else(|| {
            serde::de::Error::custom(format!("invalid interval [{lo}, {hi}]: expected lo ≤ hi"))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 12: JSON has no infinities; unbounded ends are strings.
    #[test]
    fn json_keeps_unbounded_and_empty_intervals() {
        let cases = [
            Interval::new(1.0, f64::INFINITY),
            Interval::ENTIRE,
            Interval::new(-0.5, 0.25),
            Interval::EMPTY,
        ];
        let text = serde_json::to_string(&cases).unwrap();
        assert_eq!(text, r#"[[1.0,"inf"],["-inf","inf"],[-0.5,0.25],null]"#);
        let back: Vec<Interval> = serde_json::from_str(&text).unwrap();
        assert!(back[3].is_empty());
        assert_eq!(&back[..3], &cases[..3]);
        assert!(serde_json::from_str::<Interval>("[2.0, 1.0]").is_err());
        assert!(serde_json::from_str::<Interval>(r#"[0.0, "big"]"#).is_err());
    }
}
