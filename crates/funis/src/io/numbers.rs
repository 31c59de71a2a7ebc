//! Decimal numbers of input files as sound enclosures.
//!
//! A decimal literal such as `0.025` is generally not a float: it is parsed to
//! the nearest float `r` and enclosed in `[next_down(r), next_up(r)]`, unless
//! the literal is exactly representable (`10`, `-7.5`, `0.25`), in which case
//! the degenerate interval is used.

use crate::interval::Interval;

/// Splits a decimal literal into (negative, digits, exponent) with
/// `value = ±digits · 10^exponent`, or `None` if it is not a plain decimal.
fn decompose(text: &str) -> Option<(bool, u128, i64)> {
    let t = text.replace('_', "");
    let (neg, t) = match t.strip_prefix('-') {
        Some(r) => (true, r.to_string()),
        None => (false, t.strip_prefix('+').unwrap_or(&t).to_string()),
    };
    let (mantissa, exp) = match t.find(['e', 'E']) {
        Some(i) => (&t[..i], t[i + 1..].parse::<i64>().ok()?),
        None => (&t[..], 0),
    };
    let (int_part, frac_part) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    if !(int_part.chars().all(|c| c.is_ascii_digit())
        && frac_part.chars().all(|c| c.is_ascii_digit()))
    {
        return None;
    }
    let digits = format!("{int_part}{frac_part}");
    let digits = digits.trim_start_matches('0');
    let d = if digits.is_empty() {
        0
    } else {
        digits.parse::<u128>().ok()?
    };
    Some((neg, d, exp - frac_part.len() as i64))
}

/// `m · 2^e` with `m` odd, for a finite non-zero float's magnitude.
fn binary_decompose(v: f64) -> (u64, i64) {
    let bits = v.abs().to_bits();
    let exp_bits = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1u64 << 52) - 1);
    let (mut m, mut e) = if exp_bits == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp_bits - 1075)
    };
    while m != 0 && m % 2 == 0 {
        m /= 2;
        e += 1;
    }
    (m, e)
}

fn pow_checked(base: u128, exp: u32) -> Option<u128> {
    base.checked_pow(exp)
}

/// Whether the decimal `±d·10^e10` equals the float `v` exactly.
fn is_exact(d: u128, e10: i64, v: f64) -> bool {
    if d == 0 || v == 0.0 {
        return d == 0 && v == 0.0;
    }
    let (m, e2) = binary_decompose(v);
    let m = u128::from(m);
    let check = || -> Option<bool> {
        if e10 >= 0 {
            // d·10^e10 = m·2^e2 (both sides integers).
            let lhs = d.checked_mul(pow_checked(10, u32::try_from(e10).ok()?)?)?;
            if e2 < 0 {
                return Some(false);
            }
            let rhs = m.checked_mul(pow_checked(2, u32::try_from(e2).ok()?)?)?;
            Some(lhs == rhs)
        } else {
            // d = m · 5^(−e10) · 2^(e2 − e10).
            let shift = e2 - e10;
            if shift < 0 {
                return Some(false);
            }
            let rhs = m
                .checked_mul(pow_checked(5, u32::try_from(-e10).ok()?)?)?
                .checked_mul(pow_checked(2, u32::try_from(shift).ok()?)?)?;
            Some(d == rhs)
        }
    };
    check().unwrap_or(false)
}

/// The enclosure of the real number written by the decimal literal `text`,
/// or `None` if it is not a finite decimal number.
#[must_use]
pub fn decimal_enclosure(text: &str) -> Option<Interval> {
    let (neg, d, e) = decompose(text.trim())?;
    let v: f64 = text.trim().replace('_', "").parse().ok()?;
    if !v.is_finite() {
        return None;
    }
    let v = if neg && v == 0.0 { 0.0 } else { v };
    if is_exact(d, e, v.abs()) {
        Some(Interval::point(v))
    } else {
        Some(Interval::around(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_and_inexact_literals() {
        for s in [
            "10",
            "-7.5",
            "0.25",
            "1e3",
            "2.5e-1",
            "0",
            "-0.0",
            "1_000.5",
            "9007199254740992",
        ] {
            let x = decimal_enclosure(s).unwrap();
            assert_eq!(x.lo(), x.hi(), "{s} should be exact");
        }
        for s in [
            "0.1",
            "0.025",
            "-10.1",
            "1e-3",
            "3.14159",
            "123456789012345678",
        ] {
            let x = decimal_enclosure(s).unwrap();
            assert!(x.lo() < x.hi(), "{s} should be widened");
            let r: f64 = s.parse().unwrap();
            assert!(x.contains(r));
        }
        assert!(decimal_enclosure("abc").is_none());
        assert!(decimal_enclosure("inf").is_none());
    }
}
