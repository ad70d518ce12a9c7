"""The README's Python example runs verbatim; the example script runs and writes a valid PNG."""

import os
import re
import struct
import subprocess
import sys
import zlib

from conftest import REPO


def test_readme_python_example(tmp_path, monkeypatch, capsys):
    text = (REPO / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "README.md has no ```python block"
    monkeypatch.chdir(tmp_path)
    exec(compile(blocks[0], "README.md", "exec"), {"__name__": "__readme__"})
    out = capsys.readouterr().out
    assert "(8000, 4) int32" in out and "[7 0]" in out
    assert (tmp_path / "menger.dacvox").is_file()


def read_png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, size, idat = 8, None, b""
    while pos < len(data):
        n, tag = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        assert struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0] == zlib.crc32(tag + body) & 0xFFFFFFFF
        if tag == b"IHDR":
            size = struct.unpack(">II", body[:8])
        elif tag == b"IDAT":
            idat += body
        pos += 12 + n
    w, h = size
    assert len(zlib.decompress(idat)) == h * (1 + 3 * w)
    return size


def test_example_script(tmp_path):
    script = REPO / "examples" / "python" / "convert_and_render.py"
    env = dict(os.environ, PYTHONNOUSERSITE="1")
    r = subprocess.run([sys.executable, str(script), "-o", str(tmp_path / "ex"), "--size", "64x40"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert "bits/voxel" in r.stdout
    assert (tmp_path / "ex.dacvox").is_file()
    assert read_png_size(tmp_path / "ex.png") == (64, 40)


def test_headers_and_glsl_are_shipped():
    import dacvox

    inc, glsl = dacvox.get_include(), dacvox.get_glsl_dir()
    assert os.path.isfile(os.path.join(inc, "dacvox", "dacvox.h"))
    assert os.path.isfile(os.path.join(glsl, "dacvox.glsl"))
    header = open(os.path.join(inc, "dacvox", "base.h"), encoding="utf-8").read()
    assert '#define DACVOX_VERSION_STRING "%s"' % dacvox.__version__ in header


def test_public_names_are_all():
    """The package's public names are exactly __all__ (no stray imports such as typing's), and
    each is documented."""
    import dacvox
    public = {n for n in dir(dacvox) if not n.startswith("_")}
    assert public == set(dacvox.__all__), (public ^ set(dacvox.__all__))
    for name in dacvox.__all__:
        assert getattr(dacvox, name).__doc__, name
