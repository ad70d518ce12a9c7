#!/usr/bin/env python3
"""Writes the seed corpus of the .vox reader's fuzzer (tests/fuzz/corpus/vox/seed_*.vox):
small hand-made files that reach every chunk kind and scene-graph feature, a few KB in all.
Regression inputs found by the fuzzer live beside them (crash-*, named by libFuzzer).
Usage: tools/fuzz_seeds.py [OUTPUT_DIR]"""
import os
import struct
import sys


def i32(v):
    return struct.pack('<i', v)


def u32(v):
    return struct.pack('<I', v)


def string(s):
    b = s.encode()
    return u32(len(b)) + b


def dict_(pairs):
    return u32(len(pairs)) + b''.join(string(k) + string(v) for k, v in pairs)


def chunk(cid, content=b'', children=b''):
    return cid.encode() + u32(len(content)) + u32(len(children)) + content + children


def vox(version, chunks):
    return b'VOX ' + u32(version) + chunk('MAIN', b'', b''.join(chunks))


def model(size, voxels):
    return [chunk('SIZE', b''.join(u32(s) for s in size)),
            chunk('XYZI', u32(len(voxels)) + b''.join(bytes(v) for v in voxels))]


def trn(nid, child, layer=-1, attrs=(), frames=({},)):
    body = i32(nid) + dict_(list(attrs)) + i32(child) + i32(-1) + i32(layer) + u32(len(frames))
    body += b''.join(dict_(list(f.items())) for f in frames)
    return chunk('nTRN', body)


def grp(nid, kids):
    return chunk('nGRP', i32(nid) + dict_([]) + u32(len(kids)) + b''.join(i32(k) for k in kids))


def shp(nid, models):
    return chunk('nSHP', i32(nid) + dict_([]) + u32(len(models)) +
                 b''.join(i32(m) + dict_([('_f', str(f))] if f is not None else []) for m, f in models))


def seeds():
    cube = [(x, y, z, 1 + x + 2 * y + 4 * z) for x in range(2) for y in range(2) for z in range(2)]
    odd = [(0, 0, 0, 5), (2, 1, 0, 6), (1, 2, 2, 7), (2, 2, 2, 0), (0, 0, 0, 9)]
    rgba = bytes((k * 3) & 255 for k in range(1024))
    yield 'single', vox(150, model((2, 2, 2), cube))
    yield 'rgba1020', vox(150, model((3, 3, 3), odd) + [chunk('RGBA', rgba[:1020])])
    yield 'pack', vox(150, [chunk('PACK', u32(3))] + model((1, 1, 1), [(0, 0, 0, 1)]) +
                      model((2, 1, 1), [(1, 0, 0, 2)]) + model((1, 1, 3), [(0, 0, 2, 3)]))
    graph = [trn(0, 1), grp(1, [2, 4, 6]),
             trn(2, 3, 0, [('_name', 'a')], [{'_r': '20', '_t': '3 -2 1'}]), shp(3, [(0, None)]),
             trn(4, 3, 1, [('_hidden', '1')], [{'_r': '40', '_t': '-5 0 0'}]),
             trn(6, 7, 0, [], [{'_t': '0 0 9'}]), grp(7, [8]),
             trn(8, 9, 0, [], [{'_r': '98', '_t': '1 1 1', '_f': '0'}, {'_r': '4', '_t': '2 2 2', '_f': '3'}]),
             shp(9, [(1, 0), (0, 2)])]
    layers = [chunk('LAYR', i32(0) + dict_([('_name', 'base')]) + i32(-1)),
              chunk('LAYR', i32(1) + dict_([('_hidden', '1'), ('_color', '255 0 0')]) + i32(-1))]
    mats = [chunk('MATL', i32(1) + dict_([('_type', '_metal'), ('_rough', '0.25'), ('_ior', '1.5e0')])),
            chunk('MATL', i32(256) + dict_([('_type', '_emit'), ('_emit', '3')])),
            chunk('MATT', i32(2) + i32(1) + struct.pack('<f', 0.5) + u32(0x8e) +
                  b''.join(struct.pack('<f', v) for v in (0.1, 0.5, 0.3, 0.3)))]
    extra = [chunk('IMAP', bytes(range(255, -1, -1))), chunk('NOTE', u32(2) + string('red') + string('')),
             chunk('rOBJ', dict_([('_type', '_bg')])), chunk('rCAM', i32(0) + dict_([('_mode', 'pers')])),
             chunk('RGBA', rgba), chunk('META', dict_([('_anim_range', '0 30')]))]
    body = model((2, 2, 2), cube) + model((3, 3, 3), odd) + graph + layers + mats + extra
    yield 'graph200', vox(200, body)
    yield 'graph150', vox(150, body)
    yield 'cycle', vox(200, model((1, 1, 1), [(0, 0, 0, 1)]) + [trn(0, 1), grp(1, [2]), trn(2, 1)])
    yield 'dup_ids', vox(200, model((1, 1, 1), [(0, 0, 0, 1)]) + [trn(0, 0), trn(0, 0), trn(0, 0)])
    yield 'diamond', vox(200, model((1, 1, 1), [(0, 0, 0, 1)]) +
                         [trn(0, 1), grp(1, [2, 3]), trn(2, 4), trn(3, 4), grp(4, [5, 6]), trn(5, 7), trn(6, 7),
                          shp(7, [(0, None)])])
    yield 'tdcz', vox(150, [chunk('TDCZ', u32(8) + b'\x78\x9c\x03\x00\x00\x00\x00\x01')])
    yield 'slab6', u32(2) + u32(2) + u32(2) + bytes(8) + bytes(768)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', 'tests', 'fuzz',
                                                             'corpus', 'vox')
    os.makedirs(out, exist_ok=True)
    for name, data in seeds():
        with open(os.path.join(out, 'seed_%s.vox' % name), 'wb') as f:
            f.write(data)


if __name__ == '__main__':
    main()
