"""The README and docs/: short, every link resolves, every command shown parses."""
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def slugs(path: Path) -> set[str]:
    """GitHub's heading anchors of a Markdown file (repeated headings get -1, -2, ...)."""
    seen: dict[str, int] = {}
    out = set()
    in_code = False
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            in_code = not in_code
        m = re.match(r"^#{1,6} (.*)$", line)
        if m and not in_code:
            base = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-")
            n = seen.get(base, 0)
            seen[base] = n + 1
            out.add(base if n == 0 else f"{base}-{n}")
    return out


def test_the_readme_is_short():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 300


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_link_resolves(page):
    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
    for target in LINK.findall(text):
        if target.startswith(("http://", "https://", "mailto:")):
            continue
        file, _, anchor = target.partition("#")
        dest = (page.parent / file).resolve() if file else page
        assert dest.exists(), f"{page.name}: link to {target}: no such file"
        if anchor and dest.suffix == ".md":
            assert anchor in slugs(dest), f"{page.name}: link to {target}: no such heading in {dest.name}"


def readme_commands() -> list[tuple[str, str | None]]:
    """(module, verb) of every `python -m` the README shows, in code or in its command table."""
    found = []
    for line in (ROOT / "README.md").read_text(encoding="utf-8").splitlines():
        for m in re.finditer(r"python -m (\w+)(?: ([a-z][\w-]*))?", line):
            found.append((m.group(1), m.group(2)))
            rest = line[m.end():].split("|")[0]
            found += [(m.group(1), verb) for verb in re.findall(r"/ `([a-z][\w-]*)`", rest)]
    return sorted(set(found), key=lambda mv: (mv[0], mv[1] or ""))


@pytest.mark.parametrize("module, verb", readme_commands(), ids=lambda v: str(v))
def test_every_command_the_readme_shows_parses(module, verb, capsys):
    import importlib

    main = importlib.import_module(f"{module}.__main__").main
    with pytest.raises(SystemExit) as done:
        main(([verb] if verb else []) + ["--help"])
    assert done.value.code == 0 and "usage:" in capsys.readouterr().out


STAGES = ("hands", "events", "calibration", "sim", "model", "export", "quantize", "device_profiles", "runtime",
          "demo")


@pytest.mark.parametrize("stage", STAGES)
def test_every_verb_has_an_example_that_parses(stage):
    import importlib
    import shlex

    from common.cli import set_examples, verb_parsers

    module = importlib.import_module(f"{stage}.__main__")
    parsers = {}

    def capture(parser, argv=None, errors=None, examples=None):
        parsers["top"] = parser
        return 0

    real = module.run_cli
    module.run_cli = capture
    try:
        module.main([])
    finally:
        module.run_cli = real
    top = parsers["top"]
    assert set(verb_parsers(top)) == set(module.EXAMPLES), stage
    set_examples(top, module.EXAMPLES)
    for verb, example in module.EXAMPLES.items():
        words = shlex.split(example)
        assert words[:3] == ["python", "-m", stage] and (verb == "" or words[3] == verb), example
        top.parse_args(words[3:])  # argparse exits (SystemExit 2) on an example that does not parse
        assert "example:" in verb_parsers(top)[verb].format_help()


def test_the_bring_your_own_examples_run_as_written():
    import subprocess
    import sys

    result = subprocess.run([sys.executable, "docs/run_recipes.py", "docs/bring-your-own.md"], cwd=ROOT,
                            capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, (result.stdout[-2000:], result.stderr[-3000:])
    assert "4 recipes, all succeeded" in result.stdout
    poses = (ROOT / "out" / "byo" / "poses.jsonl").read_text().splitlines()
    assert poses and all('"joints_3d"' in line for line in poses)
