"""Run a page's recipes as written: every fenced block under a `<!-- recipe -->` line, each
as one bash script (`set -euo pipefail`, commands echoed) from the repository root,
stopping at the first that fails.

    python docs/run_recipes.py README.md docs/bring-your-own.md
"""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def recipes(text: str) -> list[str]:
    """The text of each block that follows a `<!-- recipe -->` marker."""
    return re.findall(r"<!-- recipe -->\s*```[^\n]*\n(.*?)```", text, flags=re.S)


def run_page(page: Path) -> int:
    """0 when every recipe of `page` succeeds; 1 at the first that fails; 2 when it has none."""
    found = recipes(page.read_text(encoding="utf-8"))
    if not found:
        print(f"error: {page}: no <!-- recipe --> block", file=sys.stderr)
        return 2
    for n, block in enumerate(found, 1):
        print(f"[{page.name}: recipe {n}]", flush=True)
        if subprocess.run(["bash", "-euxo", "pipefail", "-c", block], cwd=ROOT).returncode != 0:
            print(f"error: {page}: recipe {n} failed (the command echoed last)", file=sys.stderr)
            return 1
    print(f"{page}: {len(found)} recipes, all succeeded")
    return 0


def main(argv: list[str]) -> int:
    for page in [Path(a) for a in argv] or [ROOT / "README.md"]:
        code = run_page(page)
        if code:
            return code
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
