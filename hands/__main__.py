"""CLI: `python -m hands skeleton` and `python -m hands gestures [--group G]`."""

from __future__ import annotations

import sys

from common.cli import add_verb, make_parser, run_cli

from .gestures import GESTURES, GROUPS, gestures_in_group
from .skeleton import BONES, JOINT_NAMES, PARENTS


def _print_skeleton() -> None:
    print(f"{len(JOINT_NAMES)} joints")
    print(f"{'idx':>3}  {'name':<20} parent")
    for i, name in enumerate(JOINT_NAMES):
        parent = "-" if PARENTS[i] < 0 else JOINT_NAMES[PARENTS[i]]
        print(f"{i:>3}  {name:<20} {parent}")
    print(f"\n{len(BONES)} bones (parent -> child)")
    for p, c in BONES:
        print(f"{p:>3} -> {c:<3} {JOINT_NAMES[p]} -> {JOINT_NAMES[c]}")


def _print_gestures(group: str | None) -> None:
    rows = GESTURES if group is None else gestures_in_group(group)
    width = max(len(g.name) for g in rows)
    print(f"{'idx':>3}  {'name':<{width}}  {'group':<16}  {'hands':<5}  description")
    for g in rows:
        print(f"{g.index:>3}  {g.name:<{width}}  {g.group:<16}  {g.hands:<5}  {g.description}")
    print(f"{len(rows)} gestures")


# One example command line per verb, shown by its --help.
EXAMPLES = {
    'skeleton': 'python -m hands skeleton',
    'gestures': 'python -m hands gestures',
}


def main(argv: list[str] | None = None) -> int:
    parser, verbs = make_parser("python -m hands", __doc__)
    add_verb(verbs, "skeleton", lambda args: _print_skeleton(), "print the 42 joints and 40 bones")
    g = add_verb(verbs, "gestures", lambda args: _print_gestures(args.group), "print the 38-gesture vocabulary")
    g.add_argument("--group", choices=GROUPS, help="only this group")
    return run_cli(parser, argv, examples=EXAMPLES)


if __name__ == "__main__":
    sys.exit(main())
