//! Property tests of every interval operation: for random intervals and random
//! points in them, the correctly rounded point value lies in the interval
//! result. (Rounding to nearest is monotone, so if the exact value lies in a
//! float interval, its rounded value does too: the test is exact.)

use core_math as cm;
use funis::interval::Interval;
use proptest::prelude::*;

/// A random interval and a random point in it, over a given range of centres.
fn interval_and_point(range: f64) -> impl Strategy<Value = (Interval, f64)> {
    (-range..range, 0.0..range, 0.0f64..=1.0).prop_map(|(c, w, t)| {
        let x = Interval::new(c - w * 0.5, c + w * 0.5);
        let p = (x.lo() + t * (x.hi() - x.lo())).clamp(x.lo(), x.hi());
        (x, p)
    })
}

macro_rules! unary {
    ($name:ident, $range:expr, $iv:expr, $pt:expr) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(3000))]
            #[test]
            fn $name((x, p) in interval_and_point($range)) {
                let r: Interval = $iv(x);
                let v: f64 = $pt(p);
                if v.is_nan() { return Ok(()); } // outside the domain
                prop_assert!(r.contains(v), "{} at {p:e}: {v:e} not in {r} (x = {x})", stringify!($name));
            }
        }
    };
}

unary!(sqr_encloses, 1e3, |x: Interval| x.sqr(), |p: f64| p * p);
unary!(sqrt_encloses, 1e3, |x: Interval| x.sqrt(), |p: f64| p
    .sqrt());
unary!(exp_encloses, 30.0, |x: Interval| x.exp(), cm::exp);
unary!(
    ln_encloses,
    1e3,
    |x: Interval| x.ln(),
    |p: f64| if p > 0.0 { cm::log(p) } else { f64::NAN }
);
unary!(sin_encloses, 20.0, |x: Interval| x.sin(), cm::sin);
unary!(cos_encloses, 20.0, |x: Interval| x.cos(), cm::cos);
unary!(tan_encloses, 5.0, |x: Interval| x.tan(), cm::tan);
unary!(
    asin_encloses,
    1.5,
    |x: Interval| x.asin(),
    |p: f64| if p.abs() <= 1.0 {
        cm::asin(p)
    } else {
        f64::NAN
    }
);
unary!(
    acos_encloses,
    1.5,
    |x: Interval| x.acos(),
    |p: f64| if p.abs() <= 1.0 {
        cm::acos(p)
    } else {
        f64::NAN
    }
);
unary!(atan_encloses, 50.0, |x: Interval| x.atan(), cm::atan);
unary!(sinh_encloses, 20.0, |x: Interval| x.sinh(), cm::sinh);
unary!(cosh_encloses, 20.0, |x: Interval| x.cosh(), cm::cosh);
unary!(tanh_encloses, 10.0, |x: Interval| x.tanh(), cm::tanh);
unary!(asinh_encloses, 1e3, |x: Interval| x.asinh(), cm::asinh);
unary!(
    acosh_encloses,
    1e3,
    |x: Interval| x.acosh(),
    |p: f64| if p >= 1.0 { cm::acosh(p) } else { f64::NAN }
);
unary!(powi3_encloses, 50.0, |x: Interval| x.powi(3), |p: f64| {
    cm::pow(p, 3.0)
});
unary!(powi4_encloses, 50.0, |x: Interval| x.powi(4), |p: f64| {
    cm::pow(p, 4.0)
});
unary!(
    powi_neg3_encloses,
    50.0,
    |x: Interval| x.powi(-3),
    |p: f64| if p != 0.0 { cm::pow(p, -3.0) } else { f64::NAN }
);
unary!(
    powi_neg2_encloses,
    50.0,
    |x: Interval| x.powi(-2),
    |p: f64| if p != 0.0 { cm::pow(p, -2.0) } else { f64::NAN }
);
unary!(abs_encloses, 1e3, |x: Interval| x.abs(), f64::abs);
unary!(
    recip_encloses,
    10.0,
    |x: Interval| x.recip(),
    |p: f64| if p != 0.0 { 1.0 / p } else { f64::NAN }
);

macro_rules! binary {
    ($name:ident, $range:expr, $iv:expr, $pt:expr) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(3000))]
            #[test]
            fn $name((x, p) in interval_and_point($range), (y, q) in interval_and_point($range)) {
                let r: Interval = $iv(x, y);
                let v: f64 = $pt(p, q);
                if v.is_nan() { return Ok(()); }
                prop_assert!(r.contains(v), "{}({p:e}, {q:e}) = {v:e} not in {r} (x = {x}, y = {y})", stringify!($name));
            }
        }
    };
}

binary!(
    add_encloses,
    1e6,
    |x: Interval, y: Interval| x + y,
    |p: f64, q: f64| p + q
);
binary!(
    sub_encloses,
    1e6,
    |x: Interval, y: Interval| x - y,
    |p: f64, q: f64| p - q
);
binary!(
    mul_encloses,
    1e6,
    |x: Interval, y: Interval| x * y,
    |p: f64, q: f64| p * q
);
binary!(
    div_encloses,
    1e3,
    |x: Interval, y: Interval| x / y,
    |p: f64, q: f64| if q != 0.0 { p / q } else { f64::NAN }
);
binary!(
    atan2_encloses,
    10.0,
    |y: Interval, x: Interval| y.atan2(x),
    |p: f64, q: f64| cm::atan2(p + 0.0, q)
);
binary!(
    pow_encloses,
    10.0,
    |x: Interval, y: Interval| x.pow(y),
    |p: f64, q: f64| if p > 0.0 { cm::pow(p, q) } else { f64::NAN }
);
binary!(
    min_encloses,
    1e3,
    |x: Interval, y: Interval| x.min(y),
    f64::min
);
binary!(
    max_encloses,
    1e3,
    |x: Interval, y: Interval| x.max(y),
    f64::max
);

proptest! {
    /// Intervals near the critical points of the periodic functions.
    #[test]
    fn trig_near_critical_points(k in -40i32..40, off in -1e-12f64..1e-12, w in 0.0f64..1e-9, t in 0.0f64..=1.0) {
        let c = f64::from(k) * std::f64::consts::FRAC_PI_2 + off;
        let x = Interval::new(c - w, c + w);
        let p = (x.lo() + t * (x.hi() - x.lo())).clamp(x.lo(), x.hi());
        prop_assert!(x.sin().contains(cm::sin(p)));
        prop_assert!(x.cos().contains(cm::cos(p)));
        let tn = cm::tan(p);
        prop_assert!(x.tan().contains(tn));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]
    /// `scale` gives the product by the point interval bound for bound, and
    /// so encloses the scaled points (zero, subnormal and unbounded cases
    /// included).
    #[test]
    fn scale_is_the_product_by_a_point(
        (x, p) in interval_and_point(1e3),
        k in prop_oneof![-1e3f64..1e3, Just(0.0), Just(-0.0), Just(5e-324), Just(-1e-310)],
        unbounded in 0u8..4,
    ) {
        let x = match unbounded {
            0 => Interval::new(x.lo(), f64::INFINITY),
            1 => Interval::new(0.0, x.hi().abs()),
            _ => x,
        };
        let r = x.scale(k);
        let q = x * Interval::point(k);
        // Equal bounds (a zero bound may differ in sign: min(−0, 0) is either).
        prop_assert!(r.lo() == q.lo() && r.hi() == q.hi(), "{x} × {k:e}: {r} against {q}");
        let v = p.clamp(x.lo(), x.hi()) * k;
        if x.contains(p) {
            prop_assert!(r.contains(v), "{v:e} not in {r}");
        }
    }
}
