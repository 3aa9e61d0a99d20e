//! The robot model: links in topological order (the root first, every link after its
//! parent), the joint above each link, collision geometry in link frames, and the layout of
//! the configuration vector.

use crate::math::{Transform, Vec3};
use constraint_manifold::CoordinateKind;

/// Collision geometry of a link (URDF's primitives; cylinders and capsules lie along the
/// local z axis, capsule `half_length` is half the distance between the cap centres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Geometry {
    /// A box with these half extents.
    Box {
        /// Half extents along x, y, z.
        half_extents: Vec3,
    },
    /// A cylinder along z.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Half its length.
        half_length: f64,
    },
    /// A sphere.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A capsule along z (a segment of length 2 half_length swept by a ball).
    Capsule {
        /// Radius.
        radius: f64,
        /// Half the distance between the cap centres.
        half_length: f64,
    },
}

impl Geometry {
    /// The kind's URDF name: `box`, `cylinder`, `sphere` or `capsule`.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Geometry::Box { .. } => "box",
            Geometry::Cylinder { .. } => "cylinder",
            Geometry::Sphere { .. } => "sphere",
            Geometry::Capsule { .. } => "capsule",
        }
    }

    /// The dimensions in order: a box's half extents; a sphere's radius; a cylinder's or
    /// capsule's radius and half length.
    pub fn dimensions(&self) -> Vec<f64> {
        match *self {
            Geometry::Box { half_extents } => half_extents.to_vec(),
            Geometry::Sphere { radius } => vec![radius],
            Geometry::Cylinder {
                radius,
                half_length,
            }
            | Geometry::Capsule {
                radius,
                half_length,
            } => vec![radius, half_length],
        }
    }

    /// The radius of a ball about the geometry's origin that contains it.
    pub fn bounding_radius(&self) -> f64 {
        match *self {
            Geometry::Box { half_extents: h } => (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt(),
            Geometry::Sphere { radius } => radius,
            Geometry::Cylinder {
                radius,
                half_length,
            } => (radius * radius + half_length * half_length).sqrt(),
            Geometry::Capsule {
                radius,
                half_length,
            } => radius + half_length,
        }
    }
}

/// A geometry placed in a frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CollisionShape {
    /// Pose of the geometry in the frame (URDF's `<collision><origin>`).
    pub origin: Transform,
    /// The geometry.
    pub geometry: Geometry,
}

/// The kind of a joint, as in URDF.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis within limits (one coordinate).
    Revolute,
    /// Rotation about the axis without limits (one coordinate, bounded to [-pi, pi] in
    /// the configuration box).
    Continuous,
    /// Translation along the axis within limits (one coordinate).
    Prismatic,
    /// No motion (no coordinate).
    Fixed,
    /// A free rigid motion (seven coordinates: x, y, z, then the quaternion w, x, y, z).
    Floating,
}

impl JointKind {
    /// How many configuration coordinates the joint takes.
    pub fn coordinates(self) -> usize {
        match self {
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic => 1,
            JointKind::Fixed => 0,
            JointKind::Floating => 7,
        }
    }
}

/// A joint: the motion of its child link relative to its parent link,
/// child = parent * origin * motion(q).
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The joint's name.
    pub name: String,
    /// Its kind.
    pub kind: JointKind,
    /// URDF's `<origin>`: the joint frame in the parent link's frame.
    pub origin: Transform,
    /// Unit axis in the joint frame (revolute, continuous, prismatic).
    pub axis: Vec3,
    /// Index of the parent link.
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// (lower, upper) of a revolute or prismatic joint; (-pi, pi) for a continuous one;
    /// unused otherwise.
    pub limits: (f64, f64),
    /// Index of the joint's first coordinate in the configuration vector.
    pub first_coordinate: usize,
}

/// A link: a rigid body with collision geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// The link's name.
    pub name: String,
    /// The joint whose child this link is (`None` for the root).
    pub parent_joint: Option<usize>,
    /// Collision geometry in the link frame.
    pub collision: Vec<CollisionShape>,
}

/// One coordinate of the configuration vector.
#[derive(Debug, Clone, PartialEq)]
pub struct Coordinate {
    /// `joint` for one-coordinate joints, `joint.x` ... `joint.qz` for floating ones.
    pub name: String,
    /// The joint it belongs to.
    pub joint: usize,
    /// Lower bound (-inf for a floating joint's position).
    pub lower: f64,
    /// Upper bound (+inf for a floating joint's position).
    pub upper: f64,
}

/// A kinematic tree read from URDF (see [`Robot::from_urdf_file`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    pub(crate) name: String,
    pub(crate) links: Vec<Link>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) coordinates: Vec<Coordinate>,
    /// Per link, the moving joints from the root down to it.
    pub(crate) chains: Vec<Vec<usize>>,
    pub(crate) base: Transform,
    /// Per joint, what forward kinematics prepares (origin kind, coordinate axis).
    pub(crate) plans: Vec<crate::kinematics::JointPlan>,
    /// Which built robot this is (the key of the kinematics memo; no part of its value).
    pub(crate) instance: crate::kinematics::Instance,
}

