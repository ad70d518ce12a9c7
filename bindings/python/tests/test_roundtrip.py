"""build(scene).voxels() gives back the scene's voxels, checked against independent references."""

import numpy as np
import pytest

import dacvox
from conftest import corpus_dir, corpus_files, corpus_manifest, parse_dump, reference_voxels


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("leaf", [2, 4])
def test_random_voxels_round_trip(seed, leaf):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 3000))
    span = int(rng.integers(1, 80))
    cells = rng.integers(-span, span, size=(n, 3)).astype(np.int64) + int(rng.integers(-10**6, 10**6))
    colors = rng.integers(1, 256, size=n)
    expect = reference_voxels(cells, colors)
    scene = dacvox.from_voxels(np.column_stack([cells, colors]))
    assert np.array_equal(scene.voxels, expect)
    blob = dacvox.build(scene, leaf=leaf)
    assert np.array_equal(blob.voxels(), expect)
    geo = dacvox.build(scene, geometry_only=True, leaf=leaf).voxels()
    assert np.array_equal(geo[:, :3], expect[:, :3]) and (geo[:, 3] == 1).all()


def test_cells_and_colours_given_apart():
    cells = np.array([[0, 0, 0], [5, 1, 2], [0, 0, 0]], dtype=np.int16)
    scene = dacvox.from_voxels(cells, colors=np.array([3, 4, 9]))
    assert scene.voxels.tolist() == [[0, 0, 0, 9], [5, 1, 2, 4]]
    assert dacvox.from_voxels(cells, colors=7).voxels[:, 3].tolist() == [7, 7]
    assert dacvox.from_voxels(cells).voxels[:, 3].tolist() == [1, 1]


def test_empty_scene():
    scene = dacvox.from_voxels(np.zeros((0, 4), dtype=np.int32))
    blob = dacvox.build(scene)
    assert blob.voxels().shape == (0, 4)
    assert blob.stats()["voxels"] == 0 and blob.stats()["bbox_min"] is None


def test_palette_is_kept():
    pal = np.zeros((256, 4), dtype=np.uint8)
    pal[:, 0] = np.arange(256)
    pal[:, 3] = 255
    scene = dacvox.from_voxels(np.array([[1, 2, 3, 200]]), palette=pal)
    assert np.array_equal(scene.palette, pal)
    blob = dacvox.build(scene)
    assert np.array_equal(blob.palette[:201], pal[:201])
    rgb = dacvox.from_voxels(np.array([[1, 2, 3, 200]]), palette=pal[:, :3])
    assert np.array_equal(rgb.palette, pal)


def menger_reference(level):
    """Cells of the Menger sponge by its definition: empty iff some base-3 digit position has
    at least two coordinates with digit 1."""
    side = 3 ** level
    g = np.arange(side)
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    solid = np.ones_like(x, dtype=bool)
    for _ in range(level):
        ones = (x % 3 == 1).astype(int) + (y % 3 == 1) + (z % 3 == 1)
        solid &= ones < 2
        x, y, z = x // 3, y // 3, z // 3
    return np.argwhere(solid)


def test_generated_menger_matches_its_definition():
    scene = dacvox.generate("menger", level=3)
    assert np.array_equal(scene.voxels[:, :3], menger_reference(3))
    blob = dacvox.build(scene)
    assert np.array_equal(blob.voxels(), scene.voxels)
    # The brick-streamed build of the same scene holds the same cells.
    assert np.array_equal(dacvox.build_generated("menger", level=3).voxels(), scene.voxels)


def test_generated_sphere_matches_its_definition():
    size = 21
    g = np.arange(size) + 0.5
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    r = size / 2
    inside = (x - r) ** 2 + (y - r) ** 2 + (z - r) ** 2 <= r * r
    scene = dacvox.generate("sphere", size=size)
    assert np.array_equal(scene.voxels[:, :3], np.argwhere(inside))


@pytest.mark.parametrize("kind,kw", [("terrain", {"size": 48, "seed": 7}), ("shell", {"size": 30}),
                                     ("color", {}), ("menger", {"level": 2})])
