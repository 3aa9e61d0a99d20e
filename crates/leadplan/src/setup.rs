//! [`Setup`]: the library's front door (the role of OMPL's `SimpleSetup`). One value owns a
//! loaded scene (with the digest of its file), the planner settings, the lead strategy and,
//! when asked to, the experience kept between queries; it solves (and simplifies the
//! planner's path, unless told not to), validates, reads and
//! writes plan files, saves and loads weights, and hands out the drawable geometry and the
//! pictures. The command, the benchmarks, the integration tests and the examples all go
//! through it.

use crate::error::Error;
use crate::plan_file::PlanFile;
use crate::scene::{self, LoadedScene};
use domains::DrawItem;
use multimodal_planner::{
    Experience, MultiModalPath, MultiModalProblem, PlanReport, Planner, PlannerConfig, ProbeConfig,
    Query, Simplified, Simplifier, SimplifyConfig, StopFlag, StrategyKind, ValidatorConfig,
    WithQuery, planning_graph, validate,
};
use std::path::Path;
use transition_graph::{TransitionGraph, TransitionWeights};

/// A scene ready to be solved: see the [module documentation](self).
///
/// By default every [`solve`](Self::solve) starts from scratch, so a seed replays bit for
/// bit. With [`keep_experience`](Self::keep_experience) on, the learnt transition weights
/// and the per-leaf roadmaps carry over from one query to the next; with a
/// [prior](Self::set_prior), every solve (or the first, when experience is kept) starts
/// from weights learnt before. Every solved path is simplified
/// ([`multimodal_planner::Simplifier`], seeded with the solve's seed) unless
/// [`set_simplify(false)`](Self::set_simplify).
#[derive(Debug)]
pub struct Setup {
    scene: LoadedScene,
    config: PlannerConfig,
    strategy: StrategyKind,
    simplify: bool,
    simplify_config: SimplifyConfig,
    keep_experience: bool,
    prior: Option<TransitionWeights>,
    experience: Option<Experience>,
    stop: StopFlag,
    probe: ProbeConfig,
}

/// What one solve returned: the planner's report (outcome, work counts and times), the
/// simplification of its path, and the plan file made of them.
#[derive(Debug, Clone)]
pub struct Solution {
    /// The planner's report: outcome with the planner's first solution (before
    /// simplification), work counts, learnt weights.
    pub report: PlanReport,
    /// The simplified path with the before and after counts, lengths and time (`None`
    /// when simplification is off or the solve failed).
    pub simplified: Option<Simplified>,
    /// The plan file of this solve (written by [`PlanFile::to_json`]): the returned path.
    pub plan: PlanFile,
}

impl Solution {
    /// Whether a path was found.
    pub fn solved(&self) -> bool {
        self.report.solved()
    }

    /// The returned path, when solved: the simplified one when simplification is on.
    pub fn path(&self) -> Option<&MultiModalPath> {
        match &self.simplified {
            Some(s) => Some(&s.path),
            None => self.report.path(),
        }
    }

    /// The planner's first solution, before simplification.
    pub fn first_solution(&self) -> Option<&MultiModalPath> {
        self.report.path()
    }
}

/// A plan that passed the independent validator.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidPlan {
    /// The path, in the planner's types.
    pub path: MultiModalPath,
}

/// Why a plan is not valid for its scene (a plan of the right scene, read without error).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Invalid {
    /// The plan holds no path (its solve failed).
    #[error("the plan holds no path (the solve failed: {0})")]
    NoPath(String),
    /// The validator's first violation.
    #[error("{0}")]
    Violation(multimodal_planner::Violation),
}

impl Setup {
    /// Loads a shipped scene by name (`leadplan::scene::shipped()` lists them) or else the
    /// scene TOML file at that path, with the scene's planner settings (its `[planner]`
    /// table over the defaults) and the Augmented strategy.
    ///
    /// # Errors
    /// [`Error::Scene`] (unknown, unreadable or malformed scene) or [`Error::Read`].
    pub fn new(scene: &str) -> Result<Self, Error> {
        Ok(Self::from_loaded(scene::load(scene)?))
    }

    /// A scene given as TOML text; `file` names it in errors (e.g. `"my-scene.toml"`).
    /// The planner settings are the scene's, as with [`new`](Self::new).
    ///
    /// # Errors
    /// [`Error::Scene`] with the file, line and column or the item.
    pub fn from_toml(text: &str, file: &str) -> Result<Self, Error> {
        Ok(Self::from_loaded(scene::from_text(
            text,
            file,
            file.to_string(),
        )?))
    }

