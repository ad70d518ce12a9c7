"""The `info` and `convert` commands of the dacvox CLI, in Python (python -m dacvox).

For a .dacvox file, `info` prints what `dacvox info` prints, byte for byte (`--json` too);
`convert` reads a .vox or builds a generated scene (gen:KIND[:N[:SEED]], brick by brick, as
the CLI does) and writes the same blob the CLI writes. Exit status 0 on success, 1 with a
one-line "dacvox: ..." message on stderr otherwise.
"""

import argparse
import sys
from typing import Any, Dict, List, Optional, Sequence

from . import Blob, Error, build, build_generated, read_vox

_BLOB_SIGNATURE = b"\x89DVX\r\n\x1a\n"


class _Usage(Exception):
    pass


def _fail(message: str) -> int:
    sys.stderr.write("dacvox: %s\n" % message)
    return 1


def _json_string(s: str) -> str:
    # The CLI's escaping: quote and backslash, control characters as \u00XX, the rest verbatim.
    out = ['"']
    for ch in s:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ord(ch) < 0x20:
            out.append("\\u%04x" % ord(ch))
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def to_json(value: Any) -> str:
    """JSON the way `dacvox info --json` writes it (", " and ": " separators, floats %.4f)."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return "%.4f" % value
    if isinstance(value, str):
        return _json_string(value)
    if isinstance(value, dict):
        return "{" + ", ".join("%s: %s" % (_json_string(k), to_json(v)) for k, v in value.items()) + "}"
    return "[" + ", ".join(to_json(v) for v in value) + "]"


def info_dict(path: str, blob: Blob) -> Dict[str, Any]:
    """blob.stats() with the input's name, in the CLI's key order."""
    stats = blob.stats()
    out: Dict[str, Any] = {"format": stats.pop("format"), "file": path}
    out.update(stats)
    return out


def _encoding_text(encoding: str, widths: List[int]) -> str:
    return "%s(%s)" % (encoding, ",".join(str(w) for w in widths) if widths else "0")


def info_text(path: str, st: Dict[str, Any]) -> str:
    """The CLI's plain-text `info` of a blob."""
    b = st["bytes"]
    lines = ["file:             %s" % path]
    lines.append("format:           dacvox blob %s, %s, %d^3 leaves%s%s" % (
        st["version"], "geometry-only" if st["mode"] == "geometry" else "colour", st["leaf_side"],
        ", inline leaf masks" if st["leaf_masks_inline"] else "", ", checksums" if st["checksums"] else ""))
    lines.append("voxels:           %d" % st["voxels"])
    if st["voxels"]:
        lines.append("bbox_min:         %d %d %d" % tuple(st["bbox_min"]))
        lines.append("bbox_max:         %d %d %d" % tuple(st["bbox_max"]))
    else:
        lines.append("bbox:             empty")
    lines.append("levels:           %d (root side 2^%d), %d inner" % (st["levels"], st["levels"], st["inner_levels"]))
    lines.append("nodes per level: " + "".join(" %d" % n for n in st["nodes_per_level"]) + "  (%d)" % st["nodes_total"])
    enc = ""
    for e, w, u in zip(st["pointer_encoding"], st["dac_widths"], st["unique_per_level"]):
        enc += " " + _encoding_text(e, w) + ("+%d unique" % u if u else "")
    lines.append("pointer encoding:" + enc)
    lines.append("leaves:           %d%s" % (st["leaves"], " (masks inline)" if st["leaf_masks_inline"] else ""))
    lines.append("materials:        %d" % st["materials"])
    lines.append("bytes total:      %d" % b["total"])
    lines.append("  header          %d" % b["header"])
    lines.append("  directory       %d" % b["directory"])
    lines.append("  masks+rank      %d  (%s)" % (b["masks_rank"], " ".join(str(x) for x in b["masks_rank_by_level"])))
    lines.append("  pointers        %d  (%s)" % (b["pointers"], " ".join(str(x) for x in b["pointers_by_level"])))
    for key in ("leaves", "palette", "materials", "padding"):
        lines.append("  %-15s %d" % (key, b[key]))
    lines.append("bits per voxel:   %.4f" % st["bits_per_voxel"])
    lines.append("glsl defines:     " + ", ".join("%s %d" % kv for kv in st["glsl_defines"].items()))
    return "\n".join(lines) + "\n"


def _is_blob(path: str) -> bool:
    try:
        with open(path, "rb") as f:
            return f.read(8) == _BLOB_SIGNATURE
    except OSError:
        return False


