/* The builder core: leaf records from voxel lists, dense cells and boxes; the Morton-order
 * reducer that hash-conses each completed node into its level's table; cubes of one colour;
 * and the voxel-stream build (one cube holding every voxel). */
#include "dag.h"
#include "morton.h"

#include <string.h>

#define DV_LEAF_MEMO_BITS 12u
#define DV_LEAF_MEMO_SIZE (1u << DV_LEAF_MEMO_BITS)

dacvox_status dv_build_init(dv_build *b, dv_dag *dag)
{
    uint32_t d, depths;
    memset(b, 0, sizeof *b);
    b->dag = dag;
    b->a = &dag->meter.a;
    b->levels = dag->levels;
    b->leaf_log2 = dag->leaf_log2;
    b->leaf_depth = dag->inner_levels;
    b->leaf_words = (dag->leaf_bytes + 3) / 4;
    depths = b->leaf_depth + 1;
    b->tables = (dv_node_table *)dv_alloc_array(b->a, depths, sizeof *b->tables);
    if (b->tables)
        for (d = 0; d < depths; d++) dv_node_table_init(&b->tables[d], b->a);
    b->full = (uint32_t *)dv_alloc_array(b->a, (size_t)depths * 256, sizeof(uint32_t));
    if (b->leaf_words <= 2) {
        b->memo_key = (uint64_t *)dv_calloc_array(b->a, DV_LEAF_MEMO_SIZE, sizeof(uint64_t));
        b->memo_id = (uint32_t *)dv_alloc_array(b->a, DV_LEAF_MEMO_SIZE, sizeof(uint32_t));
    }
    if (!b->tables || !b->full || (b->leaf_words <= 2 && (!b->memo_key || !b->memo_id))) {
        dv_build_free(b);
        return DACVOX_ERROR_OUT_OF_MEMORY;
    }
    memset(b->full, 0xFF, (size_t)depths * 256 * sizeof(uint32_t));
    return DACVOX_OK;
}

void dv_build_free(dv_build *b)
{
    uint32_t d;
    if (b->tables)
        for (d = 0; d <= b->leaf_depth; d++) dv_node_table_free(&b->tables[d]);
    dv_free(b->a, b->tables);
    dv_free(b->a, b->full);
    dv_free(b->a, b->memo_key);
    dv_free(b->a, b->memo_id);
    b->tables = NULL;
    b->full = NULL;
    b->memo_key = NULL;
    b->memo_id = NULL;
}

dacvox_status dv_build_report(const dv_build *b, dacvox_status status, dacvox_error *err, const char *where)
{
    if (status == DACVOX_ERROR_LIMIT && b->overflow)
        return dv_error(err, status, where, DACVOX_NO_OFFSET,
                        "a DAG level would need more than 2^32 - 2 nodes or pointers");
    return dv_meter_status(&b->dag->meter, status, err, where);
}

static dacvox_status intern(dv_build *b, uint32_t depth, const uint32_t *key, uint32_t n, uint32_t *id)
{
    dacvox_status s = dv_node_table_intern(&b->tables[depth], key, n, id);
    if (s == DACVOX_ERROR_LIMIT) b->overflow = 1;
    return s;
}

/* ---- leaf records ---- */

/* Bit / byte index x + 4y + 16z of the cell at Morton index m (6 bits) inside a 4^3 leaf. */
static inline uint32_t morton6_to_linear(uint32_t m)
{
    uint32_t x = (m & 1u) | ((m >> 2) & 2u);
    uint32_t y = ((m >> 1) & 1u) | ((m >> 3) & 2u);
    uint32_t z = ((m >> 2) & 1u) | ((m >> 4) & 2u);
    return x + 4u * y + 16u * z;
}

/* Sets the cell at Morton index m inside the leaf to colour c (nonzero). */
static inline void leaf_set(const dv_build *b, uint32_t *rec, uint32_t m, uint32_t c)
{
    uint32_t idx = b->leaf_log2 == 2 ? morton6_to_linear(m) : m;
    if (b->dag->geometry_only) {
        rec[idx >> 5] |= 1u << (idx & 31u);
    } else {
        uint32_t sh = (idx & 3u) * 8u;
        rec[idx >> 2] = (rec[idx >> 2] & ~(0xFFu << sh)) | (c << sh);
    }
}

