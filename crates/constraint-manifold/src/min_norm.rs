//! The minimum-norm least-squares step J^+ F used by Newton projection.
//!
//! Two paths: for k <= [`SMALL_CODIM`] a damped Cholesky of J J^T on stack buffers
//! (tens of nanoseconds, no allocation); for larger k, or when J J^T is numerically
//! singular, a thin SVD from faer that truncates tiny singular values, which gives the true
//! minimum-norm solution even for rank-deficient J. [`damped_step`] takes the damped
//! least-squares (Levenberg-Marquardt) step J^T (J J^T + mu I)^-1 F on the same Cholesky
//! code, for up to [`DAMPED_CODIM`] rows, where the SVD would be needed: the damping keeps
//! J J^T + mu I positive definite where rows are dependent (two leaves that share a row).

use faer::Mat;

/// Largest co-dimension handled by the stack-buffer Cholesky path.
pub const SMALL_CODIM: usize = 8;

/// Largest co-dimension handled by the stack-buffer Cholesky path of [`damped_step`].
pub const DAMPED_CODIM: usize = 16;

/// Relative Tikhonov damping added to the diagonal of J J^T on the fast path.
const DAMPING: f64 = 1e-12;

/// A Cholesky pivot below this fraction of the largest diagonal entry of J J^T means the
/// rows of J are (numerically) dependent: the fast path hands over to the SVD.
const PIVOT_FLOOR: f64 = 1e-10;

/// Singular values below this fraction of the largest are treated as zero by the SVD path.
const SVD_RCOND: f64 = 1e-10;

/// Which linear-algebra path produced a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepMethod {
    /// Damped Cholesky of J J^T (full row rank, small k).
    Cholesky,
    /// Cholesky of J J^T + mu I with the caller's damping ([`damped_step`]), in place of
    /// the SVD.
    Damped,
    /// Truncated thin SVD; `rank` singular values were kept (0 means J is numerically zero
    /// and the step is zero).
    Svd {
        /// Number of singular values above the truncation threshold.
        rank: usize,
    },
}

/// Writes the minimum-norm least-squares solution of J x = F into `step` (length n), for a
/// row-major k x n `jac` and `f` of length k.
///
/// # Panics
/// Panics if the slice lengths do not match k and n (a programming error inside the
/// workspace; the projector checks dimensions before calling).
pub fn minimum_norm_step(
    k: usize,
    n: usize,
    jac: &[f64],
    f: &[f64],
    step: &mut [f64],
) -> StepMethod {
    damped_step(k, n, jac, f, step, 0.0)
}

/// The undamped Cholesky paths of [`minimum_norm_step`]; `None` when they do not apply.
fn cholesky_paths(
    k: usize,
    n: usize,
    jac: &[f64],
    f: &[f64],
    step: &mut [f64],
) -> Option<StepMethod> {
    if k == 0 {
        step.fill(0.0);
        return Some(StepMethod::Cholesky);
    }
    if k == 2 && two_row_step(n, jac, f, step) {
        return Some(StepMethod::Cholesky);
    }
    if k != 2 && k <= SMALL_CODIM && cholesky_step::<SMALL_CODIM>([k, n], jac, f, step, 0.0) {
        return Some(StepMethod::Cholesky);
    }
    None
}

/// [`minimum_norm_step`] where its Cholesky paths apply (k <= [`SMALL_CODIM`] rows of full
/// rank), else, when `damping > 0` and k <= [`DAMPED_CODIM`], the damped least-squares
/// (Levenberg-Marquardt) step J^T (J J^T + mu I)^-1 F with `mu = damping * max_i (J J^T)_ii`
/// (relative to the largest squared row norm, so it does not depend on the units of the
/// rows) in place of the SVD: the damping keeps J J^T + mu I positive definite where rows
/// are dependent, at the cost of a Cholesky. Otherwise the SVD step.
///
/// # Panics
/// As [`minimum_norm_step`], on slice lengths that do not match k and n.
pub fn damped_step(
    k: usize,
    n: usize,
    jac: &[f64],
    f: &[f64],
    step: &mut [f64],
    damping: f64,
) -> StepMethod {
    assert_eq!(jac.len(), k * n, "jacobian must be k x n");
    assert_eq!(f.len(), k, "residual must have k entries");
    assert_eq!(step.len(), n, "step must have n entries");
    if let Some(m) = cholesky_paths(k, n, jac, f, step) {
        return m;
    }
    if damping > 0.0
        && k <= DAMPED_CODIM
        && cholesky_step::<DAMPED_CODIM>([k, n], jac, f, step, damping)
    {
        return StepMethod::Damped;
    }
    svd_step(k, n, jac, f, step)
}

