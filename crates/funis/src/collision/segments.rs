//! The distance between two straight cables over a pose box (thesis 4.5,
//! SPEC 5.3): the query behind the cable/cable constraint and the sections
//! of sagging cables.
//!
//! Cable i is the segment `M_i(l) = A_i + l·(B_i − A_i)`, `l ∈ [0, 1]`. With
//! `λ = l_j − l_i` (thesis eq. 4.3) the vector between the two cables'
//! points is, exactly,
//!
//! `D(l, λ) = c·(1 − l) + W·l − λ·U`, with `c = A_i − A_j`,
//! `W = R·(b_i − b_j)` and `U = B_j − A_j`,
//!
//! where only `W` (orientation) and `U` (cable j's chord) depend on the pose.
//! For fixed `c, W, U`, D is affine in `(l, λ)`: the enclosure of each
//! component over a cell `[l] × [λ]` is the hull of its four corners, each
//! evaluated with one occurrence of each interval — no dependency
//! over-estimation in `(l, λ)`. With `a` the sum of the radii:
//!
//! * **2B contraction** (eq. 4.12–4.14, here on every axis and both ways):
//!   a collision needs `D ∈ [−a, a]³`, so `λ ∈ (c_k(1 − l) + W_k l + [−a, a]) / U_k`
//!   and `l ∈ ([−a, a] − c_k + λU_k) / (W_k − c_k)`, with `l_j = l + λ ∈ [0, 1]`;
//!   for a suspended robot `U_z` is large and λ shrinks to a thin band;
//! * **elimination**: a cell is free when `inf ‖D‖² > a²` over its box
//!   enclosure, or when `n·D` (affine too, so enclosed exactly by its
//!   corners) stays beyond ±a along the float direction n of D at the cell's
//!   centre (or the chords' common perpendicular on the whole square);
//! * **monotonicity** (the speed-up the thesis names): where the cell lies
//!   inside `l_j ∈ [0, 1]` and `∂‖D‖²/∂l = 2D·(W − c)` (or `∂/∂λ = −2D·U`)
//!   has a proven sign, the minimum is on a face: the parameter is pinned to
//!   that bound;
//! * otherwise the cell is bisected along the parameter that moves D most,
//!   up to a budget of cells per pair.

use crate::interval::{IVec3, Interval};
use parry3d_f64::math::Vector;
use parry3d_f64::shape::SegmentPointLocation;

/// Cells examined per pair and pose box before the pair is left
/// undetermined (the thesis's n_max).
const CELL_BUDGET: usize = 48;

/// A cell of the parameters: `l = l_i ∈ [0, 1]`, `λ = l_j − l_i`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cell {
    pub(crate) l: Interval,
    pub(crate) lambda: Interval,
}

impl Cell {
    /// The whole square.
    pub(crate) const ROOT: Cell = Cell {
        l: Interval::from_bounds_unchecked(0.0, 1.0),
        lambda: Interval::from_bounds_unchecked(-1.0, 1.0),
    };
}

/// One pair of cables over a pose box: `D(l, λ) = c(1 − l) + W l − λ U`.
pub(crate) struct Pair {
    pub(crate) c: IVec3,
    pub(crate) w: IVec3,
    pub(crate) u: IVec3,
    /// `r_i + r_j`, largest radii.
    pub(crate) reach: Interval,
}

impl Pair {
    /// The enclosure of D at the point `(l, λ)`, each interval once.
    pub(crate) fn at(&self, l: f64, lambda: f64) -> IVec3 {
        let (l, lambda) = (Interval::point(l), Interval::point(lambda));
        let rest = Interval::ONE - l;
        IVec3([0, 1, 2].map(|k| self.c[k] * rest + self.w[k] * l - lambda * self.u[k]))
    }

    /// The enclosure of D over the cell: the hull of its corners (D is
    /// affine in `(l, λ)` for fixed c, W, U).
    fn over(&self, cell: &Cell) -> IVec3 {
        let corners = [
            self.at(cell.l.lo(), cell.lambda.lo()),
            self.at(cell.l.lo(), cell.lambda.hi()),
            self.at(cell.l.hi(), cell.lambda.lo()),
            self.at(cell.l.hi(), cell.lambda.hi()),
        ];
        IVec3([0, 1, 2].map(|k| {
            corners[1..]
                .iter()
                .fold(corners[0][k], |acc, v| acc.hull(v[k]))
        }))
    }

