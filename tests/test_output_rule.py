"""The output rule and the number rule, through the command line: a user's file is
byte-identical afterwards or the error names it (exit 2, one line, no traceback)."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

import calibration
import events
from common.outputs import MARKER, OutputError, check_output_file, check_output_folder, folder_output, same_file

from conftest import make_tiny_rig

ROOT = Path(__file__).resolve().parents[1]


def cli(module: str, *args, timeout=300) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", module, *map(str, args)], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


def refused(result: subprocess.CompletedProcess, *names) -> None:
    assert result.returncode == 2, (result.returncode, result.stdout[-1000:], result.stderr[-2000:])
    lines = result.stderr.strip().splitlines()
    assert lines and lines[-1].startswith("error: ") and "Traceback" not in result.stderr, result.stderr[-2000:]
    for name in names:
        assert str(name) in result.stderr, (name, result.stderr)


def snapshot(folder: Path) -> dict:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def small_recording(path: Path, seed=0) -> Path:
    rng = np.random.default_rng(seed)
    n = 2000
    ev = events.EventArray.from_arrays(np.sort(rng.integers(0, 200_000, n)), rng.integers(0, 96, n),
                                       rng.integers(0, 64, n), rng.integers(0, 2, n), 96, 64)
    events.write_events(path, ev)
    return path


def user_folder(path: Path) -> dict:
    path.mkdir()
    (path / "manifest.json").write_text(json.dumps({"name": "my web app"}))
    (path / "src").mkdir()
    (path / "src" / "app.js").write_text("console.log('mine')\n")
    (path / "README.txt").write_text("years of work\n")
    return snapshot(path)


# --------------------------------------------------------------------------- the rule itself

def test_same_file_sees_hard_and_symbolic_links(tmp_path):
    a = tmp_path / "a.raw"
    a.write_bytes(b"x")
    os.link(a, tmp_path / "hard.raw")
    (tmp_path / "soft.raw").symlink_to(a)
    assert same_file(a, tmp_path / "hard.raw") and same_file(a, tmp_path / "soft.raw")
    assert same_file(tmp_path / "new.raw", tmp_path / "." / "new.raw") and not same_file(a, tmp_path / "new.raw")
    with pytest.raises(OutputError, match="hard.raw: output is the same file as the input"):
        check_output_file(tmp_path / "hard.raw", [a])


def test_a_folder_is_replaced_only_when_ours_and_a_failed_build_leaves_it(tmp_path):
    mine = tmp_path / "mine"
    before = user_folder(mine)
    with pytest.raises(OutputError, match=f"{mine}: --out is a folder that is not a demo"):
        check_output_folder(mine, "demo")
    ours = tmp_path / "ours"
    with folder_output(ours, "demo") as tmp:
        (tmp / "report.md").write_text("one")
    assert json.loads((ours / MARKER).read_text()) == {"kind": "demo"}
    with pytest.raises(RuntimeError), folder_output(ours, "demo") as tmp:
        (tmp / "report.md").write_text("half")
        raise RuntimeError("killed")
    assert (ours / "report.md").read_text() == "one"
    stale = tmp_path / ".ours.partial-killed"
    stale.mkdir()
    with folder_output(ours, "demo") as tmp:
        (tmp / "report.md").write_text("two")
    assert not stale.exists() and (ours / "report.md").read_text() == "two"
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
    with pytest.raises(OutputError, match="holds the input"):
        check_output_folder(ours, "demo", inputs=[ours / "report.md"])
    assert snapshot(mine) == before


# --------------------------------------------------------------------------- user files destroyed

def test_events_convert_onto_its_input_is_refused(tmp_path):
    rec = small_recording(tmp_path / "rec.raw")
    before = rec.read_bytes()
    refused(cli("events", "convert", rec, rec, "--to", "dat"), rec)
    os.link(rec, tmp_path / "link.dat")
    refused(cli("events", "convert", rec, tmp_path / "link.dat", "--to", "dat"), "link.dat")
    assert rec.read_bytes() == before


def test_calibration_convert_onto_its_input_or_the_other_file_of_a_pair_is_refused(tmp_path):
    rig = make_tiny_rig()
    kalibr = tmp_path / "rig.yaml"
    calibration.save_rig(rig, kalibr, format="kalibr")
    before = kalibr.read_bytes()
    refused(cli("calibration", "convert", kalibr, kalibr, "--to", "kalibr"), kalibr)
    assert kalibr.read_bytes() == before
    left, right = calibration.save_rig(rig, tmp_path / "cam.yaml", format="ros")
    pair = {p: p.read_bytes() for p in (left, right)}
    refused(cli("calibration", "convert", left, right, "--to", "kalibr"), right)
    assert all(p.read_bytes() == b for p, b in pair.items())


def test_sim_generate_into_a_folder_that_is_not_a_dataset_is_refused(tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "calibration.yaml").write_text("my own rig\n")
    (mine / "dataset.json").write_text(json.dumps({"name": "my own data"}))
    before = snapshot(mine)
    refused(cli("sim", "generate", "--out", mine, "--preset", "tiny", "--participants", "0", "--reps", "0",
                "--gestures", "0", "--workers", "1", "--no-progress"), mine)
    assert snapshot(mine) == before


def test_export_make_int8_and_demo_refuse_a_folder_that_is_not_theirs(tmp_path, tiny_bundle):
    rig = tmp_path / "rig.yaml"
    calibration.save_rig(make_tiny_rig(), rig, format="kalibr")
    mine = tmp_path / "mine"
    before = user_folder(mine)
    refused(cli("export", "bundle", "--config", "tiny", "--calibration", rig, "--out", mine, "--samples", "2",
                "--recording-frames", "2"), mine, "not a bundle")
    refused(cli("device_profiles", "make-int8", tiny_bundle[0], "--out", mine), mine)
    refused(cli("demo", "--out", mine, "--devices", "host"), mine)
    refused(cli("demo", "--out", tmp_path / "new", "--checkpoint", tmp_path / "missing.pt"), "missing.pt")
    assert snapshot(mine) == before and not (tmp_path / "new").exists()


def test_runtime_output_hard_linked_to_a_recording_is_refused(tmp_path, tiny_bundle):
    folder = tiny_bundle[0] / "conformance" / "recording"
    left = tmp_path / "L.raw"
    shutil.copy(folder / "left.raw", left)
    os.link(left, tmp_path / "out.jsonl")
    before = left.read_bytes()
    refused(cli("runtime", "run", "--bundle", tiny_bundle[0], "--left", left, "--right", folder / "right.raw",
                "--out", tmp_path / "out.jsonl", "--quiet"), "out.jsonl", "same file as the input")
    assert left.read_bytes() == before


def test_a_run_with_no_frame_leaves_the_earlier_outputs(tmp_path, tiny_bundle):
    folder = tiny_bundle[0] / "conformance" / "recording"
    empty = tmp_path / "empty.raw"
    events.write_events(empty, events.EventArray.empty(96, 64))  # a header and no event
    out, csv = tmp_path / "p.jsonl", tmp_path / "p.csv"
    out.write_text('{"earlier": "run"}\n')
    csv.write_text("earlier,run\n")
    result = cli("runtime", "run", "--bundle", tiny_bundle[0], "--left", empty, "--right", folder / "right.raw",
                 "--out", out, "--csv", csv, "--quiet")
    refused(result, "no frame came out")
    assert out.read_text() == '{"earlier": "run"}\n' and csv.read_text() == "earlier,run\n"


def test_every_verb_refuses_an_output_option_naming_one_of_its_inputs(tmp_path, tiny_dataset):
    import argparse

    from common.cli import UsageError, check_outputs

    ckpt = tmp_path / "model.pt"
    ckpt.write_bytes(b"weights")
    os.symlink(ckpt, tmp_path / "alias.json")
    with pytest.raises(UsageError, match="alias.json: --json is the same file as the input --checkpoint"):
        check_outputs(argparse.Namespace(checkpoint=str(ckpt), json=str(tmp_path / "alias.json")))
    check_outputs(argparse.Namespace(checkpoint=str(ckpt), json=str(tmp_path / "new.json")))
    refused(cli("model", "evaluate", "--checkpoint", ckpt, "--data", tiny_dataset, "--predictions", ckpt),
            "--predictions is the same file as the input --checkpoint")
    assert ckpt.read_bytes() == b"weights"


# --------------------------------------------------------------------------- silent wrong results

def test_nan_weights_are_refused_by_export_fail_conformance_and_warn_in_evaluate(tmp_path, tiny_bundle, tiny_dataset):
    from model import create_model
    from model.checkpoint import save_checkpoint

    model = create_model("tiny", seed=0)
    with torch.no_grad():
        for p in model.classifier.parameters():
            p.fill_(float("nan"))
    ckpt = tmp_path / "nan.pt"
    save_checkpoint(ckpt, model)
    rig = tmp_path / "rig.yaml"
    calibration.save_rig(make_tiny_rig(), rig, format="kalibr")
    refused(cli("export", "bundle", "--checkpoint", ckpt, "--calibration", rig, "--out", tmp_path / "b",
                "--samples", "2", "--recording-frames", "2"), "nan.pt", "NaN or infinity")
    assert not (tmp_path / "b").exists()

    # A bundle whose classifier computes NaN: its vectors hold NaN, and NaN against NaN fails.
    from bundle.vectors import agreement
    assert not agreement(np.array([np.nan, 1.0]), np.array([np.nan, 1.0]), 1e-3).passed
    assert not agreement(np.array([np.inf]), np.array([np.inf]), 1e-3).passed
    assert agreement(np.array([1.0]), np.array([1.0005]), 1e-3).passed

    result = cli("model", "evaluate", "--checkpoint", ckpt, "--data", tiny_dataset, "--split", "heter")
    assert "warning: " in result.stderr and "NaN or infinity" in result.stderr, result.stderr[-2000:]


@pytest.mark.parametrize("value", [".nan", ".inf"])
def test_non_finite_runtime_settings_are_refused(tmp_path, tiny_bundle, value):
    folder = tiny_bundle[0] / "conformance" / "recording"
    cfg = tmp_path / "rt.yaml"
    cfg.write_text(f"scheduler:\n  max_refine_interval_ms: {value}\n")
    refused(cli("runtime", "run", "--bundle", tiny_bundle[0], "--left", folder / "left.raw", "--right",
                folder / "right.raw", "--config", cfg, "--quiet"), "scheduler.max_refine_interval_ms",
            "finite")


def test_both_views_from_one_file_are_refused_unless_forced(tmp_path, tiny_bundle):
    left = tiny_bundle[0] / "conformance" / "recording" / "left.raw"
    copy = tmp_path / "copy.raw"
    shutil.copy(left, copy)
    args = ["runtime", "run", "--bundle", tiny_bundle[0], "--left", left, "--quiet"]
    refused(cli(*args, "--right", left), "are the same file", "--force")
    refused(cli(*args, "--right", copy), "hold identical events")
    forced = cli(*args, "--right", copy, "--force", "--out", tmp_path / "p.jsonl")
    assert forced.returncode == 0 and "warning: " in forced.stderr, forced.stderr[-2000:]


# --------------------------------------------------------------------------- options

@pytest.mark.parametrize("args, named", [
    (["sim", "generate", "--out", "OUT", "--preset", "tiny", "--duration", "inf"], "--duration"),
    (["sim", "generate", "--out", "OUT", "--preset", "tiny", "--seed", "-1"], "--seed"),
    (["sim", "generate", "--out", "OUT", "--preset", "tiny", "--participants", "-1"], "--participants"),
    (["events", "info", "REC", "--peak-bin-us", "0"], "--peak-bin-us"),
    (["model", "compare", "REC", "REC"], "not a predictions"),
])
def test_bad_options_name_the_option(tmp_path, args, named):
    rec = small_recording(tmp_path / "rec.raw")
    args = [str(tmp_path / "out") if a == "OUT" else str(rec) if a == "REC" else a for a in args]
    refused(cli(*args), named)
    assert not (tmp_path / "out").exists()


def test_a_closed_pipe_ends_quietly(tmp_path):
    script = tmp_path / "talk.py"
    script.write_text("import sys\nfrom common.cli import add_verb, make_parser, run_cli\n"
                      "parser, verbs = make_parser('talk', None)\n"
                      "add_verb(verbs, 'lines', lambda a: [print('x' * 100) for _ in range(20000)] and 0, 'many lines')\n"
                      "sys.exit(run_cli(parser, ['lines']))\n")
    proc = subprocess.run(f"{sys.executable} {script} | head -c 1", shell=True, cwd=ROOT, capture_output=True,
                          text=True, timeout=120, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert proc.stdout == "x" and proc.stderr == "", proc.stderr
