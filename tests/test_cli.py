"""The shared command-line style (common.cli) across the stages, and common.atomic."""
import hashlib
import importlib
import os

import pytest

import common
from common.atomic import atomic_path, atomic_write_bytes, atomic_write_text, file_sha256
from common.cli import UsageError, add_verb, make_parser, run_cli

STAGES = ("hands", "events", "calibration", "sim", "model", "device_profiles", "demo")


def stage_main(stage):
    return importlib.import_module(f"{stage}.__main__").main


@pytest.mark.parametrize("stage", STAGES)
def test_version(stage, capsys):
    with pytest.raises(SystemExit) as exit_:
        stage_main(stage)(["--version"])
    assert exit_.value.code == 0
    assert capsys.readouterr().out == f"python -m {stage} {common.__version__}\n"


# Each: stage, argv with {missing} for a path that does not exist.
MISSING = [
    ("events", ["info", "{missing}"]),
    ("events", ["convert", "{missing}", "{tmp}/out.npz"]),
    ("calibration", ["check", "{missing}"]),
    ("calibration", ["convert", "{missing}", "{tmp}/out.yaml"]),
    ("sim", ["info", "{missing}"]),
    ("sim", ["preview", "{missing}"]),
    ("device_profiles", ["profile", "{tmp}", "--device", "{missing}"]),
    ("model", ["evaluate", "--checkpoint", "{missing}"]),
]


@pytest.mark.parametrize("stage, argv", MISSING, ids=[f"{s}-{a[0]}" for s, a in MISSING])
def test_missing_input_is_one_line_and_exit_2(stage, argv, tmp_path, capsys):
    missing = tmp_path / "missing.yaml"
    argv = [a.format(missing=missing, tmp=tmp_path) for a in argv]
    assert stage_main(stage)(argv) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    assert err.startswith("error: ") and str(missing) in err


def test_not_a_dataset_folder_is_named(tmp_path, capsys):
    assert stage_main("sim")(["info", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "dataset.json" in err and len(err.strip().splitlines()) == 1


def test_not_a_checkpoint_is_named(tmp_path, capsys):
    bad = tmp_path / "not_a_checkpoint"
    bad.write_text("x")
    assert stage_main("model")(["evaluate", "--checkpoint", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {bad}: not a readable checkpoint") and len(err.strip().splitlines()) == 1


def test_sim_option_errors_name_the_option(tmp_path, capsys):
    assert stage_main("sim")(["generate", "--out", str(tmp_path / "d"), "--participants", "12"]) == 2
    assert capsys.readouterr().err == "error: --participants: 12 is outside 0..9\n"


def tiny_cli(run):
    parser, verbs = make_parser("python -m tiny", "A test command.")
    p = add_verb(verbs, "go", run, "run it")
    p.add_argument("--n", type=int, default=0)
    return parser


def test_run_cli_exit_codes(capsys):
    def interrupted(args):
        raise KeyboardInterrupt

    assert run_cli(tiny_cli(interrupted), ["go"]) == 130
    assert "interrupted" in capsys.readouterr().err
    assert run_cli(tiny_cli(lambda args: None), ["go"]) == 0
    assert run_cli(tiny_cli(lambda args: 1), ["go"]) == 1  # a check that ran and failed

    def bad(args):
        raise UsageError("--n: must be\npositive")

    assert run_cli(tiny_cli(bad), ["go"]) == 2
    assert capsys.readouterr().err == "error: --n: must be | positive\n"

    def missing(args):
        open("/nonexistent/file.txt")

    assert run_cli(tiny_cli(missing), ["go"]) == 2
    assert capsys.readouterr().err == "error: /nonexistent/file.txt: No such file or directory\n"


def test_run_cli_lets_bugs_through():
    def bug(args):
        raise RuntimeError("a bug, not a user's mistake")

    with pytest.raises(RuntimeError):
        run_cli(tiny_cli(bug), ["go"])


def test_usage_errors_are_argparse_exit_2(capsys):
    with pytest.raises(SystemExit) as exit_:
        run_cli(tiny_cli(lambda args: 0), ["go", "--n", "x"])
    assert exit_.value.code == 2
    assert "--n" in capsys.readouterr().err


def test_parser_without_verbs(capsys):
    parser, verbs = make_parser("python -m flat", None, verbs=False)
    assert verbs is None
    parser.add_argument("--n", type=int, default=3)
    parser.set_defaults(run=lambda args: print(args.n))
    assert run_cli(parser, ["--n", "5"]) == 0
    assert capsys.readouterr().out == "5\n"


# --------------------------------------------------------------------------- common.atomic

def test_failed_write_keeps_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "a.json"
    path.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_path(path) as tmp:
            tmp.write_text("half")
            raise RuntimeError("disk full")
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.json"]


def test_temporary_is_a_sibling_with_the_suffix_and_is_renamed_away(tmp_path):
    path = tmp_path / "a.npz"
    with atomic_path(path) as tmp:
        assert tmp.parent == tmp_path and tmp.suffix == ".npz" and tmp != path
        tmp.write_bytes(b"new")
    assert path.read_bytes() == b"new" and not tmp.exists()
    assert [p.name for p in tmp_path.iterdir()] == ["a.npz"]


def test_missing_parent_is_created(tmp_path):
    path = tmp_path / "x" / "y" / "a.txt"
    assert atomic_write_text(path, "héllo\n") == path
    assert path.read_bytes() == "héllo\n".encode()


def test_written_file_has_a_normal_mode(tmp_path):
    mask = os.umask(0)
    os.umask(mask)
    path = atomic_write_bytes(tmp_path / "a.bin", b"\x00\x01")
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask != 0o600


def test_file_sha256(tmp_path):
    data = os.urandom(3 << 20)  # more than one read block
    path = atomic_write_bytes(tmp_path / "a.bin", data)
    assert file_sha256(path) == hashlib.sha256(data).hexdigest()


def test_stage_writers_are_commons(tmp_path):
    import calibration.formats
    from model.checkpoint import atomic_write

    assert calibration.formats.atomic_write_text is atomic_write_text
    atomic_write(tmp_path / "new" / "r.json", lambda f: f.write("{}"), mode="w")
    assert (tmp_path / "new" / "r.json").read_text() == "{}"
    with pytest.raises(ValueError):
        atomic_write(tmp_path / "new" / "r.json", lambda f: (f.write("{"), int("x")), mode="w")
    assert (tmp_path / "new" / "r.json").read_text() == "{}"
    assert [p.name for p in (tmp_path / "new").iterdir()] == ["r.json"]