impl Robot {
    /// Builds the derived tables; `links` are in topological order and `joints[i].child`
    /// is a link after `joints[i].parent`.
    pub(crate) fn assemble(name: String, links: Vec<Link>, joints: Vec<Joint>) -> Robot {
        let coordinates = layout(&joints);
        let chains = links
            .iter()
            .map(|link| {
                let mut chain = Vec::new();
                let mut at = link.parent_joint;
                while let Some(j) = at {
                    if joints[j].kind != JointKind::Fixed {
                        chain.push(j);
                    }
                    at = links[joints[j].parent].parent_joint;
                }
                chain.reverse();
                chain
            })
            .collect();
        let plans = joints
            .iter()
            .map(|j| crate::kinematics::JointPlan::new(j.origin, j.axis))
            .collect();
        Robot {
            plans,
            name,
            links,
            joints,
            coordinates,
            chains,
            base: Transform::IDENTITY,
            instance: crate::kinematics::Instance::fresh(),
        }
    }

    /// The robot's name (URDF `<robot name>`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The links, root first, every link after its parent.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The joints.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Index of the link named `name`.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Index of the joint named `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Length of the configuration vector.
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// The coordinates of the configuration vector, in order: joints in the order of the
    /// links they move, one coordinate per revolute, continuous or prismatic joint, seven
    /// (position, unit quaternion w x y z) per floating joint.
    pub fn coordinates(&self) -> &[Coordinate] {
        &self.coordinates
    }

    /// What each coordinate is, for the configuration box
    /// ([`Bounds::with_kinds`](constraint_manifold::Bounds::with_kinds)): a revolute joint's
    /// angle is [`Revolute`](CoordinateKind::Revolute) (brought into its limits by whole
    /// turns), a continuous joint's [`Continuous`](CoordinateKind::Continuous) (an angle on
    /// the circle, its box [-pi, pi]), every other coordinate linear.
    pub fn coordinate_kinds(&self) -> Vec<CoordinateKind> {
        self.coordinates
            .iter()
            .map(|c| match self.joints[c.joint].kind {
                JointKind::Revolute => CoordinateKind::Revolute,
                JointKind::Continuous => CoordinateKind::Continuous,
                _ => CoordinateKind::Linear,
            })
            .collect()
    }

    /// First coordinates of the floating joints (position at +0..3, quaternion at +3..7).
    pub fn floating_starts(&self) -> Vec<usize> {
        self.joints
            .iter()
            .filter(|j| j.kind == JointKind::Floating)
            .map(|j| j.first_coordinate)
            .collect()
    }

    /// The pose of the root link in the world.
    pub fn base(&self) -> Transform {
        self.base
    }

    /// The same robot with its root link placed at `base` in the world.
    pub fn with_base(mut self, base: Transform) -> Robot {
        self.base = base;
        self.instance = crate::kinematics::Instance::fresh();
        self
    }

    /// The configuration with every coordinate at zero (clamped into its bounds) and every
    /// quaternion the identity.
    pub fn neutral(&self) -> Vec<f64> {
        let mut q: Vec<f64> = self
            .coordinates
            .iter()
            .map(|c| 0.0_f64.clamp(c.lower, c.upper))
            .collect();
        for start in self.floating_starts() {
            q[start + 3] = 1.0;
        }
        q
    }

    /// Whether links `a` and `b` are joined by one joint.
    pub fn adjacent(&self, a: usize, b: usize) -> bool {
        let parent_of = |l: usize| self.links[l].parent_joint.map(|j| self.joints[j].parent);
        parent_of(a) == Some(b) || parent_of(b) == Some(a)
    }

    /// The link that carries `link` rigidly: the nearest ancestor reached through fixed
    /// joints only (the link itself when its joint moves).
    pub fn rigid_root(&self, link: usize) -> usize {
        let mut at = link;
        while let Some(j) = self.links[at].parent_joint {
            if self.joints[j].kind != JointKind::Fixed {
                break;
            }
            at = self.joints[j].parent;
        }
        at
    }
}

/// The coordinates of `joints`, in joint order.
fn layout(joints: &[Joint]) -> Vec<Coordinate> {
    let mut out = Vec::new();
    for (index, joint) in joints.iter().enumerate() {
        let mut push = |name: String, lower: f64, upper: f64| {
            out.push(Coordinate {
                name,
                joint: index,
                lower,
                upper,
            })
        };
        match joint.kind {
            JointKind::Fixed => {}
            JointKind::Revolute | JointKind::Prismatic => {
                push(joint.name.clone(), joint.limits.0, joint.limits.1);
            }
            JointKind::Continuous => {
                push(
                    joint.name.clone(),
                    -std::f64::consts::PI,
                    std::f64::consts::PI,
                );
            }
            JointKind::Floating => {
                for axis in ["x", "y", "z"] {
                    push(
                        format!("{}.{axis}", joint.name),
                        f64::NEG_INFINITY,
                        f64::INFINITY,
                    );
                }
                for part in ["qw", "qx", "qy", "qz"] {
                    push(format!("{}.{part}", joint.name), -1.0, 1.0);
                }
            }
        }
    }
    out
}
