#!/usr/bin/env python3
"""Convert a voxel scene to a .dacvox blob, print its stats, render it to a PNG.

    python examples/python/convert_and_render.py                  # a generated Menger sponge
    python examples/python/convert_and_render.py model.vox -o out  # a MagicaVoxel file

Writes OUT.dacvox and OUT.png (and OUT_bytes.png, bytes per section, when matplotlib is
installed). Needs only numpy and the dacvox package (`pip install .` at the repository root);
the PNG is written by Pillow when it is installed, else by the tiny writer below.
"""

import argparse
import struct
import sys
import zlib

import numpy as np

import dacvox


def write_png(path, rgb):
    """An (H, W, 3) uint8 image as an 8-bit RGB PNG: zlib and struct, nothing else."""
    try:
        from PIL import Image
    except ImportError:
        pass
    else:
        Image.fromarray(rgb, "RGB").save(path)
        return
    h, w, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(h))  # filter type 0 on every row

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def plot_sections(path, stats):
    """Bytes per blob section as a bar chart; skipped cleanly without matplotlib."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plot")
        return None
    sections = ["header", "directory", "masks_rank", "pointers", "leaves", "palette", "materials", "padding"]
    sizes = [stats["bytes"][k] for k in sections]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.bar(sections, sizes)
    ax.set_ylabel("bytes")
    ax.set_title("%d voxels, %.2f bits/voxel" % (stats["voxels"], stats["bits_per_voxel"]))
    ax.tick_params(axis="x", rotation=30)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("input", nargs="?", help=".vox file (default: a generated Menger sponge of level 3)")
    p.add_argument("-o", "--output", default="scene", help="output stem (default: scene)")
    p.add_argument("--size", default="320x240", help="image WxH (default 320x240)")
    p.add_argument("--geometry-only", action="store_true")
    p.add_argument("--shadows", action="store_true")
    args = p.parse_args(argv)
    width, height = (int(v) for v in args.size.split("x"))

    scene = dacvox.read_vox(args.input) if args.input else dacvox.generate("menger", level=3)
    blob = dacvox.build(scene, geometry_only=args.geometry_only)
    blob.save(args.output + ".dacvox")
    stats = blob.stats()
    print("%s.dacvox: %d voxels, %d bytes, %.3f bits/voxel, nodes per level %s" % (
        args.output, stats["voxels"], stats["bytes"]["total"], stats["bits_per_voxel"], stats["nodes_per_level"]))

    # The blob is the GPU buffer: np.asarray(blob) is a zero-copy uint32 view to upload as one SSBO.
    words = np.asarray(blob)
    print("GPU buffer: %d uint32 words; GLSL include in %s" % (words.size, dacvox.get_glsl_dir()))

    image = blob.render(width, height, shadows=args.shadows)
    write_png(args.output + ".png", image)
    print("wrote %s.png (%dx%d)" % (args.output, width, height))
    plotted = plot_sections(args.output + "_bytes.png", stats)
    if plotted:
        print("wrote %s" % plotted)
    return 0


if __name__ == "__main__":
    sys.exit(main())