    /// Whether `n·D` stays beyond ±a over the cell (n a float direction of
    /// unit length up to rounding; `|n·D| ≤ ‖n‖‖D‖`, so ‖n‖ is bounded
    /// above in intervals).
    fn separated_along(&self, n: [f64; 3], cell: &Cell) -> bool {
        let n_i = IVec3::point(n);
        let norm = n_i.norm_squared().sqrt();
        if norm.lo() <= 0.0 {
            return false;
        }
        let (nc, nw, nu) = (self.c.dot(&n_i), self.w.dot(&n_i), self.u.dot(&n_i));
        let at = |l: f64, lambda: f64| {
            let (l, lambda) = (Interval::point(l), Interval::point(lambda));
            nc * (Interval::ONE - l) + nw * l - lambda * nu
        };
        let range = at(cell.l.lo(), cell.lambda.lo())
            .hull(at(cell.l.lo(), cell.lambda.hi()))
            .hull(at(cell.l.hi(), cell.lambda.lo()))
            .hull(at(cell.l.hi(), cell.lambda.hi()));
        let bound = self.reach * norm;
        range.lo() > bound.hi() || range.hi() < -bound.hi()
    }

    /// Whether no point of the cell brings the cables within `a`.
    fn separated(&self, cell: &Cell) -> bool {
        let d = self.over(cell);
        if d.norm_squared().lo() > self.reach.sqr().hi() {
            return true;
        }
        let centre = self.at(cell.l.mid(), cell.lambda.mid()).mid();
        self.separated_along(centre, cell)
    }

    /// 2B contraction of the cell under `D ∈ [−a, a]³` and `l + λ ∈ [0, 1]`;
    /// `None` if it empties.
    pub(crate) fn contract(&self, mut cell: Cell) -> Option<Cell> {
        let slack = Interval::new(-self.reach.hi(), self.reach.hi());
        for _ in 0..2 {
            for k in 0..3 {
                let (c, w, u) = (self.c[k], self.w[k], self.u[k]);
                if !u.contains(0.0) {
                    let lo = Interval::point(cell.l.lo());
                    let hi = Interval::point(cell.l.hi());
                    let e =
                        (c * (Interval::ONE - lo) + w * lo).hull(c * (Interval::ONE - hi) + w * hi);
                    cell.lambda = cell.lambda.intersect((e + slack) / u);
                }
                let slope = w - c;
                if !slope.contains(0.0) {
                    cell.l = cell.l.intersect((slack - c + cell.lambda * u) / slope);
                }
                if cell.l.is_empty() || cell.lambda.is_empty() {
                    return None;
                }
            }
            let unit = Interval::new(0.0, 1.0);
            cell.lambda = cell.lambda.intersect(unit - cell.l);
            cell.l = cell.l.intersect(unit - cell.lambda);
            if cell.l.is_empty() || cell.lambda.is_empty() {
                return None;
            }
        }
        Some(cell)
    }

    /// Pins `l` or `λ` to the bound where ‖D‖² is smallest when its partial
    /// derivative has a proven sign over a cell inside `l_j ∈ [0, 1]`.
    fn pin(&self, mut cell: Cell) -> Cell {
        let l_j = cell.l + cell.lambda;
        if l_j.lo() < 0.0 || l_j.hi() > 1.0 {
            return cell;
        }
        let d = self.over(&cell);
        let slope = self.w - self.c;
        let along_l = d.dot(&slope);
        if along_l.lo() > 0.0 {
            cell.l = Interval::point(cell.l.lo());
        } else if along_l.hi() < 0.0 {
            cell.l = Interval::point(cell.l.hi());
        }
        let d = self.over(&cell);
        let along_lambda = -d.dot(&self.u);
        if along_lambda.lo() > 0.0 {
            cell.lambda = Interval::point(cell.lambda.lo());
        } else if along_lambda.hi() < 0.0 {
            cell.lambda = Interval::point(cell.lambda.hi());
        }
        cell
    }

    /// Whether the pair is proven apart over the whole square (a bounded
    /// depth-first search of cells; no allocation).
    pub(crate) fn apart(&self, perpendicular: [f64; 3]) -> bool {
        let root = Cell::ROOT;
        if self.separated_along(perpendicular, &root) {
            return true;
        }
        let scale_l = (self.w - self.c).norm_squared().sqrt().hi();
        let scale_lambda = self.u.norm_squared().sqrt().hi();
        let mut stack = [root; CELL_BUDGET];
        let mut len = 1;
        let mut visited = 0;
        while len > 0 {
            len -= 1;
            visited += 1;
            if visited > CELL_BUDGET {
                return false;
            }
            let Some(cell) = self.contract(stack[len]) else {
                continue;
            };
            if self.separated(&cell) {
                continue;
            }
            let cell = self.pin(cell);
            if self.separated(&cell) {
                continue;
            }
            let (wl, wm) = (cell.l.width() * scale_l, cell.lambda.width() * scale_lambda);
            if !(wl > 0.0 || wm > 0.0) || len + 2 > CELL_BUDGET {
                return false;
            }
            let (a, b) = if wl >= wm {
                let (x, y) = cell.l.bisect();
                (Cell { l: x, ..cell }, Cell { l: y, ..cell })
            } else {
                let (x, y) = cell.lambda.bisect();
                (Cell { lambda: x, ..cell }, Cell { lambda: y, ..cell })
            };
            stack[len] = a;
            stack[len + 1] = b;
            len += 2;
        }
        true
    }
}

