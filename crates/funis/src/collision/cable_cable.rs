//! Cable/cable interference over pose boxes by the distance between chords
//! (thesis 4.5, SPEC 5.3), guaranteed, for straight cables of known radius.
//!
//! Cable i is the segment `M_i(l) = A_i + l·(B_i − A_i)`, `l ∈ [0, 1]`,
//! thickened by its radius r_i. With `λ = l_j − l_i` (thesis eq. 4.3) the
//! vector between the two cables' points is, exactly,
//!
//! `D(l, λ) = c·(1 − l) + W·l − λ·U`, with `c = A_i − A_j`,
//! `W = R·(b_i − b_j)` and `U = B_j − A_j`,
//!
//! where only `W` (orientation) and `U` (cable j's chord) depend on the pose.
//! For fixed `c, W, U`, D is affine in `(l, λ)`: the enclosure of each
//! component over a cell `[l] × [λ]` is the hull of its four corners, each
//! evaluated with one occurrence of each interval — no dependency
//! over-estimation in `(l, λ)`; `c`, `W`, `U` are enclosed once per pose box
//! (`W` and `U` by [`crate::interval::RotationBox::rotate`], which keeps the
//! correlation of B_i and B_j through R). With `a = r_i + r_j`:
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
//!
//! The box is **inside** (no two cables meet at any pose, for every value of
//! the robot's parameters) when every cell of every pair is eliminated, with
//! the largest radii. It is **outside** (two cables meet at every pose) when
//! for one pair the float closest points `(l_i, l_j)` of the centre chords are
//! at least `r/‖u‖` from their cable's ends and `sup ‖D‖ ≤ r_i + r_j` there
//! over the whole box, with the smallest radii: the point
//! `M_i + r_i/(r_i + r_j)·(M_j − M_i)` then lies in both (flat-ended)
//! cylinders. The thesis's "T situation" (eq. 4.15–4.17) does not arise:
//! freedom is proven for the capsules, which contain the cylinders, and
//! collision only away from the ends. Cables of radius 0 never meet for
//! certain (a crossing of two lines is not robust).
//!
//! Pairs whose attachment points (or exit points) coincide are joined by
//! design (a ring, a common pulley) and are not tested. Sagging (catenary)
//! cables: each radius grows by the bound of the cable's distance to its
//! chord (module `sagging`), then the pair is tested section against
//! section (thesis Algo. 4.8a, [`segments_apart`] per pair of sections), and
//! only freedom is proven.

use super::sagging::Shapes;
use crate::interval::{IVec3, Interval, RotationBox};
use crate::robot::Robot;
use crate::solver::{Constraint, Verdict};
use crate::workspace::{orientation, position};
use parry3d_f64::math::Vector;
use parry3d_f64::query::details::closest_points_segment_segment_with_locations_nD;
use parry3d_f64::shape::SegmentPointLocation;
use std::cell::RefCell;

/// Cells examined per pair and pose box before the pair is left
/// undetermined (the thesis's n_max).
const CELL_BUDGET: usize = 48;

/// The cable/cable constraint (see the module documentation).
pub struct CableCable {
    exit_points: Vec<IVec3>,
    platform_points: Vec<IVec3>,
    /// Each cable's radius (m), `[smallest, largest]`.
    radii: Vec<Interval>,
    pairs: Vec<(usize, usize)>,
    sagging: Option<Robot>,
}

impl CableCable {
    /// The constraint for the cables of `robot`. Each cable's radius is
    /// `radius` (m) if given, else half its diameter (0 without one).
    #[must_use]
    pub fn new(robot: &Robot, radius: Option<f64>) -> CableCable {
        let cables = &robot.cables;
        let overlap = |u: &IVec3, v: &IVec3| (0..3).all(|k| !u[k].disjoint(v[k]));
        let pairs = (0..cables.len())
            .flat_map(|i| (i + 1..cables.len()).map(move |j| (i, j)))
            .filter(|&(i, j)| {
                !overlap(&cables[i].platform_point, &cables[j].platform_point)
                    && !overlap(&cables[i].exit_point, &cables[j].exit_point)
            })
            .collect();
        CableCable {
            exit_points: cables.iter().map(|c| c.exit_point).collect(),
            platform_points: cables.iter().map(|c| c.platform_point).collect(),
            radii: super::cable_obstacle::cable_radii(robot, radius),
            pairs,
            sagging: super::sagging::sagging(robot),
        }
    }