/* The leaf of cells p[x + y * sy + z * sz]; returns 0 when it is empty. */
static int leaf_from_dense(const dv_build *b, const uint8_t *p, size_t sy, size_t sz, uint32_t *rec)
{
    int geo = b->dag->geometry_only;
    uint32_t x, y, z;
    if (b->leaf_log2 == 0) {
        rec[0] = geo ? (uint32_t)(p[0] != 0) : p[0];
        return rec[0] != 0;
    }
    if (b->leaf_log2 == 1) {
        const uint8_t *q = p + sz;
        if (geo) {
            rec[0] = (uint32_t)(p[0] != 0) | (uint32_t)(p[1] != 0) << 1 | (uint32_t)(p[sy] != 0) << 2 |
                     (uint32_t)(p[sy + 1] != 0) << 3 | (uint32_t)(q[0] != 0) << 4 | (uint32_t)(q[1] != 0) << 5 |
                     (uint32_t)(q[sy] != 0) << 6 | (uint32_t)(q[sy + 1] != 0) << 7;
            return rec[0] != 0;
        }
        rec[0] = (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[sy] << 16 | (uint32_t)p[sy + 1] << 24;
        rec[1] = (uint32_t)q[0] | (uint32_t)q[1] << 8 | (uint32_t)q[sy] << 16 | (uint32_t)q[sy + 1] << 24;
        return (rec[0] | rec[1]) != 0;
    }
    if (geo) {
        rec[0] = rec[1] = 0;
        for (z = 0; z < 4; z++)
            for (y = 0; y < 4; y++)
                for (x = 0; x < 4; x++)
                    if (p[x + y * sy + z * sz]) {
                        uint32_t bit = x + 4u * y + 16u * z;
                        rec[bit >> 5] |= 1u << (bit & 31u);
                    }
        return (rec[0] | rec[1]) != 0;
    } else {
        uint32_t any = 0;
        for (z = 0; z < 4; z++)
            for (y = 0; y < 4; y++) {
                rec[4 * z + y] = dv_load_le32(p + y * sy + z * sz);
                any |= rec[4 * z + y];
            }
        return any != 0;
    }
}

/* The leaf with every cell of colour c (geometry mode: all occupied). */
static void leaf_uniform(const dv_build *b, uint32_t c, uint32_t *rec)
{
    uint32_t i;
    if (b->dag->geometry_only) {
        uint32_t cells = 1u << (3 * b->leaf_log2);
        for (i = 0; i < b->leaf_words; i++) rec[i] = cells >= 32 ? 0xFFFFFFFFu : (1u << cells) - 1u;
    } else {
        uint32_t w = b->leaf_log2 == 0 ? c : c * 0x01010101u;
        for (i = 0; i < b->leaf_words; i++) rec[i] = w;
    }
}

/* Colour of a uniform leaf record, or 0 when its cells differ (geometry mode: 1 when full). */
static uint32_t leaf_uniform_colour(const dv_build *b, const uint32_t *rec)
{
    uint32_t full[DV_LEAF_MAX_WORDS], c, i;
    if (b->dag->geometry_only) {
        c = 1;
    } else {
        c = rec[0] & 0xFFu;
        if (c == 0) return 0;
    }
    leaf_uniform(b, c, full);
    for (i = 0; i < b->leaf_words; i++)
        if (rec[i] != full[i]) return 0;
    return c;
}

/* Interns a leaf of at most 64 bits through the memo: a hit costs one probe of a small array. */
static inline dacvox_status small_leaf_id(dv_build *b, uint64_t key, uint32_t *id)
{
    size_t at = (size_t)((key * 0x9E3779B97F4A7C15ull) >> (64 - DV_LEAF_MEMO_BITS));
    uint32_t rec[2];
    dacvox_status s;
    if (b->memo_key[at] == key) {
        *id = b->memo_id[at];
        return DACVOX_OK;
    }
    rec[0] = (uint32_t)key;
    rec[1] = (uint32_t)(key >> 32);
    s = intern(b, b->leaf_depth, rec, b->leaf_words, id);
    if (s == DACVOX_OK) {
        b->memo_key[at] = key;
        b->memo_id[at] = *id;
    }
    return s;
}

/* Interns a non-empty leaf: small ones through the memo, uniform large ones through the cache of
 * cubes of one colour, the rest through the hash table. */
static dacvox_status leaf_id(dv_build *b, const uint32_t *rec, uint32_t *id)
{
    uint32_t c;
    if (b->memo_key) return small_leaf_id(b, rec[0] | (b->leaf_words == 2 ? (uint64_t)rec[1] << 32 : 0), id);
    c = leaf_uniform_colour(b, rec);
    uint32_t *slot = c ? &b->full[(size_t)b->leaf_depth * 256 + c] : NULL;
    dacvox_status s;
    if (slot && *slot != DV_NONE) {
        *id = *slot;
        return DACVOX_OK;
    }
    s = intern(b, b->leaf_depth, rec, b->leaf_words, id);
    if (s == DACVOX_OK && slot) *slot = *id;
    return s;
}

dacvox_status dv_build_full(dv_build *b, uint32_t top, uint8_t fill, uint32_t *id)
{
    uint32_t c = b->dag->geometry_only ? 1u : fill, d = b->leaf_depth + 1;
    while (d-- > top) {
        uint32_t *slot = &b->full[(size_t)d * 256 + c];
        if (*slot == DV_NONE) {
            uint32_t key[DV_LEAF_MAX_WORDS > 9 ? DV_LEAF_MAX_WORDS : 9], i;
            dacvox_status s;
            if (d == b->leaf_depth) {
                leaf_uniform(b, c, key);
                s = intern(b, d, key, b->leaf_words, slot);
            } else {
                key[0] = 0xFFu;
                for (i = 1; i <= 8; i++) key[i] = b->full[(size_t)(d + 1) * 256 + c];
                s = intern(b, d, key, 9, slot);
            }
            if (s != DACVOX_OK) {
                *slot = DV_NONE;
                return s;
            }
        }
    }
    *id = b->full[(size_t)top * 256 + c];
    return DACVOX_OK;
}

/* ---- the reducer ---- */

void dv_reducer_begin(dv_reducer *r, dv_build *b, uint32_t top, uint32_t item_depth)
{
    uint32_t d;
    r->b = b;
    r->top = top;
    r->item_depth = item_depth;
    r->has_root = 0;
    r->root = DV_NONE;
    for (d = top; d < item_depth; d++) r->pending[d].mask = 0;
}

static dacvox_status reducer_put(dv_reducer *r, uint32_t depth, uint64_t code, uint32_t id);

/* Completes the node pending at depth d and hands it to its parent. */
static dacvox_status reducer_flush(dv_reducer *r, uint32_t d)
{
    dv_reducer_pending *p = &r->pending[d];
    uint32_t key[9], n = 1, c, id;
    dacvox_status s;
    key[0] = p->mask;
    for (c = 0; c < 8; c++)
        if (p->mask >> c & 1u) key[n++] = p->child[c];
    p->mask = 0;
    s = intern(r->b, d, key, n, &id);
    if (s != DACVOX_OK) return s;
    return reducer_put(r, d, p->prefix, id);
}

static dacvox_status reducer_put(dv_reducer *r, uint32_t depth, uint64_t code, uint32_t id)
{
    dv_reducer_pending *p;
    uint32_t slot;
    if (depth == r->top) {
        if (r->has_root) return DACVOX_ERROR_INTERNAL; /* two items for one cube */
        r->has_root = 1;
        r->root = id;
        return DACVOX_OK;
    }
    p = &r->pending[depth - 1];
    if (p->mask && p->prefix != code >> 3) {
        dacvox_status s = reducer_flush(r, depth - 1);
        if (s != DACVOX_OK) return s;
    }
    if (!p->mask) p->prefix = code >> 3;
    slot = (uint32_t)(code & 7u);
    p->mask |= 1u << slot;
    p->child[slot] = id;
    return DACVOX_OK;
}

dacvox_status dv_reducer_add(dv_reducer *r, uint64_t code, uint32_t id)
{
    return reducer_put(r, r->item_depth, code, id);
}

dacvox_status dv_reducer_end(dv_reducer *r)
{
    uint32_t d = r->item_depth;
    while (d-- > r->top) {
        if (r->pending[d].mask) {
            dacvox_status s = reducer_flush(r, d);
            if (s != DACVOX_OK) return s;
        }
    }
    return DACVOX_OK;
}

/* ---- cubes from cells, boxes and voxel lists ---- */

dacvox_status dv_build_dense(dv_build *b, uint32_t top, const uint8_t *cells, size_t stride_y, size_t stride_z,
                             int *has, uint32_t *id)
{
    uint32_t l = b->leaf_log2, blocks_log2 = b->levels - top - l, rec[DV_LEAF_MAX_WORDS];
    uint64_t m, blocks = (uint64_t)1 << (3 * blocks_log2);
    dv_reducer r;
    dacvox_status s;

    dv_reducer_begin(&r, b, top, b->leaf_depth);
    for (m = 0; m < blocks; m++) {
        uint32_t bx, by, bz, leaf;
        const uint8_t *p;
        dv_morton_decode3(m, &bx, &by, &bz);
        p = cells + ((size_t)bx << l) + ((size_t)by << l) * stride_y + ((size_t)bz << l) * stride_z;
        if (l == 1 && !b->dag->geometry_only) {
            /* The default kind, 2^3 colour leaves: four 2-byte rows into one 64-bit word. */
            const uint8_t *q = p + stride_z;
            uint64_t bits = (uint64_t)p[0] | (uint64_t)p[1] << 8 | (uint64_t)p[stride_y] << 16 |
                            (uint64_t)p[stride_y + 1] << 24 | (uint64_t)q[0] << 32 | (uint64_t)q[1] << 40 |
                            (uint64_t)q[stride_y] << 48 | (uint64_t)q[stride_y + 1] << 56;
            if (!bits) continue;
            s = small_leaf_id(b, bits, &leaf);
        } else {
            if (!leaf_from_dense(b, p, stride_y, stride_z, rec)) continue;
            s = leaf_id(b, rec, &leaf);
        }
        if (s == DACVOX_OK) s = dv_reducer_add(&r, m, leaf);
        if (s != DACVOX_OK) return s;
    }
    s = dv_reducer_end(&r);
    if (s != DACVOX_OK) return s;
    *has = r.has_root;
    *id = r.root;
    return DACVOX_OK;
}

/* The part of the box in the node at depth d whose minimum corner is (x, y, z) (cube-relative). */
static dacvox_status box_node(dv_build *b, uint32_t d, uint32_t x, uint32_t y, uint32_t z, const uint32_t lo[3],
                              const uint32_t hi[3], uint8_t fill, int *has, uint32_t *id)
{
    uint32_t side = 1u << (b->levels - d), last = side - 1u;
    uint32_t key[9], n = 1, c;
    dacvox_status s;

    *has = 0;
    if (x > hi[0] || y > hi[1] || z > hi[2] || x + last < lo[0] || y + last < lo[1] || z + last < lo[2])
        return DACVOX_OK;
    if (x >= lo[0] && y >= lo[1] && z >= lo[2] && x + last <= hi[0] && y + last <= hi[1] && z + last <= hi[2]) {
        *has = 1;
        return dv_build_full(b, d, fill, id);
    }
    if (d == b->leaf_depth) {
        uint8_t cells[64];
        uint32_t rec[DV_LEAF_MAX_WORDS], cx, cy, cz;
        for (cz = 0; cz < side; cz++)
            for (cy = 0; cy < side; cy++)
                for (cx = 0; cx < side; cx++) {
                    int in = x + cx >= lo[0] && x + cx <= hi[0] && y + cy >= lo[1] && y + cy <= hi[1] &&
                             z + cz >= lo[2] && z + cz <= hi[2];
                    cells[cx + side * (cy + side * cz)] = in ? fill : 0;
                }
        *has = leaf_from_dense(b, cells, side, (size_t)side * side, rec);
        return *has ? leaf_id(b, rec, id) : DACVOX_OK;
    }
    key[0] = 0;
    for (c = 0; c < 8; c++) {
        uint32_t h = side / 2, cid;
        int child;
        s = box_node(b, d + 1, x + (c & 1u) * h, y + (c >> 1 & 1u) * h, z + (c >> 2 & 1u) * h, lo, hi, fill,
                     &child, &cid);
        if (s != DACVOX_OK) return s;
        if (child) {
            key[0] |= 1u << c;
            key[n++] = cid;
        }
    }
    if (!key[0]) return DACVOX_OK;
    *has = 1;
    return intern(b, d, key, n, id);
}

dacvox_status dv_build_box(dv_build *b, uint32_t top, const uint32_t lo[3], const uint32_t hi[3], uint8_t fill,
                           int *has, uint32_t *id)
{
    return box_node(b, top, 0, 0, 0, lo, hi, fill, has, id);
}

/* Nonzero bytes of a word: fold each byte onto its low bit, then one multiply adds the four bits
 * into the top byte (no popcount instruction needed). */
static inline uint32_t bytes_set(uint32_t w)
{
    w |= w >> 4;
    w |= w >> 2;
    w |= w >> 1;
    return ((w & 0x01010101u) * 0x01010101u) >> 24;
}

/* Occupied cells of a leaf record. */
static uint32_t leaf_cells(const dv_build *b, const uint32_t *rec)
{
    uint32_t i, n = 0;
    for (i = 0; i < b->leaf_words; i++) n += b->dag->geometry_only ? dv_popcount32(rec[i]) : bytes_set(rec[i]);
    return n;
}

/* Builds the leaves of a run of sort keys, sorted by leaf, and feeds them to the reducer; adds the
 * distinct cells to *cells. A key is the cell's Morton code, with the palette index packed below it
 * when both fit 64 bits (packed), else the index comes from cs. */
static dacvox_status reduce_run(dv_build *b, dv_reducer *r, const uint64_t *k, const uint32_t *cs, size_t n, int packed,
                                uint64_t *cells)
{
    unsigned low = packed ? 8u : 0u;
    uint32_t shift = 3 * b->leaf_log2, rec[DV_LEAF_MAX_WORDS];
    uint64_t cell_mask = ((uint64_t)1 << shift) - 1;
    size_t i;
    if (packed && b->leaf_log2 == 1 && !b->dag->geometry_only) {
        /* The default kind, 2^3 colour leaves: the leaf is one 64-bit word, byte = Morton cell. */
        uint32_t *full = &b->full[(size_t)b->leaf_depth * 256];
        for (i = 0; i < n;) {
            uint64_t leaf = k[i] >> 11, bits = 0;
            uint32_t lid, c;
            dacvox_status s;
            do {
                uint32_t sh = (uint32_t)(k[i] >> 5) & 56u; /* 8 * cell */
                bits = (bits & ~((uint64_t)0xFF << sh)) | (k[i] & 0xFFu) << sh;
                i++;
            } while (i < n && (k[i] >> 11) == leaf);
            c = (uint32_t)(bits & 0xFFu);
            *cells += bytes_set((uint32_t)bits) + bytes_set((uint32_t)(bits >> 32));
            if (c && bits == c * 0x0101010101010101ull && full[c] != DV_NONE) {
                lid = full[c];
            } else {
                rec[0] = (uint32_t)bits;
                rec[1] = (uint32_t)(bits >> 32);
                s = leaf_id(b, rec, &lid);
                if (s != DACVOX_OK) return s;
            }
            s = dv_reducer_add(r, leaf, lid);
            if (s != DACVOX_OK) return s;
        }
        return DACVOX_OK;
    }
    for (i = 0; i < n;) {
        uint64_t leaf = (k[i] >> low) >> shift;
        uint32_t lid;
        dacvox_status s;
        memset(rec, 0, b->leaf_words * sizeof(uint32_t));
        do {
            uint64_t code = k[i] >> low;
            uint32_t c = packed ? (uint32_t)(k[i] & 0xFFu) : cs[i];
            leaf_set(b, rec, (uint32_t)(code & cell_mask), c);
            i++;
        } while (i < n && ((k[i] >> low) >> shift) == leaf);
        *cells += leaf_cells(b, rec);
        s = leaf_id(b, rec, &lid);
        if (s == DACVOX_OK) s = dv_reducer_add(r, leaf, lid);
        if (s != DACVOX_OK) return s;
    }
    return DACVOX_OK;
}

static int inside(const dacvox_voxel *v, const int64_t lo[3], const int64_t hi[3])
{
    return v->x >= lo[0] && v->x <= hi[0] && v->y >= lo[1] && v->y <= hi[1] && v->z >= lo[2] && v->z <= hi[2];
}

static inline uint64_t voxel_code(const dacvox_voxel *v, const int64_t corner[3])
{
    return dv_morton_encode3((uint32_t)(v->x - corner[0]), (uint32_t)(v->y - corner[1]), (uint32_t)(v->z - corner[2]));
}

/* The bucket of a voxel: its code's bits [m, m + 11), with m = 3q + rem: the Morton code of the
 * coordinates shifted right by q (at most 5 bits each below the top of the cube), shifted by rem.
 * Cheaper than the whole code, and equal to code >> m, so buckets follow Morton order. */
static inline size_t bucket_of(const dacvox_voxel *p, const int64_t corner[3], unsigned m)
{
    const unsigned q = m / 3, rem = m % 3;
    uint32_t bits = dv_morton_spread8[((uint32_t)(p->x - corner[0]) >> q) & 31u] |
                    dv_morton_spread8[((uint32_t)(p->y - corner[1]) >> q) & 31u] << 1 |
                    dv_morton_spread8[((uint32_t)(p->z - corner[2]) >> q) & 31u] << 2;
    return (bits >> rem) & ((1u << DV_RADIX_PARTITION_BITS) - 1u);
}

/* Below this many voxels one plain radix sort is as good as bucketing first. */
#define DV_BUCKET_MIN_VOXELS 65536u

/* Reduces the kept voxels (those of v[0, n) inside [keep_lo, keep_hi], a box in the cube at depth
 * top whose minimum corner is corner; all valid) into the cube's node. Sorting is by leaf and
 * stable, so cells of a leaf keep their input order and the last voxel of a cell wins. Large
 * inputs go to buckets by the top bits of their code straight from the input (no second array
 * of all keys), then each bucket is sorted in a small scratch and reduced while in cache. */
static dacvox_status reduce_voxels(dv_build *b, uint32_t top, const int64_t corner[3], const int64_t keep_lo[3],
                                   const int64_t keep_hi[3], const dacvox_voxel *v, size_t n, size_t kept, int *has,
                                   uint32_t *id, uint64_t *cells)
{
    const int packed = 3 * (b->levels - top) + 8 <= 64;
    const unsigned low = packed ? 8u : 0u, lo = low + 3 * b->leaf_log2;
    const uint64_t far = dv_morton_encode3((uint32_t)(keep_hi[0] - corner[0]), (uint32_t)(keep_hi[1] - corner[1]),
                                           (uint32_t)(keep_hi[2] - corner[2]));
    /* No code has a bit above far's highest: that coordinate's top bit is the highest there is. */
    unsigned hi = low + dv_bit_width64(far);
    const int all = kept == n; /* every voxel is inside: skip the checks */
    int bucketed;
    size_t nbuckets = (size_t)1 << DV_RADIX_PARTITION_BITS, at[(1u << DV_RADIX_PARTITION_BITS) + 1];
    size_t i, d, scratch_n = kept;
    unsigned mid;
    uint64_t *keys = NULL, *scratch = NULL;
    uint32_t *sat = NULL, *sat_scratch = NULL;
    dv_reducer r;
    dacvox_status s = DACVOX_OK;

    if (hi < lo) hi = lo;
    bucketed = kept >= DV_BUCKET_MIN_VOXELS && hi - lo > DV_RADIX_PARTITION_BITS;
    mid = bucketed ? hi - DV_RADIX_PARTITION_BITS : hi;
    memset(at, 0, sizeof at);
    if (bucketed) {
        for (i = 0; i < n; i++)
            if (all || inside(&v[i], keep_lo, keep_hi)) at[bucket_of(&v[i], corner, mid - low) + 1]++;
        for (d = 0, scratch_n = 0; d < nbuckets; d++) {
            if (at[d + 1] > scratch_n) scratch_n = at[d + 1];
            at[d + 1] += at[d];
        }
    }
    keys = (uint64_t *)dv_alloc_array(b->a, kept, sizeof(uint64_t));
    scratch = (uint64_t *)dv_alloc_array(b->a, scratch_n, sizeof(uint64_t));
    if (!packed) {
        sat = (uint32_t *)dv_alloc_array(b->a, kept, sizeof(uint32_t));
        sat_scratch = (uint32_t *)dv_alloc_array(b->a, scratch_n, sizeof(uint32_t));
    }
    if (!keys || !scratch || (!packed && (!sat || !sat_scratch))) {
        s = DACVOX_ERROR_OUT_OF_MEMORY;
        goto done;
    }
    {
        size_t next[(1u << DV_RADIX_PARTITION_BITS) + 1];
        memcpy(next, at, sizeof next);
        for (i = 0; i < n; i++) {
            uint64_t code, key;
            size_t to;
            if (!all && !inside(&v[i], keep_lo, keep_hi)) continue;
            code = voxel_code(&v[i], corner);
            key = packed ? code << 8 | v[i].c : code;
            /* The same function as the histogram: every bucket gets exactly its count. */
            to = next[bucketed ? bucket_of(&v[i], corner, mid - low) : 0]++;
            keys[to] = key;
            if (!packed) sat[to] = v[i].c;
        }
    }
    if (!bucketed) at[1] = kept;
    dv_reducer_begin(&r, b, top, b->leaf_depth);
    for (d = 0; d < (bucketed ? nbuckets : 1) && s == DACVOX_OK; d++) {
        size_t from = at[d], len = at[d + 1] - from;
        uint32_t *bsat = sat ? sat + from : NULL;
        int in_scratch;
        if (!len) continue;
        in_scratch = dv_radix_sort_u64(keys + from, scratch, bsat, sat_scratch, len, lo, mid);
        s = reduce_run(b, &r, in_scratch ? scratch : keys + from, in_scratch ? sat_scratch : bsat, len, packed, cells);
    }
    if (s == DACVOX_OK) s = dv_reducer_end(&r);
    if (s == DACVOX_OK) {
        *has = r.has_root;
        *id = r.root;
    }
done:
    dv_free(b->a, keys);
    dv_free(b->a, scratch);
    dv_free(b->a, sat);
    dv_free(b->a, sat_scratch);
    return s;
}

dacvox_status dv_build_sparse(dv_build *b, uint32_t top, const int64_t corner[3], const int64_t allow_lo[3],
                              const int64_t allow_hi[3], const int64_t keep_lo[3], const int64_t keep_hi[3],
                              const dacvox_voxel *voxels, size_t count, int *has, uint32_t *id,
                              dacvox_error *err)
{
    size_t i, kept = 0;
    uint64_t cells = 0; /* the brick builder counts from the finished structure */

    *has = 0;
    for (i = 0; i < count; i++) {
        const dacvox_voxel *v = &voxels[i];
        if (v->c == 0)
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "voxels", DACVOX_NO_OFFSET,
                            "voxel %lu at (%ld, %ld, %ld) has palette index 0 (empty)", (unsigned long)i,
                            (long)v->x, (long)v->y, (long)v->z);
        if (!inside(v, allow_lo, allow_hi))
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "voxels", DACVOX_NO_OFFSET,
                            "voxel %lu at (%ld, %ld, %ld) lies outside its brick [%lld..%lld, %lld..%lld, %lld..%lld]",
                            (unsigned long)i, (long)v->x, (long)v->y, (long)v->z, (long long)allow_lo[0],
                            (long long)allow_hi[0], (long long)allow_lo[1], (long long)allow_hi[1],
                            (long long)allow_lo[2], (long long)allow_hi[2]);
        kept += inside(v, keep_lo, keep_hi);
    }
    if (kept == 0) return DACVOX_OK;
    return reduce_voxels(b, top, corner, keep_lo, keep_hi, voxels, count, kept, has, id, &cells);
}

