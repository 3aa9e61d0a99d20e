//! The problem with its transition graph unrolled by mode changes ([`Layered`]): family
//! (F, t) is F reached after t mode changes, with an edge (F, t) -> (G, t + 1) for every
//! edge F -> G of the problem's graph as long as G can still reach the goal within the
//! limit (t + 1 + the fewest edges from G to the goal <= `max_changes`), and one more copy
//! of the goal family, the unrolled problem's goal, entered from any layer within the
//! limit (the goal family's layered copies are visits on the way, which must leave it). Every path of the unrolled problem is
//! a path of the problem with at most `max_changes` mode changes, so the planner itself,
//! solving it, searches only among paths that short. Constraints, co-parameters and
//! validity are the problem's, looked up through each family's original. It counts the
//! validity checks made through it and can stop its planner after a number of them.

use crate::mode::{Mode, MultiModalPath};
use crate::problem::MultiModalProblem;
use crate::query::{QueryStart, Task};
use crate::stop::StopFlag;
use constraint_manifold::{Bounds, Constraint};
use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, Ordering};
use transition_graph::{FamilyId, TransitionGraph};

thread_local! {
    /// The mode of the original problem that [`Layered::is_valid`] hands on: one per
    /// thread, its co-parameter overwritten in place, so that a validity check (the
    /// innermost loop of planning) allocates nothing.
    static ORIGINAL_MODE: RefCell<Mode> = RefCell::new(Mode::new(FamilyId(0), Vec::new()));
}

/// `problem` with its graph unrolled to at most `max_changes` mode changes (see the
/// [module documentation](self)).
pub(super) struct Layered<'a, P: ?Sized> {
    problem: &'a P,
    /// Validity checks made through it so far.
    checks: AtomicU64,
    /// Validity checks after which `stop` is raised, if any.
    check_budget: Option<u64>,
    /// Raised when the check budget is spent; a planner of this problem holds a clone.
    stop: StopFlag,
    graph: TransitionGraph,
    /// The original family of every unrolled one, by id.
    original: Vec<FamilyId>,
    task: Task,
}

impl<'a, P: MultiModalProblem + ?Sized> Layered<'a, P> {
    /// The unrolled problem over `graph` (the planner's graph of `problem`); `None` when no
    /// path of at most `max_changes` mode changes exists in the graph.
    pub fn new(problem: &'a P, graph: &TransitionGraph, max_changes: usize) -> Option<Self> {
        let goal = problem.goal();
        let start = problem.start_mode();
        let to_goal = graph.edges_to(goal.family);
        // A visit of the goal family on the way (out of the goal box) must still leave it.
        let fits = |f: FamilyId, t: usize| {
            let d = to_goal.get(f.index()).copied().flatten();
            d.is_some_and(|d| t + d <= max_changes && (f != goal.family || t < max_changes))
        };
        if !fits(start.family, 0) {
            return None;
        }
        let mut out = TransitionGraph::with_default_cells(graph.default_cells_per_dim()).ok()?;
        let mut original = Vec::new();
        let mut add = |out: &mut TransitionGraph, f: FamilyId, name: String| {
            let family = graph.family(f).ok()?;
            let id = out
                .add_family_with_cells(name, family.dim(), family.grid().cells_per_dim())
                .ok()?;
            original.push(f);
            Some(id)
        };
        let goal_id = add(
            &mut out,
            goal.family,
            graph.family(goal.family).ok()?.name().into(),
        )?;
        // ids[t][f]: family f at layer t, when it fits.
        let mut ids: Vec<Vec<Option<FamilyId>>> = Vec::with_capacity(max_changes);
        for t in 0..max_changes {
            let mut layer = vec![None; graph.family_count()];
            for family in graph.families() {
                let f = family.id();
                if fits(f, t) {
                    layer[f.index()] = Some(add(&mut out, f, format!("{}@{t}", family.name()))?);
                }
            }
            ids.push(layer);
        }
        let start_id = ids.first()?.get(start.family.index()).copied().flatten()?;
        for (t, layer) in ids.iter().enumerate() {
            for (from, to) in graph.edges().map(|(_, a, b)| (a, b)) {
                let Some(a) = layer[from.index()] else {
                    continue;
                };
                if to == goal.family {
                    out.add_edge(a, goal_id).ok()?;
                }
                if let Some(b) = ids.get(t + 1).and_then(|l| l[to.index()]) {
                    out.add_edge(a, b).ok()?;
                }
            }
        }
        let own = problem.task();
        let task = Task {
            start: QueryStart {
                configuration: own.start.configuration.clone(),
                mode: Mode::new(start_id, own.start.mode.theta.clone()),
            },
            goal: crate::mode::Goal {
                family: goal_id,
                ..own.goal.clone()
            },
        };
        Some(Self {
            problem,
            checks: AtomicU64::new(0),
            check_budget: None,
            stop: StopFlag::new(),
            graph: out,
            original,
            task,
        })
    }