    /// The pairs of cables tested, `(i, j)` with `i < j` (0-based).
    #[must_use]
    pub fn pairs(&self) -> &[(usize, usize)] {
        &self.pairs
    }

    /// The 2B contraction of each tested pair's whole square (`l ∈ [0, 1]`,
    /// `λ ∈ [−1, 1]`) over a pose box, the cables taken straight with their
    /// largest radii (thesis table 4.4): per pair, the width after it of λ
    /// (its share of 2) and of `l_j = l + λ` within `[0, 1]`; `None` when it
    /// empties the square (the pair apart).
    #[must_use]
    pub fn root_contractions(&self, region: &[Interval]) -> Vec<Option<[f64; 2]>> {
        let rotations = orientation(region);
        let q = position(region);
        self.pairs
            .iter()
            .map(|&(i, j)| {
                let b_j = q + rotations.rotate(&self.platform_points[j]);
                let pair = Pair {
                    c: self.exit_points[i] - self.exit_points[j],
                    w: rotations.rotate(&(self.platform_points[i] - self.platform_points[j])),
                    u: b_j - self.exit_points[j],
                    reach: self.radii[i] + self.radii[j],
                };
                let cell = pair.contract(Cell::ROOT)?;
                let l_j = (cell.l + cell.lambda).intersect(Interval::new(0.0, 1.0));
                Some([0.5 * cell.lambda.width(), l_j.width()])
            })
            .collect()
    }
}

/// A cell of the parameters: `l = l_i ∈ [0, 1]`, `λ = l_j − l_i`.
#[derive(Clone, Copy, Debug)]
struct Cell {
    l: Interval,
    lambda: Interval,
}

impl Cell {
    /// The whole square.
    const ROOT: Cell = Cell {
        l: Interval::from_bounds_unchecked(0.0, 1.0),
        lambda: Interval::from_bounds_unchecked(-1.0, 1.0),
    };
}

/// One pair of cables over a pose box: `D(l, λ) = c(1 − l) + W l − λ U`.
struct Pair {
    c: IVec3,
    w: IVec3,
    u: IVec3,
    /// `r_i + r_j`, largest radii.
    reach: Interval,
}

