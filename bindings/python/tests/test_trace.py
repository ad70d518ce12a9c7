"""lookup, trace and render against brute force over the voxel set."""

import numpy as np
import pytest

import dacvox


def random_scene(seed, n=600, span=24):
    rng = np.random.default_rng(seed)
    cells = rng.integers(0, span, size=(n, 3)) + np.array([-7, 3, 11])
    colors = rng.integers(1, 256, size=n)
    scene = dacvox.from_voxels(np.column_stack([cells, colors]))
    return scene, {tuple(v[:3]): v[3] for v in scene.voxels.tolist()}


@pytest.mark.parametrize("leaf", [2, 4])
def test_lookup_matches_the_voxel_set(leaf):
    scene, cells = random_scene(5)
    blob = dacvox.build(scene, leaf=leaf)
    lo, hi = scene.bbox
    rng = np.random.default_rng(6)
    q = rng.integers(np.array(lo) - 3, np.array(hi) + 4, size=(5000, 3))
    q = np.vstack([q, scene.voxels[:, :3], [[2**31 - 1, 0, 0], [-2**31, -2**31, -2**31]]])
    expect = np.array([cells.get(tuple(c), 0) for c in q.tolist()], dtype=np.uint8)
    assert np.array_equal(blob.lookup(q), expect)
    assert np.array_equal(blob.lookup(q.astype(np.uint64) if (q >= 0).all() else q), expect)


@pytest.mark.parametrize("leaf", [2, 4])
def test_cube_matches_the_voxel_set(leaf):
    scene, cells = random_scene(7)
    blob = dacvox.build(scene, leaf=leaf)
    lo, hi = scene.bbox
    for corner, side in [(lo, 24), ((lo[0] - 5, lo[1] + 3, hi[2] - 4), 9), ((0, 0, 0), 1), (hi, 3)]:
        got = blob.cube(corner, side)
        assert got.shape == (side, side, side) and got.dtype == np.uint8
        z, y, x = np.meshgrid(*[np.arange(side)] * 3, indexing="ij")
        expect = np.array([cells.get((corner[0] + a, corner[1] + b, corner[2] + c), 0)
                           for a, b, c in zip(x.ravel().tolist(), y.ravel().tolist(), z.ravel().tolist())])
        assert np.array_equal(got.ravel(), expect)
    assert blob.cube(lo, 32).astype(bool).sum() == len(cells)  # the box fits in one 32^3 cube
    for bad, err in [((0, 0), ValueError), ((0, 0, 2**31), ValueError), ("abc", TypeError)]:
        with pytest.raises(err):
            blob.cube(bad, 4)
    for side in (0, 1025):
        with pytest.raises(ValueError):
            blob.cube(lo, side)


def brute_force_axis_ray(cells, start, axis, sign, steps):
    """First solid cell along an axis-aligned ray from a cell centre, by stepping cell by cell."""
    c = list(start)
    for i in range(steps):
        if tuple(c) in cells:
            return i, tuple(c)
        c[axis] += sign
    return None


@pytest.mark.parametrize("geometry_only", [False, True])
def test_axis_aligned_rays_against_brute_force(geometry_only):
    scene, cells = random_scene(9, n=900, span=16)
    blob = dacvox.build(scene, geometry_only=geometry_only)
    lo, hi = np.array(scene.bbox[0]), np.array(scene.bbox[1])
    rng = np.random.default_rng(10)
    origins, dirs, expect = [], [], []
    for _ in range(1500):
        axis = int(rng.integers(3))
        sign = int(rng.choice([-1, 1]))
        start = rng.integers(lo - 2, hi + 3)
        # Start at the centre of a cell; a ray whose origin is in a solid cell hits it at t = 0.
        o = start + 0.5
        d = np.zeros(3)
        d[axis] = sign
        origins.append(o)
        dirs.append(d)
        expect.append((brute_force_axis_ray(cells, start, axis, sign, 64), axis, sign))
    r = blob.trace(np.array(origins, np.float32), np.array(dirs, np.float32))
    for i, (e, axis, sign) in enumerate(expect):
        if e is None:
            assert not r.hit[i]
            continue
        k, cell = e
        assert r.hit[i], i
        assert tuple(r.cell[i]) == cell
        assert r.c[i] == (1 if geometry_only else cells[cell])
        if k == 0:
            assert r.t[i] == 0 and (r.normal[i] == 0).all()
        else:
            assert r.t[i] == pytest.approx(k - 0.5)
            n = np.zeros(3, np.int8)
            n[axis] = -sign
            assert np.array_equal(r.normal[i], n)
    # The shadow-ray query agrees with the first hits (no t limit).
    assert np.array_equal(blob.occluded(np.array(origins, np.float32), np.array(dirs, np.float32)), r.hit)


def test_t_max_and_threads_do_not_change_hits():
    scene, _ = random_scene(11)
    blob = dacvox.build(scene)
    rng = np.random.default_rng(12)
    lo = np.array(scene.bbox[0]) - 10
    o = (rng.random((20000, 3)) * 40 + lo).astype(np.float32)
    d = (rng.random((20000, 3)) - 0.5).astype(np.float32)
    one = blob.trace(o, d, threads=1)
    many = blob.trace(o, d, threads=4)
    for a, b in zip(one, many):
        assert np.array_equal(a, b)
    limited = blob.trace(o, d, t_max=5.0)
    assert np.array_equal(limited.hit, one.hit & (one.t <= 5.0))


