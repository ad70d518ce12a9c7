"""Shared fixtures: the CLI (DACVOX_CLI, set by tools/test.sh) and the shared .vox corpus."""

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[3]


def corpus_dir():
    """DACVOX_CORPUS, else ../shared/corpus beside the checkout; None when absent."""
    d = os.environ.get("DACVOX_CORPUS") or str(REPO.parent / "shared" / "corpus")
    return Path(d) if Path(d).is_dir() else None


def corpus_manifest():
    """MANIFEST.tsv rows (dicts) of the corpus files that hold visible voxels, smallest first."""
    d = corpus_dir()
    if d is None or not (d / "MANIFEST.tsv").is_file():
        return []
    with open(d / "MANIFEST.tsv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    rows = [r for r in rows if r["voxels_visible"].isdigit() and int(r["voxels_visible"]) > 0]
    return sorted(rows, key=lambda r: (int(r["bytes"]), r["file"]))


def corpus_files(limit):
    """The paths of a few small corpus files with voxels, so the suite stays fast."""
    d = corpus_dir()
    return [d / r["file"] for r in corpus_manifest()[:limit]]


@pytest.fixture
def cli():
    """Runs the dacvox CLI: cli(args...) -> CompletedProcess. Skips when DACVOX_CLI is unset."""
    path = os.environ.get("DACVOX_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("DACVOX_CLI not set (tools/test.sh sets it to the built dacvox tool)")

    def run(*args, stdin=None, check=True):
        r = subprocess.run([path, *map(str, args)], input=stdin, capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError("dacvox %s failed: %s" % (" ".join(map(str, args)), r.stderr))
        return r

    return run


def parse_dump(text):
    """The CLI's dump ('x y z c' lines) as an (N, 4) int32 array."""
    rows = [line.split() for line in text.splitlines() if line.strip()]
    return np.array(rows, dtype=np.int32).reshape(-1, 4)


def reference_voxels(cells, colors):
    """Distinct cells, the last colour of a cell winning, sorted by (x, y, z): a dict, not the library."""
    last = {}
    for (x, y, z), c in zip(cells.tolist(), colors.tolist()):
        last[(x, y, z)] = c
    rows = sorted((x, y, z, c) for (x, y, z), c in last.items())
    return np.array(rows, dtype=np.int32).reshape(-1, 4)
