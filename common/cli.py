"""The one command-line helper behind every `python -m <stage> <verb>`.

    parser, verbs = make_parser("python -m stage", __doc__)
    p = add_verb(verbs, "info", _info, "what it does")
    p.add_argument(...)
    sys.exit(run_cli(parser, argv))

A verb's function takes the parsed arguments and returns its exit code (None is 0).
Exit codes: 0 done; 1 the command ran and its check failed (a FAIL verdict); 2 bad input
or usage, printed as one line `error: ...` naming the file or option, no traceback;
130 interrupted (Ctrl-C); 141 the reader of its output went away (a closed pipe).
"""
from __future__ import annotations

import argparse
import math
import os
import sys

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED, EXIT_PIPE = 0, 1, 2, 130, 141


class UsageError(ValueError):
    """A mistake of the user's (bad option, missing file, wrong format): one line, exit 2."""


def make_parser(prog: str, doc: str | None, *, verbs: bool = True):
    """The top-level parser (with --version) and the sub-parser group its verbs go in.

    A command without verbs (``verbs=False``, e.g. ``python -m demo``) gets ``(parser, None)``
    and sets its function with ``parser.set_defaults(run=...)``."""
    from .version import __version__

    parser = argparse.ArgumentParser(prog=prog, description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    if not verbs:
        return parser, None
    return parser, parser.add_subparsers(dest="verb", required=True, metavar="VERB")


def add_verb(verbs, name: str, run, help: str) -> argparse.ArgumentParser:
    """A verb's sub-parser; `run(args) -> exit code` is called when it is chosen."""
    p = verbs.add_parser(name, help=help, description=help)
    p.set_defaults(run=run)
    return p


def one_line(err: BaseException) -> str:
    """The error's message on one line (OSError gives the file it was about)."""
    if isinstance(err, OSError) and err.filename is not None and err.strerror:
        text = f"{err.filename}: {err.strerror}"
    else:
        text = str(err) or type(err).__name__
    return " | ".join(line.strip() for line in text.splitlines() if line.strip())


def check_finite(args: argparse.Namespace) -> None:
    """The number rule for options: every float given is finite (no option documents an
    infinity); the first that is not is named."""
    for name, value in vars(args).items():
        for v in value if isinstance(value, (list, tuple)) else (value,):
            if isinstance(v, float) and not math.isfinite(v):
                raise UsageError(f"--{name.replace('_', '-')}: {v} is not a finite number")


# Options that name a file a verb writes; every other option or argument naming an existing
# file is an input it may read.
OUTPUT_OPTIONS = ("out", "output", "json", "csv", "report", "png", "predictions", "export", "save_reference")


def check_outputs(args: argparse.Namespace) -> None:
    """The output rule for every verb (common.outputs): a file an output option names may
    not be the same file as any other argument that names an existing file. Folders are
    left to the verb, which knows what it may replace."""
    from .outputs import same_file

    values = vars(args)
    inputs = [(k, v) for k, value in values.items() if k not in OUTPUT_OPTIONS
              for v in (value if isinstance(value, (list, tuple)) else (value,))
              if isinstance(v, str) and os.path.isfile(v)]
    for option in OUTPUT_OPTIONS:
        out = values.get(option)
        if isinstance(out, str) and not os.path.isdir(out):
            for name, given in inputs:
                if same_file(out, given):
                    flag = "" if name in ("input", "inputs", "file", "files") else f"--{name.replace('_', '-')} "
                    raise UsageError(f"{out}: --{option.replace('_', '-')} is the same file as the input "
                                     f"{flag}{given}; refusing to overwrite it")


def verb_parsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    """The verbs' sub-parsers by name ({"": parser} for a command without verbs)."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {"": parser}


def set_examples(parser: argparse.ArgumentParser, examples: dict[str, str]) -> None:
    """Give each verb's --help its example line (key "" for a command without verbs)."""
    for name, sub in verb_parsers(parser).items():
        if name in examples:
            sub.epilog = f"example:\n  {examples[name]}"
            sub.formatter_class = argparse.RawDescriptionHelpFormatter


def run_cli(parser: argparse.ArgumentParser, argv=None, errors: tuple = (ValueError, OSError),
            examples: dict[str, str] | None = None) -> int:
    """Parse, run the chosen verb, and turn ordinary mistakes (`errors`: ValueError, which
    every project error derives from, and OSError) into `error: ...` and exit 2. A reader
    that closes the pipe early (`| head`) ends the command quietly with exit 141.
    `examples`: verb -> one example command line, shown by its --help."""
    set_examples(parser, examples or {})
    args = parser.parse_args(argv)
    try:
        check_finite(args)
        check_outputs(args)
        code = args.run(args)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        # Python would report the pipe again when it flushes stdout at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_PIPE
    except errors as err:
        print(f"error: {one_line(err)}", file=sys.stderr)
        return EXIT_USAGE
    return EXIT_OK if code is None else int(code)


def resolution_arg(text: str) -> tuple[int, int]:
    """An argparse type for `--resolution WxH` (both > 0)."""
    w, sep, h = str(text).lower().partition("x")
    if not sep or not w.isdigit() or not h.isdigit() or int(w) <= 0 or int(h) <= 0:
        raise argparse.ArgumentTypeError(f"resolution must be WxH, e.g. 640x480, got {text!r}")
    return int(w), int(h)