    /// A setup of an already loaded scene, with the scene's planner settings.
    pub fn from_loaded(scene: LoadedScene) -> Self {
        Self {
            config: scene.planner().config().clone(),
            scene,
            strategy: StrategyKind::Augmented,
            simplify: true,
            simplify_config: SimplifyConfig::default(),
            keep_experience: false,
            prior: None,
            experience: None,
            stop: StopFlag::default(),
            probe: ProbeConfig::default(),
        }
    }

    /// The loaded scene (problem, name, source and digest).
    pub fn scene(&self) -> &LoadedScene {
        &self.scene
    }

    /// The scene's name.
    pub fn name(&self) -> &str {
        &self.scene.name
    }

    /// The digest of the scene file, as plan files record it.
    pub fn digest(&self) -> &str {
        &self.scene.digest
    }

    /// The degrees of freedom: the length of one configuration (joints and object poses).
    pub fn dof(&self) -> usize {
        self.scene.scene.bounds().dim()
    }

    /// The names of the scene's mode families, in the order of their ids.
    pub fn families(&self) -> Vec<String> {
        let graph = self.scene.scene.graph();
        graph
            .families()
            .iter()
            .map(|f| f.name().to_string())
            .collect()
    }

    /// Makes the following solves watch `stop`: raising it (from any thread) ends a
    /// running solve at the planner's next deadline check, unsolved with
    /// [`SearchFailure::Stopped`](multimodal_planner::SearchFailure::Stopped). Give a
    /// fresh flag for each solve that may be stopped: a raised flag stops every solve.
    pub fn set_stop_flag(&mut self, stop: StopFlag) {
        self.stop = stop;
    }

    /// The planner settings: the scene's (its `[planner]` table over
    /// [`PlannerConfig::default()`]) until [`read_config`](Self::read_config),
    /// [`set_config`](Self::set_config) or [`set_time_limit`](Self::set_time_limit) change
    /// them. The layers, lowest first, are documented in one place:
    /// [`domains::scene::planner`].
    pub fn config(&self) -> &PlannerConfig {
        &self.config
    }

    /// Replaces the whole planner configuration (the scene's settings included: start from
    /// [`config`](Self::config) and change fields to keep them) after checking it; drops
    /// kept experience (it was grown with the old settings).
    ///
    /// # Errors
    /// [`Error::Usage`] naming the bad field.
    pub fn set_config(&mut self, config: PlannerConfig) -> Result<(), Error> {
        config
            .validate()
            .map_err(|e| bad_setting(format!("planner settings: {e}")))?;
        self.config = config;
        self.experience = None;
        Ok(())
    }

    /// Reads planner settings from a TOML file (the fields of [`PlannerConfig`], all
    /// optional, unknown keys rejected) and merges them onto the scene's own settings: a
    /// key of the file replaces that key only, a nested table such as `[weights]` merges
    /// key by key, every key neither sets keeps its default. The result replaces the
    /// settings of earlier calls (`set_config`, `set_time_limit`, another `read_config`);
    /// drops kept experience.
    ///
    /// # Errors
    /// [`Error::Read`] or [`Error::Malformed`] with the line and column.
    pub fn read_config(&mut self, path: &Path) -> Result<(), Error> {
        let settings = crate::config_file::read(path, self.scene.planner())?;
        self.config = settings.config().clone();
        self.experience = None;
        Ok(())
    }

    /// Sets the wall-clock limit of each solve, in seconds.
    ///
    /// # Errors
    /// [`Error::Usage`] unless `seconds` is finite and positive.
    pub fn set_time_limit(&mut self, seconds: f64) -> Result<(), Error> {
        check_time_limit("the time limit", seconds)?;
        self.config.time_limit_s = Some(seconds);
        Ok(())
    }

    /// The lead strategy.
    pub fn strategy(&self) -> StrategyKind {
        self.strategy
    }

    /// Chooses the lead strategy; drops kept experience learnt by another one.
    pub fn set_strategy(&mut self, strategy: StrategyKind) {
        if strategy != self.strategy {
            self.experience = None;
        }
        self.strategy = strategy;
    }

    /// Whether solved paths are simplified (on by default).
    pub fn simplifies(&self) -> bool {
        self.simplify
    }

    /// Simplifies every solved path (`true`, the default) or returns the planner's first
    /// solution as it is (`false`, `leadplan solve --no-simplify`).
    pub fn set_simplify(&mut self, simplify: bool) {
        self.simplify = simplify;
    }

    /// The simplifier's budgets.
    pub fn simplify_config(&self) -> &SimplifyConfig {
        &self.simplify_config
    }

