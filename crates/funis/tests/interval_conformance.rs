//! ITF1788 conformance: the standard's test vectors for the operations funis
//! implements (files in `tests/itf1788/`, Apache-2.0, see the NOTICE there).
//!
//! funis's intervals are *accurate*, not *tight*: each rounded bound may be one
//! float further out than the tightest one (see `interval::Interval`). A vector
//! passes when the result contains the expected interval and each bound is at
//! most one float beyond it; empty and unbounded results must match exactly.

use funis::interval::{apply_named, Interval};

fn parse_hex_float(s: &str) -> f64 {
    let (neg, body) = match s.strip_prefix('-') {
        Some(b) => (true, b),
        None => (false, s.strip_prefix('+').unwrap_or(s)),
    };
    let body = body.to_ascii_lowercase();
    let body = body.strip_prefix("0x").expect("hex float");
    let (mantissa, exponent) = body.split_once('p').expect("hex exponent");
    let (int_part, frac_part) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = format!("{int_part}{frac_part}");
    let m = u64::from_str_radix(&digits, 16).expect("hex digits");
    let e: i32 = exponent.parse::<i32>().expect("exponent") - 4 * frac_part.len() as i32;
    // m < 2^57 and the vectors are normal numbers: the scaling is exact.
    let v = m as f64 * 2f64.powi(e.clamp(-1074, 1023)) * 2f64.powi(e - e.clamp(-1074, 1023));
    if neg {
        -v
    } else {
        v
    }
}

fn parse_number(s: &str) -> f64 {
    let s = s.trim();
    match s {
        "infinity" | "+infinity" => f64::INFINITY,
        "-infinity" => f64::NEG_INFINITY,
        _ if s.to_ascii_lowercase().contains("0x") => parse_hex_float(s),
        _ => s.parse().unwrap_or_else(|_| panic!("number {s}")),
    }
}

fn parse_interval(s: &str) -> Interval {
    let inner = s.trim().trim_start_matches('[').trim_end_matches(']');
    match inner.trim() {
        "empty" => Interval::EMPTY,
        "entire" => Interval::ENTIRE,
        pair => {
            let (a, b) = pair.split_once(',').expect("pair");
            Interval::try_new(parse_number(a), parse_number(b)).expect("valid interval")
        }
    }
}

fn accurate(result: Interval, expected: Interval) -> bool {
    if expected.is_empty() {
        return result.is_empty();
    }
    if result.is_empty() || !expected.subset(result) {
        return false;
    }
    let lo_ok = result.lo() == expected.lo()
        || (expected.lo().is_finite() && result.lo() >= expected.lo().next_down());
    let hi_ok = result.hi() == expected.hi()
        || (expected.hi().is_finite() && result.hi() <= expected.hi().next_up());
    lo_ok && hi_ok
}

fn run_file(text: &str) -> usize {
    let mut count = 0;
    let mut failures = Vec::new();
    for line in text.lines() {
        let line = line.trim();
        let Some(stmt) = line.strip_suffix(';') else {
            continue;
        };
        let Some((lhs, rhs)) = stmt.split_once('=') else {
            continue;
        };
        let mut parts = lhs.trim().splitn(2, ' ');
        let op = parts.next().unwrap();
        let rest = parts.next().unwrap_or("");
        let args: Vec<Interval> = rest
            .split(']')
            .filter(|s| !s.trim().is_empty())
            .map(|s| parse_interval(&format!("{}]", s.trim())))
            .collect();
        let expected = parse_interval(rhs);
        let got = apply_named(op, &args).unwrap_or_else(|| panic!("unknown operation {op}"));
        count += 1;
        if !accurate(got, expected) {
            failures.push(format!("{stmt}: got {got}"));
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    count
}

#[test]
fn itf1788_arithmetic() {
    let n = run_file(include_str!("itf1788/elem_arith.itl"));
    assert!(n >= 238, "only {n} vectors");
}

#[test]
fn itf1788_elementary() {
    let n = run_file(include_str!("itf1788/elem_functions.itl"));
    assert!(n > 20, "only {n} vectors");
}