/// The parameter along `p → q` of the point a [`SegmentPointLocation`]
/// names.
pub(crate) fn parameter(location: SegmentPointLocation) -> f64 {
    match location {
        SegmentPointLocation::OnVertex(0) => 0.0,
        SegmentPointLocation::OnVertex(_) => 1.0,
        SegmentPointLocation::OnEdge([_, v]) => v,
    }
}

pub(crate) fn vector(p: [f64; 3]) -> Vector {
    Vector::new(p[0], p[1], p[2])
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Whether every segment from a point of `[p_i]` to one of `[q_i]` keeps
/// farther than `reach` from every segment from `[p_j]` to `[q_j]`: their
/// sheaths' bounding boxes apart, or the pair's cells all eliminated
/// (`D = c(1 − l) + W·l − λ·U` with `c = p_i − p_j`, `W = q_i − q_j`,
/// `U = q_j − p_j`).
pub(crate) fn segments_apart(
    p_i: &IVec3,
    q_i: &IVec3,
    p_j: &IVec3,
    q_j: &IVec3,
    reach: f64,
) -> bool {
    if sheaths_apart(p_i, q_i, p_j, q_j, reach) {
        return true;
    }
    let pair = Pair {
        c: *p_i - *p_j,
        w: *q_i - *q_j,
        u: *q_j - *p_j,
        reach: Interval::point(reach),
    };
    pair.apart(cross((*q_i - *p_i).mid(), (*q_j - *p_j).mid()))
}

/// Whether the bounding boxes of the two sheaths, grown by `reach`, are
/// disjoint.
pub(crate) fn sheaths_apart(
    a_i: &IVec3,
    b_i: &IVec3,
    a_j: &IVec3,
    b_j: &IVec3,
    reach: f64,
) -> bool {
    (0..3).any(|k| {
        let s_i = a_i[k].hull(b_i[k]);
        let s_j = a_j[k].hull(b_j[k]);
        let gap = |lo: f64, hi: f64| (Interval::point(lo) - Interval::point(hi)).lo() > reach;
        gap(s_i.lo(), s_j.hi()) || gap(s_j.lo(), s_i.hi())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ivec(centre: [f64; 3], half: f64) -> IVec3 {
        IVec3(centre.map(|c| Interval::new(c - half, c + half)))
    }

    fn pick(x: Interval, f: f64) -> f64 {
        (x.lo() + f * (x.hi() - x.lo())).clamp(x.lo(), x.hi())
    }

    proptest::proptest! {
        /// The corner enclosure of D over a cell holds D at every point of
        /// the cell and every value of c, W, U; a point of the cell within
        /// `a` of zero survives the contraction, is not declared separated,
        /// and pinning keeps the cell's minimum of ‖D‖.
        #[test]
        fn cell_enclosures_hold_their_points(
            c in proptest::array::uniform3(-3.0f64..3.0),
            w in proptest::array::uniform3(-3.0f64..3.0),
            u in proptest::array::uniform3(-3.0f64..3.0),
            half in 0.0f64..0.05,
            l in (0.0f64..1.0, 0.0f64..0.5),
            lambda in (-1.0f64..1.0, 0.0f64..0.5),
            f in proptest::array::uniform4(0.0f64..1.0),
            g in proptest::array::uniform3(0.0f64..1.0),
            reach in 0.0f64..1.0,
        ) {
            let pair = Pair { c: ivec(c, half), w: ivec(w, half), u: ivec(u, half), reach: Interval::point(reach) };
            let cell = Cell {
                l: Interval::new(l.0, (l.0 + l.1).min(1.0)),
                lambda: Interval::new(lambda.0, (lambda.0 + lambda.1).min(1.0)),
            };
            let (x, y) = (pick(cell.l, f[0]), pick(cell.lambda, f[1]));
            let (cp, wp, up) = (
                [0, 1, 2].map(|k| pick(pair.c[k], g[k])),
                [0, 1, 2].map(|k| pick(pair.w[k], f[2] * g[k])),
                [0, 1, 2].map(|k| pick(pair.u[k], f[3])),
            );
            let d: [f64; 3] = std::array::from_fn(|k| cp[k] * (1.0 - x) + wp[k] * x - y * up[k]);
            let over = pair.over(&cell);
            for k in 0..3 {
                proptest::prop_assert!(over[k].lo() - 1e-12 <= d[k] && d[k] <= over[k].hi() + 1e-12);
            }
            let norm = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            let feasible = (0.0..=1.0).contains(&(x + y));
            if norm < reach * (1.0 - 1e-9) && feasible {
                proptest::prop_assert!(!pair.separated(&cell));
                let contracted = pair.contract(cell);
                proptest::prop_assert!(contracted.is_some_and(|k| k.l.contains(x) && k.lambda.contains(y)));
                let pinned = pair.pin(contracted.unwrap());
                proptest::prop_assert!(!pair.separated(&pinned), "pinning lost a point within reach");
            }
        }
    }
}