    /// Replaces the simplifier's budgets after checking them. Without a time limit of its
    /// own, a simplification is bounded by the solve's time limit.
    ///
    /// # Errors
    /// [`Error::Usage`] naming the bad field.
    pub fn set_simplify_config(&mut self, config: SimplifyConfig) -> Result<(), Error> {
        config.validate().map_err(|e| bad_setting(e.to_string()))?;
        self.simplify_config = config;
        Ok(())
    }

    /// Whether solves keep what they learnt (weights and roadmaps) for the next query.
    /// Off by default, so that a seed replays bit for bit; turning it off drops what was
    /// kept.
    pub fn keep_experience(&mut self, keep: bool) {
        self.keep_experience = keep;
        if !keep {
            self.experience = None;
        }
    }

    /// The experience kept so far (with [`keep_experience`](Self::keep_experience) on).
    pub fn experience(&self) -> Option<&Experience> {
        self.experience.as_ref()
    }

    /// Starts solves from `weights` (learnt before) instead of the base weight.
    ///
    /// # Errors
    /// [`Error::Usage`] when the weights do not fit the scene's graph or the strategy.
    pub fn set_prior(&mut self, weights: TransitionWeights) -> Result<(), Error> {
        let planner = self.planner()?;
        planner
            .experience_from_prior(weights.clone())
            .map_err(|e| Error::Usage {
                message: e.to_string(),
                fix: "give weights saved by `leadplan solve` on this scene with the same \
                      --planner (augmented or dijkstra)"
                    .to_string(),
            })?;
        self.prior = Some(weights);
        self.experience = None;
        Ok(())
    }

    /// Reads a weights file (written by [`save_weights`](Self::save_weights)) as the prior.
    ///
    /// # Errors
    /// [`Error::Read`], [`Error::Malformed`] (not a weights file of this scene's graph) or
    /// [`Error::Usage`] (weights of another strategy).
    pub fn load_prior(&mut self, path: &Path) -> Result<(), Error> {
        let weights = self.read_weights(path)?;
        self.set_prior(weights)
    }

    /// Reads a weights file learnt on this scene.
    ///
    /// # Errors
    /// [`Error::Read`] or [`Error::Malformed`].
    pub fn read_weights(&self, path: &Path) -> Result<TransitionWeights, Error> {
        let text =
            std::fs::read_to_string(path).map_err(|e| Error::read("weights file", path, &e))?;
        let graph = self.planning_graph()?;
        TransitionWeights::from_json(&graph, &text).map_err(|e| Error::Malformed {
            what: "weights file",
            location: path.display().to_string(),
            message: e.to_string(),
            fix: format!(
                "give a file written by `leadplan solve {} --weights FILE`",
                self.scene.name
            ),
        })
    }

    /// The weights learnt by `solution` as the text of a weights file.
    ///
    /// # Errors
    /// [`Error::Usage`] for a Uniform solve (it learns no weights).
    pub fn weights_json(&self, solution: &Solution) -> Result<String, Error> {
        let Some(weights) = &solution.report.weights else {
            return Err(Error::Usage {
                message: format!("the {} strategy learns no weights", solution.plan.planner),
                fix: "use --planner augmented or --planner dijkstra".to_string(),
            });
        };
        let graph = self.planning_graph()?;
        weights.to_json(&graph).map_err(|e| Error::Internal {
            message: format!("saving the learnt weights: {e}"),
        })
    }

    /// Writes the weights learnt by `solution` to `path`.
    ///
    /// # Errors
    /// As [`weights_json`](Self::weights_json), or [`Error::Write`].
    pub fn save_weights(&self, solution: &Solution, path: &Path) -> Result<(), Error> {
        let json = self.weights_json(solution)?;
        std::fs::write(path, json).map_err(|e| Error::write("weights file", path, &e))
    }

    /// Solves the scene's own query with `seed`.
    ///
    /// # Errors
    /// [`Error::Problem`] when the scene cannot be planned on with these settings (bad
    /// start or goal, unusable settings), [`Error::Internal`] for a bug. Not being solved
    /// in time is not an error: see [`Solution::solved`].
    pub fn solve(&mut self, seed: u64) -> Result<Solution, Error> {
        self.solve_query(&Query::default(), seed)
    }

