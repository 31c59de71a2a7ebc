//! The geometric workspace GW (thesis 5.2.1, eq. 5.7): every cable's chord
//! length within its limits, `ρ_min ≤ ‖A_iB_i‖ ≤ ρ_max`.

use crate::interval::{IVec3, Interval};
use crate::robot::Robot;
use crate::robot::{chord_offset, orientation, POSE_DIM};
use crate::solver::{Constraint, Expr, ExprBuilder, Revision, Verdict};

/// GW over pose boxes, with every tolerance of A_i, B_i and the limits.
///
/// Evaluated on squared lengths `‖OQ + (R·B_i − A_i)‖²`, in which each
/// position coordinate appears once and `R·B_i − A_i` is enclosed tightly
/// ([`crate::interval::rotate_box`]); the position is contracted by HC4-revise
/// (2B consistency) against the loosest length limits.
pub struct CableLength {
    cables: Vec<CableData>,
    squared_length: Expr,
}

struct CableData {
    exit_point: IVec3,
    platform_point: IVec3,
    /// Enclosure of ρ_min².
    min_sq: Interval,
    /// Enclosure of ρ_max².
    max_sq: Interval,
}

/// `‖OQ + offset‖²` over the box, the natural evaluation of
/// [`CableLength::squared_length`]'s expression written out (the same
/// operations in the same order: the same enclosure, without the expression
/// tree's interpretation on the hot path).
fn squared_chord(region: &[Interval], offset: &IVec3) -> Interval {
    let s = |k: usize| (region[k] + offset[k]).sqr();
    (s(0) + s(1)) + s(2)
}

impl CableLength {
    /// The GW constraint of `robot` with each cable's `length_min`/`length_max`.
    #[must_use]
    pub fn new(robot: &Robot) -> CableLength {
        let cables = robot
            .cables
            .iter()
            .map(|c| CableData {
                exit_point: c.exit_point,
                platform_point: c.platform_point,
                min_sq: c.length_min.max(Interval::ZERO).sqr(),
                max_sq: c.length_max.max(Interval::ZERO).sqr(),
            })
            .collect();
        // Inputs: x, y, z (0–2) and the offset R·B − A (3–5).
        let mut b = ExprBuilder::default();
        let mut squares = Vec::new();
        for k in 0..3 {
            let p = b.input(k);
            let q = b.input(3 + k);
            let s = b.add(p, q);
            squares.push(b.sqr(s));
        }
        let s = b.add(squares[0], squares[1]);
        let root = b.add(s, squares[2]);
        CableLength {
            cables,
            squared_length: b.finish(root),
        }
    }

    /// The inputs of [`CableLength::squared_length`] (its contraction).
    fn inputs(region: &[Interval], offset: &IVec3) -> [Interval; 6] {
        [
            region[0], region[1], region[2], offset[0], offset[1], offset[2],
        ]
    }

    /// Each cable with the enclosure of its squared chord length over the
    /// box (the tight `R·B_i − A_i`), the rotation enclosed once.
    fn squared_lengths<'a>(
        &'a self,
        region: &'a [Interval],
    ) -> impl Iterator<Item = (&'a CableData, Interval)> + 'a {
        let angles = orientation(region);
        self.cables.iter().map(move |cable| {
            let offset = chord_offset(&angles, &cable.exit_point, &cable.platform_point);
            (cable, squared_chord(region, &offset))
        })
    }
}

impl Constraint for CableLength {
    fn name(&self) -> &str {
        "cable_length"
    }

    fn margin_unit(&self) -> Option<&'static str> {
        Some("m")
    }

    /// The smallest distance (m) of a chord length to its limits over the
    /// box.
    fn margin(&self, region: &[Interval]) -> Option<f64> {
        let margin = self
            .squared_lengths(region)
            .fold(f64::INFINITY, |acc, (cable, sq)| {
                let length = sq.sqrt();
                let below = length - cable.min_sq.sqrt();
                let above = cable.max_sq.sqrt() - length;
                acc.min(below.lo()).min(above.lo())
            });
        Some(margin.max(0.0))
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        debug_assert!(region.len() >= POSE_DIM);
        let angles = orientation(region);
        let mut all_inside = true;
        for cable in &self.cables {
            let inside =
                |sq: Interval| sq.lo() >= cable.min_sq.hi() && sq.hi() <= cable.max_sq.lo();
            let loose = Interval::new(cable.min_sq.lo(), cable.max_sq.hi());
            // The natural enclosure of `R·B` first: it decides most cables of
            // a box for a fifth of the cost. It contains the tight one, so a
            // cable it decides would be decided the same way by the tight one.
            let natural = angles.rotate_natural(&cable.platform_point) - cable.exit_point;
            let sq = squared_chord(region, &natural);
            if inside(sq) {
                continue;
            }
            if sq.disjoint(loose) {
                return Verdict::Outside;
            }
            let offset = chord_offset(&angles, &cable.exit_point, &cable.platform_point);
            if inside(squared_chord(region, &offset)) {
                continue;
            }
            let mut inputs = Self::inputs(region, &offset);
            all_inside = false;
            match self.squared_length.revise(&mut inputs, loose) {
                Revision::Empty => return Verdict::Outside,
                Revision::Contracted => region[..3].copy_from_slice(&inputs[..3]),
                Revision::Unchanged => {}
            }
        }
        if all_inside {
            Verdict::Inside
        } else {
            Verdict::Undetermined
        }
    }

    /// The first cable proven too long or too short over the box, with its
    /// chord length and limit (m), else the cables not proven within their
    /// limits.
    fn culprit(&self, region: &[Interval]) -> Option<String> {
        let mut open = Vec::new();
        for (i, (cable, sq)) in self.squared_lengths(region).enumerate() {
            let length = sq.sqrt();
            let (min, max) = (cable.min_sq.sqrt(), cable.max_sq.sqrt());
            if length.lo() > max.hi() {
                return Some(format!(
                    "cable {} is too long: {:.6} m > length_max {:.6} m",
                    i + 1,
                    length.lo(),
                    max.hi()
                ));
            }
            if length.hi() < min.lo() {
                return Some(format!(
                    "cable {} is too short: {:.6} m < length_min {:.6} m",
                    i + 1,
                    length.hi(),
                    min.lo()
                ));
            }
            if length.lo() < min.hi() || length.hi() > max.lo() {
                open.push((i + 1).to_string());
            }
        }
        (!open.is_empty())
            .then(|| format!("cables {} not proven within their limits", open.join(", ")))
    }

    fn functions(&self, region: &[Interval], out: &mut Vec<Interval>) {
        out.extend(self.squared_lengths(region).map(|(_, sq)| sq));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        /// The written-out evaluation is the expression's, bound for bound.
        #[test]
        fn squared_chord_is_the_expression(
            centre in proptest::array::uniform6(-30.0f64..30.0),
            half in proptest::array::uniform6(0.0f64..3.0),
        ) {
            let robot = crate::io::read_robot(
                &std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/thesis6/robot.toml"),
            )
            .unwrap();
            let gw = CableLength::new(&robot);
            let x: Vec<Interval> = (0..6).map(|k| Interval::new(centre[k] - half[k], centre[k] + half[k])).collect();
            let offset = IVec3([x[3], x[4], x[5]]);
            let direct = squared_chord(&x, &offset);
            let tree = gw.squared_length.eval(&CableLength::inputs(&x, &offset));
            proptest::prop_assert_eq!((direct.lo(), direct.hi()), (tree.lo(), tree.hi()));
        }
    }
}
