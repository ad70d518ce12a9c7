"""The blob's words as numpy: zero-copy, read-only, uint32, the file's bytes."""

import numpy as np

import dacvox


def test_numpy_view_is_zero_copy_and_read_only(tmp_path):
    blob = dacvox.build(dacvox.generate("terrain", size=32))
    a = np.asarray(blob)
    w = blob.words
    assert a.dtype == np.uint32 and w.dtype == np.uint32
    assert len(a) == len(w) == blob.nbytes // 4 == len(blob)
    assert a.__array_interface__["data"][0] == w.__array_interface__["data"][0]
    assert np.shares_memory(a, w)
    assert not a.flags.writeable and not w.flags.writeable
    try:
        w[0] = 0
        raise AssertionError("the view must be read-only")
    except ValueError:
        pass
    assert memoryview(blob).readonly and memoryview(blob).format == "I"
    path = tmp_path / "t.dacvox"
    blob.save(str(path))
    assert np.array_equal(np.fromfile(path, dtype="<u4"), w)
    assert path.read_bytes() == bytes(blob) == w.astype("<u4").tobytes()


def test_view_keeps_the_blob_alive():
    w = dacvox.build(dacvox.generate("menger", level=2)).words
    import gc

    gc.collect()
    again = dacvox.Blob.from_bytes(w.tobytes())
    assert np.array_equal(again.words, w)
    again.validate()