/* ---- the voxel-stream build ---- */

dacvox_status dacvox_dag_build_voxels(const dacvox_voxel *voxels, size_t count, const dacvox_build_options *options,
                                      dacvox_dag **out, dacvox_error *err)
{
    int64_t lo[3], hi[3];
    uint64_t largest = 0;
    dv_dag *dag;
    dv_build b;
    uint32_t root = 0;
    int has = 0, axis;
    size_t i;
    dacvox_status s;

    if (!out) return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "build", DACVOX_NO_OFFSET, "dag is NULL");
    *out = NULL;
    if (!voxels && count)
        return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "build", DACVOX_NO_OFFSET,
                        "voxels is NULL but count is %lu", (unsigned long)count);
    s = dv_dag_create(options, &dag, err);
    if (s != DACVOX_OK) return s;
    if (count == 0) {
        dag->build_peak = dag->meter.peak;
        *out = dag;
        return DACVOX_OK;
    }

    {
        int32_t x0 = voxels[0].x, x1 = x0, y0 = voxels[0].y, y1 = y0, z0 = voxels[0].z, z1 = z0;
        size_t zero = count;
        for (i = 0; i < count; i++) {
            const dacvox_voxel *v = &voxels[i];
            x0 = v->x < x0 ? v->x : x0;
            x1 = v->x > x1 ? v->x : x1;
            y0 = v->y < y0 ? v->y : y0;
            y1 = v->y > y1 ? v->y : y1;
            z0 = v->z < z0 ? v->z : z0;
            z1 = v->z > z1 ? v->z : z1;
            if (v->c == 0 && zero == count) zero = i;
        }
        if (zero != count) {
            dacvox_dag_destroy(dag);
            return dv_error(err, DACVOX_ERROR_INVALID_ARGUMENT, "voxels", DACVOX_NO_OFFSET,
                            "voxel %lu at (%ld, %ld, %ld) has palette index 0 (empty)", (unsigned long)zero,
                            (long)voxels[zero].x, (long)voxels[zero].y, (long)voxels[zero].z);
        }
        lo[0] = x0, lo[1] = y0, lo[2] = z0;
        hi[0] = x1, hi[1] = y1, hi[2] = z1;
    }
    for (axis = 0; axis < 3; axis++) {
        uint64_t side = (uint64_t)(hi[axis] - lo[axis]) + 1;
        if (side > largest) largest = side;
        dag->origin[axis] = (int32_t)lo[axis];
    }
    if (largest > ((uint64_t)1 << DACVOX_DAG_MAX_LEVELS)) {
        dacvox_dag_destroy(dag);
        return dv_error(err, DACVOX_ERROR_LIMIT, "voxels", DACVOX_NO_OFFSET,
                        "the voxels span %llu cells on one axis; a DAG holds at most 2^%d",
                        (unsigned long long)largest, DACVOX_DAG_MAX_LEVELS);
    }
    dv_dag_set_levels(dag, largest);

    s = dv_build_init(&b, dag);
    if (s == DACVOX_OK) s = reduce_voxels(&b, 0, lo, lo, hi, voxels, count, count, &has, &root, &dag->voxel_count);
    if (s == DACVOX_OK && !has) s = DACVOX_ERROR_INTERNAL;
    if (s == DACVOX_OK) s = dv_build_canonicalize(&b, root);
    if (s != DACVOX_OK) {
        s = b.dag ? dv_build_report(&b, s, err, "build") : dv_meter_status(&dag->meter, s, err, "build");
        dv_build_free(&b);
        dacvox_dag_destroy(dag);
        return s;
    }
    dv_build_free(&b);
    /* The box is the input's and the count was taken leaf by leaf: no pass over the DAG. */
    for (axis = 0; axis < 3; axis++) {
        dag->bbox_min[axis] = (int32_t)lo[axis];
        dag->bbox_max[axis] = (int32_t)hi[axis];
    }
    dag->build_peak = dag->meter.peak;
    *out = dag;
    return DACVOX_OK;
}
