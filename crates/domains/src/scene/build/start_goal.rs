//! Step 5: the goal (a family and a box of its co-parameters) and the start (joint values
//! by body, put onto the start family's leaf, inside the joint limits).

use super::Builder;
use super::robot::Robot;
use crate::problem::Family;
use crate::scene::SceneError;
use crate::scene::format::{GoalFile, JointValue, StartFile};
use crate::spatial::SpatialFamily;
use constraint_manifold::{Constraint, Projector, norm};
use multimodal_planner::{Goal, Mode};
use transition_graph::{FamilyId, TransitionGraph};

/// How far (Euclidean, in configuration space) the loader moves a start onto its leaf
/// before calling it an error.
pub const START_CORRECTION: f64 = 1e-2;

/// A family a start is put onto, planar or 3-D: its leaf rows, co-parameter map and name.
pub(super) trait StartFamily {
    /// (rows, co-parameter map, name).
    fn leaf_parts(&self) -> (&dyn Constraint, &dyn Constraint, &str);
}

impl StartFamily for Family {
    fn leaf_parts(&self) -> (&dyn Constraint, &dyn Constraint, &str) {
        (&*self.rows, &*self.map, &self.name)
    }
}

impl StartFamily for SpatialFamily {
    fn leaf_parts(&self) -> (&dyn Constraint, &dyn Constraint, &str) {
        (&*self.rows, &*self.map, &self.name)
    }
}

