//! Mode-family primitives. Each kind supplies a family constraint and a co-parameter map as
//! [`Constraint`](constraint_manifold::Constraint)s with analytic Jacobians:
//!
//! - [`SegmentContact`]: a point of one body on a segment fixed to another body or to the
//!   world, optionally with a relative angle. It serves three scene-file kinds: an
//!   end-effector grasping a bar (`grasp_bar`), an object resting on a surface
//!   (`on_surface`) and an object held by an end-effector (`held`); the co-parameter is the
//!   position along the segment, normalised to [0, 1].
//! - [`FrameInBox`]: a point of a body inside an axis-aligned box (`in_box`); no family
//!   rows, the co-parameter is the point's position in the box normalised to [0, 1]^2.
//! - [`NoRows`]: the empty constraint (k = 0), the family constraint of `in_box`.
//!
//! Each kind also has a fused leaf ([`SegmentContactLeaf`], [`FrameInBoxLeaf`]): the rows
//! [F(q); pi(q) - theta] from one forward-kinematics pass, equal to the generic leaf.

mod frame_in_box;
mod no_rows;
mod segment_contact;

pub use frame_in_box::{FrameInBox, FrameInBoxLeaf};
pub use no_rows::NoRows;
pub use segment_contact::{ContactPart, SegmentContact, SegmentContactLeaf, SegmentContactSpec};
