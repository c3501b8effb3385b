"""Command line: ``python -m modalcpp {reproduce} ...`` (``--help`` on each command)."""

from __future__ import annotations

import argparse
import sys


def _reproduce(args: argparse.Namespace) -> int:
    from .reproduce import reproduce

    summary = reproduce(args.out)
    for key, s in summary.items():
        print(f"{key}: omega = {', '.join(f'{w:.4f}' for w in s['omega'])} rad/s; "
              f"rms error first/last cycle of mode 1 = "
              f"{max(s['rms_error_first_cycle']):.3e} / {max(s['rms_error_last_cycle']):.3e} m")
    print(f"wrote figures and summary.json to {args.out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m modalcpp", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("reproduce", help="write the paper's figures and summary.json")
    rep.add_argument("--out", default="out", help="output directory (default: out)")
    rep.set_defaults(func=_reproduce)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
