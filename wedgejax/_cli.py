"""The ``wedgejax`` command line: ``plan``, ``analyze`` and ``figures``."""

from __future__ import annotations

import argparse
import sys

__all__ = ["main"]


def _plan(args: argparse.Namespace) -> int:
    import jax

    from . import _explain
    from ._planner import domain, plan
    from ._space import Config

    with jax.enable_x64(True):                  # exact decimal angles in the printout
        start, goal = Config.parse(args.start), Config.parse(args.goal)
        p = plan(start, goal, n_circles=args.circles, route=args.route)
        d = int(domain(start, goal, n_circles=args.circles))
        lines = _explain.explain(p)
        length = float(p.length)
    name = _explain.DOMAIN_NAMES[d] if args.circles > 1 else ("non-antipodal", "antipodal")[d]
    print(f"P_i = {start}   P_f = {goal}   (circles numbered 1 … {args.circles})")
    print(f"domain: {name}   path length: {length:.6g}")
    for k, line in enumerate(lines):
        print(f"  {k}. {line}" if k else f"  {line}")
    return 0


def _figures(args: argparse.Namespace) -> int:
    from .render import render_figures

    only = [int(x) for x in args.only.split(",")] if args.only else None
    render_figures(out=args.out, only=only, fmt=args.format)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="wedgejax", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("plan", help="plan one motion and print its steps")
    p.add_argument("--start", required=True, help="e.g. A=1:0.20,B=2:0.70 (circles from 1)")
    p.add_argument("--goal", required=True, help="e.g. A=3:0.40,B=3:0.90")
    p.add_argument("--circles", type=int, default=3, help="number of circles n (default 3)")
    p.add_argument("--route", choices=("zigzag", "shortest"), default=None,
                   help="route policy (default: zigzag for n = 3, shortest otherwise)")
    p.set_defaults(func=_plan)
    from .analysis import _command

    _command.configure(sub)
    f = sub.add_parser("figures", help="regenerate the paper's figures headlessly")
    f.add_argument("--out", required=True, help="output folder")
    f.add_argument("--only", default=None, help="comma-separated figure numbers, e.g. 9,13")
    f.add_argument("--format", choices=("png", "pdf", "svg"), default="png")
    f.set_defaults(func=_figures)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except ValueError as err:
        print(f"wedgejax {args.command}: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
