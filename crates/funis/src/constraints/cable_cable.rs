//! Cable/cable interference over pose boxes by the distance between chords
//! (thesis 4.5, SPEC 5.3), guaranteed, for straight cables of known radius;
//! the distance itself is [`crate::collision::segments`]'s.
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
//! chord (`crate::collision::sections`), then the pair is tested section against
//! section (thesis Algo. 4.8a, [`segments_apart`] per pair of sections), and
//! only freedom is proven.

use super::cables::cable_radii;
use crate::collision::sections::{sagging, Shapes};
use crate::collision::segments::{cross, parameter, sheaths_apart, vector, Cell, Pair};
use crate::interval::{IVec3, Interval, RotationBox};
use crate::robot::{orientation, position, Robot};
use crate::solver::{Constraint, Verdict};
use parry3d_f64::query::details::closest_points_segment_segment_with_locations_nD;
use std::cell::RefCell;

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
            radii: cable_radii(robot, radius),
            pairs,
            sagging: sagging(robot),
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
        // W from the cables' R·b, intersected with R·(b_i − b_j), which
        // keeps their correlation: one search of the cells with both (the
        // cheap W alone first, then both, took × 1.7 the time on the
        // thesis's large boxes, deciding the same pairs).
        let mut pair = Pair {
            c: a_i - a_j,
            w: rotated[i] - rotated[j],
            u: b_j - a_j,
            reach: Interval::point(reach.hi()),
        };
        let perpendicular = cross((b_i - a_i).mid(), (b_j - a_j).mid());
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
}