/// The k = 2 case of [`cholesky_step`] in closed form (the monkey's grasp leaves and many
/// transitions have two rows): the same damping and pivot test, unrolled.
fn two_row_step(n: usize, jac: &[f64], f: &[f64], step: &mut [f64]) -> bool {
    let (r0, r1) = jac.split_at(n);
    let (mut a, mut b, mut c) = (0.0, 0.0, 0.0);
    for (x, y) in r0.iter().zip(r1) {
        a += x * x;
        b += x * y;
        c += y * y;
    }
    let max_diag = a.max(c);
    if !(max_diag.is_finite() && max_diag > 0.0) {
        return false;
    }
    let mu = DAMPING * max_diag;
    let floor = PIVOT_FLOOR * max_diag;
    let d0 = a + mu;
    if d0.is_nan() || d0 <= floor {
        return false;
    }
    let l10 = b / d0.sqrt();
    let d1 = c + mu - l10 * l10;
    if d1.is_nan() || d1 <= floor {
        return false;
    }
    // Solve [[d0, b], [b, c + mu]] y = f (its Cholesky factor is [[sqrt d0, 0], [l10, sqrt d1]]).
    let y1 = (f[1] - b / d0 * f[0]) / d1;
    let y0 = (f[0] - b * y1) / d0;
    for ((s, x), y) in step.iter_mut().zip(r0).zip(r1) {
        *s = x * y0 + y * y1;
    }
    true
}

/// Fast path: step = J^T (J J^T + mu I)^-1 F with a hand-written Cholesky for k <= `MAX`
/// rows, mu = (1e-12 + `damping`) times the largest diagonal entry of J J^T. Returns false
/// (leaving `step` unspecified) when J J^T + mu I is numerically singular or not finite.
fn cholesky_step<const MAX: usize>(
    [k, n]: [usize; 2],
    jac: &[f64],
    f: &[f64],
    step: &mut [f64],
    damping: f64,
) -> bool {
    let mut g = [[0.0f64; MAX]; MAX];
    let g = g.as_flattened_mut();
    let mut max_diag = 0.0f64;
    for i in 0..k {
        let ri = &jac[i * n..(i + 1) * n];
        for j in 0..=i {
            let rj = &jac[j * n..(j + 1) * n];
            let dot: f64 = ri.iter().zip(rj).map(|(a, b)| a * b).sum();
            g[i * k + j] = dot;
        }
        max_diag = max_diag.max(g[i * k + i]);
    }
    if !(max_diag.is_finite() && max_diag > 0.0) {
        return false;
    }
    let mu = (DAMPING + damping) * max_diag;
    let floor = PIVOT_FLOOR * max_diag;
    // In-place lower Cholesky of the lower triangle of g.
    for j in 0..k {
        let mut d = g[j * k + j] + mu;
        for p in 0..j {
            d -= g[j * k + p] * g[j * k + p];
        }
        if d.is_nan() || d <= floor {
            return false;
        }
        let d = d.sqrt();
        g[j * k + j] = d;
        for i in j + 1..k {
            let mut s = g[i * k + j];
            for p in 0..j {
                s -= g[i * k + p] * g[j * k + p];
            }
            g[i * k + j] = s / d;
        }
    }
    // Solve L L^T y = f.
    let mut y = [0.0f64; MAX];
    for i in 0..k {
        let mut s = f[i];
        for p in 0..i {
            s -= g[i * k + p] * y[p];
        }
        y[i] = s / g[i * k + i];
    }
    for i in (0..k).rev() {
        let mut s = y[i];
        for p in i + 1..k {
            s -= g[p * k + i] * y[p];
        }
        y[i] = s / g[i * k + i];
    }
    // step = J^T y.
    step.fill(0.0);
    for (i, yi) in y.iter().take(k).enumerate() {
        let row = &jac[i * n..(i + 1) * n];
        for (s, a) in step.iter_mut().zip(row) {
            *s += a * yi;
        }
    }
    true
}

