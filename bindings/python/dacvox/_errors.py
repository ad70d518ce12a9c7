"""Exceptions raised for libdacvox status codes: one class per status, all under Error."""

from typing import Dict, Optional, Type


class Error(Exception):
    """A libdacvox call failed.

    Attributes: ``status`` (the C status code), ``message`` (the library's one-line message),
    ``where`` (a .vox chunk id such as ``"XYZI"``, a blob section such as ``"level 3"``, or
    ``""``) and ``offset`` (byte offset in the input, or None).
    """

    def __init__(self, message: str, status: int = 0, where: str = "", offset: Optional[int] = None):
        super().__init__(message)
        self.message = message
        self.status = status
        self.where = where
        self.offset = offset

    def __str__(self) -> str:
        # The CLI's wording: "message (where at byte N)".
        if self.where and self.offset is not None:
            return "%s (%s at byte %d)" % (self.message, self.where, self.offset)
        if self.where:
            return "%s (%s)" % (self.message, self.where)
        if self.offset is not None:
            return "%s (at byte %d)" % (self.message, self.offset)
        return self.message


class InvalidArgumentError(Error, ValueError):
    """A bad argument or option (DACVOX_ERROR_INVALID_ARGUMENT)."""


class OutOfMemory(Error, MemoryError):
    """The allocator failed (DACVOX_ERROR_OUT_OF_MEMORY)."""


class FileError(Error, OSError):
    """A file could not be opened, read, written or renamed (DACVOX_ERROR_IO)."""


class NotVoxError(Error):
    """Not a MagicaVoxel .vox file (DACVOX_ERROR_NOT_VOX)."""


class TruncatedError(Error):
    """The data ends inside a structure it announces (DACVOX_ERROR_TRUNCATED)."""


class MalformedError(Error):
    """Inconsistent structure: sizes that lie, values out of range (DACVOX_ERROR_MALFORMED)."""


class UnsupportedError(Error):
    """Well-formed but not supported, e.g. Teardown's TDCZ (DACVOX_ERROR_UNSUPPORTED)."""


class SceneGraphError(Error):
    """Scene-graph cycle, dangling or duplicate id, too deep (DACVOX_ERROR_SCENE_GRAPH)."""


class LimitError(Error):
    """A configured resource limit would be exceeded (DACVOX_ERROR_LIMIT)."""


class NotBlobError(Error):
    """Not a .dacvox blob (DACVOX_ERROR_NOT_BLOB)."""


class BlobVersionError(Error):
    """A blob format version this library cannot read (DACVOX_ERROR_BLOB_VERSION)."""


class ChecksumError(Error):
    """A CRC32C does not match (DACVOX_ERROR_CHECKSUM)."""


class InvalidBlobError(Error):
    """The blob fails validation; the message names the rule (DACVOX_ERROR_INVALID_BLOB)."""


class BufferTooSmallError(Error):
    """A caller-owned output buffer is too small (DACVOX_ERROR_BUFFER_TOO_SMALL)."""


class CancelledError(Error):
    """A callback asked to stop (DACVOX_ERROR_CANCELLED)."""


class InternalError(Error):
    """A bug in libdacvox (DACVOX_ERROR_INTERNAL): please report it."""


# Status code -> class; the extension module raises through this table (values of dacvox/base.h).
_BY_STATUS: Dict[int, Type[Error]] = {
    1: InvalidArgumentError,
    2: OutOfMemory,
    3: FileError,
    4: NotVoxError,
    5: TruncatedError,
    6: MalformedError,
    7: UnsupportedError,
    8: SceneGraphError,
    9: LimitError,
    10: NotBlobError,
    11: BlobVersionError,
    12: ChecksumError,
    13: InvalidBlobError,
    14: BufferTooSmallError,
    15: CancelledError,
    16: InternalError,
}
