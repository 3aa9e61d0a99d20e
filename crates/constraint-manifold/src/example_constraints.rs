//! Example constraints used by tests, benchmarks and the single-mode parity problems: the
//! sphere, the torus, and the planar kinematic chain whose tip stays on a line or a point.

use crate::constraint::Constraint;
use arrayvec::ArrayVec;
use thiserror::Error;

/// Invalid parameters for an example constraint.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ExampleError {
    /// A length or radius is not finite and positive.
    #[error("{what} must be finite and > 0, got {value}")]
    NotPositive {
        /// Which parameter.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// A coordinate is not finite.
    #[error("{what} must be finite")]
    NotFinite {
        /// Which parameter.
        what: &'static str,
    },
    /// The chain needs at least one link.
    #[error("a chain needs at least one link")]
    NoLinks,
}

fn positive(what: &'static str, value: f64) -> Result<f64, ExampleError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ExampleError::NotPositive { what, value })
    }
}

/// The sphere ||q - center|| = radius in R^n (F(q) = ||q - c|| - r, one equation).
#[derive(Debug, Clone, PartialEq)]
pub struct Sphere {
    center: Vec<f64>,
    radius: f64,
}

impl Sphere {
    /// The sphere of `radius` around `center`.
    pub fn new(center: Vec<f64>, radius: f64) -> Result<Self, ExampleError> {
        if center.iter().any(|x| !x.is_finite()) {
            return Err(ExampleError::NotFinite { what: "center" });
        }
        Ok(Self {
            center,
            radius: positive("radius", radius)?,
        })
    }

    /// The unit sphere about the origin of R^n.
    pub fn unit(n: usize) -> Self {
        Self {
            center: vec![0.0; n],
            radius: 1.0,
        }
    }
}

impl Constraint for Sphere {
    fn ambient_dim(&self) -> usize {
        self.center.len()
    }
    fn codim(&self) -> usize {
        1
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        let d: f64 = q
            .iter()
            .zip(&self.center)
            .map(|(a, c)| (a - c).powi(2))
            .sum();
        out[0] = d.sqrt() - self.radius;
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let d: f64 = q
            .iter()
            .zip(&self.center)
            .map(|(a, c)| (a - c).powi(2))
            .sum::<f64>()
            .sqrt();
        for ((o, a), c) in out.iter_mut().zip(q).zip(&self.center) {
            // At the centre the gradient is undefined; report zero (a singular Jacobian).
            *o = if d > 0.0 { (a - c) / d } else { 0.0 };
        }
    }
}

/// The torus in R^3 about the z axis: points at distance `minor` from the circle of radius
/// `major` in the xy plane (F(p) = ||p - c(p)|| - r, c(p) the nearest point of the circle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torus {
    major: f64,
    minor: f64,
}

impl Torus {
    /// The torus with the given radii (OMPL's torus demo uses major 2, minor 1).
    pub fn new(major: f64, minor: f64) -> Result<Self, ExampleError> {
        Ok(Self {
            major: positive("major radius", major)?,
            minor: positive("minor radius", minor)?,
        })
    }

    fn offset(&self, q: &[f64]) -> ([f64; 3], f64, f64) {
        let rho = (q[0] * q[0] + q[1] * q[1]).sqrt();
        let (cx, cy) = if rho > 0.0 {
            (self.major * q[0] / rho, self.major * q[1] / rho)
        } else {
            (self.major, 0.0)
        };
        let d = [q[0] - cx, q[1] - cy, q[2]];
        let dn = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        (d, dn, rho)
    }
}

impl Constraint for Torus {
    fn ambient_dim(&self) -> usize {
        3
    }
    fn codim(&self) -> usize {
        1
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        out[0] = self.offset(q).1 - self.minor;
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        let (d, dn, rho) = self.offset(q);
        if dn == 0.0 || rho == 0.0 {
            out[..3].fill(0.0);
            return;
        }
        // dF/dp = (d / |d|)^T (I - dc/dp); dc/dp = (R / rho) (I2 - u u^T) on the xy block.
        let (ux, uy) = (q[0] / rho, q[1] / rho);
        let s = self.major / rho;
        let m = [
            [1.0 - s * (1.0 - ux * ux), s * ux * uy],
            [s * ux * uy, 1.0 - s * (1.0 - uy * uy)],
        ];
        let g = [d[0] / dn, d[1] / dn];
        out[0] = g[0] * m[0][0] + g[1] * m[1][0];
        out[1] = g[0] * m[0][1] + g[1] * m[1][1];
        out[2] = d[2] / dn;
    }
}

