//! HC4-revise: forward–backward contraction over an expression (SPEC 2.3,
//! 2B / hull consistency).
//!
//! An [`Expr`] is a list of nodes in evaluation order (the last one is the
//! root). `revise` evaluates it forward, intersects the root with the target
//! set, and projects back onto every sub-expression and input with the
//! inverse operations, all in outward-rounded interval arithmetic, so that no
//! point satisfying `expr(inputs) ∈ target` is ever removed. Evaluation works
//! on a fixed-size stack buffer: no allocation.

use crate::interval::Interval;

/// Maximum number of nodes of an expression (the buffer lives on the stack).
pub const MAX_NODES: usize = 64;

/// Index of a node in an expression under construction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NodeId(u16);

/// One operation of an expression.
#[derive(Clone, Copy, Debug)]
enum Node {
    Input(usize),
    Const(Interval),
    Add(u16, u16),
    Sub(u16, u16),
    Mul(u16, u16),
    Neg(u16),
    Sqr(u16),
    Sqrt(u16),
    Exp(u16),
    Ln(u16),
    Sin(u16),
    Cos(u16),
}

/// An expression of intervals, built with [`ExprBuilder`].
#[derive(Clone, Debug)]
pub struct Expr {
    nodes: Vec<Node>,
}

/// Builds an [`Expr`] node by node.
///
/// # Example
///
/// ```
/// use funis::interval::Interval;
/// use funis::solver::{ExprBuilder, Revision};
/// // y = (x + 1)², with x ∈ [−2, 3] and y ∈ [0, 1] ⇒ x ∈ [−2, 0].
/// let mut b = ExprBuilder::default();
/// let x = b.input(0);
/// let one = b.constant(Interval::ONE);
/// let s = b.add(x, one);
/// let y = b.sqr(s);
/// let expr = b.finish(y);
/// let mut inputs = [Interval::new(-2.0, 3.0)];
/// assert_eq!(expr.revise(&mut inputs, Interval::new(0.0, 1.0)), Revision::Contracted);
/// assert!(inputs[0].hi() < 1e-15 && inputs[0].lo() == -2.0);
/// ```
#[derive(Default)]
pub struct ExprBuilder {
    nodes: Vec<Node>,
}

macro_rules! binary_builder {
    ($($name:ident => $variant:ident),*) => {$(
        #[doc = concat!("The node `", stringify!($name), "(a, b)`.")]
        pub fn $name(&mut self, a: NodeId, b: NodeId) -> NodeId {
            self.push(Node::$variant(a.0, b.0))
        }
    )*};
}

macro_rules! unary_builder {
    ($($name:ident => $variant:ident),*) => {$(
        #[doc = concat!("The node `", stringify!($name), "(a)`.")]
        pub fn $name(&mut self, a: NodeId) -> NodeId {
            self.push(Node::$variant(a.0))
        }
    )*};
}

impl ExprBuilder {
    fn push(&mut self, node: Node) -> NodeId {
        assert!(
            self.nodes.len() < MAX_NODES,
            "expression larger than {MAX_NODES} nodes"
        );
        self.nodes.push(node);
        NodeId((self.nodes.len() - 1) as u16)
    }

    /// The input variable number `index`.
    pub fn input(&mut self, index: usize) -> NodeId {
        self.push(Node::Input(index))
    }

    /// A constant interval (e.g. an uncertain parameter).
    pub fn constant(&mut self, value: Interval) -> NodeId {
        self.push(Node::Const(value))
    }

    binary_builder!(add => Add, sub => Sub, mul => Mul);
    unary_builder!(neg => Neg, sqr => Sqr, sqrt => Sqrt, exp => Exp, ln => Ln, sin => Sin, cos => Cos);

