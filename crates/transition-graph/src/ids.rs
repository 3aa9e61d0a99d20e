//! Identifier newtypes: mode families, family edges and co-parameter cells.
//!
//! All three are plain indices (insertion order for families and edges, the
//! row-major linear index of a cell in its family's grid), wrapped so they
//! cannot be mixed up.

use std::fmt;

use serde::{Deserialize, Serialize};

/// Declares a `u32` index newtype with `index()` and a `Display` of `"<what> #<n>"`.
macro_rules! index_newtype {
    ($(#[$doc:meta])* $name:ident, $what:literal) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
        #[serde(transparent)]
        pub struct $name(pub u32);

        impl $name {
            /// The id as a `usize` index.
            #[must_use]
            pub const fn index(self) -> usize {
                self.0 as usize
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, concat!($what, " #{}"), self.0)
            }
        }
    };
}

index_newtype!(
    /// A mode family of one [`TransitionGraph`](crate::TransitionGraph): its insertion index.
    FamilyId,
    "family"
);

index_newtype!(
    /// A directed family edge of one [`TransitionGraph`](crate::TransitionGraph): its insertion index.
    EdgeId,
    "edge"
);

index_newtype!(
    /// A co-parameter cell of one family: the row-major linear index of its
    /// multi-index in the family's [`CellGrid`](crate::CellGrid) (axis 0 varies slowest).
    CellIndex,
    "cell"
);
