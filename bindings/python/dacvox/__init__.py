"""libdacvox for Python: MagicaVoxel scenes and numpy voxels -> compact GPU-traversable blobs.

    import dacvox
    scene = dacvox.read_vox("model.vox")            # or dacvox.generate("menger", level=3)
    blob = dacvox.build(scene)                       # Sparse Voxel DAG, DAC-encoded pointers
    blob.save("model.dacvox")
    words = blob.words                               # zero-copy uint32 view: upload as one SSBO
    image = blob.render(256, 256)                    # (256, 256, 3) uint8, CPU reference

Coordinates are MagicaVoxel world cells (z up); voxel (x, y, z) is the unit cube
[x, x+1) x [y, y+1) x [z, z+1); colour index c is 1..255 (0 is empty).
Long calls release the GIL. Errors raise dacvox.Error subclasses (see dacvox._errors).
"""

import os as _os
from pathlib import Path as _Path
from typing import Optional as _Optional, Union as _Union

from ._errors import (
    BlobVersionError,
    BufferTooSmallError,
    CancelledError,
    ChecksumError,
    Error,
    FileError,
    InternalError,
    InvalidArgumentError,
    InvalidBlobError,
    LimitError,
    MalformedError,
    NotBlobError,
    NotVoxError,
    OutOfMemory,
    SceneGraphError,
    TruncatedError,
    UnsupportedError,
)
from ._dacvox import (
    Blob,
    Scene,
    TraceResult,
    build,
    build_generated,
    default_palette,
    from_voxels,
    generate,
    status_string,
    version_string,
)
from . import _dacvox

__version__ = version_string()

__all__ = [
    "Blob", "Scene", "TraceResult", "build", "build_generated", "default_palette", "from_voxels",
    "generate", "get_glsl_dir", "get_include", "read_vox", "status_string", "version_string",
    "Error", "InvalidArgumentError", "OutOfMemory", "FileError", "NotVoxError", "TruncatedError",
    "MalformedError", "UnsupportedError", "SceneGraphError", "LimitError", "NotBlobError",
    "BlobVersionError", "ChecksumError", "InvalidBlobError", "BufferTooSmallError",
    "CancelledError", "InternalError",
]

_HERE = _Path(__file__).resolve().parent


def read_vox(source: _Union[str, "_os.PathLike[str]", bytes, bytearray, memoryview],
             include_hidden: bool = False, frame: _Optional[int] = None) -> Scene:
    """Reads a MagicaVoxel .vox scene from a path or from bytes.

    include_hidden: put hidden instances into the voxel stream (excluded by default).
    frame: None for the static frame (the first keyframe of each node), or an animation frame >= 0.
    """
    if isinstance(source, (bytes, bytearray, memoryview)):
        return _dacvox.read_vox_bytes(source, include_hidden, frame)
    return _dacvox.read_vox_file(_os.fspath(source), include_hidden, frame)


def _data_dir(name: str) -> str:
    # Installed wheels carry the directory inside the package; a source checkout has it at its root.
    for candidate in (_HERE / name, _HERE.parents[2] / name):
        if candidate.is_dir():
            return str(candidate)
    raise FileNotFoundError("dacvox: %s directory not found beside %s" % (name, _HERE))


def get_include() -> str:
    """Directory holding the C headers (dacvox/dacvox.h and the rest)."""
    return _data_dir("include")


def get_glsl_dir() -> str:
    """Directory holding the GLSL include dacvox.glsl (the GPU traversal over the blob SSBO)."""
    return _data_dir("glsl")
