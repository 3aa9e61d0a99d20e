//! Intersections of constraints: [F1; F2; ...] as one constraint, built from borrowed parts
//! so that user constraints are never copied. A transition between two leaves is the
//! intersection of the two leaf constraints.

use crate::constraint::Constraint;
use thiserror::Error;

/// Why a set of constraints cannot be stacked.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum StackError {
    /// The parts live in ambient spaces of different dimension.
    #[error("constraint {index} has ambient dimension {found}, expected {expected}")]
    AmbientMismatch {
        /// Position of the offending part in the list.
        index: usize,
        /// Ambient dimension of the first part.
        expected: usize,
        /// Ambient dimension of the offending part.
        found: usize,
    },
    /// No parts were given, so the ambient dimension is unknown.
    #[error("an intersection needs at least one constraint")]
    Empty,
}

/// Two constraints stacked as [F_a; F_b]: the intersection of their zero sets.
///
/// Generic over its parts (which may be references), so stacking costs nothing at run time.
#[derive(Debug, Clone, Copy)]
pub struct Stacked<A, B> {
    first: A,
    second: B,
}

impl<A: Constraint, B: Constraint> Stacked<A, B> {
    /// Stacks `first` over `second`; both must share the ambient dimension.
    pub fn new(first: A, second: B) -> Result<Self, StackError> {
        if first.ambient_dim() != second.ambient_dim() {
            return Err(StackError::AmbientMismatch {
                index: 1,
                expected: first.ambient_dim(),
                found: second.ambient_dim(),
            });
        }
        Ok(Self { first, second })
    }

    /// The upper block F_a.
    pub fn first(&self) -> &A {
        &self.first
    }

    /// The lower block F_b.
    pub fn second(&self) -> &B {
        &self.second
    }
}

impl<A: Constraint, B: Constraint> Constraint for Stacked<A, B> {
    fn ambient_dim(&self) -> usize {
        self.first.ambient_dim()
    }
    fn codim(&self) -> usize {
        self.first.codim() + self.second.codim()
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        let (a, b) = out.split_at_mut(self.first.codim());
        self.first.function(q, a);
        self.second.function(q, b);
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let (a, b) = out.split_at_mut(self.first.codim() * self.ambient_dim());
        self.first.jacobian(q, a);
        self.second.jacobian(q, b);
    }
}

/// Any number of borrowed constraints stacked as [F_1; ...; F_m].
#[derive(Clone)]
pub struct Intersection<'a> {
    parts: Vec<&'a dyn Constraint>,
    ambient: usize,
    codim: usize,
}

impl std::fmt::Debug for Intersection<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Intersection")
            .field("parts", &self.parts.len())
            .field("ambient", &self.ambient)
            .field("codim", &self.codim)
            .finish()
    }
}

impl<'a> Intersection<'a> {
    /// Stacks the parts in order; all must share the ambient dimension.
    pub fn new(parts: Vec<&'a dyn Constraint>) -> Result<Self, StackError> {
        let first = parts.first().ok_or(StackError::Empty)?;
        let ambient = first.ambient_dim();
        for (index, p) in parts.iter().enumerate() {
            if p.ambient_dim() != ambient {
                return Err(StackError::AmbientMismatch {
                    index,
                    expected: ambient,
                    found: p.ambient_dim(),
                });
            }
        }
        let codim = parts.iter().map(|p| p.codim()).sum();
        Ok(Self {
            parts,
            ambient,
            codim,
        })
    }

    /// The stacked parts, in order.
    pub fn parts(&self) -> &[&'a dyn Constraint] {
        &self.parts
    }
}

impl Constraint for Intersection<'_> {
    fn ambient_dim(&self) -> usize {
        self.ambient
    }
    fn codim(&self) -> usize {
        self.codim
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        let mut rest = out;
        for p in &self.parts {
            let (head, tail) = rest.split_at_mut(p.codim());
            p.function(q, head);
            rest = tail;
        }
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let n = self.ambient;
        let mut rest = out;
        for p in &self.parts {
            let (head, tail) = rest.split_at_mut(p.codim() * n);
            p.jacobian(q, head);
            rest = tail;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::example_constraints::{Sphere, Torus};

    #[test]
    fn stacked_rows_are_in_order() {
        let s = Sphere::unit(3);
        let t = Torus::new(2.0, 1.0).unwrap();
        let st = Stacked::new(&s, &t).unwrap();
        let inter = Intersection::new(vec![&s, &t]).unwrap();
        let q = [0.3, -1.2, 0.5];
        let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
        st.function(&q, &mut a);
        inter.function(&q, &mut b);
        let (mut fs, mut ft) = ([0.0; 1], [0.0; 1]);
        s.function(&q, &mut fs);
        t.function(&q, &mut ft);
        assert_eq!(a, [fs[0], ft[0]]);
        assert_eq!(a, b);
        let (mut ja, mut jb) = ([0.0; 6], [0.0; 6]);
        st.jacobian(&q, &mut ja);
        inter.jacobian(&q, &mut jb);
        assert_eq!(ja, jb);
        let mut js = [0.0; 3];
        s.jacobian(&q, &mut js);
        assert_eq!(&ja[..3], &js);
    }

    #[test]
    fn mismatched_dimensions_are_rejected() {
        let s3 = Sphere::unit(3);
        let s4 = Sphere::unit(4);
        assert_eq!(
            Intersection::new(vec![&s3, &s4]).unwrap_err(),
            StackError::AmbientMismatch {
                index: 1,
                expected: 3,
                found: 4
            }
        );
        assert!(Stacked::new(&s3, &s4).is_err());
        assert_eq!(Intersection::new(vec![]).unwrap_err(), StackError::Empty);
    }
}