    /// The finished expression, whose value is the node `root` (the last one).
    ///
    /// # Panics
    ///
    /// If `root` is not the last node added.
    #[must_use]
    pub fn finish(self, root: NodeId) -> Expr {
        assert_eq!(
            usize::from(root.0) + 1,
            self.nodes.len(),
            "the root must be the last node"
        );
        Expr { nodes: self.nodes }
    }
}

/// What a revision did to the inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Revision {
    /// No input point satisfies the constraint: the box is outside.
    Empty,
    /// Some input was narrowed.
    Contracted,
    /// No input changed.
    Unchanged,
}

impl Expr {
    /// Replaces the value of constant node `id` (to reuse one expression for
    /// several parameter values).
    pub fn set_constant(&mut self, id: NodeId, value: Interval) {
        if let Node::Const(c) = &mut self.nodes[usize::from(id.0)] {
            *c = value;
        }
    }

    fn forward(&self, inputs: &[Interval], values: &mut [Interval; MAX_NODES]) -> Interval {
        for (i, node) in self.nodes.iter().enumerate() {
            let v = |k: u16| values[usize::from(k)];
            values[i] = match *node {
                Node::Input(j) => inputs[j],
                Node::Const(c) => c,
                Node::Add(a, b) => v(a) + v(b),
                Node::Sub(a, b) => v(a) - v(b),
                Node::Mul(a, b) => v(a) * v(b),
                Node::Neg(a) => -v(a),
                Node::Sqr(a) => v(a).sqr(),
                Node::Sqrt(a) => v(a).sqrt(),
                Node::Exp(a) => v(a).exp(),
                Node::Ln(a) => v(a).ln(),
                Node::Sin(a) => v(a).sin(),
                Node::Cos(a) => v(a).cos(),
            };
        }
        values[self.nodes.len() - 1]
    }

    /// Enclosure of the expression over the input box.
    #[must_use]
    pub fn eval(&self, inputs: &[Interval]) -> Interval {
        let mut values = [Interval::ZERO; MAX_NODES];
        self.forward(inputs, &mut values)
    }

    /// HC4-revise: contracts `inputs` to (a box containing) the points with
    /// `expr(inputs) ∈ target`.
    pub fn revise(&self, inputs: &mut [Interval], target: Interval) -> Revision {
        let mut values = [Interval::ZERO; MAX_NODES];
        let root = self.nodes.len() - 1;
        values[root] = self.forward(inputs, &mut values).intersect(target);
        if values[root].is_empty() {
            return Revision::Empty;
        }
        let mut changed = false;
        for i in (0..self.nodes.len()).rev() {
            let r = values[i];
            if r.is_empty() {
                return Revision::Empty;
            }
            let ok = match self.nodes[i] {
                Node::Input(j) => {
                    let new = inputs[j].intersect(r);
                    changed |= new != inputs[j];
                    inputs[j] = new;
                    !new.is_empty()
                }
                Node::Const(c) => !c.intersect(r).is_empty(),
                Node::Add(a, b) => {
                    let vb = values[usize::from(b)];
                    narrow(&mut values, a, r - vb) && {
                        let va = values[usize::from(a)];
                        narrow(&mut values, b, r - va)
                    }
                }
                Node::Sub(a, b) => {
                    let vb = values[usize::from(b)];
                    narrow(&mut values, a, r + vb) && {
                        let va = values[usize::from(a)];
                        narrow(&mut values, b, va - r)
                    }
                }
                Node::Mul(a, b) => {
                    // x·y ∈ r with 0 ∈ y and 0 ∈ r leaves x free.
                    let vb = values[usize::from(b)];
                    let pa = if vb.contains(0.0) && r.contains(0.0) {
                        Interval::ENTIRE
                    } else {
                        r / vb
                    };
                    narrow(&mut values, a, pa) && {
                        let va = values[usize::from(a)];
                        let pb = if va.contains(0.0) && r.contains(0.0) {
                            Interval::ENTIRE
                        } else {
                            r / va
                        };
                        narrow(&mut values, b, pb)
                    }
                }
                Node::Neg(a) => narrow(&mut values, a, -r),
                Node::Sqr(a) => {
                    let s = r.intersect(Interval::new(0.0, f64::INFINITY)).sqrt();
                    let va = values[usize::from(a)];
                    let proj = va.intersect(s).hull(va.intersect(-s));
                    narrow(&mut values, a, proj)
                }
                Node::Sqrt(a) => narrow(
                    &mut values,
                    a,
                    r.intersect(Interval::new(0.0, f64::INFINITY)).sqr(),
                ),
                Node::Exp(a) => narrow(&mut values, a, r.ln()),
                Node::Ln(a) => narrow(&mut values, a, r.exp()),
                Node::Sin(_) | Node::Cos(_) => true,
            };
            if !ok {
                return Revision::Empty;
            }
        }
        if changed {
            Revision::Contracted
        } else {
            Revision::Unchanged
        }
    }
}