impl Builder<'_> {
    /// The goal: a known family and a box in [0, 1]^d (default all of it), lower <= upper.
    pub(super) fn goal(&self, g: &GoalFile, graph: &TransitionGraph) -> Result<Goal, SceneError> {
        let goal_family = self.family(graph, "goal", &g.family)?;
        let gdim = graph
            .family(FamilyId(goal_family as u32))
            .map_or(0, |f| f.dim());
        let lower = g.lower.clone().unwrap_or_else(|| vec![0.0; gdim]);
        let upper = g.upper.clone().unwrap_or_else(|| vec![1.0; gdim]);
        for (what, v) in [("lower", &lower), ("upper", &upper)] {
            if v.len() != gdim {
                return Err(self.err(
                    "goal",
                    format!(
                        "{what} has {} entries, family '{}' has {gdim} co-parameters",
                        v.len(),
                        g.family
                    ),
                ));
            }
            if v.iter()
                .any(|x| !(x.is_finite() && (0.0..=1.0).contains(x)))
            {
                return Err(self.err("goal", format!("{what} must lie in [0, 1]")));
            }
        }
        if lower.iter().zip(&upper).any(|(l, u)| l > u) {
            return Err(self.err("goal", "empty co-parameter box (lower > upper)"));
        }
        Ok(Goal {
            family: FamilyId(goal_family as u32),
            theta_lower: lower,
            theta_upper: upper,
            configuration: None,
        })
    }

    /// The start configuration and mode: the file's joint values, projected onto the start
    /// family's leaf (moved at most [`START_CORRECTION`]), with its co-parameter in
    /// [0, 1] and every coordinate within its joint limits.
    pub(super) fn start(
        &self,
        s: &StartFile,
        robot: &Robot<'_>,
        graph: &TransitionGraph,
        families: &[Family],
    ) -> Result<(Vec<f64>, Mode), SceneError> {
        let start_family = self.family(graph, "start", &s.family)?;
        let q0 = self.start_values(s, robot)?;
        let (q, theta) = self.onto_start_leaf(&families[start_family], q0)?;
        self.within_limits(robot, &q)?;
        Ok((q, Mode::new(FamilyId(start_family as u32), theta)))
    }

    /// The start's co-parameter: `map` (of family `name`) at `q`, which must lie in
    /// [0, 1]^d (up to 1e-9, then clamped).
    pub(super) fn start_coparameter(
        &self,
        map: &dyn Constraint,
        name: &str,
        q: &[f64],
    ) -> Result<Vec<f64>, SceneError> {
        let mut theta = vec![0.0; map.codim()];
        map.function(q, &mut theta);
        if theta
            .iter()
            .any(|t| !(t.is_finite() && (-1e-9..=1.0 + 1e-9).contains(t)))
        {
            return Err(self.err(
                "start",
                format!(
                    "off its leaf: co-parameter {theta:?} of family '{name}' is outside [0, 1] \
                     (e.g. past the end of its bar)"
                ),
            ));
        }
        theta.iter_mut().for_each(|t| *t = t.clamp(0.0, 1.0));
        Ok(theta)
    }

    /// The configuration the start's joint values spell: every body with coordinates has a
    /// finite value of the right length, and every name is a body.
    fn start_values(&self, s: &StartFile, robot: &Robot<'_>) -> Result<Vec<f64>, SceneError> {
        for k in s.joints.keys() {
            if !robot.body_index.contains_key(k.as_str()) {
                return Err(self.err("start", format!("unknown body '{k}' in joints")));
            }
        }
        let tree = &robot.tree;
        let mut q0 = vec![0.0; tree.dof()];
        for b in 0..tree.body_count() {
            let name = tree.body_name(b).unwrap_or("?");
            let dof = tree.joint(b).map_or(0, |j| j.kind.dof());
            let off = tree.coordinate_offset(b).unwrap_or(0);
            let values: Vec<f64> = match s.joints.get(name) {
                None if dof == 0 => vec![],
                None => return Err(self.err("start", format!("no joint value for body '{name}'"))),
                Some(JointValue::One(v)) => vec![*v],
                Some(JointValue::Many(v)) => v.clone(),
            };
            if values.len() != dof {
                return Err(self.err(
                    "start",
                    format!(
                        "body '{name}' needs {dof} joint value(s), got {}",
                        values.len()
                    ),
                ));
            }
            self.finite("start", &format!("joint value of '{name}'"), &values)?;
            q0[off..off + dof].copy_from_slice(&values);
        }
        Ok(q0)
    }

    /// `q0` put onto `family`'s leaf (see [`Self::onto_leaf`]), and its co-parameter there.
    pub(super) fn onto_start_leaf(
        &self,
        family: &impl StartFamily,
        q0: Vec<f64>,
    ) -> Result<(Vec<f64>, Vec<f64>), SceneError> {
        let (rows, map, name) = family.leaf_parts();
        let q = self.onto_leaf(rows, name, q0)?;
        let theta = self.start_coparameter(map, name, &q)?;
        Ok((q, theta))
    }

    /// `q0` projected onto the `rows` of family `name` (when it has any), moved at most
    /// [`START_CORRECTION`].
    pub(super) fn onto_leaf(
        &self,
        rows: &dyn Constraint,
        name: &str,
        q0: Vec<f64>,
    ) -> Result<Vec<f64>, SceneError> {
        if rows.codim() == 0 {
            return Ok(q0);
        }
        let mut q = q0.clone();
        Projector::default().project(rows, &mut q).map_err(|e| {
            self.err(
                "start",
                format!("cannot be put on a leaf of family '{name}': {e}"),
            )
        })?;
        let moved = norm(&q.iter().zip(&q0).map(|(a, b)| a - b).collect::<Vec<_>>());
        if moved > START_CORRECTION {
            return Err(self.err(
                "start",
                format!(
                    "off its leaf: the joint values are {moved:.3} away from family '{name}' \
                     (at most {START_CORRECTION} is corrected)"
                ),
            ));
        }
        Ok(q)
    }

    /// Every coordinate of `q` within its joint limits (the first one outside is named by
    /// body and coordinate).
    fn within_limits(&self, robot: &Robot<'_>, q: &[f64]) -> Result<(), SceneError> {
        let (tree, bounds) = (&robot.tree, &robot.bounds);
        let (lo, hi) = (bounds.lower(), bounds.upper());
        let Some(i) = (0..q.len()).find(|&i| q[i] < lo[i] || q[i] > hi[i]) else {
            return Ok(());
        };
        let body = (0..tree.body_count())
            .rev()
            .find(|&b| tree.coordinate_offset(b).is_some_and(|o| o <= i))
            .unwrap_or(0);
        let k = i - tree.coordinate_offset(body).unwrap_or(0);
        Err(self.err(
            "start",
            format!(
                "body '{}' coordinate {} = {} is outside its joint limits [{}, {}]",
                tree.body_name(body).unwrap_or("?"),
                k + 1,
                q[i],
                lo[i],
                hi[i]
            ),
        ))
    }
}