    /// Solves another start and/or goal of the same scene with `seed`; with experience
    /// kept, on top of what earlier queries learnt.
    ///
    /// # Errors
    /// As [`solve`](Self::solve); a bad start or goal of the query is [`Error::Problem`].
    pub fn solve_query(&mut self, query: &Query, seed: u64) -> Result<Solution, Error> {
        let (report, simplified) = self.run_query(query, seed)?;
        if let Some(failure) = report.failure().filter(|f| f.is_internal()) {
            return Err(Error::Internal {
                message: failure.to_string(),
            });
        }
        let validator = ValidatorConfig::for_planner(&self.config);
        let mut plan = PlanFile::from_report(&self.scene, self.strategy.name(), &report, validator)
            .with_query(query);
        if let Some(s) = &simplified {
            plan = plan.with_simplification(&self.scene, s);
        }
        Ok(Solution {
            report,
            simplified,
            plan,
        })
    }

    /// One planner run for `query` (fresh, from the prior, or on the kept experience) and
    /// the simplification of its path.
    fn run_query(
        &mut self,
        query: &Query,
        seed: u64,
    ) -> Result<(PlanReport, Option<Simplified>), Error> {
        let problem = WithQuery::new(&self.scene.scene, query);
        let planner = Planner::new(&problem, self.config.clone(), self.strategy)
            .map_err(|e| self.problem_error(e))?
            .with_stop_flag(self.stop.clone());
        // Every solve runs on an experience (a fresh one replays `Planner::solve` bit for
        // bit), so that the simplification plans on the solve's roadmaps.
        let mut experience = match self.experience.take() {
            Some(kept) => kept,
            None => match &self.prior {
                Some(prior) => planner.experience_from_prior(prior.clone()),
                None => planner.experience(),
            }
            .map_err(|e| self.problem_error(e))?,
        };
        let report = planner
            .solve_with_experience(seed, &mut experience)
            .map_err(|e| self.problem_error(e))?;
        let simplified = self.simplified(&planner, &report, seed, &mut experience)?;
        if self.keep_experience {
            self.experience = Some(experience);
        }
        Ok((report, simplified))
    }

    /// The simplification of `report`'s path with the solve's `seed` (`None` when off or
    /// unsolved) on the roadmaps of the solve's `experience`, its budgets in proportion to
    /// the solve's work ([`SimplifyConfig::for_solve`]), bounded by the solve's time limit
    /// unless its settings have their own.
    fn simplified<P: MultiModalProblem + ?Sized>(
        &self,
        planner: &Planner<'_, P>,
        report: &PlanReport,
        seed: u64,
        experience: &mut Experience,
    ) -> Result<Option<Simplified>, Error> {
        if !self.simplify {
            return Ok(None);
        }
        let mut config = self.simplify_config.clone().for_solve(&report.stats);
        config.time_limit_s = config.time_limit_s.or(self.config.time_limit_s);
        Simplifier::new(planner, config)
            .and_then(|s| s.simplify_solution(report, seed, experience))
            .map_err(|e| Error::Internal {
                message: format!("simplifying the planner's own path: {e}"),
            })
    }

