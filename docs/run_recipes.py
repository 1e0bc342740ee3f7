"""Run the README's recipes as written: every fenced block under a `<!-- recipe -->` line,
line by line, from the repository root, stopping at the first command that fails.

    python docs/run_recipes.py [README.md]
"""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def recipes(text: str) -> list[list[str]]:
    """The command lines of each block that follows a `<!-- recipe -->` marker."""
    blocks = re.findall(r"<!-- recipe -->\s*```[^\n]*\n(.*?)```", text, flags=re.S)
    return [[line.strip() for line in b.splitlines() if line.strip()] for b in blocks]


def main(argv: list[str]) -> int:
    readme = Path(argv[0]) if argv else ROOT / "README.md"
    found = recipes(readme.read_text(encoding="utf-8"))
    if not found:
        print(f"error: {readme}: no <!-- recipe --> block", file=sys.stderr)
        return 2
    for n, block in enumerate(found, 1):
        for line in block:
            print(f"[recipe {n}] {line}", flush=True)
            if subprocess.run(line, shell=True, cwd=ROOT).returncode != 0:
                print(f"error: {readme}: recipe {n} failed at: {line}", file=sys.stderr)
                return 1
    print(f"{len(found)} recipes, {sum(map(len, found))} commands: all succeeded")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