/// Intersects node `k`'s value with `proj`; false if it became empty.
#[inline]
fn narrow(values: &mut [Interval; MAX_NODES], k: u16, proj: Interval) -> bool {
    let k = usize::from(k);
    values[k] = values[k].intersect(proj);
    !values[k].is_empty()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// ‖x + q‖² for a 3-vector input and a constant offset.
    fn squared_distance(q: [Interval; 3]) -> Expr {
        let mut b = ExprBuilder::default();
        let mut terms = Vec::new();
        for (k, qk) in q.iter().enumerate() {
            let x = b.input(k);
            let c = b.constant(*qk);
            let s = b.add(x, c);
            terms.push(b.sqr(s));
        }
        let s01 = b.add(terms[0], terms[1]);
        let root = b.add(s01, terms[2]);
        b.finish(root)
    }

    proptest! {
        /// HC4 never removes a point that satisfies the constraint.
        #[test]
        fn revise_keeps_every_solution(
            c in prop::array::uniform3(-3.0f64..3.0), w in prop::array::uniform3(0.0f64..2.0),
            t in prop::array::uniform3(0.0f64..=1.0), r in 0.5f64..4.0, dr in 0.0f64..1.0,
        ) {
            let q = [Interval::new(0.1, 0.2), Interval::new(-0.3, -0.25), Interval::ZERO];
            let expr = squared_distance(q);
            let mut inputs = [0, 1, 2].map(|k| Interval::new(c[k] - w[k], c[k] + w[k]));
            let point = [0, 1, 2].map(|k| (inputs[k].lo() + t[k] * (inputs[k].hi() - inputs[k].lo())).clamp(inputs[k].lo(), inputs[k].hi()));
            let target = Interval::new(r * r, (r + dr) * (r + dr));
            // The point satisfies the constraint for some parameter value?
            let value = expr.eval(&point.map(Interval::point));
            let surely_satisfied = value.subset(target);
            let outcome = expr.revise(&mut inputs, target);
            if surely_satisfied {
                prop_assert_ne!(outcome, Revision::Empty);
                for k in 0..3 { prop_assert!(inputs[k].contains(point[k])); }
            }
        }
    }

    #[test]
    fn empty_when_unreachable() {
        let expr = squared_distance([Interval::ZERO; 3]);
        let mut inputs = [Interval::new(5.0, 6.0), Interval::ZERO, Interval::ZERO];
        assert_eq!(
            expr.revise(&mut inputs, Interval::new(0.0, 1.0)),
            Revision::Empty
        );
    }

    #[test]
    fn product_with_zero_keeps_the_other_factor() {
        let mut b = ExprBuilder::default();
        let x = b.input(0);
        let y = b.input(1);
        let p = b.mul(x, y);
        let expr = b.finish(p);
        let mut inputs = [Interval::new(-5.0, 5.0), Interval::new(0.0, 1.0)];
        expr.revise(&mut inputs, Interval::ZERO);
        assert_eq!(inputs[0], Interval::new(-5.0, 5.0));
    }
}
