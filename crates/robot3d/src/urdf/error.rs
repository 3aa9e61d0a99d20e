//! The typed errors of URDF loading: every variant names the file, and where it can the
//! line and the element (link or joint) at fault.

use super::limits::{MAX_COORDINATE, MAX_SIZE};
use std::path::PathBuf;

/// The range limit an [`UrdfError::OutOfRange`] number broke (named as its constant).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(non_camel_case_types)]
pub enum RangeLimit {
    /// [`MAX_COORDINATE`]: origins, axes and joint limits.
    MAX_COORDINATE,
    /// [`MAX_SIZE`]: box sizes, radii and lengths.
    MAX_SIZE,
}

impl RangeLimit {
    /// The largest magnitude allowed.
    pub fn value(self) -> f64 {
        match self {
            RangeLimit::MAX_COORDINATE => MAX_COORDINATE,
            RangeLimit::MAX_SIZE => MAX_SIZE,
        }
    }
}

/// Why a URDF file could not be turned into a [`Robot`](crate::Robot).
#[derive(Debug, thiserror::Error)]
pub enum UrdfError {
    /// The file could not be read.
    #[error("{file}: cannot read the URDF file: {source}")]
    Io {
        /// The file.
        file: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The text is not well-formed XML.
    #[error("{file}:{line}:{column}: not well-formed XML: {message}")]
    Xml {
        /// The file.
        file: PathBuf,
        /// Line (1-based).
        line: u32,
        /// Column (1-based).
        column: u32,
        /// The XML parser's message.
        message: String,
    },
    /// urdf-rs rejected the document (a missing required element or attribute).
    #[error("{file}: not a valid URDF document: {message}")]
    Parse {
        /// The file.
        file: PathBuf,
        /// urdf-rs's message.
        message: String,
    },
    /// A joint's `type` is not a URDF joint type.
    #[error(
        "{file}:{line}: joint \"{joint}\": unknown joint type \"{kind}\" (expected revolute, \
         continuous, prismatic, fixed or floating)"
    )]
    UnknownJointType {
        /// The file.
        file: PathBuf,
        /// Line of the joint element.
        line: u32,
        /// The joint's name.
        joint: String,
        /// The type given.
        kind: String,
    },
    /// A URDF joint type this crate does not model (planar, spherical).
    #[error(
        "{file}:{line}: joint \"{joint}\": joint type \"{kind}\" is not supported (use \
         revolute, continuous, prismatic, fixed or floating joints)"
    )]
    UnsupportedJointType {
        /// The file.
        file: PathBuf,
        /// Line of the joint element.
        line: u32,
        /// The joint's name.
        joint: String,
        /// The type given.
        kind: String,
    },
    /// A number is malformed, NaN or infinite.
    #[error(
        "{file}:{line}: {element}: attribute \"{attribute}\" = \"{value}\" must be finite \
         numbers ({expected} of them)"
    )]
    BadNumber {
        /// The file.
        file: PathBuf,
        /// Line of the element holding the attribute.
        line: u32,
        /// The element, e.g. `joint "j1" <origin>`.
        element: String,
        /// The attribute.
        attribute: String,
        /// Its text.
        value: String,
        /// How many numbers the attribute holds.
        expected: usize,
    },
    /// A number is finite but outside its range in [`urdf_limits`](crate::urdf_limits).
    #[error(
        "{file}:{line}: {element}: attribute \"{attribute}\" = \"{value}\" is out of range: \
         every value must have magnitude at most {} (robot3d::urdf_limits::{limit:?})",
        limit.value()
    )]
    OutOfRange {
        /// The file.
        file: PathBuf,
        /// Line of the element holding the attribute.
        line: u32,
        /// The element, e.g. `joint "j1" <origin>`.
        element: String,
        /// The attribute.
        attribute: String,
        /// Its text.
        value: String,
        /// The limit broken.
        limit: RangeLimit,
    },
    /// The document has more elements of a kind than [`urdf_limits`](crate::urdf_limits)
    /// allows.
    #[error("{file}: {count} <{element}> elements; a robot may have at most {limit}")]
    TooMany {
        /// The file.
        file: PathBuf,
        /// The element: "link", "joint" or "collision".
        element: &'static str,
        /// How many the document has.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// The file is larger than [`MAX_FILE_BYTES`](crate::urdf_limits::MAX_FILE_BYTES).
    #[error("{file}: {bytes} bytes; a URDF file may have at most {limit}")]
    TooLarge {
        /// The file.
        file: PathBuf,
        /// Its size.
        bytes: u64,
        /// The limit.
        limit: usize,
    },
    /// A revolute or prismatic joint has no `<limit>`.
    #[error("{file}:{line}: joint \"{joint}\": a {kind} joint needs <limit lower upper>")]
    MissingLimit {
        /// The file.
        file: PathBuf,
        /// Line of the joint element.
        line: u32,
        /// The joint's name.
        joint: String,
        /// Its type.
        kind: String,
    },
    /// `lower > upper`.
    #[error("{file}:{line}: joint \"{joint}\": limit lower {lower} is above upper {upper}")]
    BadLimit {
        /// The file.
        file: PathBuf,
        /// Line of the joint element.
        line: u32,
        /// The joint's name.
        joint: String,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A moving joint's axis is the zero vector.
    #[error("{file}:{line}: joint \"{joint}\": <axis xyz> must not be zero")]
    ZeroAxis {
        /// The file.
        file: PathBuf,
        /// Line of the joint element.
        line: u32,
        /// The joint's name.
        joint: String,
    },
    /// Two links or two joints share a name.
    #[error("{file}:{line}: {what} \"{name}\" is defined twice")]
    DuplicateName {
        /// The file.
        file: PathBuf,
        /// Line of the second definition.
        line: u32,
        /// "link" or "joint".
        what: &'static str,
        /// The name.
        name: String,
    },
    /// A joint's parent or child names no link.
    #[error("{file}:{line}: joint \"{joint}\": {role} link \"{link}\" does not exist")]
    MissingLink {
        /// The file.
        file: PathBuf,
        /// Line of the joint element.
        line: u32,
        /// The joint's name.
        joint: String,
        /// "parent" or "child".
        role: &'static str,
        /// The missing link's name.
        link: String,
    },
    /// A link is the child of two joints.
    #[error(
        "{file}:{line}: joint \"{joint}\": link \"{link}\" is already the child of joint \
         \"{other}\" (a kinematic tree gives each link one parent)"
    )]
    TwoParents {
        /// The file.
        file: PathBuf,
        /// Line of the second joint.
        line: u32,
        /// The second joint.
        joint: String,
        /// The link.
        link: String,
        /// The first joint.
        other: String,
    },
    /// The joints form a cycle.
    #[error("{file}:{line}: joint \"{}\": the joints {} form a cycle", joints[0], joints.join(" -> "))]
    JointCycle {
        /// The file.
        file: PathBuf,
        /// Line of the first joint of the cycle.
        line: u32,
        /// The joints of the cycle, in order.
        joints: Vec<String>,
    },
    /// More than one link has no parent joint.
    #[error("{file}: the links {} have no parent joint; a robot has exactly one root link", roots.join(", "))]
    MultipleRoots {
        /// The file.
        file: PathBuf,
        /// The parentless links.
        roots: Vec<String>,
    },
    /// The robot has no link.
    #[error("{file}: the robot has no <link>")]
    NoLinks {
        /// The file.
        file: PathBuf,
    },
    /// A mesh's file does not exist.
    #[error("{file}:{line}: link \"{link}\": mesh file {} does not exist", mesh.display())]
    MissingMesh {
        /// The file.
        file: PathBuf,
        /// Line of the link element.
        line: u32,
        /// The link.
        link: String,
        /// The mesh path as resolved against the URDF's folder.
        mesh: PathBuf,
    },
    /// Mesh collision geometry is not supported.
    #[error(
        "{file}:{line}: link \"{link}\": mesh collision geometry ({mesh}) is not supported; \
         approximate it with box, cylinder, sphere or capsule elements"
    )]
    UnsupportedMesh {
        /// The file.
        file: PathBuf,
        /// Line of the link element.
        line: u32,
        /// The link.
        link: String,
        /// The mesh's file name as written.
        mesh: String,
    },
    /// A geometry has a zero or negative size.
    #[error("{file}:{line}: link \"{link}\": {message}")]
    BadGeometry {
        /// The file.
        file: PathBuf,
        /// Line of the link element.
        line: u32,
        /// The link.
        link: String,
        /// What is wrong.
        message: String,
    },
}