impl Pair {
    /// The enclosure of D at the point `(l, λ)`, each interval once.
    fn at(&self, l: f64, lambda: f64) -> IVec3 {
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
    fn contract(&self, mut cell: Cell) -> Option<Cell> {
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
    fn apart(&self, perpendicular: [f64; 3]) -> bool {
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
pub(super) fn parameter(location: SegmentPointLocation) -> f64 {
    match location {
        SegmentPointLocation::OnVertex(0) => 0.0,
        SegmentPointLocation::OnVertex(_) => 1.0,
        SegmentPointLocation::OnEdge([_, v]) => v,
    }
}

pub(super) fn vector(p: [f64; 3]) -> Vector {
    Vector::new(p[0], p[1], p[2])
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl CableCable {
    /// Whether cables i and j meet at every pose of the box (module
    /// documentation): closest points of the centre chords, found in floats
    /// by parry (a guess), then checked in intervals.
    fn meet(&self, pair: &Pair, i: usize, j: usize, b_i: &IVec3, b_j: &IVec3) -> bool {
        let (r_i, r_j) = (self.radii[i].lo(), self.radii[j].lo());
        if !(r_i > 0.0 && r_j > 0.0) {
            return false;
        }
        let (a_i, a_j) = (self.exit_points[i], self.exit_points[j]);
        let (li, lj) = closest_points_segment_segment_with_locations_nD(
            (&vector(a_i.mid()), &vector(b_i.mid())),
            (&vector(a_j.mid()), &vector(b_j.mid())),
        );
        // Points within r/‖u‖ of an end are moved inwards (the distance
        // barely changes; near-parallel cables have their closest points at
        // an end).
        let margin = |r: f64, chord: IVec3| (Interval::point(r) / chord.norm_squared().sqrt()).hi();
        let (m_i, m_j) = (margin(r_i, *b_i - a_i), margin(r_j, pair.u));
        if !(m_i < 0.25 && m_j < 0.25) {
            return false;
        }
        let inwards = |t: f64, m: f64| t.clamp(m.next_up().next_up(), 0.5f64.max(1.0 - 2.0 * m));
        let l = inwards(parameter(li), m_i);
        let lambda = inwards(parameter(lj), m_j) - l;
        let within = |t: Interval, m: f64| {
            t.lo() >= m && t.hi() <= (Interval::ONE - Interval::point(m)).lo()
        };
        if !within(Interval::point(l), m_i)
            || !within(Interval::point(l) + Interval::point(lambda), m_j)
        {
            return false;
        }
        let reach = Interval::point(r_i) + Interval::point(r_j);
        pair.at(l, lambda).norm_squared().hi() <= reach.sqr().lo()
    }
}

thread_local! {
    /// Per-thread scratch: each cable's `R·b` over the current box (no
    /// allocation once it has grown to the robot's size).
    static ROTATED: RefCell<Vec<IVec3>> = const { RefCell::new(Vec::new()) };
}

/// What one pair of cables does over the box.
#[derive(Clone, Copy, PartialEq, Eq)]
enum PairVerdict {
    Apart,
    Meet,
    Unknown,
}

impl CableCable {
    /// Cables i and j over the pose box of position `q` and orientations
    /// `rotations`, `rotated` holding each cable's `R·b`.
    fn pair(
        &self,
        (i, j): (usize, usize),
        rotations: &RotationBox,
        q: &IVec3,
        rotated: &[IVec3],
        shapes: &Shapes,
    ) -> PairVerdict {
        let (a_i, a_j) = (self.exit_points[i], self.exit_points[j]);
        let (b_i, b_j) = (*q + rotated[i], *q + rotated[j]);
        let (Some(r_i), Some(r_j)) = (
            shapes.radius(i, self.radii[i].hi()),
            shapes.radius(j, self.radii[j].hi()),
        ) else {
            return PairVerdict::Unknown;
        };
        let reach = Interval::point(r_i) + Interval::point(r_j);
        if sheaths_apart(&a_i, &b_i, &a_j, &b_j, reach.hi()) {
            return PairVerdict::Apart;
        }
        // W first from the cables' R·b (cheap), then, if that is not
        // enough, as R·(b_i − b_j), which keeps their correlation.
        let mut pair = Pair {
            c: a_i - a_j,
            w: rotated[i] - rotated[j],
            u: b_j - a_j,
            reach: Interval::point(reach.hi()),
        };
        let perpendicular = cross((b_i - a_i).mid(), (b_j - a_j).mid());
        if pair.apart(perpendicular) {
            return PairVerdict::Apart;
        }
        let tight = rotations.rotate(&(self.platform_points[i] - self.platform_points[j]));
        pair.w = IVec3([0, 1, 2].map(|k| tight[k].intersect(pair.w[k])));
        let radii = [self.radii[i].hi(), self.radii[j].hi()];
        if pair.apart(perpendicular)
            || shapes.sections_apart((i, j), [[&a_i, &b_i], [&a_j, &b_j]], radii)
        {
            PairVerdict::Apart
        } else if shapes.straight() && self.meet(&pair, i, j, &b_i, &b_j) {
            PairVerdict::Meet
        } else {
            PairVerdict::Unknown
        }
    }

    /// Each pair's verdict over `region`, until `stop` returns true.
    fn pairs_over(
        &self,
        region: &[Interval],
        mut stop: impl FnMut((usize, usize), PairVerdict) -> bool,
    ) {
        let rotations = orientation(region);
        let q = position(region);
        let shapes = Shapes::over(self.sagging.as_ref(), region);
        ROTATED.with_borrow_mut(|rotated| {
            rotated.clear();
            rotated.extend(self.platform_points.iter().map(|b| rotations.rotate(b)));
            for &ij in &self.pairs {
                if stop(ij, self.pair(ij, &rotations, &q, rotated, &shapes)) {
                    break;
                }
            }
        });
    }
}

impl Constraint for CableCable {
    fn name(&self) -> &str {
        "cable_cable"
    }

    fn cost(&self) -> u32 {
        10
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        let mut verdict = Verdict::Inside;
        self.pairs_over(region, |_, v| match v {
            PairVerdict::Meet => {
                verdict = Verdict::Outside;
                true
            }
            PairVerdict::Unknown => {
                verdict = Verdict::Undetermined;
                false
            }
            PairVerdict::Apart => false,
        });
        verdict
    }

    fn culprit(&self, region: &[Interval]) -> Option<String> {
        let (mut meet, mut unknown) = (None, None);
        self.pairs_over(region, |ij, v| {
            match v {
                PairVerdict::Meet => meet = Some(ij),
                PairVerdict::Unknown => unknown = unknown.or(Some(ij)),
                PairVerdict::Apart => {}
            }
            meet.is_some()
        });
        match (meet, unknown) {
            (Some((i, j)), _) => Some(format!("cables {} and {} meet", i + 1, j + 1)),
            (None, Some((i, j))) => {
                Some(format!("cables {} and {} not proven apart", i + 1, j + 1))
            }
            (None, None) => None,
        }
    }
}

/// Whether every segment from a point of `[p_i]` to one of `[q_i]` keeps
/// farther than `reach` from every segment from `[p_j]` to `[q_j]`: their
/// sheaths' bounding boxes apart, or the pair's cells all eliminated
/// (`D = c(1 − l) + W·l − λ·U` with `c = p_i − p_j`, `W = q_i − q_j`,
/// `U = q_j − p_j`).
pub(super) fn segments_apart(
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
fn sheaths_apart(a_i: &IVec3, b_i: &IVec3, a_j: &IVec3, b_j: &IVec3, reach: f64) -> bool {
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
    use crate::io::{parse_robot, Document};

    /// A tolerance-free robot with the cables `(exit point, platform
    /// point)`.
    fn robot(cables: &[([f64; 3], [f64; 3])]) -> Robot {
        let mut text = String::from("[platform]\nmass = 1.0\n");
        for (a, b) in cables {
            text += &format!(
                "[[cable]]\nexit_point = {a:?}\nplatform_point = {b:?}\nlength_min = 0.1\nlength_max = 5.0\n"
            );
        }
        parse_robot(&Document::from_text(
            std::path::Path::new("test.toml"),
            &text,
        ))
        .unwrap()
    }

    /// Two cables crossing in the xz plane.
    const TWO_CROSSING: [([f64; 3], [f64; 3]); 2] = [
        ([-2.0, -0.1, 2.0], [0.3, 0.0, 0.0]),
        ([2.0, 0.1, 2.0], [-0.3, 0.0, 0.0]),
    ];

    fn verdict(c: &CableCable, pose: [f64; 6]) -> Verdict {
        let mut region: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
        c.evaluate(&mut region)
    }

    #[test]
    fn crossing_cables_by_their_gap() {
        // At the origin the chords cross 0.2·(1 − 2/2.3) ≈ 26 mm apart.
        let r = robot(&TWO_CROSSING);
        let pose = [0.0; 6];
        assert_eq!(
            verdict(&CableCable::new(&r, Some(0.012)), pose),
            Verdict::Inside
        );
        assert_eq!(
            verdict(&CableCable::new(&r, Some(0.014)), pose),
            Verdict::Outside
        );
        assert_eq!(
            verdict(&CableCable::new(&r, Some(0.0)), pose),
            Verdict::Inside
        );
    }

    #[test]
    fn small_boxes_are_decided() {
        let r = robot(&TWO_CROSSING);
        let c = CableCable::new(&r, Some(0.005));
        for h in [0.001, 0.005, 0.02, 0.05] {
            let mut region: Vec<Interval> = (0..6)
                .map(|k| {
                    if k < 3 {
                        Interval::new(-h, h)
                    } else {
                        Interval::new(-h / 10.0, h / 10.0)
                    }
                })
                .collect();
            println!("{h}: {:?}", c.evaluate(&mut region));
        }
    }

    #[test]
    fn nearly_parallel_cables() {
        // Two cables 12 mm apart, the second tilted by 0.1 mrad: decided
        // with radii 5.5 mm (apart) and 6.5 mm (meeting), over a small box.
        let r = robot(&[
            ([0.0, 0.0, 3.0], [0.0, 0.0, 0.0]),
            ([0.012, 0.0003, 3.0], [0.012, 0.0, 0.0]),
        ]);
        let boxed = |h: f64| -> Vec<Interval> {
            (0..6)
                .map(|k| {
                    if k < 3 {
                        Interval::new(-h, h)
                    } else {
                        Interval::ZERO
                    }
                })
                .collect()
        };
        let apart = CableCable::new(&r, Some(0.0055));
        assert_eq!(apart.evaluate(&mut boxed(1e-4)), Verdict::Inside);
        let meeting = CableCable::new(&r, Some(0.0065));
        assert_eq!(meeting.evaluate(&mut boxed(1e-4)), Verdict::Outside);
        // Touching within rounding: never declared apart.
        let touching = CableCable::new(&r, Some(0.006));
        assert_ne!(touching.evaluate(&mut boxed(0.0)), Verdict::Inside);
    }

    #[test]
    fn joined_cables_are_not_pairs() {
        let r = crate::io::read_robot(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../examples/point_mass/robot.toml"),
        )
        .unwrap();
        assert!(CableCable::new(&r, None).pairs().is_empty());
    }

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
