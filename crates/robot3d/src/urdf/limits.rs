//! The ranges every number and count of a URDF file must lie in: the one place they are
//! written down. The first pass over the XML checks each one before urdf-rs or
//! the tree builder sees the document and reports a violation as a [`UrdfError`]
//! (`OutOfRange`, `TooMany`, `TooLarge`) naming the file, the line, the element and the
//! limit.
//!
//! Together they keep every accepted robot inside the resource budgets: poses finite in
//! parry3d's `f32` narrow phase (a chain of [`MAX_LINKS`] offsets of [`MAX_COORDINATE`] is
//! about 1e9, its squares far below `f32::MAX`), a load that is near-linear in the file's
//! size, and a collider whose self-collision pairs ([`MAX_SHAPES`]^2 / 2) fit in memory.
//! The shipped robots are far inside every limit.
//!
//! [`UrdfError`]: super::UrdfError

/// The scene scale: every `<origin xyz rpy>`, `<axis xyz>` component and
/// `<limit lower upper>` has magnitude at most this (metres or radians), as the 2-D scene
/// format's `domains::scene::limits::MAX_COORDINATE`.
pub const MAX_COORDINATE: f64 = 1e6;

/// The largest size of a collision geometry: every `<box size>` component, radius and
/// length lies in (0, `MAX_SIZE`] (a capsule's length may be 0).
pub const MAX_SIZE: f64 = 1e6;

/// The most `<link>` elements a robot may have (the shipped ones have at most 24).
pub const MAX_LINKS: usize = 1024;

/// The most `<joint>` elements (a tree of [`MAX_LINKS`] links has one fewer).
pub const MAX_JOINTS: usize = MAX_LINKS;

/// The most `<collision>` elements of the whole robot; the collider checks up to
/// `MAX_SHAPES * (MAX_SHAPES - 1) / 2` (about 524,000) self-collision pairs.
pub const MAX_SHAPES: usize = 1024;

/// The most bytes a URDF file may have (8 MiB, as a scene file; the shipped robots have
/// about 20 KB together). Checked before parsing, so that parsing time and memory are bounded too.
pub const MAX_FILE_BYTES: usize = 8 << 20;