def test_generated_scenes_against_cli_dump(cli, tmp_path, kind, kw):
    scene = dacvox.generate(kind, **kw)
    blob = dacvox.build(scene)
    path = tmp_path / "s.dacvox"
    blob.save(str(path))
    dumped = parse_dump(cli("dump", path).stdout)
    assert np.array_equal(dumped, scene.voxels)
    assert np.array_equal(blob.voxels(), dumped)


@pytest.mark.parametrize("path", corpus_files(6), ids=lambda p: p.name)
def test_corpus_round_trip(path):
    scene = dacvox.read_vox(path)
    for geometry_only in (False, True):
        v = dacvox.build(scene, geometry_only=geometry_only).voxels()
        assert np.array_equal(v[:, :3], scene.voxels[:, :3])
        assert np.array_equal(v[:, 3], np.ones(len(v)) if geometry_only else scene.voxels[:, 3])
    assert np.array_equal(dacvox.read_vox(path.read_bytes()).voxels, scene.voxels)


@pytest.mark.parametrize("path", corpus_files(4), ids=lambda p: p.name)
def test_corpus_against_cli_dump(cli, tmp_path, path):
    scene = dacvox.read_vox(path)
    assert np.array_equal(parse_dump(cli("dump", path).stdout), scene.voxels)
    out = tmp_path / "c.dacvox"
    cli("convert", path, out)
    assert np.array_equal(dacvox.Blob.load(out).voxels(), scene.voxels)
    # The CLI and the binding write the same bytes for the same scene.
    assert dacvox.Blob.load(out).to_bytes() == dacvox.build(scene).to_bytes()


def test_scene_graph_fields_of_a_corpus_file():
    files = corpus_files(40)
    if not files:
        pytest.skip("corpus not present")
    for path in files:
        scene = dacvox.read_vox(path)
        for inst in scene.instances:
            r = inst["rotation"]
            assert r.shape == (3, 3) and r.dtype == np.int8
            assert (np.abs(r).sum(axis=0) == 1).all() and (np.abs(r).sum(axis=1) == 1).all()
            assert 0 <= inst["model"] < len(scene.models)
        for m in scene.models:
            v = m["voxels"]
            assert v.dtype == np.uint8 and v.shape[1] == 4
            assert (v[:, :3] < np.array(m["size"])).all()
        assert scene.palette.shape == (256, 4)


def test_write_vox_round_trip(tmp_path):
    scene = dacvox.generate("terrain", size=32, seed=3)
    path = tmp_path / "t.vox"
    scene.save_vox(str(path))
    assert np.array_equal(dacvox.read_vox(path).voxels, scene.voxels)


def test_corpus_counts_match_the_manifest():
    # MANIFEST.tsv's figures come from another reader (ogt_vox): voxel counts and boxes agree.
    rows = [r for r in corpus_manifest() if int(r["bytes"]) < 400_000]
    if not rows:
        pytest.skip("corpus not present")
    for r in rows:
        scene = dacvox.read_vox(corpus_dir() / r["file"])
        assert scene.num_voxels == int(r["voxels_visible"]), r["file"]
        box = [int(v) for v in r["bbox_min"].split(",")], [int(v) for v in r["bbox_max"].split(",")]
        assert [list(b) for b in scene.bbox] == list(box), r["file"]
        assert len(scene.models) == int(r["models"]), r["file"]
        assert sum(i["hidden"] for i in scene.instances) == int(r["hidden_instances"]), r["file"]
        everything = dacvox.read_vox(corpus_dir() / r["file"], include_hidden=True)
        assert everything.num_voxels == int(r["voxels"]), r["file"]


def test_animation_frames_of_a_pack_file():
    # 0.98 PACK animations (several models, no scene graph): frame N is model N modulo the count.
    rows = [r for r in corpus_manifest() if int(r["models"]) > 1 and "no scene graph" in r["notes"]]
    if not rows:
        pytest.skip("no PACK animation in the corpus")
    path = corpus_dir() / rows[0]["file"]
    static = dacvox.read_vox(path)
    assert np.array_equal(dacvox.read_vox(path, frame=0).voxels, static.voxels)
    for k in range(len(static.models) + 1):
        m = static.models[k % len(static.models)]
        cells = {tuple(v[:3]) for v in m["voxels"].tolist() if v[3] != 0}
        assert dacvox.read_vox(path, frame=k).num_voxels == len(cells)
    with pytest.raises(ValueError):
        dacvox.read_vox(path, frame=-1)
