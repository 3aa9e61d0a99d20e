//! [`Fnv1a64`]: the workspace's one small stable hash (FNV-1a, 64 bit). It names graph
//! shapes, digests scene files and derives trial seeds: uses that need a hash stable across
//! platforms and releases, not a cryptographic one.

/// FNV-1a 64 as a running state: start with [`Fnv1a64::new`], feed bytes, read
/// [`finish`](Self::finish).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fnv1a64(u64);

impl Fnv1a64 {
    /// The FNV-1a offset basis.
    pub const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    /// The FNV-1a 64-bit prime.
    pub const PRIME: u64 = 0x0000_0100_0000_01b3;

    /// The state of the empty input.
    #[must_use]
    pub const fn new() -> Self {
        Self(Self::OFFSET)
    }

    /// Goes on from a hash finished earlier (a running hash kept as a plain `u64`).
    #[must_use]
    pub const fn resume(hash: u64) -> Self {
        Self(hash)
    }

    /// The state after feeding `bytes`.
    #[must_use]
    pub fn write(self, bytes: &[u8]) -> Self {
        Self(
            bytes
                .iter()
                .fold(self.0, |h, &b| (h ^ u64::from(b)).wrapping_mul(Self::PRIME)),
        )
    }

    /// The state after feeding `value` as 8 little-endian bytes.
    #[must_use]
    pub fn write_u64(self, value: u64) -> Self {
        self.write(&value.to_le_bytes())
    }

    /// The hash so far.
    #[must_use]
    pub const fn finish(self) -> u64 {
        self.0
    }
}

impl Default for Fnv1a64 {
    fn default() -> Self {
        Self::new()
    }
}

/// FNV-1a 64 of `bytes`.
#[must_use]
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    Fnv1a64::new().write(bytes).finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn published_test_vectors() {
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
        assert_eq!(
            Fnv1a64::new().write(b"foo").write(b"bar").finish(),
            fnv1a64(b"foobar")
        );
    }
}
