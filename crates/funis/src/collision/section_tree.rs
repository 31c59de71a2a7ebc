//! The sections of sagging cables (thesis Algo. 4.8): each cable of a
//! catenary enclosure cut into sections of unstretched abscissa, each in the
//! hull of the boxes of its end points grown by a bound of its sag, split at
//! the maximal sag's abscissa until a test passes (module `sections`).

use crate::cable::{CableProperties, Catenary, CatenaryBox};
use crate::interval::{IMat3, IVec3, Interval};
use std::f64::consts::FRAC_PI_2;

/// Sections are split down to this depth (of the tree of sections) before
/// a cable is left undetermined.
const SECTION_DEPTH: u32 = 6;

/// Pairs of sections tested per pair of cables and configuration before
/// the pair is left undetermined.
const PAIR_BUDGET: usize = 256;

/// A section `[u, v]` (fractions of the unstretched length from A) of
/// every cable of a set: the boxes of its end points, and a bound (m) of
/// its distance to its chord segment (infinite when not known).
#[derive(Clone, Copy)]
pub(super) struct Section {
    pub(super) u: f64,
    pub(super) v: f64,
    pub(super) start: IVec3,
    pub(super) end: IVec3,
    pub(super) sag: f64,
    pub(super) depth: u32,
}

/// A frame other than the world's that sections are expressed in: the
/// platform's over a pose box, where a world vector `v` is `Rᵀv`.
#[derive(Clone, Copy)]
pub(crate) struct Frame<'a> {
    /// The enclosure of the rotation matrices R.
    pub rotations: &'a IMat3,
    /// The cable's exit and attachment points in this frame.
    pub ends: [&'a IVec3; 2],
}

/// The cables of one `CatenaryBox` from `a` to `b` (their plane's
/// horizontal direction `towards`), cut into sections expressed in a frame.
pub(super) struct Sectioned<'a> {
    cat: &'a CatenaryBox,
    /// A and B in the sections' frame.
    ends: [&'a IVec3; 2],
    /// The rotations into the sections' frame (none: the world's).
    rotations: Option<&'a IMat3>,
    towards: IVec3,
    /// The stretched length per unstretched length, `1 + T/EA`.
    stretch: Interval,
}

impl<'a> Sectioned<'a> {
    pub(super) fn new(
        cat: &'a CatenaryBox,
        [a, b]: [&'a IVec3; 2],
        frame: Option<Frame<'a>>,
    ) -> Option<Sectioned<'a>> {
        let span = IVec3([b[0] - a[0], b[1] - a[1], Interval::ZERO]);
        let length = span.norm_squared().sqrt();
        if length.lo() <= 0.0 || cat.horizontal.lo() <= 0.0 {
            return None;
        }
        let towards =
            IVec3([0, 1, 2].map(|k| (span[k] / length).intersect(Interval::new(-1.0, 1.0))));
        // The tension is largest at an end and at least H.
        let (t_b, t_a) = cat.end_tensions();
        let stretch = Interval::ONE + t_b.hull(t_a).hull(cat.horizontal) / cat.axial_stiffness;
        Some(Sectioned {
            cat,
            ends: frame.map_or([a, b], |f| f.ends),
            rotations: frame.map(|f| f.rotations),
            towards,
            stretch,
        })
    }

    /// The vector `x·towards + z·e_z` (world frame) in the sections' frame.
    fn vector(&self, [x, z]: [Interval; 2]) -> IVec3 {
        let t = &self.towards;
        let v = IVec3([x * t[0], x * t[1], z]);
        self.rotations.map_or(v, |r| r.mul_vec_transposed(&v))
    }

    /// The point at fraction `f`, enclosed from A (the section `[0, f]`)
    /// and from B (the section `[f, 1]`, whose force at its end is the
    /// force at B), the two intersected; `None` if not finite.
    pub(super) fn point(&self, f: f64) -> Option<IVec3> {
        let cat = self.cat;
        let back = CatenaryBox {
            unstretched_length: cat.unstretched_length * (Interval::ONE - Interval::point(f)),
            ..*cat
        };
        let from_a = *self.ends[0] + self.vector(cat.point_at(Interval::point(f)));
        let from_b = *self.ends[1] - self.vector(back.end_point());
        let p = IVec3([0, 1, 2].map(|k| from_a[k].intersect(from_b[k])));
        (0..3)
            .all(|k| !p[k].is_empty() && p[k].lo().is_finite() && p[k].hi().is_finite())
            .then_some(p)
    }

