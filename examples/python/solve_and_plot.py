"""Solve a scene from Python, check the plan, print its mode sequence, draw it, and plot
the joint trajectories (with matplotlib, if it is installed).

    pip install ./crates/leadplan-py          # once, from the checkout
    python examples/python/solve_and_plot.py long-monkey-6 --seed 1 --out plots/
"""

import argparse
from pathlib import Path

import leadplan


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="long-monkey-6",
                        help="a shipped scene (%s) or a scene TOML file" % ", ".join(leadplan.scenes()))
    parser.add_argument("--planner", default="augmented", choices=["augmented", "dijkstra", "uniform"])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--time-limit", type=float, default=None, help="seconds")
    parser.add_argument("--out", type=Path, default=Path("."), help="folder for the pictures")
    args = parser.parse_args()

    setup = leadplan.Setup(args.scene)
    print(f"{setup.name}: {setup.description} ({setup.dof} DOF, {len(setup.families)} families)")
    plan = setup.solve(planner=args.planner, seed=args.seed, time_limit=args.time_limit)
    stats = plan.stats
    if not plan.solved:
        raise SystemExit(f"not solved: {plan.failure} ({stats['iterations']} iterations)")
    setup.validate(plan)  # raises leadplan.InvalidPlan if the plan is not valid
    print(f"solved and valid in {stats['total_time']:.2f} s: {stats['iterations']} iterations, "
          f"{stats['mode_changes']} mode changes, {plan.configurations.shape[0]} configurations")

    print("mode sequence:")
    for (family, theta), (start, stop) in zip(plan.modes, plan.segments):
        coparameters = ", ".join(f"{t:.3f}" for t in theta)
        print(f"  {family:<12} theta=({coparameters})  configurations {start}..{stop - 1}")

    args.out.mkdir(parents=True, exist_ok=True)
    stem = f"{setup.name}-seed{args.seed}"
    setup.render_svg(plan, args.out / f"{stem}.svg")
    setup.render_html(plan, args.out / f"{stem}.html")
    plan.save(args.out / f"{stem}.json")
    print(f"wrote {stem}.svg, {stem}.html and {stem}.json in {args.out}")
    plot_joints(plan, args.out / f"{stem}-joints.png")


def plot_joints(plan: "leadplan.Plan", path: Path) -> None:
    """Every coordinate of the configuration against its index along the path, with the
    mode changes marked."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no joint plot (pip install matplotlib)")
        return
    q = plan.configurations
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for j in range(q.shape[1]):
        ax.plot(q[:, j], linewidth=1.2, label=f"q[{j}]")
    for start, _ in plan.segments[1:]:
        ax.axvline(start, color="grey", linewidth=0.6, linestyle=":")
    ax.set_xlabel("configuration index along the path (dotted: mode changes)")
    ax.set_ylabel("coordinate value")
    ax.set_title(f"{plan.scene}, {plan.planner}, seed {plan.seed}")
    ax.legend(ncol=min(q.shape[1], 6), fontsize="small", loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path.name} in {path.parent}")


if __name__ == "__main__":
    main()
