"""python -m dacvox info / convert against the dacvox CLI, and stats() against info --json."""

import json
import subprocess
import sys

import numpy as np
import pytest

import dacvox
from conftest import corpus_files


def pym(*args, check=True):
    r = subprocess.run([sys.executable, "-m", "dacvox", *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError("python -m dacvox %s: %s" % (" ".join(map(str, args)), r.stderr))
    return r


SPECS = ["gen:menger:3", "gen:terrain:40:5", "gen:sphere:20", "gen:color"]


@pytest.mark.parametrize("spec", SPECS)
@pytest.mark.parametrize("flags", [[], ["--geometry-only"], ["--leaf", "4"]])
def test_convert_and_info_match_the_cli(cli, tmp_path, spec, flags):
    ours, theirs = tmp_path / "py.dacvox", tmp_path / "cli.dacvox"
    r = pym("convert", spec, ours, *flags)
    c = cli("convert", spec, theirs, *flags)
    assert ours.read_bytes() == theirs.read_bytes()
    assert r.stdout.replace(str(ours), "OUT") == c.stdout.replace(str(theirs), "OUT")
    for mode in (["--json"], []):
        assert pym("info", *mode, theirs).stdout == cli("info", *mode, theirs).stdout
    st = dacvox.Blob.load(str(ours)).stats()
    expect = json.loads(cli("info", "--json", theirs).stdout)
    del expect["file"]
    assert round(st.pop("bits_per_voxel"), 4) == expect.pop("bits_per_voxel")
    assert st == expect


@pytest.mark.parametrize("path", corpus_files(3), ids=lambda p: p.name)
def test_convert_corpus_matches_the_cli(cli, tmp_path, path):
    ours, theirs = tmp_path / "py.dacvox", tmp_path / "cli.dacvox"
    pym("convert", path, ours)
    cli("convert", path, theirs)
    assert ours.read_bytes() == theirs.read_bytes()
    assert pym("info", "--json", theirs).stdout == cli("info", "--json", theirs).stdout


def test_stats_add_up_without_the_cli():
    blob = dacvox.build(dacvox.generate("terrain", size=40))
    st = blob.stats()
    b = st["bytes"]
    assert b["total"] == blob.nbytes
    parts = ["header", "directory", "masks_rank", "pointers", "leaves", "palette", "materials", "padding"]
    assert sum(b[k] for k in parts) == b["total"]
    assert sum(b["pointers_by_level"]) == b["pointers"] and sum(b["masks_rank_by_level"]) == b["masks_rank"]
    assert st["voxels"] == len(blob.voxels())
    assert st["bits_per_voxel"] == pytest.approx(8 * blob.nbytes / st["voxels"])
    assert len(st["nodes_per_level"]) == st["inner_levels"] and st["nodes_per_level"][0] == 1


def test_errors_and_usage(tmp_path):
    bad = tmp_path / "bad.dacvox"
    bad.write_bytes(b"\x89DVX\r\n\x1a\n" + bytes(100))
    r = pym("info", bad, check=False)
    assert r.returncode == 1 and r.stderr.startswith("dacvox: ") and r.stderr.count("\n") == 1
    r = pym("convert", "gen:cube", tmp_path / "o.dacvox", check=False)
    assert r.returncode == 1 and "bad generator" in r.stderr
    r = pym("convert", tmp_path / "missing.vox", tmp_path / "o.dacvox", check=False)
    assert r.returncode == 1 and not (tmp_path / "o.dacvox").exists()
    assert pym(check=False).returncode == 1
    r = pym("info", "--json", tmp_path / "none.vox", check=False)
    assert r.returncode == 1


def test_info_of_a_vox(tmp_path):
    path = tmp_path / "m.vox"
    dacvox.generate("menger", level=2).save_vox(str(path))
    out = json.loads(pym("info", "--json", path).stdout)
    assert out["format"] == "vox" and out["voxels"] == 400 and out["bbox_max"] == [8, 8, 8]
    assert np.array_equal(dacvox.read_vox(path).voxels, dacvox.generate("menger", level=2).voxels)


@pytest.mark.parametrize("options,kind", [({}, 3), ({"leaf": 4}, 4), ({"geometry_only": True, "leaf": 4}, 2)])
def test_glsl_defines(options, kind):
    blob = dacvox.build(dacvox.generate("terrain", size=40), **options)
    defines = blob.stats()["glsl_defines"]
    assert list(defines) == ["DACVOX_LEAF_KIND", "DACVOX_DAC_LEVELS", "DACVOX_UNIQUE_CHILDREN", "DACVOX_INNER_LEVELS"]
    assert defines["DACVOX_INNER_LEVELS"] == blob.stats()["inner_levels"]
    assert defines["DACVOX_LEAF_KIND"] == kind
    assert 1 <= defines["DACVOX_DAC_LEVELS"] <= 8 and defines["DACVOX_UNIQUE_CHILDREN"] in (0, 1)
    assert blob.glsl_defines() == "".join("#define %s %d\n" % kv for kv in defines.items())


def test_stats_are_kept_and_fresh():
    """stats() and glsl_defines() are computed once per blob; each call still gets its own dict."""
    blob = dacvox.build(dacvox.generate("menger", level=2))
    first = blob.stats()
    first["voxels"] = -1
    first["glsl_defines"]["DACVOX_LEAF_KIND"] = 99
    again = blob.stats()
    assert again["voxels"] == 400 and again["glsl_defines"]["DACVOX_LEAF_KIND"] == 3
    assert blob.glsl_defines() == blob.glsl_defines() and blob.glsl_defines().startswith("#define DACVOX_LEAF_KIND 3\n")


def later_minor(blob):
    """The blob as a later minor of format 1 may lay it out: a header grown by 16 words (offsets
    moved with it), minor 1, checksums off (tests/test_blob_later_minor.h does the same in C)."""
    w = np.array(blob.words, dtype=np.uint32)
    hw, inner, rec = int(w[4]), int(w[8]), int(w[21])
    c = np.concatenate([w[:hw], np.zeros(16, np.uint32), w[hw:]])
    c[3], c[4] = 1, hw + 16
    c[6] &= ~np.uint32(0x8)  # DV_BLOB_FLAG_CHECKSUMS: both CRC words then 0
    c[30] = c[31] = 0
    for i in (5, 22, 23, 25, 28):  # total words and the header's section offsets
        if c[i]:
            c[i] += 16
    for k in range(inner):  # each record's rank directories and DAC
        for f in (5, 6, 8):
            at = hw + 16 + k * rec + f
            if c[at]:
                c[at] += 16
    return dacvox.Blob.from_bytes(c.astype("<u4").tobytes())


def test_later_minor_layout_has_no_specialisation():
    blob = dacvox.build(dacvox.generate("terrain", size=40))
    later = later_minor(blob)
    assert np.array_equal(later.voxels(), blob.voxels())
    assert later.stats()["glsl_defines"] == {} and later.stats()["voxels"] == blob.stats()["voxels"]
    with pytest.raises(dacvox.UnsupportedError, match="generic shader"):
        later.glsl_defines()