    /// The section `[u, v]` between the point boxes `start` and `end`: its
    /// sag is at most `(S/2)·tan(Δφ/2)`, with `Δφ ≤ w·L0·(v − u)/H` the turn
    /// of its tangent and `S` its stretched length (valid while
    /// `Δφ ≤ π/2`: the triangle of its chord and end tangents then projects
    /// into the chord).
    pub(super) fn section(
        &self,
        [u, v]: [f64; 2],
        start: IVec3,
        end: IVec3,
        depth: u32,
    ) -> Section {
        let cat = self.cat;
        let length = cat.unstretched_length * (Interval::point(v) - Interval::point(u));
        let (h, load) = (cat.horizontal, cat.weight_per_length * length);
        // Δφ = atan(V_v/H) − atan(V_u/H) ≤ (V_v − V_u)/H = w·ℓ/H; and, when
        // H² + V_u·V_v > 0, tan Δφ = H·w·ℓ/(H² + V_u·V_v) exactly (much
        // smaller for steep cables). Both are upper bounds: the smaller
        // upper end is kept (their enclosures are not of the same value).
        let vertical = |f: f64| {
            cat.vertical
                - cat.weight_per_length
                    * cat.unstretched_length
                    * (Interval::ONE - Interval::point(f))
        };
        let mut turn = (load / h).hi();
        let denominator = h.sqr() + vertical(u) * vertical(v);
        if denominator.lo() > 0.0 {
            turn = turn.min((h * load / denominator).atan().hi());
        }
        let sag = if (0.0..=FRAC_PI_2).contains(&turn) {
            ((length * self.stretch).scale(0.5) * Interval::point(turn).scale(0.5).tan()).hi()
        } else {
            f64::INFINITY
        };
        Section {
            u,
            v,
            start,
            end,
            // NaN is no bound.
            sag: if sag.is_nan() { f64::INFINITY } else { sag },
            depth,
        }
    }

    /// The section from A to the fraction whose rest, to B, is at most
    /// `clearance` metres long once stretched (the whole cable when 0);
    /// `None` when the cable is not longer than that.
    pub(super) fn root(&self, clearance: f64) -> Option<Section> {
        let end = if clearance > 0.0 {
            let rest = Interval::point(clearance) / (self.cat.unstretched_length * self.stretch);
            (Interval::ONE - Interval::point(rest.lo())).hi()
        } else {
            1.0
        };
        if !(end > 0.0 && end <= 1.0) {
            return None;
        }
        let start = self.point(0.0)?;
        let stop = self.point(end)?;
        Some(self.section([0.0, end], start, stop, 0))
    }

    /// The abscissa of the section's maximal sag (thesis eq. 3.10) for the
    /// cable at the box's centre, in floats — a guess, since any abscissa
    /// splits soundly — kept within the section's middle 3/4.
    fn split_point(&self, s: &Section) -> f64 {
        let cat = self.cat;
        let centre = Catenary::with_force(
            CableProperties {
                weight_per_length: cat.weight_per_length.mid(),
                axial_stiffness: cat.axial_stiffness.mid(),
            },
            cat.unstretched_length.mid(),
            cat.horizontal.mid(),
            cat.vertical.mid(),
        );
        let at = centre.max_sag_abscissa(s.u, s.v);
        let margin = (s.v - s.u) / 8.0;
        if at.is_finite() {
            at.clamp(s.u + margin, s.v - margin)
        } else {
            0.5 * (s.u + s.v)
        }
    }

    /// The two halves of a section, split at its maximal sag's abscissa;
    /// `None` at the depth limit or when the point cannot be enclosed.
    pub(super) fn split(&self, s: &Section) -> Option<[Section; 2]> {
        if s.depth >= SECTION_DEPTH {
            return None;
        }
        let m = self.split_point(s);
        let p = self.point(m)?;
        Some([
            self.section([s.u, m], s.start, p, s.depth + 1),
            self.section([m, s.v], p, s.end, s.depth + 1),
        ])
    }
}

/// Whether every section of `cable` from `root` passes `pass`, those that
/// do not being split (depth first, thesis Algo. 4.8; no allocation).
pub(super) fn every_section(
    cable: &Sectioned,
    root: Section,
    pass: impl Fn(&Section) -> bool,
) -> bool {
    let mut stack = [root; SECTION_DEPTH as usize + 2];
    let mut len = 1;
    while len > 0 {
        len -= 1;
        let section = stack[len];
        if pass(&section) {
            continue;
        }
        let Some([first, second]) = cable.split(&section) else {
            return false;
        };
        stack[len] = second;
        stack[len + 1] = first;
        len += 2;
    }
    true
}