def _cmd_info(args: argparse.Namespace) -> int:
    path = args.file
    if _is_blob(path):
        blob = Blob.load(path)
        st = info_dict(path, blob)
        sys.stdout.write(to_json(st) + "\n" if args.json else info_text(path, st))
        return 0
    # A .vox: a short summary of the scene (the CLI's own .vox report has more).
    scene = read_vox(path, include_hidden=args.include_hidden)
    summary: Dict[str, Any] = {
        "format": "vox", "file": path, "version": scene.version, "models": len(scene.models),
        "instances": len(scene.instances), "layers": len(scene.layers), "materials": len(scene.materials),
        "voxels": scene.num_voxels,
        "bbox_min": list(scene.bbox[0]) if scene.bbox else None,
        "bbox_max": list(scene.bbox[1]) if scene.bbox else None,
    }
    if args.json:
        sys.stdout.write(to_json(summary) + "\n")
    else:
        for k, v in summary.items():
            sys.stdout.write("%-17s %s\n" % (k + ":", v))
    return 0


def _parse_gen(spec: str) -> Optional[Dict[str, Any]]:
    """gen:KIND[:N[:SEED]] -> build_generated keywords, or None when malformed."""
    parts = spec[4:].split(":")
    if not 1 <= len(parts) <= 3 or not parts[0]:
        return None
    kind = {"colortest": "color", "color_test": "color"}.get(parts[0], parts[0])
    if kind not in ("menger", "terrain", "sphere", "shell", "color"):
        return None
    kw: Dict[str, Any] = {"kind": kind}
    try:
        if len(parts) >= 2:
            n = int(parts[1], 10)
            if kind == "menger":
                if not 0 <= n <= 12:
                    return None
                kw["level"] = n
            else:
                if not 1 <= n <= 65536:
                    return None
                kw["size"] = n
        if len(parts) == 3:
            if parts[2].startswith("-"):
                return None
            kw["seed"] = int(parts[2], 10)
    except ValueError:
        return None
    return kw


def _cmd_convert(args: argparse.Namespace) -> int:
    if args.read_cost is not None and args.read_cost < 0:
        return _fail("convert: --read-cost needs a number >= 0")
    if args.input.startswith("gen:"):
        kw = _parse_gen(args.input)
        if kw is None:
            return _fail("convert: bad generator '%s' (gen:KIND[:N[:SEED]], KIND menger, terrain, sphere, "
                         "shell or color; N the menger level or the side)" % args.input)
        blob = build_generated(geometry_only=args.geometry_only, leaf=args.leaf, read_cost=args.read_cost, **kw)
    else:
        try:
            scene = read_vox(args.input, include_hidden=args.include_hidden)
        except Error as e:
            return _fail("%s: %s" % (args.input, e))
        blob = build(scene, geometry_only=args.geometry_only, leaf=args.leaf, read_cost=args.read_cost)
    blob.save(args.output)
    st = blob.stats()
    print("wrote %s: %d voxels, %d levels, %d bytes (%.3f bits/voxel), %s, %d^3 leaves" % (
        args.output, st["voxels"], st["levels"], st["bytes"]["total"], st["bits_per_voxel"],
        "geometry-only" if st["mode"] == "geometry" else "colour", st["leaf_side"]))
    return 0


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        raise _Usage(message)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="python -m dacvox", description="libdacvox from Python: info and convert")
    sub = p.add_subparsers(dest="command")
    i = sub.add_parser("info", help="summary of a .dacvox blob (as `dacvox info`) or a .vox scene")
    i.add_argument("--json", action="store_true")
    i.add_argument("--include-hidden", action="store_true")
    i.add_argument("file")
    c = sub.add_parser("convert", help="a .vox or gen:KIND[:N[:SEED]] -> .dacvox")
    c.add_argument("input")
    c.add_argument("output")
    c.add_argument("--geometry-only", action="store_true")
    c.add_argument("--leaf", type=int, choices=(2, 4), default=2)
    c.add_argument("--include-hidden", action="store_true")
    c.add_argument("--read-cost", type=float, default=None)
    return p


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Runs one command; returns the exit status."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except _Usage as e:
        return _fail(str(e))
    if args.command is None:
        parser.print_usage(sys.stderr)
        return 1
    try:
        return _cmd_info(args) if args.command == "info" else _cmd_convert(args)
    except Error as e:
        what = args.file if args.command == "info" else "convert"
        return _fail("%s: %s" % (what, e))
