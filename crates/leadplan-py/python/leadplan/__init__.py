"""leadplan: multi-modal motion planning with synergistic discrete leads, from Python.

Solve a shipped scene (or a scene TOML file), check the plan with the independent
validator, and get its configurations as a numpy array::

    import leadplan

    setup = leadplan.Setup("long-monkey-6")
    plan = setup.solve(planner="augmented", seed=1)
    setup.validate(plan)                     # raises leadplan.InvalidPlan if not valid
    print(plan.configurations.shape, [family for family, _ in plan.modes])
    setup.render_svg(plan, "plan.svg")

The same seed gives the same plan, bit for bit. Solving releases the interpreter lock,
and Ctrl-C stops a solve (``KeyboardInterrupt``).
"""

from ._leadplan import (
    InvalidPlan,
    Plan,
    SceneError,
    Setup,
    __version__,
    load_plan,
    scenes,
)

__all__ = [
    "InvalidPlan",
    "Plan",
    "SceneError",
    "Setup",
    "__version__",
    "load_plan",
    "scenes",
]