def test_trace_against_cli(cli, tmp_path):
    r = cli("trace", "--help", check=False)
    if "unknown command" in r.stderr:
        pytest.skip("this CLI has no trace command yet")
    scene, _ = random_scene(13)
    blob = dacvox.build(scene)
    path = tmp_path / "r.dacvox"
    blob.save(str(path))
    rng = np.random.default_rng(14)
    o = (rng.random((300, 3)) * 40 - 10).astype(np.float32)
    d = (rng.random((300, 3)) - 0.5).astype(np.float32)
    lines = "".join("%r %r %r %r %r %r\n" % tuple(map(float, (*a, *b))) for a, b in zip(o, d))
    out = cli("trace", path, stdin=lines).stdout.split("\n")
    res = blob.trace(o, d)
    for i, line in enumerate(out[:300]):
        f = line.split()
        assert int(f[0]) == int(res.hit[i])
        if res.hit[i]:
            assert float(f[1]) == pytest.approx(float(res.t[i]), rel=1e-6, abs=1e-6)
            assert [int(v) for v in f[2:5]] == res.cell[i].tolist()
            assert int(f[5]) == res.c[i]
            assert [int(v) for v in f[6:9]] == res.normal[i].tolist()


def test_render_matches_traced_rays_and_the_documented_shading():
    scene = dacvox.generate("menger", level=2)
    blob = dacvox.build(scene)
    w, h = 48, 32
    img = blob.render(w, h)
    assert img.shape == (h, w, 3) and img.dtype == np.uint8
    o, d = blob.camera_rays(w, h)
    r = blob.trace(o.reshape(-1, 3), d.reshape(-1, 3))
    # render.h's shading: C * (ambient + (1 - ambient) * max(0, n . l)), background on a miss.
    light = np.array([0.45, -0.6, 0.66])
    light /= np.linalg.norm(light)
    ambient = 0.35
    lam = np.clip(r.normal.astype(float) @ light, 0, None)
    lam[(r.normal == 0).all(axis=1)] = 1.0
    colour = blob.palette[r.c][:, :3].astype(float)
    shaded = np.rint(colour * (ambient + (1 - ambient) * lam)[:, None])
    expect = np.where(r.hit[:, None], shaded, np.array([40, 46, 58])).reshape(h, w, 3)
    assert r.hit.any() and not r.hit.all()
    assert np.abs(img.astype(int) - expect).max() <= 1
    # Threads split the image without changing it; an explicit camera gives an image too.
    assert np.array_equal(blob.render(w, h, threads=1), blob.render(w, h, threads=3))
    away = blob.render(8, 8, eye=(-50, -50, -50), target=(-100, -100, -100))
    assert (away == np.array([40, 46, 58])).all()
    shadowed = blob.render(w, h, shadows=True)
    assert (shadowed.astype(int) <= img.astype(int)).all()


def decode_png_rgb(data):
    """An 8-bit RGB PNG as (H, W, 3) uint8 (the five row filters undone), for the CLI's images."""
    import struct
    import zlib

    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat = 8, b""
    while pos < len(data):
        n, tag = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if tag == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert (depth, ctype) == (8, 2)
        elif tag == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = 3 * w
    out = np.zeros((h, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        cur = np.zeros(stride, dtype=np.int32)
        for i in range(stride):
            a = cur[i - 3] if i >= 3 else 0
            b = prev[i]
            c = prev[i - 3] if i >= 3 else 0
            if f == 0:
                pred = 0
            elif f == 1:
                pred = a
            elif f == 2:
                pred = b
            elif f == 3:
                pred = (a + b) // 2
            else:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[i] = (line[i] + pred) & 0xFF
        out[y] = cur
        prev = cur
    return out.reshape(h, w, 3).astype(np.uint8)


@pytest.mark.parametrize("camera", ["orbit", "eye"])
def test_render_matches_the_cli(cli, tmp_path, camera):
    r = cli("render", "--help", check=False)
    if "unknown command" in r.stderr:
        pytest.skip("this CLI has no render command yet")
    blob = dacvox.build(dacvox.generate("shell", size=20))
    path, png = tmp_path / "s.dacvox", tmp_path / "s.png"
    blob.save(str(path))
    if camera == "orbit":
        cli("render", path, "-o", png, "--size", "40x30", "--fov", "45", "--orbit", "30", "--elevation", "20",
            "--threads", "1")
        ours = blob.render(40, 30)
    else:
        cli("render", path, "-o", png, "--size", "40x30", "--eye", "-20,-25,30", "--target", "10,10,10",
            "--fov", "45", "--threads", "1")
        ours = blob.render(40, 30, eye=(-20, -25, 30), target=(10, 10, 10))
    assert np.array_equal(decode_png_rgb(png.read_bytes()), ours)