/// Where the tip of a [`PlanarChain`] must be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ChainTarget {
    /// Tip's y coordinate equals this value (one equation).
    OnHorizontalLine(f64),
    /// Tip at this point (two equations).
    AtPoint(f64, f64),
}

/// A planar serial chain of equal links based at the origin, with relative joint angles
/// q_1..q_m, whose tip must lie on a target: the tip is sum_i L (cos phi_i, sin phi_i) with
/// phi_i = q_1 + ... + q_i.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarChain {
    links: usize,
    link_length: f64,
    target: ChainTarget,
}

impl PlanarChain {
    /// A chain with `links` links of `link_length` and the given tip target.
    pub fn new(links: usize, link_length: f64, target: ChainTarget) -> Result<Self, ExampleError> {
        if links == 0 {
            return Err(ExampleError::NoLinks);
        }
        let finite = match target {
            ChainTarget::OnHorizontalLine(y) => y.is_finite(),
            ChainTarget::AtPoint(x, y) => x.is_finite() && y.is_finite(),
        };
        if !finite {
            return Err(ExampleError::NotFinite { what: "target" });
        }
        Ok(Self {
            links,
            link_length: positive("link length", link_length)?,
            target,
        })
    }

    /// The chain whose tip's y coordinate stays at `line_y` (OMPL's chain demo uses
    /// link length 1/m and line_y = 1/m).
    pub fn tip_on_line(links: usize, link_length: f64, line_y: f64) -> Result<Self, ExampleError> {
        Self::new(links, link_length, ChainTarget::OnHorizontalLine(line_y))
    }

    /// Number of links (= ambient dimension).
    pub fn links(&self) -> usize {
        self.links
    }

    /// Length of each link.
    pub fn link_length(&self) -> f64 {
        self.link_length
    }

    /// Writes the joint positions (base first, tip last; links + 1 points) into `out`.
    pub fn joint_positions(&self, q: &[f64], out: &mut Vec<[f64; 2]>) {
        out.clear();
        let (mut x, mut y, mut phi) = (0.0, 0.0, 0.0);
        out.push([x, y]);
        for qi in q.iter().take(self.links) {
            phi += qi;
            x += self.link_length * phi.cos();
            y += self.link_length * phi.sin();
            out.push([x, y]);
        }
    }

    fn tip(&self, q: &[f64]) -> (f64, f64) {
        let (mut x, mut y, mut phi) = (0.0, 0.0, 0.0);
        for qi in q.iter().take(self.links) {
            phi += qi;
            x += self.link_length * phi.cos();
            y += self.link_length * phi.sin();
        }
        (x, y)
    }
}

impl Constraint for PlanarChain {
    fn ambient_dim(&self) -> usize {
        self.links
    }
    fn codim(&self) -> usize {
        match self.target {
            ChainTarget::OnHorizontalLine(_) => 1,
            ChainTarget::AtPoint(..) => 2,
        }
    }
    fn function(&self, q: &[f64], out: &mut [f64]) {
        let (x, y) = self.tip(q);
        self.write_function(x, y, out);
    }
    fn jacobian(&self, q: &[f64], out: &mut [f64]) {
        self.evaluate(q, None, out);
    }

    /// Both from one pass over the links (one cosine and one sine per link).
    fn function_and_jacobian(&self, q: &[f64], f: &mut [f64], jacobian: &mut [f64]) -> bool {
        self.evaluate(q, Some(f), jacobian);
        true
    }
}

impl PlanarChain {
    /// The Jacobian into `jacobian` and, when given, F into `f`: the same values, bit for
    /// bit, as [`function`](Constraint::function) (the tip summed from the base) and the
    /// Jacobian alone.
    fn evaluate(&self, q: &[f64], f: Option<&mut [f64]>, jacobian: &mut [f64]) {
        // d tip / d q_j = sum_{i >= j} L (-sin phi_i, cos phi_i): accumulate from the tip.
        // (sin, cos) of each link's angle, kept for the pass from the tip: on the stack up to
        // STACK_LINKS links, uninitialised until pushed (zeroing a fixed array on every
        // evaluation was 13% of a chain-5 PRM solve), on the heap beyond.
        const STACK_LINKS: usize = 64;
        let m = self.links;
        let mut phi = 0.0;
        let mut stack: ArrayVec<[f64; 2], STACK_LINKS> = ArrayVec::new();
        let mut heap = Vec::new();
        let (mut x, mut y) = (0.0, 0.0);
        for qi in q.iter().take(m) {
            phi += qi;
            let t = [phi.sin(), phi.cos()];
            x += self.link_length * t[1];
            y += self.link_length * t[0];
            if m <= STACK_LINKS {
                stack.push(t);
            } else {
                heap.push(t);
            }
        }
        let trig: &[[f64; 2]] = if m <= STACK_LINKS { &stack } else { &heap };
        if let Some(out) = f {
            self.write_function(x, y, out);
        }
        let (mut sx, mut sy) = (0.0, 0.0);
        for j in (0..trig.len()).rev() {
            sx -= self.link_length * trig[j][0];
            sy += self.link_length * trig[j][1];
            match self.target {
                ChainTarget::OnHorizontalLine(_) => jacobian[j] = sy,
                ChainTarget::AtPoint(..) => {
                    jacobian[j] = sx;
                    jacobian[m + j] = sy;
                }
            }
        }
    }