/// Robust path: truncated pseudo-inverse from a thin SVD (faer, sequential).
fn svd_step(k: usize, n: usize, jac: &[f64], f: &[f64], step: &mut [f64]) -> StepMethod {
    step.fill(0.0);
    if jac.iter().chain(f).any(|x| !x.is_finite()) {
        step.fill(f64::NAN);
        return StepMethod::Svd { rank: 0 };
    }
    let j = Mat::<f64>::from_fn(k, n, |r, c| jac[r * n + c]);
    let Ok(svd) = j.thin_svd() else {
        step.fill(f64::NAN);
        return StepMethod::Svd { rank: 0 };
    };
    let (u, s, v) = (svd.U(), svd.S().column_vector(), svd.V());
    let smax = if s.nrows() > 0 { s[0] } else { 0.0 };
    if smax.is_nan() || smax <= 0.0 {
        return StepMethod::Svd { rank: 0 };
    }
    let mut rank = 0;
    for i in 0..s.nrows() {
        let si = s[i];
        if si <= SVD_RCOND * smax {
            break;
        }
        rank += 1;
        let mut uf = 0.0;
        for (r, fr) in f.iter().enumerate() {
            uf += u[(r, i)] * fr;
        }
        let coef = uf / si;
        for (c, st) in step.iter_mut().enumerate() {
            *st += coef * v[(c, i)];
        }
    }
    StepMethod::Svd { rank }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn residual(k: usize, n: usize, jac: &[f64], f: &[f64], x: &[f64]) -> Vec<f64> {
        (0..k)
            .map(|i| (0..n).map(|j| jac[i * n + j] * x[j]).sum::<f64>() - f[i])
            .collect()
    }

    #[test]
    fn full_rank_step_solves_exactly_and_is_minimum_norm() {
        // 2 x 3: x = J^T (J J^T)^-1 f is the unique minimum-norm solution.
        let jac = [1.0, 2.0, 0.0, 0.0, 1.0, 1.0];
        let f = [3.0, -1.0];
        let mut x = [0.0; 3];
        assert_eq!(
            minimum_norm_step(2, 3, &jac, &f, &mut x),
            StepMethod::Cholesky
        );
        for r in residual(2, 3, &jac, &f, &x) {
            assert!(r.abs() < 1e-9);
        }
        // Minimum norm: x lies in the row space of J (orthogonal to the null vector).
        let null = [2.0, -1.0, 1.0];
        let dot: f64 = x.iter().zip(null).map(|(a, b)| a * b).sum();
        assert!(dot.abs() < 1e-9);
        let mut y = [0.0; 3];
        assert!(matches!(
            svd_step(2, 3, &jac, &f, &mut y),
            StepMethod::Svd { rank: 2 }
        ));
        for (a, b) in x.iter().zip(y) {
            assert!((a - b).abs() < 1e-9);
        }
    }

    #[test]
    fn two_row_closed_form_matches_general_cholesky() {
        let n = 9;
        let jac: Vec<f64> = (0..2 * n)
            .map(|i| ((i * 5 + 1) as f64).sin() + if i % (n + 1) == 0 { 1.5 } else { 0.0 })
            .collect();
        let f = [0.3, -0.7];
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        assert!(two_row_step(n, &jac, &f, &mut a));
        assert!(cholesky_step::<SMALL_CODIM>([2, n], &jac, &f, &mut b, 0.0));
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-12, "{x} vs {y}");
        }
        for r in residual(2, n, &jac, &f, &a) {
            assert!(r.abs() < 1e-9);
        }
    }

    #[test]
    fn dependent_rows_fall_back_to_svd() {
        // Row 2 = 2 * row 1: rank 1, consistent right-hand side.
        let jac = [1.0, 1.0, 0.0, 2.0, 2.0, 0.0];
        let f = [1.0, 2.0];
        let mut x = [0.0; 3];
        let m = minimum_norm_step(2, 3, &jac, &f, &mut x);
        assert_eq!(m, StepMethod::Svd { rank: 1 });
        assert!((x[0] - 0.5).abs() < 1e-12 && (x[1] - 0.5).abs() < 1e-12 && x[2] == 0.0);
    }

    #[test]
    fn damped_step_replaces_the_svd_only() {
        // Full rank, 2 rows: the damping is not used (the undamped Cholesky applies).
        let jac = [1.0, 2.0, 0.0, 0.0, 1.0, 1.0];
        let f = [3.0, -1.0];
        let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
        minimum_norm_step(2, 3, &jac, &f, &mut a);
        assert_eq!(
            damped_step(2, 3, &jac, &f, &mut b, 0.1),
            StepMethod::Cholesky
        );
        assert_eq!(a, b);
        // A duplicated row (as when two stacked leaves share one): damped, close to the
        // minimum-norm solution, and undamped without damping.
        let jac = [1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let f = [1.0, 1.0, 2.0];
        let mut x = [0.0; 3];
        assert_eq!(
            damped_step(3, 3, &jac, &f, &mut x, 1e-6),
            StepMethod::Damped
        );
        for (v, want) in x.iter().zip([0.5, 0.5, 2.0]) {
            assert!((v - want).abs() < 1e-5, "{x:?}");
        }
        assert!(matches!(
            damped_step(3, 3, &jac, &f, &mut x, 0.0),
            StepMethod::Svd { rank: 2 }
        ));
    }

    #[test]
    fn zero_jacobian_gives_zero_step() {
        let mut x = [1.0; 4];
        let m = minimum_norm_step(1, 4, &[0.0; 4], &[1.0], &mut x);
        assert_eq!(m, StepMethod::Svd { rank: 0 });
        assert_eq!(x, [0.0; 4]);
    }

    #[test]
    fn large_codim_uses_svd() {
        let k = 10;
        let n = 12;
        let jac: Vec<f64> = (0..k * n)
            .map(|i| ((i * 7919) % 13) as f64 - 6.0 + if i % (n + 1) == 0 { 20.0 } else { 0.0 })
            .collect();
        let f: Vec<f64> = (0..k).map(|i| i as f64 - 4.5).collect();
        let mut x = vec![0.0; n];
        assert!(matches!(
            minimum_norm_step(k, n, &jac, &f, &mut x),
            StepMethod::Svd { rank: 10 }
        ));
        for r in residual(k, n, &jac, &f, &x) {
            assert!(r.abs() < 1e-9, "{r}");
        }
    }

    #[test]
    fn non_finite_input_never_looks_like_a_step() {
        let mut x = [0.0; 2];
        minimum_norm_step(1, 2, &[f64::NAN, 1.0], &[1.0], &mut x);
        assert!(x.iter().any(|v| !v.is_finite()));
    }
}