/// Whether every pair of sections of two cables passes `pass`, splitting
/// the section of larger sag of a pair that does not (depth first, up to
/// [`PAIR_BUDGET`] pairs; no allocation).
pub(super) fn every_pair(
    first: &Sectioned,
    second: &Sectioned,
    pass: impl Fn(&Section, &Section) -> bool,
) -> bool {
    let (Some(s), Some(t)) = (first.root(0.0), second.root(0.0)) else {
        return false;
    };
    let mut stack = [(s, t); 2 * SECTION_DEPTH as usize + 2];
    let mut len = 1;
    let mut tested = 0;
    while len > 0 {
        len -= 1;
        tested += 1;
        if tested > PAIR_BUDGET {
            return false;
        }
        let (s, t) = stack[len];
        if pass(&s, &t) {
            continue;
        }
        let split_first = t.depth >= SECTION_DEPTH || (s.sag >= t.sag && s.depth < SECTION_DEPTH);
        let halves = if split_first {
            first.split(&s).map(|[x, y]| [(x, t), (y, t)])
        } else {
            second.split(&t).map(|[x, y]| [(s, x), (s, y)])
        };
        let Some([x, y]) = halves else {
            return false;
        };
        stack[len] = y;
        stack[len + 1] = x;
        len += 2;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The cable of the float model and its point enclosure, from
    /// `a = (1, 2, 3)` towards `(0.6, 0.8)`; B as an interval box of
    /// `±1e-9` around the float end point.
    fn cable(h: f64, vb: f64, l0: f64, w: f64, ea: f64) -> (Catenary, CatenaryBox, [IVec3; 2]) {
        let properties = CableProperties {
            weight_per_length: w,
            axial_stiffness: ea,
        };
        let cat = Catenary::with_force(properties, l0, h, vb);
        let boxed = CatenaryBox {
            horizontal: Interval::point(h),
            vertical: Interval::point(vb),
            unstretched_length: Interval::point(l0),
            weight_per_length: Interval::point(w),
            axial_stiffness: Interval::point(ea),
        };
        let [x, z] = cat.end_point();
        let b = [1.0 + 0.6 * x, 2.0 + 0.8 * x, 3.0 + z];
        let ends = [
            IVec3::point([1.0, 2.0, 3.0]),
            IVec3(b.map(|c| Interval::new(c - 1e-9, c + 1e-9))),
        ];
        (cat, boxed, ends)
    }

    fn world(cat: &Catenary, s: f64) -> [f64; 3] {
        let [x, z] = cat.point(s * cat.unstretched_length);
        [1.0 + 0.6 * x, 2.0 + 0.8 * x, 3.0 + z]
    }

    fn holds(b: &IVec3, p: [f64; 3]) -> bool {
        (0..3).all(|k| b[k].lo() - 1e-8 <= p[k] && p[k] <= b[k].hi() + 1e-8)
    }

    /// The distance from `p` to the segment `a → b`.
    fn to_segment(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
        let d: [f64; 3] = std::array::from_fn(|k| b[k] - a[k]);
        let r: [f64; 3] = std::array::from_fn(|k| p[k] - a[k]);
        let dd: f64 = d.iter().map(|x| x * x).sum();
        let t = if dd > 0.0 {
            ((0..3).map(|k| r[k] * d[k]).sum::<f64>() / dd).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (0..3)
            .map(|k| (r[k] - t * d[k]).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    proptest! {
        /// The section's end-point boxes hold the float catenary's points,
        /// and every point of the section lies within its sag bound of its
        /// chord (the direct model, 200 points); so do its two halves,
        /// split at the maximal sag's abscissa, which is inside it.
        #[test]
        fn sections_hold_the_catenary(
            h in 20.0f64..2000.0, vb in -3000.0f64..3000.0, l0 in 1.0f64..30.0,
            w in 0.05f64..5.0, ea in 1e4f64..1e7, u in 0.0f64..1.0, v in 0.0f64..1.0,
        ) {
            let (cat, boxed, ends) = cable(h, vb, l0, w, ea);
            let sectioned = Sectioned::new(&boxed, [&ends[0], &ends[1]], None).unwrap();
            let (u, v) = (u.min(v), u.max(v));
            prop_assume!(v - u > 1e-6);
            let (p, q) = (sectioned.point(u).unwrap(), sectioned.point(v).unwrap());
            let section = sectioned.section([u, v], p, q, 0);
            let mut sections = vec![section];
            if let Some(halves) = sectioned.split(&section) {
                prop_assert!(halves[0].v > u && halves[0].v < v);
                sections.extend(halves);
            }
            for s in sections {
                let (a, b) = (world(&cat, s.u), world(&cat, s.v));
                prop_assert!(holds(&s.start, a) && holds(&s.end, b));
                if s.sag.is_finite() {
                    for k in 0..=200 {
                        let f = s.u + (s.v - s.u) * f64::from(k) / 200.0;
                        let d = to_segment(world(&cat, f), a, b);
                        prop_assert!(d <= s.sag + 1e-9, "{d} > {} on [{}, {}]", s.sag, s.u, s.v);
                    }
                }
            }
        }
    }

    /// A steep cable (|V| ≫ H): the tangent's turn from `tan Δφ` is far
    /// below `w·ℓ/H`, so that the bound of the sag is within the triangle
    /// bound's factor 2 of the real sag (a bound from `w·ℓ/H` would be
    /// 1.27 m here).
    #[test]
    fn steep_cables_have_small_sag_bounds() {
        let (cat, boxed, ends) = cable(50.0, -1000.0, 20.0, 0.63, 1e6);
        let sectioned = Sectioned::new(&boxed, [&ends[0], &ends[1]], None).unwrap();
        let root = sectioned.root(0.0).unwrap();
        let exact = cat.max_sag(0.0, 1.0).abs();
        assert!(
            root.sag >= exact && root.sag < 2.1 * exact,
            "{} vs {exact}",
            root.sag
        );
    }
}