    /// F from the tip position.
    fn write_function(&self, x: f64, y: f64, out: &mut [f64]) {
        match self.target {
            ChainTarget::OnHorizontalLine(ly) => out[0] = y - ly,
            ChainTarget::AtPoint(tx, ty) => {
                out[0] = x - tx;
                out[1] = y - ty;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check_jacobian;

    #[test]
    fn jacobians_match_finite_differences() {
        let q3 = [0.4, -1.1, 0.7];
        assert!(check_jacobian(&Sphere::unit(3), &q3).unwrap().within(1e-6));
        assert!(
            check_jacobian(&Torus::new(2.0, 1.0).unwrap(), &[2.5, 0.7, 0.4])
                .unwrap()
                .within(1e-6)
        );
        let q = [0.3, -0.2, 0.9, 0.1, -0.5, 0.2, 0.4, -0.8, 0.6];
        let line = PlanarChain::tip_on_line(9, 0.1, 0.1).unwrap();
        let point = PlanarChain::new(9, 0.1, ChainTarget::AtPoint(0.5, 0.2)).unwrap();
        assert!(check_jacobian(&line, &q).unwrap().within(1e-6));
        assert!(check_jacobian(&point, &q).unwrap().within(1e-6));
    }

    #[test]
    fn fused_chain_evaluation_is_bit_identical() {
        let q = [0.3, -0.2, 0.9, 0.1, -0.5, 0.2, 0.4, -0.8, 0.6];
        for c in [
            PlanarChain::tip_on_line(9, 0.1, 0.1).unwrap(),
            PlanarChain::new(9, 0.1, ChainTarget::AtPoint(0.5, 0.2)).unwrap(),
        ] {
            let k = c.codim();
            let (mut f, mut j) = (vec![0.0; k], vec![0.0; k * 9]);
            let (mut f2, mut j2) = (vec![1.0; k], vec![1.0; k * 9]);
            c.function(&q, &mut f);
            c.jacobian(&q, &mut j);
            assert!(c.function_and_jacobian(&q, &mut f2, &mut j2));
            assert_eq!((f, j), (f2, j2));
        }
        // The default writes F only and says so.
        let s = Sphere::unit(3);
        let (mut f, mut j) = ([0.0], [7.0; 3]);
        assert!(!s.function_and_jacobian(&[0.5, 0.5, 0.5], &mut f, &mut j));
        assert_eq!(j, [7.0; 3]);
        assert_eq!(f[0], 0.75f64.sqrt() - 1.0);
    }

    #[test]
    fn ompl_chain_start_and_goal_satisfy_the_constraint() {
        let chain = PlanarChain::tip_on_line(5, 0.2, 0.2).unwrap();
        let pi = std::f64::consts::PI;
        let mut f = [0.0];
        chain.function(&[0.0, 0.0, 0.0, 0.0, pi / 2.0], &mut f);
        assert!(f[0].abs() < 1e-12);
        chain.function(&[pi, 0.0, 0.0, 0.0, -pi / 2.0], &mut f);
        assert!(f[0].abs() < 1e-12);
        let mut pts = Vec::new();
        chain.joint_positions(&[0.0; 5], &mut pts);
        assert_eq!(pts.len(), 6);
        assert!((pts[5][0] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_are_errors() {
        assert!(Sphere::new(vec![f64::NAN], 1.0).is_err());
        assert!(Sphere::new(vec![0.0], -1.0).is_err());
        assert!(Torus::new(0.0, 1.0).is_err());
        assert!(PlanarChain::tip_on_line(0, 0.2, 0.2).is_err());
        assert!(PlanarChain::tip_on_line(3, f64::INFINITY, 0.2).is_err());
    }
}