    /// A planner of the scene's own query with the current settings.
    fn planner(&self) -> Result<Planner<'_, domains::AnyScene>, Error> {
        Planner::new(&self.scene.scene, self.config.clone(), self.strategy)
            .map_err(|e| self.problem_error(e))
    }

    /// The graph solves plan over (the configured cells): the one weights files fit.
    fn planning_graph(&self) -> Result<TransitionGraph, Error> {
        planning_graph(&self.scene.scene, &self.config).map_err(|e| self.problem_error(e))
    }

    fn problem_error(&self, e: impl std::fmt::Display) -> Error {
        Error::Problem {
            scene: self.scene.name.clone(),
            message: e.to_string(),
        }
    }

    /// Reads the plan file at `path` and checks that it was made for this scene (name and
    /// digest) and that its families are the scene's.
    ///
    /// # Errors
    /// [`Error::Read`], [`Error::Malformed`], [`Error::WrongScene`].
    pub fn read_plan(&self, path: &Path) -> Result<PlanFile, Error> {
        let plan = PlanFile::read(path)?;
        let file = path.display().to_string();
        plan.check_scene(&self.scene, &file)?;
        plan.to_path(&self.scene, &file)?;
        Ok(plan)
    }

    /// Writes `plan` to `path`.
    ///
    /// # Errors
    /// [`Error::Write`].
    pub fn write_plan(&self, plan: &PlanFile, path: &Path) -> Result<(), Error> {
        std::fs::write(path, plan.to_json()).map_err(|e| Error::write("plan file", path, &e))
    }

    /// Runs the independent validator on `plan` with `validator`'s tolerances (the plan's
    /// own query, if it has one). The outer error is bad input (another scene, unknown
    /// families); the inner one is the verdict.
    ///
    /// # Errors
    /// [`Error::WrongScene`] or [`Error::Malformed`].
    pub fn validate(
        &self,
        plan: &PlanFile,
        validator: &ValidatorConfig,
    ) -> Result<Result<ValidPlan, Invalid>, Error> {
        let file = format!("plan of scene '{}'", plan.scene);
        plan.check_scene(&self.scene, &file)?;
        let Some(path) = plan.to_path(&self.scene, &file)? else {
            return Ok(Err(Invalid::NoPath(
                plan.failure
                    .clone()
                    .unwrap_or_else(|| "no reason recorded".to_string()),
            )));
        };
        let query = plan.query.clone().unwrap_or_default();
        let problem = WithQuery::new(&self.scene.scene, &query);
        Ok(match validate(&problem, &path, validator) {
            Ok(()) => Ok(ValidPlan { path }),
            Err(v) => Err(Invalid::Violation(v)),
        })
    }

    /// Obstacles, bars, surfaces and regions, in world coordinates.
    pub fn static_items(&self) -> Vec<DrawItem> {
        self.scene.static_items()
    }

    /// Robot and object shapes and end-effector points at configuration `q`.
    pub fn shapes_at(&self, q: &[f64]) -> Vec<DrawItem> {
        self.scene.shapes_at(q)
    }

    /// The SVG picture of `plan` (of the scene alone with `None`); for a 3-D scene the
    /// three-view picture ([`crate::view3d`]).
    pub fn svg(&self, plan: Option<&PlanFile>) -> String {
        if let Some(spatial) = self.scene.scene.spatial() {
            return crate::view3d::scene::svg(&self.scene, spatial, plan);
        }
        match plan {
            Some(plan) => crate::svg::plan::render(&self.scene, plan),
            None => crate::svg::scene::render(&self.scene),
        }
    }

    /// The self-contained HTML page animating `plan`; for a 3-D scene the three.js page
    /// ([`crate::view3d`]).
    pub fn html(&self, plan: &PlanFile) -> String {
        if let Some(spatial) = self.scene.scene.spatial() {
            return crate::view3d::scene::html(&self.scene, spatial, plan);
        }
        crate::html::render(&self.scene, plan)
    }

    /// The scene's preflight warnings under the current settings: by-construction
    /// impossibilities found by a quick seeded probe before any search (a family edge with
    /// no transition, a goal box with no valid configuration, a start touching an
    /// obstacle), each with its family names and a fix ([`crate::preflight`]). The same
    /// on every call; solving does not run it.
    ///
    /// # Errors
    /// [`Error::Problem`] when the settings' projection parameters are unusable.
    pub fn preflight(&self) -> Result<Vec<multimodal_planner::PreflightWarning>, Error> {
        crate::preflight::warnings(&self.scene, &self.config, &self.probe)
            .map_err(|e| self.problem_error(e))
    }

    /// How hard [`preflight`](Self::preflight) looks (512 seeded tries per family edge and
    /// for the goal box by default).
    pub fn probe(&self) -> ProbeConfig {
        self.probe
    }

    /// Sets how hard [`preflight`](Self::preflight) looks. More tries make a warning about
    /// an edge whose transitions are rare (a 7-DoF grasp) less likely to be a false alarm;
    /// they cost time in proportion.
    ///
    /// # Errors
    /// [`Error::Usage`] when `probe.count` is 0 (a probe of no tries would warn about every
    /// edge).
    pub fn set_probe(&mut self, probe: ProbeConfig) -> Result<(), Error> {
        if probe.count == 0 {
            return Err(Error::Usage {
                message: "the preflight probe needs at least one try".to_owned(),
                fix: "give --probe-tries (ProbeConfig::count) a value of 1 or more".to_owned(),
            });
        }
        self.probe = probe;
        Ok(())
    }

    /// The scene's structure for its author: robot, families, expanded edges, the graph
    /// distance from start to goal (`leadplan info`).
    pub fn info(&self) -> crate::info::SceneInfo {
        crate::info::SceneInfo::of(&self.scene)
    }
}

/// A setting out of range: the message names the field.
fn bad_setting(message: String) -> Error {
    Error::Usage {
        message,
        fix: "change the value named above".to_string(),
    }
}

/// Checks a wall-clock limit given as `what` (a flag or a setting's name): finite and
/// positive seconds.
///
/// # Errors
/// [`Error::Usage`] naming `what` and the value.
pub fn check_time_limit(what: &str, seconds: f64) -> Result<(), Error> {
    if seconds.is_finite() && seconds > 0.0 {
        Ok(())
    } else {
        Err(Error::Usage {
            message: format!("{what} must be a positive number of seconds, got {seconds}"),
            fix: "e.g. --time-limit 30".to_string(),
        })
    }
}
