//! Order statistics and the Mann-Whitney U test used by the summary.
//!
//! Quantiles interpolate linearly between order statistics (R's type 7, NumPy's default).
//! The U test is two-sided, with the normal approximation, the tie correction of the
//! variance and a continuity correction of 0.5 (as SciPy's `mannwhitneyu` with
//! `method="asymptotic", use_continuity=True`); its tail probability is `libm`'s erfc (the
//! FreeBSD/musl one, accurate to about an ulp). The quantiles and the rank sum stay ours:
//! `statrs`, the statistics crate, interpolates quantiles by R's type 8 (changing the
//! definition would change every reported quartile) and has no Mann-Whitney test.

use libm::erfc;

/// The q-quantile (0 <= q <= 1) of `xs`, or `None` when `xs` is empty. NaNs sort last.
#[must_use]
pub fn quantile(xs: &[f64], q: f64) -> Option<f64> {
    if xs.is_empty() {
        return None;
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let h = (v.len() - 1) as f64 * q.clamp(0.0, 1.0);
    let lo = h.floor() as usize;
    let hi = h.ceil() as usize;
    Some(v[lo] + (h - lo as f64) * (v[hi] - v[lo]))
}

/// The median of `xs`, or `None` when empty.
#[must_use]
pub fn median(xs: &[f64]) -> Option<f64> {
    quantile(xs, 0.5)
}

/// The result of a Mann-Whitney U test of samples x and y.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MannWhitney {
    /// U of the first sample: the number of pairs (x_i, y_j) with x_i > y_j, ties counting
    /// one half.
    pub u: f64,
    /// The standardised statistic (continuity corrected, signed: > 0 when x tends larger).
    pub z: f64,
    /// The two-sided p-value.
    pub p: f64,
}

/// The two-sided Mann-Whitney U test of `x` against `y`; `None` when either is empty.
/// When every value is tied the test has no power: p = 1.
#[must_use]
pub fn mann_whitney(x: &[f64], y: &[f64]) -> Option<MannWhitney> {
    let (n1, n2) = (x.len(), y.len());
    if n1 == 0 || n2 == 0 {
        return None;
    }
    let mut all: Vec<(f64, bool)> = x
        .iter()
        .map(|&v| (v, true))
        .chain(y.iter().map(|&v| (v, false)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let n = all.len();
    let mut rank_sum_x = 0.0;
    let mut tie_term = 0.0;
    let mut i = 0;
    while i < n {
        let mut j = i + 1;
        while j < n && all[j].0 == all[i].0 {
            j += 1;
        }
        let t = (j - i) as f64;
        let avg_rank = (i + 1 + j) as f64 / 2.0;
        rank_sum_x += avg_rank * all[i..j].iter().filter(|e| e.1).count() as f64;
        tie_term += t * t * t - t;
        i = j;
    }
    let (n1f, n2f, nf) = (n1 as f64, n2 as f64, n as f64);
    let u = rank_sum_x - n1f * (n1f + 1.0) / 2.0;
    let mu = n1f * n2f / 2.0;
    let var = n1f * n2f / 12.0 * ((nf + 1.0) - tie_term / (nf * (nf - 1.0)));
    if var <= 0.0 {
        return Some(MannWhitney { u, z: 0.0, p: 1.0 });
    }
    let d = u - mu;
    let z = (d.abs() - 0.5).max(0.0) / var.sqrt() * d.signum();
    let p = erfc(z.abs() / std::f64::consts::SQRT_2).min(1.0);
    Some(MannWhitney { u, z, p })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn quantiles_interpolate() {
        let xs = [4.0, 1.0, 3.0, 2.0];
        assert_eq!(median(&xs), Some(2.5));
        assert_eq!(quantile(&xs, 0.25), Some(1.75));
        assert_eq!(quantile(&xs, 0.75), Some(3.25));
        assert_eq!(quantile(&xs, 0.0), Some(1.0));
        assert_eq!(quantile(&xs, 1.0), Some(4.0));
        assert_eq!(median(&[]), None);
        assert_eq!(median(&[7.0]), Some(7.0));
    }

    #[test]
    fn erfc_matches_published_values() {
        // Reference values to 16 significant digits (the tables of Abramowitz & Stegun 7.1
        // agree to their 10); the hand-written fit this replaced was good to 1.2e-7.
        for (x, want) in [
            (0.0, 1.0),
            (0.5, 0.479_500_122_186_953_5),
            (1.0, 0.157_299_207_050_285_1),
            (-1.0, 1.842_700_792_949_715),
            (2.0, 4.677_734_981_047_266e-3),
            (3.0, 2.209_049_699_858_544e-5),
            (5.0, 1.537_459_794_428_035e-12),
        ] {
            assert!(
                (erfc(x) - want).abs() <= 1e-15 * want,
                "erfc({x}) = {}",
                erfc(x)
            );
        }
    }

    #[test]
    fn mann_whitney_without_ties() {
        // x = {1,2,3}, y = {4,5,6}: ranks of x 1+2+3 = 6, U = 6 - 6 = 0, mu = 4.5,
        // var = 9/12 * 7 = 5.25, z = -(4.5 - 0.5)/sqrt(5.25) = -1.745743,
        // p = erfc(1.745743/sqrt 2) = 0.080856.
        let r = mann_whitney(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0]).expect("non-empty");
        assert_eq!(r.u, 0.0);
        assert!(close(r.z, -1.745_743, 1e-6), "{}", r.z);
        assert!(close(r.p, 0.080_856, 1e-6), "{}", r.p);
        // Symmetric: swapping the samples gives U' = n1 n2 - U and the same p.
        let s = mann_whitney(&[4.0, 5.0, 6.0], &[1.0, 2.0, 3.0]).expect("non-empty");
        assert_eq!(s.u, 9.0);
        assert!(close(s.p, r.p, 1e-12) && close(s.z, -r.z, 1e-12));
    }

    #[test]
    fn mann_whitney_with_ties() {
        // x = {1,2,2,3}, y = {2,3,4,5}. Sorted: 1 2 2 2 3 3 4 5; ranks 1, 3,3,3, 5.5,5.5, 7, 8.
        // x ranks: 1 + 3 + 3 + 5.5 = 12.5, U = 12.5 - 10 = 2.5, mu = 8.
        // Ties: one triple (27 - 3 = 24) and one pair (8 - 2 = 6): 30.
        // var = 16/12 * (9 - 30/56) = 11.285714, z = -(5.5 - 0.5)/3.359422 = -1.488351,
        // p = erfc(1.488351/sqrt 2) = 0.136658.
        let r = mann_whitney(&[1.0, 2.0, 2.0, 3.0], &[2.0, 3.0, 4.0, 5.0]).expect("non-empty");
        assert_eq!(r.u, 2.5);
        assert!(close(r.z, -1.488_351, 1e-6), "{}", r.z);
        assert!(close(r.p, 0.136_658, 1e-6), "{}", r.p);
    }

    #[test]
    fn mann_whitney_degenerate_cases() {
        assert!(mann_whitney(&[], &[1.0]).is_none());
        let all_tied = mann_whitney(&[10.0, 10.0], &[10.0, 10.0, 10.0]).expect("non-empty");
        assert_eq!(all_tied.p, 1.0);
        // Equal samples: U = mu, p = 1.
        let same = mann_whitney(&[1.0, 2.0, 3.0], &[1.0, 2.0, 3.0]).expect("non-empty");
        assert!(close(same.p, 1.0, 1e-7));
    }
}