    /// With the stop flag raised after `budget` validity checks (a count, so a solve
    /// stopped by it replays: the planner reads the flag between iterations and lead steps).
    pub fn with_check_budget(mut self, budget: u64) -> Self {
        self.check_budget = Some(budget);
        self
    }

    /// The flag raised when the check budget is spent (for the planner of this problem).
    pub fn stop_flag(&self) -> StopFlag {
        self.stop.clone()
    }

    /// Validity checks made through this problem so far.
    pub fn checks(&self) -> u64 {
        self.checks.load(Ordering::Relaxed)
    }

    /// The original family of every unrolled family, by id (for leaf planners that plan
    /// on the original leaves' roadmaps).
    pub fn originals(&self) -> &[FamilyId] {
        &self.original
    }

    /// The original family of unrolled family `f`.
    fn original(&self, f: FamilyId) -> FamilyId {
        self.original.get(f.index()).copied().unwrap_or(f)
    }

    /// `mode` of the unrolled problem as a mode of the problem.
    fn original_mode(&self, mode: &Mode) -> Mode {
        Mode::new(self.original(mode.family), mode.theta.clone())
    }

    /// A path of the unrolled problem as a path of the problem.
    pub fn original_path(&self, mut path: MultiModalPath) -> MultiModalPath {
        for s in &mut path.segments {
            s.mode.family = self.original(s.mode.family);
        }
        path
    }
}

impl<P: MultiModalProblem + ?Sized> MultiModalProblem for Layered<'_, P> {
    fn name(&self) -> &str {
        self.problem.name()
    }
    fn bounds(&self) -> &Bounds {
        self.problem.bounds()
    }
    fn distance_weights(&self) -> Option<&[f64]> {
        self.problem.distance_weights()
    }
    fn graph(&self) -> &TransitionGraph {
        &self.graph
    }
    fn family_constraint(&self, family: FamilyId) -> &dyn Constraint {
        self.problem.family_constraint(self.original(family))
    }
    fn coparameter_map(&self, family: FamilyId) -> &dyn Constraint {
        self.problem.coparameter_map(self.original(family))
    }
    fn leaf_constraint(&self, mode: &Mode) -> Option<Box<dyn Constraint + '_>> {
        self.problem.leaf_constraint(&self.original_mode(mode))
    }
    fn is_valid(&self, q: &[f64], mode: &Mode) -> bool {
        let made = self.checks.fetch_add(1, Ordering::Relaxed) + 1;
        if self.check_budget == Some(made) {
            self.stop.stop();
        }
        let family = self.original(mode.family);
        ORIGINAL_MODE.with(|scratch| match scratch.try_borrow_mut() {
            Ok(mut original) => {
                original.family = family;
                original.theta.clone_from(&mode.theta);
                self.problem.is_valid(q, &original)
            }
            // Only a validity check nested in another (an unrolled problem of an unrolled
            // problem) gets here; it pays for its own mode.
            Err(_) => self
                .problem
                .is_valid(q, &Mode::new(family, mode.theta.clone())),
        })
    }
    fn task(&self) -> &Task {
        &self.task
    }
}
