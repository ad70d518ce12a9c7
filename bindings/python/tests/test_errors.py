"""Bad files and bad arguments become the right exceptions, with the library's details."""

import numpy as np
import pytest

import dacvox


def small_vox(tmp_path):
    path = tmp_path / "s.vox"
    dacvox.generate("menger", level=2).save_vox(str(path))
    return path.read_bytes()


def test_not_vox_and_truncated_vox(tmp_path):
    with pytest.raises(dacvox.NotVoxError) as e:
        dacvox.read_vox(b"NOPE" + bytes(60))
    assert e.value.status == 4 and e.value.message
    data = small_vox(tmp_path)
    with pytest.raises(dacvox.TruncatedError) as e:
        dacvox.read_vox(data[: len(data) // 2])
    assert e.value.where and e.value.offset is not None and e.value.offset <= len(data)
    assert str(e.value).startswith(e.value.message)
    # Every prefix fails cleanly with a dacvox.Error, never a crash.
    for n in range(0, len(data), 37):
        with pytest.raises(dacvox.Error):
            dacvox.read_vox(data[:n])


def test_missing_file_is_an_oserror(tmp_path):
    with pytest.raises(dacvox.FileError) as e:
        dacvox.read_vox(tmp_path / "missing.vox")
    assert isinstance(e.value, OSError)
    with pytest.raises(OSError):
        dacvox.Blob.load(str(tmp_path / "missing.dacvox"))


def test_corrupted_blobs():
    good = dacvox.build(dacvox.generate("sphere", size=12)).to_bytes()
    with pytest.raises(dacvox.NotBlobError):
        dacvox.Blob.from_bytes(b"\x00" * len(good))
    with pytest.raises(dacvox.NotBlobError):
        dacvox.Blob.from_bytes(b"abc")
    with pytest.raises(dacvox.TruncatedError):
        dacvox.Blob.from_bytes(good[:-4])
    with pytest.raises(dacvox.TruncatedError):
        dacvox.Blob.from_bytes(good + b"\x00")
    flipped = bytearray(good)
    flipped[len(good) - 9] ^= 0x10
    with pytest.raises(dacvox.ChecksumError) as e:
        dacvox.Blob.from_bytes(bytes(flipped))
    assert e.value.where
    rng = np.random.default_rng(1)
    for _ in range(200):
        bad = bytearray(good)
        bad[int(rng.integers(len(bad)))] ^= 1 << int(rng.integers(8))
        try:
            dacvox.Blob.from_bytes(bytes(bad)).voxels()
        except (dacvox.ChecksumError, dacvox.InvalidBlobError, dacvox.NotBlobError, dacvox.TruncatedError,
                dacvox.BlobVersionError):
            pass
    assert dacvox.Blob.from_bytes(np.frombuffer(good, np.uint8)).to_bytes() == good


def test_saved_blob_corrupted_on_disk(tmp_path):
    path = tmp_path / "b.dacvox"
    dacvox.build(dacvox.generate("shell", size=16)).save(str(path))
    data = bytearray(path.read_bytes())
    data[200] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(dacvox.Error) as e:
        dacvox.Blob.load(str(path))
    assert isinstance(e.value, (dacvox.ChecksumError, dacvox.InvalidBlobError))


def test_argument_checks():
    with pytest.raises(ValueError, match="colour index 0"):
        dacvox.from_voxels(np.array([[0, 0, 0, 0]]))
    with pytest.raises(ValueError, match="colour index 256"):
        dacvox.from_voxels(np.array([[0, 0, 0, 256]]))
    with pytest.raises(TypeError, match="integer dtype"):
        dacvox.from_voxels(np.zeros((3, 4), np.float32))
    with pytest.raises(ValueError, match="shape"):
        dacvox.from_voxels(np.zeros((3, 5), np.int32))
    with pytest.raises(ValueError, match="int32"):
        dacvox.from_voxels(np.array([[2**40, 0, 0, 1]]))
    with pytest.raises(ValueError, match="palette"):
        dacvox.from_voxels(np.array([[0, 0, 0, 1]]), palette=np.zeros((255, 4), np.uint8))
    with pytest.raises(ValueError, match="unknown kind"):
        dacvox.generate("cube")
    blob = dacvox.build(dacvox.generate("menger", level=1))
    with pytest.raises(ValueError, match="leaf"):
        dacvox.build(dacvox.generate("menger", level=1), leaf=3)
    with pytest.raises(TypeError):
        blob.lookup(np.zeros((2, 3), np.float64))
    with pytest.raises(ValueError):
        blob.lookup(np.zeros((2, 2), np.int32))
    with pytest.raises(TypeError):
        blob.trace(np.array([["a", "b", "c"]]), np.zeros((1, 3), np.float32))
    with pytest.raises(ValueError, match="same number of rows"):
        blob.trace(np.zeros((2, 3), np.float32), np.zeros((1, 3), np.float32))
    with pytest.raises(dacvox.InvalidArgumentError):
        blob.render(0, 10)
    with pytest.raises(ValueError):
        blob.render(8, 8, eye=(0, 0, 0), target=(0, 0, 0))
    # Non-contiguous inputs are accepted (copied): same answers.
    cells = np.asfortranarray(blob.voxels()[:, :3])
    assert (blob.lookup(cells) > 0).all()


def test_limits():
    with pytest.raises(dacvox.LimitError):
        dacvox.generate("sphere", size=64, max_voxels=100)
    blob = dacvox.build(dacvox.generate("sphere", size=16))
    with pytest.raises(dacvox.LimitError):
        blob.voxels(max_voxels=10)
