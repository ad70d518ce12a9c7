/*
 * dacvox.glsl - ray traversal of a .dacvox blob, written once in the common subset of GLSL 4.30
 * and C99. A GLSL engine pastes (or #includes) this file into its compute shader; libdacvox
 * compiles the same text as C for its CPU reference (libdacvox/traverse_shared.h), so the CPU
 * and the GPU run the same algorithm with the same float operations and give the same hits.
 * glsl/README.md explains the integration and the exact rules (ties, t, normals).
 *
 * GLSL use (nothing here assumes a binding point, an image format or a camera):
 *
 *     layout(std430, binding = 0) readonly buffer Scene { uint words[]; } scene;
 *     #define DACVOX_BUFFER scene.words        // or: #define DACVOX_CUSTOM_READ and define
 *     #include "dacvox.glsl"                   //     uint dacvox_read_u32(uint word) first
 *     ...
 *     dacvox_hit h = dacvox_first_hit(origin, dir, 1e30);   // world cells, o + t * dir
 *     bool shadowed = dacvox_any_hit(p, to_light, t_light);
 *     uint c = dacvox_lookup(ivec3(x, y, z));                 // 0 = empty, else palette index
 *
 * Optional switches, defined before this file:
 *   DACVOX_SHARED_LEVELS  keep the per-level descriptors (16 words per inner level) in shared
 *                         memory; every invocation of the work group must then call
 *                         dacvox_load_levels() (it contains a barrier) before tracing.
 *   DACVOX_SHARED_STACK   keep the per-ray stack in shared memory, one column per invocation
 *                         (3 words per inner level of DACVOX_INNER_LEVELS, 2 without unique
 *                         children or with DACVOX_SVDAG32; 20 levels when not specialised);
 *                         the work group's size must be declared before this file. Compute
 *                         shaders only. NVIDIA H100/H200: 1.04x-1.16x faster on the
 *                         thesis models (1.4x without unique children), 0.72x-0.95x on colour
 *                         scenes of 8 or more inner levels, 1.32x on 2-word stacks of 9 and 10
 *                         (H200); llvmpipe 1.2x slower
 *                         (docs/PERFORMANCE.md). 0 or undefined: a local array per invocation.
 *   DACVOX_SVDAG32        trace a Kampe SVDAG32 buffer (libdacvox's baseline, baseline.h) with the
 *                         same skeleton instead of a .dacvox blob (benchmarks).
 *   DACVOX_BOUNDS_CHECK   checked mode, for blobs that were not validated: every read of
 *                         DACVOX_BUFFER is checked against its .length() (or DACVOX_BUFFER_WORDS,
 *                         when defined, whichever is smaller) and reads 0 out of range; a custom
 *                         dacvox_read_u32 must do its own check. An impossible header makes the
 *                         scene empty, and the step loop stops after DACVOX_MAX_STEPS (default: a
 *                         bound no ray of any blob with a sane header reaches) with a miss. Answers
 *                         on corrupted data are meaningless but every query ends; valid blobs
 *                         give the same answers as without it. See "checked mode" below.
 *   DACVOX_THESIS         trace the 2024 thesis's DAC layout (one DAC over the thesis word array,
 *                         in a header: dv_thesis_trace_build, baseline.h) the same way (benchmarks).
 *
 * Specialisation, optional (dacvox_blob_glsl_defines writes the four lines for a blob): a shader
 * compiled for what a blob uses leaves the rest of the code out, and traces faster (on llvmpipe
 * 1.3x-2x; glsl/README.md). A blob that needs more than the shader was compiled for is an empty
 * scene to it: every query misses, lookups answer 0.
 *   DACVOX_LEAF_KIND n    the blob's leaf kind: 0 geometry 2^3 with inline masks, 1 geometry 2^3,
 *                         2 geometry 4^3, 3 colour 2^3, 4 colour 4^3
 *   DACVOX_DAC_LEVELS n   1..8: the most DAC levels any inner level's pointers use (1: plain arrays)
 *   DACVOX_UNIQUE_CHILDREN 0 or 1: whether any inner level has unique children
 *   DACVOX_INNER_LEVELS n 1..20: the most inner levels of a scene, the per-ray stack's depth
 *                         (also for DACVOX_SVDAG32 and DACVOX_THESIS buffers)
 *
 * Without DACVOX_BOUNDS_CHECK the blob must have passed dacvox_blob_validate
 * (dacvox_blob_read_file does it): then every read stays inside it and every loop is bounded.
 */
#ifndef DACVOX_GLSL_INCLUDED
#define DACVOX_GLSL_INCLUDED
#if defined(DACVOX_THESIS) && (defined(DACVOX_SVDAG32) || defined(DACVOX_SHARED_LEVELS))
#error "dacvox.glsl: DACVOX_THESIS traces its own buffer: not with DACVOX_SVDAG32 or DACVOX_SHARED_LEVELS"
#endif

/* ================================ language bridge ================================ */
#ifdef DACVOX_C
/* C99: libdacvox/traverse_shared.h has defined dvt_buf, DVT_READ, DVT_READ_HDR, DVT_STEP,
 * DVT_LEVEL, the vector structs, dvt_popcount(8), DVT_AS_INT and DVT_C_INLINE before including
 * this file. */
#define DVT_FN DVT_C_INLINE
#define DVT_BUF_PARAM dvt_buf *buf,
#define DVT_BUF_ONLY_PARAM dvt_buf *buf
#define DVT_BUF_ARG buf,
#define DVT_BUF_ONLY_ARG buf
#define DVT_TYPEDEF(name) typedef struct name name;
#define DVT_UNUSED(x) (void)(x)
#define DVT_PRECISE
#define dvt_uint uint32_t
#define dvt_int int32_t
#define DVT_U(x) ((uint32_t)(x))
#define DVT_I(x) ((int32_t)(x))
#define DVT_F(x) ((float)(x))
#define DVT_POPCOUNT(x) dvt_popcount(x)
#define DVT_POPCOUNT8(x) dvt_popcount8(x)
#define DVT_FIND_LSB(x) dvt_find_lsb(x)
#define DVT_FLOOR(x) floorf(x)
#define DVT_ABS(x) fabsf(x)
#define DVT_INF ((float)INFINITY)
#else
#define DVT_FN
#define DVT_BUF_PARAM
#define DVT_BUF_ONLY_PARAM void
#define DVT_BUF_ARG
#define DVT_BUF_ONLY_ARG
#define DVT_TYPEDEF(name)
#define DVT_UNUSED(x)
#define DVT_PRECISE precise
#define dvt_uint uint
#define dvt_int int
#define dvt_vec3 vec3
#define dvt_ivec3 ivec3
#define dvt_uvec3 uvec3
#define dvt_hit dacvox_hit
#define DVT_U(x) uint(x)
#define DVT_I(x) int(x)
#define DVT_F(x) float(x)
#define DVT_AS_INT(x) int(x)
#define DVT_POPCOUNT(x) uint(bitCount(x))
#define DVT_POPCOUNT8(x) uint(bitCount(x))
#define DVT_FIND_LSB(x) uint(findLSB(x))
#define DVT_FLOOR(x) floor(x)
#define DVT_ABS(x) abs(x)
#define DVT_INF uintBitsToFloat(0x7F800000u)
#define DVT_STEP()
#ifndef DACVOX_CUSTOM_READ
#ifndef DACVOX_BUFFER
#error "dacvox.glsl: #define DACVOX_BUFFER as the engine's uint[] holding the blob, or DACVOX_CUSTOM_READ with your own uint dacvox_read_u32(uint word)"
#endif
#if !defined(DACVOX_BOUNDS_CHECK)
uint dacvox_read_u32(uint word) { return DACVOX_BUFFER[word]; }
#elif defined(DACVOX_BUFFER_WORDS)
/* checked: the engine says how many words of the buffer are the blob */
uint dacvox_read_u32(uint word)
{
    return word < min(uint(DACVOX_BUFFER_WORDS), uint(DACVOX_BUFFER.length())) ? DACVOX_BUFFER[word] : 0u;
}
#else
/* checked: out of range reads 0, like the C copy's DVT_READ */
uint dacvox_read_u32(uint word) { return word < uint(DACVOX_BUFFER.length()) ? DACVOX_BUFFER[word] : 0u; }
#endif
#endif
#define DVT_READ(w) dacvox_read_u32(w)
#define DVT_READ_HDR(w) dacvox_read_u32(w)
#endif

/* Where the step loop keeps the current inner node. The SVDAG32 and thesis readers: in
 * registers, taken back from the stack on a pop; our blob's: read from the stack at every step
 * (DVT_NODE_IN_REGISTERS, a benchmark switch for it: in registers too). Each is the faster one
 * for its reader on an H100 (registers: SVDAG32 1.55x-1.65x and thesis 1.05x faster; our blob's
 * node 0.86x-1.02x with the specialised shader, side by side: docs/PERFORMANCE.md). A stack of
 * node indices only, each node fetched again on a pop, and stack arrays forced into registers
 * were slower on the card too. The steps, the reads of the scene and the answers are the same
 * either way. */
#if defined(DACVOX_SVDAG32) || defined(DACVOX_THESIS)
#define DVT_NODE_IN_REGISTERS
#endif

/* Specialisation (top of the file): DVT_DAC_MAX DAC levels at most; DVT_NO_UNIQUE when no level
 * has unique children. The readers test these as constants. */
#if defined(DACVOX_LEAF_KIND) || defined(DACVOX_DAC_LEVELS) || defined(DACVOX_UNIQUE_CHILDREN)
#if defined(DACVOX_SVDAG32) || defined(DACVOX_THESIS)
#error "dacvox.glsl: DACVOX_LEAF_KIND, DACVOX_DAC_LEVELS and DACVOX_UNIQUE_CHILDREN specialise the blob's readers only"
#endif
#define DVT_SPECIALIZED
#endif
#if defined(DACVOX_LEAF_KIND) && (DACVOX_LEAF_KIND < 0 || DACVOX_LEAF_KIND > 4)
#error "dacvox.glsl: DACVOX_LEAF_KIND is 0..4"
#endif
#ifdef DACVOX_DAC_LEVELS
#if DACVOX_DAC_LEVELS < 1 || DACVOX_DAC_LEVELS > 8
#error "dacvox.glsl: DACVOX_DAC_LEVELS is 1..8"
#endif
#define DVT_DAC_MAX DVT_U(DACVOX_DAC_LEVELS)
#if DACVOX_DAC_LEVELS == 1
/* every level's pointers a plain array: a node carries its children's addresses (dvt_node) */
#define DVT_PLAIN_NODES
#endif
#else
#define DVT_DAC_MAX 8u
#endif
#ifdef DACVOX_UNIQUE_CHILDREN
#if DACVOX_UNIQUE_CHILDREN != 0 && DACVOX_UNIQUE_CHILDREN != 1
#error "dacvox.glsl: DACVOX_UNIQUE_CHILDREN is 0 or 1"
#endif
#if DACVOX_UNIQUE_CHILDREN == 0
#define DVT_NO_UNIQUE
#endif
#endif

/* Largest number of inner levels (DACVOX_DAG_MAX_LEVELS - 1), or the DACVOX_INNER_LEVELS a
 * shader was compiled for: the per-ray stack depth. */
#ifdef DACVOX_INNER_LEVELS
#if DACVOX_INNER_LEVELS < 1 || DACVOX_INNER_LEVELS > 20
#error "dacvox.glsl: DACVOX_INNER_LEVELS is 1..20"
#endif
#define DVT_MAX_INNER DVT_U(DACVOX_INNER_LEVELS)
/* a deeper scene than the stack is an empty scene to this shader */
#define DVT_FIT_STACK(s) if (s.inner > DVT_MAX_INNER) s.inner = 0u
#else
#define DVT_MAX_INNER 20u
#define DVT_FIT_STACK(s)
#endif
/* Words per inner level in the level descriptor table (DVT_LEVEL). */
#define DVT_LEVEL_WORDS 16u

/* Where the per-ray stack lives: a local array per invocation, or (DACVOX_SHARED_STACK) a column
 * of a shared array, entry i of invocation j at word i x (invocations) + j, so the invocations of
 * a warp touch consecutive words. NVIDIA's compiler keeps the local arrays in registers or in
 * local memory as it sees fit, and which it picks moved our blob's speed by up to 1.6x on an
 * H200 (docs/PERFORMANCE.md); shared memory takes that choice away. */
#if defined(DACVOX_SHARED_STACK) && DACVOX_SHARED_STACK != 0 && !defined(DACVOX_C)
#define DVT_SHARED_STACK
#define DVT_GROUP_THREADS (gl_WorkGroupSize.x * gl_WorkGroupSize.y * gl_WorkGroupSize.z)
#if defined(DACVOX_SVDAG32) || defined(DVT_NO_UNIQUE)
#define DVT_STACK_WORDS 2u /* two words per node */
#else
#define DVT_STACK_WORDS 3u
#endif
shared uint dvt_stack[DVT_STACK_WORDS * DVT_MAX_INNER * DVT_GROUP_THREADS];
#define DVT_STACK_AT(w, i) dvt_stack[((w) * DVT_MAX_INNER + (i)) * DVT_GROUP_THREADS + gl_LocalInvocationIndex]
#define DVT_STACK_MASK(i) DVT_STACK_AT(0u, i)
#define DVT_STACK_A(i) DVT_STACK_AT(1u, i)
#define DVT_STACK_B(i) DVT_STACK_AT(2u, i)
#else
#define DVT_STACK_MASK(i) stack_mask[i]
#define DVT_STACK_A(i) stack_a[i]
#define DVT_STACK_B(i) stack_b[i]
#endif

/* ============================ layout constants (copies) ============================ */
/* The few constants of libdacvox/blob_layout.h and baseline.h the traversal needs, so that
 * this file stands alone in GLSL. C compiles the originals instead; tests/test_traverse_glsl.c
 * checks every copy against them. */
#ifndef DACVOX_BLOB_LAYOUT_H
#define DV_BLOB_HEADER_WORDS 32u
#define DV_BLOB_HDR_HEADER_WORDS 4u
#define DV_BLOB_HDR_FLAGS 6u
#define DV_BLOB_HDR_LEVELS 7u
#define DV_BLOB_HDR_INNER_LEVELS 8u
#define DV_BLOB_HDR_ORIGIN 10u
#define DV_BLOB_HDR_BBOX_MIN 13u
#define DV_BLOB_HDR_BBOX_MAX 16u
#define DV_BLOB_HDR_DIR_RECORD_WORDS 21u
#define DV_BLOB_HDR_LEAVES_OFFSET 28u
#define DV_BLOB_FLAG_GEOMETRY_ONLY 0x1u
#define DV_BLOB_FLAG_LEAF_LOG2_MASK 0x6u
#define DV_BLOB_FLAG_LEAF_LOG2_SHIFT 1u
#define DV_BLOB_FLAG_LEAF_MASKS_INLINE 0x10u
#define DV_BLOB_DIR_SHARED 3u
#define DV_BLOB_DIR_UNIQUE 4u
#define DV_BLOB_DIR_RANK_BASE 5u
#define DV_BLOB_DIR_UNIQUE_RANK_BASE 6u
#define DV_BLOB_DIR_DAC_BASE 8u
#define DV_BLOB_DIR_DAC_WIDTHS_LO 9u
#define DV_BLOB_DIR_DAC_WIDTHS_HI 10u
#define DV_BLOB_DIR_RECORD_WORDS 11u
#endif
/* SVDAG32 header words (baseline.h's DV_SVDAG32_*, as unsigned literals). */
#define DVT_SVDAG32_LEVELS 0u
#define DVT_SVDAG32_LEAF_DEPTH 1u
#define DVT_SVDAG32_ROOT 2u
#define DVT_SVDAG32_ORIGIN 3u
#define DVT_SVDAG32_BBOX_MIN 6u
#define DVT_SVDAG32_BBOX_MAX 9u
/* Thesis trace buffer header words (baseline.h's DV_THESIS_TRACE_*). */
#define DVT_THESIS_LEVELS 0u
#define DVT_THESIS_DAC_BASE 1u
#define DVT_THESIS_DAC_WIDTHS_LO 2u
#define DVT_THESIS_DAC_WIDTHS_HI 3u
#define DVT_THESIS_ORIGIN 5u
#define DVT_THESIS_BBOX_MIN 8u
#define DVT_THESIS_BBOX_MAX 11u

/* Fields of one inner level's descriptor (DVT_LEVEL(k, field)). */
#define DVT_L_RANK 0u        /* child-mask rank directory base */
#define DVT_L_URANK 1u       /* unique-mask rank directory base */
/* field 2 is unused: a level has unique children exactly when its URANK base is not 0 */
#define DVT_L_SHARED 3u      /* index of the first unique entry of the level below */
#define DVT_L_DAC 4u         /* the shared children's DAC: level 0 base */
#define DVT_L_WIDTHS_LO 5u   /* its chunk widths, levels 0..3 */
#define DVT_L_WIDTHS_HI 6u   /* levels 4..7 */
#define DVT_L_DAC_LEVEL 7u   /* 7 + (l - 1): offset of DAC level l (1..7) from its base */

/* Leaf kinds (dvt_scene.kind). */
#define DVT_LEAF_INLINE 0u   /* geometry 2^3, the pointer is the mask */
#define DVT_LEAF_GEOM2 1u    /* geometry 2^3, 1-byte masks in a table */
#define DVT_LEAF_GEOM4 2u    /* geometry 4^3, 64-bit masks (also SVDAG32) */
#define DVT_LEAF_COLOR2 3u   /* colour 2^3, 8 palette bytes */
#define DVT_LEAF_COLOR4 4u   /* colour 4^3, 64 palette bytes */

/* ==================================== types ===================================== */
/* What the traversal needs from the header, read once per query. */
struct dvt_scene {
    dvt_uint levels;    /* L: root side 2^L; 0 = empty scene */
    dvt_uint inner;     /* inner levels (0 = empty scene) */
    dvt_uint leaf_log2; /* 1 (2^3 leaves) or 2 (4^3) */
    dvt_uint kind;      /* DVT_LEAF_* */
    dvt_uint leaves;    /* leaf table's first word */
    dvt_uint root;      /* SVDAG32: the root node's word */
    dvt_ivec3 org;      /* root cube's minimum corner, world cells */
    dvt_ivec3 bmin;     /* inclusive bounding box of the voxels */
    dvt_ivec3 bmax;
};
DVT_TYPEDEF(dvt_scene)

/* An inner node: its child mask (bits 0..7), and the two numbers its children are found from,
 * all read when the node is fetched.
 *   blob:    a = child-mask rank base, b = unique rank base, bits 8..15 the unique mask (a
 *            shader specialised for no unique children keeps two words per node on its stack);
 *            specialised for plain arrays (DVT_PLAIN_NODES), resolved further at the fetch, so
 *            that finding a child reads no level record: a = the word of the node's first
 *            stored pointer, bits 16..20 its first bit there, bits 24..29 the pointer width,
 *            b = the entry of the level below of its first unique child;
 *   SVDAG32: a = the node's word;
 *   thesis:  a = the node's word index in the thesis array (its header is DAC value a).
 * (Until the fifth session a blob node was fetched in two steps, the rank bases only when a ray
 * entered a child: reading it whole at once is faster on llvmpipe and about even on the CPU,
 * docs/PERFORMANCE.md.) */
struct dvt_node {
    dvt_uint mask;
    dvt_uint a;
    dvt_uint b;
};
DVT_TYPEDEF(dvt_node)

/* A leaf in registers: occupancy bits (lo, hi: cell x + s*y + s*s*z, s = 2 or 4) and, for
 * colour 2^3 leaves, the 8 palette bytes (c0, c1); for colour 4^3 leaves c0 is the leaf index. */
struct dvt_leaf {
    dvt_uint lo;
    dvt_uint hi;
    dvt_uint c0;
    dvt_uint c1;
};
DVT_TYPEDEF(dvt_leaf)

/* One axis of a ray, mirrored so that its direction is >= 0 (see dvt_axis_setup). */
struct dvt_axis {
    float om;     /* origin in mirrored local coordinates */
    float im;     /* 1 / |d| (+inf for a still axis) */
    dvt_int off;  /* plane P' (mirrored) has local coordinate |P' + off| */
    dvt_int m0;   /* the origin's cell, mirrored, clamped to [-1, 2^L] */
    dvt_uint lo;  /* bounding box planes, mirrored: [lo, hi) */
    dvt_uint hi;
    dvt_uint neg; /* 1 when the direction was negative (the axis is mirrored) */
};
DVT_TYPEDEF(dvt_axis)

/* Result of a first-hit query (GLSL name: dacvox_hit). */
struct dvt_hit {
    dvt_uint hit;      /* 1: a hit, 0: none (then every other field is 0) */
    float t;           /* the ray enters the cell at o + t * d */
    dvt_ivec3 cell;    /* world cell */
    dvt_ivec3 normal;  /* outward normal of the face entered; 0 when the ray starts inside */
    dvt_uint color;    /* palette index 1..255 (1 in geometry-only scenes) */
};
DVT_TYPEDEF(dvt_hit)

/* ================================= checked mode ================================= */
/* With DACVOX_BOUNDS_CHECK the traversal is safe on any words: the bridge checks every read,
 * and the helpers below make the scene empty when its header is impossible, keep DAC chunk
 * shifts below 32 and cap the step loop. Nothing else in the traversal knows the mode: it calls
 * these through the DVT_CHECK_* hooks, which expand to nothing without it. On a valid blob none
 * of them changes anything (each tests what dacvox_blob_validate already proved). */
#ifdef DACVOX_BOUNDS_CHECK
/* v as an unsigned number in the same order: int32 comparisons that cannot overflow */
DVT_FN dvt_uint dvt_ordered(dvt_int v) { return DVT_U(v) ^ 0x80000000u; }

/* 1 when the inclusive box [lo, hi] of one axis lies in the root cube [org, org + side), as
 * validation requires: then no coordinate difference of the traversal overflows. */
DVT_FN dvt_uint dvt_axis_sane(dvt_int org, dvt_int lo, dvt_int hi, dvt_uint side)
{
    if (dvt_ordered(lo) < dvt_ordered(org) || dvt_ordered(hi) < dvt_ordered(lo)) return 0u;
    return DVT_U(hi) - DVT_U(org) < side ? 1u : 0u;
}

/* s, or s made empty (inner = 0: every query misses) when its header is impossible: levels and
 * inner levels that do not fit the stack, a shift or each other, an unknown leaf kind, a box
 * outside the root cube, a header or directory record shorter than the format's. */
DVT_FN dvt_scene dvt_checked_scene(DVT_BUF_PARAM dvt_scene s)
{
    dvt_uint ok = 1u;
    if (s.inner == 0u || s.inner > DVT_MAX_INNER || s.levels > DVT_MAX_INNER + 1u) ok = 0u;
    if ((s.leaf_log2 != 1u && s.leaf_log2 != 2u) || s.levels != s.inner + s.leaf_log2) ok = 0u;
#ifndef DACVOX_SVDAG32
    {
        /* inline masks are 2^3 geometry leaves only */
        dvt_uint flags = DVT_READ_HDR(DV_BLOB_HDR_FLAGS);
        if ((flags & DV_BLOB_FLAG_LEAF_MASKS_INLINE) != 0u &&
            ((flags & DV_BLOB_FLAG_GEOMETRY_ONLY) == 0u || s.leaf_log2 != 1u))
            ok = 0u;
        if (DVT_READ_HDR(DV_BLOB_HDR_HEADER_WORDS) < DV_BLOB_HEADER_WORDS ||
            DVT_READ_HDR(DV_BLOB_HDR_DIR_RECORD_WORDS) < DV_BLOB_DIR_RECORD_WORDS)
            ok = 0u;
    }
#else
    DVT_UNUSED(buf);
#endif
    if (ok != 0u) {
        dvt_uint side = 1u << s.levels;
        if (dvt_axis_sane(s.org.x, s.bmin.x, s.bmax.x, side) == 0u || dvt_axis_sane(s.org.y, s.bmin.y, s.bmax.y, side) == 0u ||
            dvt_axis_sane(s.org.z, s.bmin.z, s.bmax.z, side) == 0u)
            ok = 0u;
    }
    if (ok == 0u) s.inner = 0u;
    return s;
}

/* Iterations dvt_trace may take in a scene of side 2^levels.
 * Why no ray of a sane header reaches it: each iteration returns (once), descends one level, or
 * leaves an empty child through its far plane P crossed first. The far planes of the current
 * child are never crossed yet and crossing times grow with P, so each exit is a later event in
 * the (t, axis, plane) order than the last: every plane of an axis is left through at most
 * once, and (being before the box's exit) lies in 1..2^L - 1: at most 3 (2^L - 1) exits. An exit
 * through P pops to height v2(P) (P's lowest set bit), rising at most v2(P), and the v2(P) of
 * distinct P < 2^L sum to 2^L - 1 - L per axis. Descents are L - 1 plus the rises minus the
 * final height, so a ray takes at most
 *     (L - 1) + 3 (2^L - 1 - L) + 3 (2^L - 1) + 1 = 6 * 2^L - 2L - 6
 * iterations, whatever the occupancy: only the geometry decides it, and the data only which
 * child is occupied. (tests/test_traverse_checked.c measures the worst rays of all-occupied
 * scenes against it.) The default, 8 * 2^L, keeps a margin; an engine's DACVOX_MAX_STEPS can
 * only lower it (to bound frame time: a valid ray cut short is then a miss). */
DVT_FN dvt_uint dvt_step_cap(dvt_uint levels)
{
    dvt_uint cap = 8u << (levels < DVT_MAX_INNER + 1u ? levels : DVT_MAX_INNER + 1u);
#ifdef DACVOX_MAX_STEPS
    if (DVT_U(DACVOX_MAX_STEPS) < cap) cap = DVT_U(DACVOX_MAX_STEPS);
#endif
    return cap;
}

/* 1 when DAC level l's chunk would end past bit 32 of the value (widths 0..l summing to more
 * than 32): the DAC then ends before it, so every width is 1..32 and every shift below 32. */
DVT_FN dvt_uint dvt_dac_width_over(dvt_uint lo, dvt_uint hi, dvt_uint l)
{
    dvt_uint bits = 0u;
    for (dvt_uint j = 0u; j < 8u && j <= l; j++) bits = bits + ((j < 4u ? lo >> (8u * j) : hi >> (8u * (j - 4u))) & 0xFFu);
    return bits > 32u ? 1u : 0u;
}

/* The hooks (one line each at their call sites). */
#define DVT_CHECK_SCENE(s) s = dvt_checked_scene(DVT_BUF_ARG s)
#define DVT_CHECK_STEPS_INIT(s) dvt_uint dvt_steps_left = dvt_step_cap(s.levels)
#define DVT_CHECK_STEP() if (dvt_steps_left-- == 0u) return dvt_no_hit()
#define DVT_CHECK_DAC_WIDTH(lo, hi, l) if (dvt_dac_width_over(lo, hi, l) != 0u) return 0u
#define DVT_CHECK_INNER(n) ((n) < DVT_MAX_INNER ? (n) : DVT_MAX_INNER)
#else
#define DVT_CHECK_SCENE(s)
#define DVT_CHECK_STEPS_INIT(s)
#define DVT_CHECK_STEP()
#define DVT_CHECK_DAC_WIDTH(lo, hi, l)
#define DVT_CHECK_INNER(n) (n)
#endif

/* ============================ per-level descriptors ============================ */
#ifndef DACVOX_SVDAG32
/* Field f (DVT_L_*) of inner level k's descriptor, from the blob's directory record. */
DVT_FN dvt_uint dvt_level_source(DVT_BUF_PARAM dvt_uint k, dvt_uint f)
{
    dvt_uint rec = DVT_READ_HDR(DV_BLOB_HDR_HEADER_WORDS) + k * DVT_READ_HDR(DV_BLOB_HDR_DIR_RECORD_WORDS);
    if (f == DVT_L_RANK) return DVT_READ_HDR(rec + DV_BLOB_DIR_RANK_BASE);
    if (f == DVT_L_URANK) return DVT_READ_HDR(rec + DV_BLOB_DIR_UNIQUE_RANK_BASE);
    if (f == DVT_L_SHARED) return DVT_READ_HDR(rec + DV_BLOB_DIR_SHARED);
    if (f == DVT_L_DAC) return DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_BASE);
    if (f == DVT_L_WIDTHS_LO) return DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_WIDTHS_LO);
    if (f == DVT_L_WIDTHS_HI) return DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_WIDTHS_HI);
    if (f >= DVT_L_DAC_LEVEL && f < DVT_L_DAC_LEVEL + 7u) {
        /* the DAC's level table lies backwards before its base: words[base - 3 - l] */
        dvt_uint l = f - DVT_L_DAC_LEVEL + 1u;
        dvt_uint widths = l < 4u ? DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_WIDTHS_LO) : DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_WIDTHS_HI);
        if (((widths >> (8u * (l & 3u))) & 0xFFu) == 0u) return 0u;
        return DVT_READ_HDR(DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_BASE) - 3u - l);
    }
    return 0u;
}

#ifdef DACVOX_C
/* DVT_LEVEL is defined by the C bridge (a table filled once per blob). */
#elif defined(DACVOX_SHARED_LEVELS)
shared uint dacvox_levels[DVT_MAX_INNER * DVT_LEVEL_WORDS];
#define DVT_LEVEL(k, f) dacvox_levels[(k) * DVT_LEVEL_WORDS + (f)]
/* Fills the shared table; call it from every invocation of the work group before tracing. */
void dacvox_load_levels()
{
    uint n = DVT_CHECK_INNER(DVT_READ_HDR(DV_BLOB_HDR_INNER_LEVELS)) * DVT_LEVEL_WORDS;
    uint threads = gl_WorkGroupSize.x * gl_WorkGroupSize.y * gl_WorkGroupSize.z;
    for (uint i = gl_LocalInvocationIndex; i < n; i += threads)
        dacvox_levels[i] = dvt_level_source(i / DVT_LEVEL_WORDS, i % DVT_LEVEL_WORDS);
    memoryBarrierShared();
    barrier();
}
#endif
#endif

/* What finding a node's children needs of its inner level k, loaded once per descent. */
struct dvt_level {
    dvt_uint k;
    dvt_uint rank;   /* child-mask rank directory */
    dvt_uint urank;  /* unique-mask rank directory (0: the level has no unique children) */
    dvt_uint first_unique; /* DV_BLOB_DIR_SHARED: index of the first unique entry below */
    dvt_uint dac;    /* the shared children's DAC: level 0 */
    dvt_uint wlo;    /* its widths, levels 0..3 and 4..7 */
    dvt_uint whi;
};
DVT_TYPEDEF(dvt_level)

#ifdef DACVOX_SVDAG32
DVT_FN dvt_level dvt_level_get(DVT_BUF_PARAM dvt_uint k)
{
    dvt_level l;
    DVT_UNUSED(buf);
    l.k = k;
    l.rank = 0u;
    l.urank = 0u;
    l.first_unique = 0u;
    l.dac = 0u;
    l.wlo = 0u;
    l.whi = 0u;
    return l;
}
#elif defined(DACVOX_THESIS)
/* One DAC for every level: its descriptor from the header (uniform reads, cached). */
DVT_FN dvt_level dvt_level_get(DVT_BUF_PARAM dvt_uint k)
{
    dvt_level l;
    l.k = k;
    l.rank = 0u;
    l.urank = 0u;
    l.first_unique = 0u;
    l.dac = DVT_READ_HDR(DVT_THESIS_DAC_BASE);
    l.wlo = DVT_READ_HDR(DVT_THESIS_DAC_WIDTHS_LO);
    l.whi = DVT_READ_HDR(DVT_THESIS_DAC_WIDTHS_HI);
    return l;
}
/* the DAC's level table lies backwards before its base (header words: uniform, cached) */
#define DVT_DAC_LEVEL_OFFSET(l, d) DVT_READ_HDR((l).dac - 3u - (d))
#elif defined(DACVOX_C) || defined(DACVOX_SHARED_LEVELS)
/* from the table (C: filled once per blob; GLSL: shared memory) */
DVT_FN dvt_level dvt_level_get(DVT_BUF_PARAM dvt_uint k)
{
    dvt_level l;
    l.k = k;
    l.rank = DVT_LEVEL(k, DVT_L_RANK);
    l.urank = DVT_LEVEL(k, DVT_L_URANK);
    l.first_unique = DVT_LEVEL(k, DVT_L_SHARED);
    l.dac = DVT_LEVEL(k, DVT_L_DAC);
    l.wlo = DVT_LEVEL(k, DVT_L_WIDTHS_LO);
    l.whi = DVT_LEVEL(k, DVT_L_WIDTHS_HI);
    return l;
}
/* Offset of DAC level d (1..7) of level l from its base. */
#define DVT_DAC_LEVEL_OFFSET(l, d) DVT_LEVEL((l).k, DVT_L_DAC_LEVEL + (d) - 1u)
#else
/* straight from the directory record: reads at the same address in every invocation, which
 * the GPU's caches serve. A specialised shader takes the record's place from this format's
 * header and record sizes (blobs with others do not fit it: dvt_specialization_fits), which
 * takes two dependent reads off every descent: 1.1x-1.3x on an H200 (docs/PERFORMANCE.md). */
dvt_level dvt_level_get(uint k)
{
    dvt_level l;
#ifdef DVT_SPECIALIZED
    uint rec = DV_BLOB_HEADER_WORDS + k * DV_BLOB_DIR_RECORD_WORDS;
#else
    uint rec = DVT_READ_HDR(DV_BLOB_HDR_HEADER_WORDS) + k * DVT_READ_HDR(DV_BLOB_HDR_DIR_RECORD_WORDS);
#endif
    l.k = k;
    l.rank = DVT_READ_HDR(rec + DV_BLOB_DIR_RANK_BASE);
    l.urank = DVT_READ_HDR(rec + DV_BLOB_DIR_UNIQUE_RANK_BASE);
    l.first_unique = DVT_READ_HDR(rec + DV_BLOB_DIR_SHARED);
    l.dac = DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_BASE);
    l.wlo = DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_WIDTHS_LO);
    l.whi = DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_WIDTHS_HI);
    return l;
}
/* the DAC's level table lies backwards before its base */
#define DVT_DAC_LEVEL_OFFSET(l, d) DVT_READ_HDR((l).dac - 3u - (d))
#endif

/* ================================ blob readers ================================= */
#ifndef DACVOX_SVDAG32
/* Rank directories (libdacvox/rank.h): groups of 45 nodes in 16 words, an anchor count in word 0,
 * three masks and a relative count in each further word. Node v's mask is byte j = v mod 45 - 3q
 * of word 16 (v / 45) + 1 + q, q = (v mod 45) / 3; that word offset alone gives the group
 * (offset & ~15) and q (offset & 15, minus 1), so a node is located once, when it is fetched.
 *
 * The rank base of the node whose mask is byte j of word `word` (its offset in the directory at
 * `base`, holding w): the group's anchor, minus or plus the word's relative count (words before
 * the group's node 21 count down from the anchor), plus the set bits before the mask in w. */
DVT_FN dvt_uint dvt_rank_base(DVT_BUF_PARAM dvt_uint base, dvt_uint word, dvt_uint w, dvt_uint j)
{
    dvt_uint anchor = DVT_READ(base + (word & ~15u));
    dvt_uint relative = w >> 24;
    dvt_uint before = DVT_POPCOUNT(w & ((1u << (8u * j)) - 1u));
    return (word & 15u) < 8u ? anchor - relative + before : anchor + relative + before;
}

/* Bits [bit, bit + b) from word w on (b in 1..32); the second word only when they reach it. */
DVT_FN dvt_uint dvt_read_field(DVT_BUF_PARAM dvt_uint w, dvt_uint bit, dvt_uint b)
{
    dvt_uint v = DVT_READ(w) >> bit;
    if (bit + b > 32u) v = v | (DVT_READ(w + 1u) << (32u - bit));
    return v & (0xFFFFFFFFu >> (32u - b));
}

DVT_FN dvt_uint dvt_dac_width(dvt_uint lo, dvt_uint hi, dvt_uint l)
{
    DVT_CHECK_DAC_WIDTH(lo, hi, l);
    if (l < 4u) return (lo >> (8u * l)) & 0xFFu;
    if (l < 8u) return (hi >> (8u * (l - 4u))) & 0xFFu;
    return 0u;
}

#ifdef DVT_SPECIALIZED
/* 1 when a blob of this leaf kind and side, with `inner` directory records, uses only what the
 * shader was specialised for (a scan of the records: per query, before any traversal state). */
DVT_FN dvt_uint dvt_specialization_fits(DVT_BUF_PARAM dvt_uint kind, dvt_uint leaf_log2, dvt_uint inner)
{
    /* this format's header and record sizes, which dvt_level_get takes as constants (a later
     * minor may grow them: dacvox_blob_glsl_defines refuses such a blob) */
    if (DVT_READ_HDR(DV_BLOB_HDR_HEADER_WORDS) != DV_BLOB_HEADER_WORDS ||
        DVT_READ_HDR(DV_BLOB_HDR_DIR_RECORD_WORDS) != DV_BLOB_DIR_RECORD_WORDS)
        return 0u;
#ifdef DACVOX_LEAF_KIND
    if (kind != DVT_U(DACVOX_LEAF_KIND) || leaf_log2 != (kind == DVT_LEAF_GEOM4 || kind == DVT_LEAF_COLOR4 ? 2u : 1u))
        return 0u;
#else
    DVT_UNUSED(kind);
    DVT_UNUSED(leaf_log2);
#endif
#if defined(DVT_NO_UNIQUE) || (defined(DACVOX_DAC_LEVELS) && DACVOX_DAC_LEVELS < 8)
    if (inner == 0u) return 1u; /* an empty scene: no record to read */
    {
        /* Records at constant offsets (their sizes were checked above) over a constant count,
         * none of the reads waiting for another: they go out together, not one record after
         * the other (the scan is per query: skipping it altogether was 1.08x faster on an
         * H100 with the loop of dependent reads, 1.04x with this one).
         * Entries past the blob's levels read its last record again, which is in the blob. */
        dvt_uint fits = 1u;
        for (dvt_uint k = 0u; k < DVT_MAX_INNER; k++) {
            dvt_uint rec = DV_BLOB_HEADER_WORDS + (k < inner ? k : inner - 1u) * DV_BLOB_DIR_RECORD_WORDS;
#ifdef DVT_NO_UNIQUE
            if (DVT_READ_HDR(rec + DV_BLOB_DIR_UNIQUE) != 0u) fits = 0u;
#endif
#if defined(DACVOX_DAC_LEVELS) && DACVOX_DAC_LEVELS < 8
            if (dvt_dac_width(DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_WIDTHS_LO), DVT_READ_HDR(rec + DV_BLOB_DIR_DAC_WIDTHS_HI), DVT_DAC_MAX) != 0u)
                fits = 0u;
#endif
        }
        return fits;
    }
#else
    DVT_UNUSED(inner);
    return 1u;
#endif
}
#endif

/* Entry p of a DAC level stored in 128-entry blocks (libdacvox/dac.h: [Q0][C0][Q1][C1][R][C2][Q2]
 * [C3][Q3], chunks of b bits) at level_base: x = its chunk, y = its index on the next level, z =
 * 1 when it continues there. */
DVT_FN dvt_uvec3 dvt_dac_block(DVT_BUF_PARAM dvt_uint level_base, dvt_uint b, dvt_uint p)
{
    dvt_uvec3 r;
    dvt_uint e = p & 31u; /* entry within its quarter */
    dvt_uint block = level_base + (p >> 7) * (4u * b + 5u);
    dvt_uint q = (p >> 5) & 3u;
    dvt_uint upper = q >> 1;
    dvt_uint cont = DVT_READ(block + (q + 1u - upper) * b + q + upper);
    r.x = dvt_read_field(DVT_BUF_ARG block + q * b + q + 2u * upper + ((e * b) >> 5), (e * b) & 31u, b);
    r.y = 0u;
    r.z = (cont >> e) & 1u;
    if (r.z != 0u) {
        /* R counts the continuing entries before entry 64 of the block */
        dvt_uint rank_mid = DVT_READ(block + 2u * b + 2u);
        if (upper == 0u) {
            r.y = rank_mid - DVT_POPCOUNT(cont >> e);
            if (q == 0u) r.y = r.y - DVT_POPCOUNT(DVT_READ(block + 2u * b + 1u));
        } else {
            r.y = rank_mid + DVT_POPCOUNT(cont & ((1u << e) - 1u));
            if (q == 3u) r.y = r.y + DVT_POPCOUNT(DVT_READ(block + 2u * b + 3u));
        }
    }
    return r;
}

/* Entry p of a DAC's last level, a packed array of b-bit chunks at level_base. */
DVT_FN dvt_uint dvt_dac_last(DVT_BUF_PARAM dvt_uint level_base, dvt_uint b, dvt_uint p)
{
    dvt_uint e = p & 31u;
    return dvt_read_field(DVT_BUF_ARG level_base + (p >> 5) * b + ((e * b) >> 5), (e * b) & 31u, b);
}

/* Value i of a level's DAC of shared children (libdacvox/dac.h: 128-entry blocks on every level
 * but the last, a packed array on the last). */
DVT_FN dvt_uint dvt_dac_get(DVT_BUF_PARAM dvt_level lv, dvt_uint i)
{
    dvt_uint wlo = lv.wlo;
    dvt_uint whi = lv.whi;
    dvt_uint value = 0u;
    dvt_uint shift = 0u;
    dvt_uint p = i;
    dvt_uint level_base = lv.dac;
    dvt_uint b = dvt_dac_width(wlo, whi, 0u);
    if (DVT_DAC_MAX == 1u || dvt_dac_width(wlo, whi, 1u) == 0u) {
        /* one level (a plain array, or none when every value is 0): one packed field, without
         * the loop (most levels are plain; CPU: 8% fewer instructions) */
        if (b == 0u) return 0u;
        return dvt_dac_last(DVT_BUF_ARG lv.dac, b, i);
    }
#ifdef DACVOX_DAC_LEVELS
    /* Specialised: DVT_DAC_MAX is a small constant, and a loop without a break unrolls into
     * straight code (RADV: 8 VGPRs fewer with two or three levels, its latency estimate 9300 ->
     * 5800; llvmpipe about 1.04x faster side by side on two- and three-level DACs). The generic
     * shader and the C copy keep the loop below, with its breaks and the block read inline:
     * unrolled eight times it traced 1.2x-1.3x slower on llvmpipe, and dvt_dac_block's result
     * struct cost the C copy 2.9% more instructions (callgrind, monu1 + T-Rex). */
    {
        dvt_uint done = 0u;
        for (dvt_uint l = 0u; l < DVT_DAC_MAX; l++) {
            dvt_uint next_b = l + 1u < DVT_DAC_MAX ? dvt_dac_width(wlo, whi, l + 1u) : 0u;
            if (done == 0u && b != 0u) {
                if (l > 0u) level_base = lv.dac + DVT_DAC_LEVEL_OFFSET(lv, l);
                if (next_b == 0u) {
                    value = value | (dvt_dac_last(DVT_BUF_ARG level_base, b, p) << shift);
                    done = 1u;
                } else {
                    dvt_uvec3 r = dvt_dac_block(DVT_BUF_ARG level_base, b, p);
                    value = value | (r.x << shift);
                    done = 1u - r.z;
                    p = r.y;
                    shift = shift + b;
                    b = next_b;
                }
            }
        }
    }
#else
    for (dvt_uint l = 0u; l < DVT_DAC_MAX && b != 0u; l++) {
        dvt_uint next_b = l + 1u < DVT_DAC_MAX ? dvt_dac_width(wlo, whi, l + 1u) : 0u;
        dvt_uint e = p & 31u; /* entry within its quarter */
        if (l > 0u) level_base = lv.dac + DVT_DAC_LEVEL_OFFSET(lv, l);
        if (next_b == 0u) {
            value = value | (dvt_read_field(DVT_BUF_ARG level_base + (p >> 5) * b + ((e * b) >> 5), (e * b) & 31u, b) << shift);
            break;
        }
        {
            dvt_uint block = level_base + (p >> 7) * (4u * b + 5u);
            dvt_uint q = (p >> 5) & 3u;
            dvt_uint upper = q >> 1;
            dvt_uint chunks = block + q * b + q + 2u * upper;
            dvt_uint cont = DVT_READ(block + (q + 1u - upper) * b + q + upper);
            dvt_uint rank_mid;
            value = value | (dvt_read_field(DVT_BUF_ARG chunks + ((e * b) >> 5), (e * b) & 31u, b) << shift);
            if (((cont >> e) & 1u) == 0u) break;
            /* R counts the continuing entries before entry 64 of the block */
            rank_mid = DVT_READ(block + 2u * b + 2u);
            if (upper == 0u) {
                p = rank_mid - DVT_POPCOUNT(cont >> e);
                if (q == 0u) p = p - DVT_POPCOUNT(DVT_READ(block + 2u * b + 1u));
            } else {
                p = rank_mid + DVT_POPCOUNT(cont & ((1u << e) - 1u));
                if (q == 3u) p = p + DVT_POPCOUNT(DVT_READ(block + 2u * b + 3u));
            }
        }
        shift = shift + b;
        b = next_b;
    }
#endif
    return value;
}
#endif

/* ============================ format: node and leaf fetch ============================ */
DVT_FN dvt_uint dvt_nonzero_bytes(dvt_uint w)
{
    /* bit i of the result: byte i is not 0. Bit 7 of each byte of t is set when the byte is
     * not 0 (its low 7 bits carry into bit 7, or bit 7 was set); shifted to bits 0, 8, 16, 24,
     * one multiply by 2^28 + 2^21 + 2^14 + 2^7 gathers them into bits 28..31 (no other product
     * lands there, none overlap) */
    dvt_uint t = (((w & 0x7F7F7F7Fu) + 0x7F7F7F7Fu) | w) & 0x80808080u;
    return ((t >> 7) * 0x10204080u) >> 28;
}

/* Header words w, w + 1, w + 2 as the int32 vector they store (an origin or a box corner). */
DVT_FN dvt_ivec3 dvt_read_ivec3(DVT_BUF_PARAM dvt_uint w)
{
    dvt_ivec3 v;
    v.x = DVT_AS_INT(DVT_READ_HDR(w));
    v.y = DVT_AS_INT(DVT_READ_HDR(w + 1u));
    v.z = DVT_AS_INT(DVT_READ_HDR(w + 2u));
    return v;
}

#ifdef DACVOX_SVDAG32
DVT_FN dvt_scene dvt_read_scene(DVT_BUF_ONLY_PARAM)
{
    dvt_scene s;
    s.levels = DVT_READ_HDR(DVT_SVDAG32_LEVELS);
    s.inner = DVT_READ_HDR(DVT_SVDAG32_LEAF_DEPTH);
    s.leaf_log2 = 2u;
    s.kind = DVT_LEAF_GEOM4;
    s.leaves = 0u;
    s.root = DVT_READ_HDR(DVT_SVDAG32_ROOT);
    s.org = dvt_read_ivec3(DVT_BUF_ARG DVT_SVDAG32_ORIGIN);
    s.bmin = dvt_read_ivec3(DVT_BUF_ARG DVT_SVDAG32_BBOX_MIN);
    s.bmax = dvt_read_ivec3(DVT_BUF_ARG DVT_SVDAG32_BBOX_MAX);
    DVT_FIT_STACK(s);
    return s;
}

/* Node at word v: one read (the header word holds the mask). */
DVT_FN dvt_node dvt_fetch_node(DVT_BUF_PARAM dvt_level lv, dvt_uint v)
{
    dvt_node n;
    DVT_UNUSED(lv);
    n.mask = DVT_READ(v) & 0xFFu;
    n.a = v;
    n.b = 0u;
    return n;
}

DVT_FN dvt_node dvt_root(DVT_BUF_PARAM dvt_level lv, dvt_scene s) { return dvt_fetch_node(DVT_BUF_ARG lv, s.root); }

/* Child c's word: the pointer after the header, one read. */
DVT_FN dvt_uint dvt_child(DVT_BUF_PARAM dvt_level lv, dvt_node n, dvt_uint c)
{
    DVT_UNUSED(lv);
    return DVT_READ(n.a + 1u + DVT_POPCOUNT8(n.mask & ((1u << c) - 1u)));
}

/* The 4^3 leaf at word v: two reads. */
DVT_FN dvt_leaf dvt_fetch_leaf(DVT_BUF_PARAM dvt_scene s, dvt_uint v)
{
    dvt_leaf f;
    DVT_UNUSED(s);
    f.lo = DVT_READ(v);
    f.hi = DVT_READ(v + 1u);
    f.c0 = 0u;
    f.c1 = 0u;
    return f;
}
#elif defined(DACVOX_THESIS)
/* The thesis layout seen through its DAC: node at word index v has header DAC(v) = mask |
 * colour << 8 and child pointers DAC(v + 1 + k). Its depth-(L-1) nodes are the skeleton's 2^3
 * leaves (mask = occupancy of their unit cells); a hit cell's colour is the header of its unit
 * leaf, read only at the hit. */
DVT_FN dvt_scene dvt_read_scene(DVT_BUF_ONLY_PARAM)
{
    dvt_scene s;
    s.levels = DVT_READ_HDR(DVT_THESIS_LEVELS);
    s.inner = s.levels > 1u ? s.levels - 1u : 0u; /* the builder refuses L = 1 */
    s.leaf_log2 = 1u;
    s.kind = DVT_LEAF_COLOR2; /* colour 2^3, read by the thesis readers below */
    s.leaves = 0u;
    s.root = 0u;
    s.org = dvt_read_ivec3(DVT_BUF_ARG DVT_THESIS_ORIGIN);
    s.bmin = dvt_read_ivec3(DVT_BUF_ARG DVT_THESIS_BBOX_MIN);
    s.bmax = dvt_read_ivec3(DVT_BUF_ARG DVT_THESIS_BBOX_MAX);
    DVT_FIT_STACK(s);
    return s;
}

/* Node at word index v: its header through the DAC (inner nodes have colour 0). */
DVT_FN dvt_node dvt_fetch_node(DVT_BUF_PARAM dvt_level lv, dvt_uint v)
{
    dvt_node n;
    n.mask = dvt_dac_get(DVT_BUF_ARG lv, v) & 0xFFu;
    n.a = v;
    n.b = 0u;
    return n;
}

DVT_FN dvt_node dvt_root(DVT_BUF_PARAM dvt_level lv, dvt_scene s)
{
    DVT_UNUSED(s);
    return dvt_fetch_node(DVT_BUF_ARG lv, 0u);
}

/* Child c's word index: the pointer after the header, one DAC access. */
DVT_FN dvt_uint dvt_child(DVT_BUF_PARAM dvt_level lv, dvt_node n, dvt_uint c)
{
    return dvt_dac_get(DVT_BUF_ARG lv, n.a + 1u + DVT_POPCOUNT8(n.mask & ((1u << c) - 1u)));
}

/* The depth-(L-1) node at word index v as a 2^3 leaf: lo = its mask, c0 = v (for the colour). */
DVT_FN dvt_leaf dvt_fetch_leaf(DVT_BUF_PARAM dvt_scene s, dvt_uint v)
{
    dvt_leaf f;
    DVT_UNUSED(s);
    f.lo = dvt_dac_get(DVT_BUF_ARG dvt_level_get(DVT_BUF_ARG 0u), v) & 0xFFu;
    f.hi = 0u;
    f.c0 = v;
    f.c1 = 0u;
    return f;
}

/* Palette index of occupied cell u of leaf f: the header of its unit leaf (pointer k of the
 * node, k = the cell's rank in the mask) is colour << 8. Two DAC accesses, at the hit only. */
DVT_FN dvt_uint dvt_leaf_color(DVT_BUF_PARAM dvt_scene s, dvt_leaf f, dvt_uvec3 u)
{
    dvt_level lv = dvt_level_get(DVT_BUF_ARG 0u);
    dvt_uint cell = u.x + 2u * u.y + 4u * u.z;
    dvt_uint leaf;
    DVT_UNUSED(s);
    leaf = dvt_dac_get(DVT_BUF_ARG lv, f.c0 + 1u + DVT_POPCOUNT8(f.lo & ((1u << cell) - 1u)));
    return (dvt_dac_get(DVT_BUF_ARG lv, leaf) >> 8) & 0xFFu;
}
#else
/* The leaf kind (DVT_LEAF_*) of a blob with these header flags. */
DVT_FN dvt_uint dvt_kind_of(dvt_uint flags)
{
    dvt_uint leaf_log2 = (flags & DV_BLOB_FLAG_LEAF_LOG2_MASK) >> DV_BLOB_FLAG_LEAF_LOG2_SHIFT;
    if ((flags & DV_BLOB_FLAG_GEOMETRY_ONLY) != 0u) {
        if ((flags & DV_BLOB_FLAG_LEAF_MASKS_INLINE) != 0u) return DVT_LEAF_INLINE;
        return leaf_log2 == 1u ? DVT_LEAF_GEOM2 : DVT_LEAF_GEOM4;
    }
    return leaf_log2 == 1u ? DVT_LEAF_COLOR2 : DVT_LEAF_COLOR4;
}

DVT_FN dvt_scene dvt_read_scene(DVT_BUF_ONLY_PARAM)
{
    dvt_scene s;
    dvt_uint flags = DVT_READ_HDR(DV_BLOB_HDR_FLAGS);
    s.levels = DVT_READ_HDR(DV_BLOB_HDR_LEVELS);
    s.inner = DVT_READ_HDR(DV_BLOB_HDR_INNER_LEVELS);
    s.leaf_log2 = (flags & DV_BLOB_FLAG_LEAF_LOG2_MASK) >> DV_BLOB_FLAG_LEAF_LOG2_SHIFT;
    s.kind = dvt_kind_of(flags);
#ifdef DVT_SPECIALIZED
    if (dvt_specialization_fits(DVT_BUF_ARG s.kind, s.leaf_log2, s.inner) == 0u) s.inner = 0u;
#endif
#ifdef DACVOX_LEAF_KIND /* constants from here on (equal to the header's when the blob fits) */
    s.kind = DVT_U(DACVOX_LEAF_KIND);
    s.leaf_log2 = s.kind == DVT_LEAF_GEOM4 || s.kind == DVT_LEAF_COLOR4 ? 2u : 1u;
#endif
    s.leaves = DVT_READ_HDR(DV_BLOB_HDR_LEAVES_OFFSET);
    s.root = 0u;
    s.org = dvt_read_ivec3(DVT_BUF_ARG DV_BLOB_HDR_ORIGIN);
    s.bmin = dvt_read_ivec3(DVT_BUF_ARG DV_BLOB_HDR_BBOX_MIN);
    s.bmax = dvt_read_ivec3(DVT_BUF_ARG DV_BLOB_HDR_BBOX_MAX);
    DVT_FIT_STACK(s);
    return s;
}

/* Node v of its level: its child mask from the rank directory (one read), its rank base from
 * the group's anchor (one read, the same 64-byte line) and, where the level has unique
 * children, its unique mask and base (two more: the unique-mask directory has the same layout,
 * so the node's word and byte are the same). */
DVT_FN dvt_node dvt_fetch_node(DVT_BUF_PARAM dvt_level lv, dvt_uint v)
{
    dvt_node n;
    dvt_uint group = v / 45u;
    dvt_uint slot = v - group * 45u;
    dvt_uint q = slot / 3u;
    dvt_uint word = group * 16u + 1u + q;
    dvt_uint j = slot - 3u * q;
    dvt_uint w = DVT_READ(lv.rank + word);
    n.mask = (w >> (8u * j)) & 0xFFu;
    n.a = dvt_rank_base(DVT_BUF_ARG lv.rank, word, w, j);
    n.b = 0u;
#ifndef DVT_NO_UNIQUE
    /* the unique-mask directory exists exactly when the level has unique children (validated),
     * so its base says whether it does: one record read fewer per fetch */
    if (lv.urank != 0u) {
        dvt_uint uw = DVT_READ(lv.urank + word);
        n.mask = n.mask | (((uw >> (8u * j)) & 0xFFu) << 8);
        n.b = dvt_rank_base(DVT_BUF_ARG lv.urank, word, uw, j);
    }
#endif
#ifdef DVT_PLAIN_NODES
    {
        /* where its shared children's pointers start (entry a - b of the level's plain array,
         * b bits each) and its first unique child, while the level's record is at hand: a
         * descent then reads the pointer straight away, not the record first (one dependent
         * read fewer; docs/PERFORMANCE.md) */
        dvt_uint b = dvt_dac_width(lv.wlo, lv.whi, 0u);
        dvt_uint first = n.a - n.b;
        n.mask = n.mask | ((((first & 31u) * b) & 31u) << 16) | (b << 24);
        n.a = lv.dac + (first >> 5) * b + (((first & 31u) * b) >> 5);
        n.b = lv.first_unique + n.b;
    }
#endif
    return n;
}

DVT_FN dvt_node dvt_root(DVT_BUF_PARAM dvt_level lv, dvt_scene s)
{
    DVT_UNUSED(s);
    return dvt_fetch_node(DVT_BUF_ARG lv, 0u);
}

/* Entry of the level below that child c (bit c of the mask set) of node n of level lv is: a
 * unique child is SHARED + its unique rank (no read), a shared one a DAC value. */
DVT_FN dvt_uint dvt_child(DVT_BUF_PARAM dvt_level lv, dvt_node n, dvt_uint c)
{
    dvt_uint below = (1u << c) - 1u;
#ifdef DVT_PLAIN_NODES
    /* the node's resolved addresses (dvt_fetch_node): no read of the level's record */
    dvt_uint umask = (n.mask >> 8) & 0xFFu;
    dvt_uint u = DVT_POPCOUNT8(umask & below);
    dvt_uint b = (n.mask >> 24) & 0x3Fu;
    dvt_uint bit;
    DVT_UNUSED(lv);
    if (((umask >> c) & 1u) != 0u) return n.b + u;
    if (b == 0u) return 0u; /* no pointer stored: every one is 0 */
    bit = ((n.mask >> 16) & 31u) + (DVT_POPCOUNT8(n.mask & 0xFFu & below) - u) * b;
    return dvt_read_field(DVT_BUF_ARG n.a + (bit >> 5), bit & 31u, b);
#elif defined(DVT_NO_UNIQUE)
    return dvt_dac_get(DVT_BUF_ARG lv, n.a + DVT_POPCOUNT8(n.mask & 0xFFu & below));
#else
    dvt_uint umask = (n.mask >> 8) & 0xFFu;
    dvt_uint urank = n.b + DVT_POPCOUNT8(umask & below);
    if (((umask >> c) & 1u) != 0u) return lv.first_unique + urank;
    return dvt_dac_get(DVT_BUF_ARG lv, n.a + DVT_POPCOUNT8(n.mask & 0xFFu & below) - urank);
#endif
}

/* Leaf v (with inline masks: the mask itself) into registers. */
DVT_FN dvt_leaf dvt_fetch_leaf(DVT_BUF_PARAM dvt_scene s, dvt_uint v)
{
    dvt_leaf f;
    f.lo = 0u;
    f.hi = 0u;
    f.c0 = 0u;
    f.c1 = 0u;
    if (s.kind == DVT_LEAF_INLINE) {
        f.lo = v;
    } else if (s.kind == DVT_LEAF_GEOM2) {
        f.lo = (DVT_READ(s.leaves + (v >> 2)) >> (8u * (v & 3u))) & 0xFFu;
    } else if (s.kind == DVT_LEAF_GEOM4) {
        f.lo = DVT_READ(s.leaves + 2u * v);
        f.hi = DVT_READ(s.leaves + 2u * v + 1u);
    } else if (s.kind == DVT_LEAF_COLOR2) {
        f.c0 = DVT_READ(s.leaves + 2u * v);
        f.c1 = DVT_READ(s.leaves + 2u * v + 1u);
        f.lo = dvt_nonzero_bytes(f.c0) | (dvt_nonzero_bytes(f.c1) << 4);
    } else {
        /* colour 4^3: occupancy from all 16 words (cell 4j + byte of word j); the colour of
         * the cell hit is read again at the end */
        for (dvt_uint j = 0u; j < 16u; j++) {
            dvt_uint bits = dvt_nonzero_bytes(DVT_READ(s.leaves + 16u * v + j));
            if (j < 8u) f.lo = f.lo | (bits << (4u * j));
            else f.hi = f.hi | (bits << (4u * (j - 8u)));
        }
        f.c0 = v;
    }
    return f;
}
#endif

/* Occupancy bit of cell u (coordinates inside the leaf, 0..side-1). */
DVT_FN dvt_uint dvt_leaf_cell_bit(dvt_uint leaf_log2, dvt_uint kind, dvt_leaf f, dvt_uvec3 u)
{
    DVT_UNUSED(kind);
    if (leaf_log2 == 1u) return (f.lo >> (u.x + 2u * u.y + 4u * u.z)) & 1u;
    {
        dvt_uint bit = u.x + 4u * u.y + 16u * u.z;
        return ((bit < 32u ? f.lo : f.hi) >> (bit & 31u)) & 1u;
    }
}

#ifndef DACVOX_THESIS /* the thesis layout has its own, with its readers */
/* Palette index of occupied cell u (1 in geometry-only scenes). */
DVT_FN dvt_uint dvt_leaf_color(DVT_BUF_PARAM dvt_scene s, dvt_leaf f, dvt_uvec3 u)
{
    if (s.kind == DVT_LEAF_COLOR2) {
        dvt_uint cell = u.x + 2u * u.y + 4u * u.z;
        return ((cell < 4u ? f.c0 : f.c1) >> (8u * (cell & 3u))) & 0xFFu;
    }
#ifndef DACVOX_SVDAG32
    if (s.kind == DVT_LEAF_COLOR4) {
        dvt_uint cell = u.x + 4u * u.y + 16u * u.z;
        return (DVT_READ(s.leaves + 16u * f.c0 + (cell >> 2)) >> (8u * (cell & 3u))) & 0xFFu;
    }
#endif
    DVT_UNUSED(buf);
    return 1u;
}
#endif

/* ==================================== rays ==================================== */
/* The rules (glsl/README.md): a ray o + t * d in world cells is first made relative to the
 * root cube's corner, ol = o - origin. Plane P of an axis (a local integer) is crossed at
 * T(P) = (P - ol) * (1 / d), every operation in binary32. Events are ordered by (T, axis, P),
 * so at an edge or corner the x crossing comes first, then y, then z: the ray visits exactly the
 * cells an Amanatides-Woo walk with that tie rule visits. A crossing at T = +inf never happens.
 * Axes are mirrored so that every direction is >= 0; negation is exact, so the mirrored times
 * are the same floats. */

#define DVT_FLT_MAX 3.40282347e38f
#define DVT_FLT_MIN 1.17549435e-38f

DVT_FN dvt_uint dvt_finite(float v) { return DVT_ABS(v) <= DVT_FLT_MAX ? 1u : 0u; }

/* Mirrors one axis. A direction of zero or subnormal size is "still": no plane of it is ever
 * crossed. The origin's cell is clamped to [-1, 2^L] (only its side of the box matters). */
DVT_FN dvt_axis dvt_axis_setup(float o, float d, dvt_int org, dvt_int bmin, dvt_int bmax, dvt_uint side)
{
    dvt_axis a;
    DVT_PRECISE float ol = o - DVT_F(org);
    float cell = DVT_FLOOR(ol);
    dvt_uint lo = DVT_U(bmin - org);
    dvt_uint hi = DVT_U(bmax - org) + 1u;
    dvt_int c;
    if (cell < -1.0f) cell = -1.0f;
    if (cell > DVT_F(side)) cell = DVT_F(side);
    c = DVT_I(cell);
    if (DVT_ABS(d) < DVT_FLT_MIN) {
        a.im = DVT_INF;
        a.neg = 0u;
    } else {
        DVT_PRECISE float im = 1.0f / DVT_ABS(d);
        a.im = im;
        a.neg = d < 0.0f ? 1u : 0u;
    }
    if (a.neg != 0u) {
        a.om = -ol;
        a.off = -DVT_I(side);
        a.m0 = DVT_I(side) - 1 - c;
        a.lo = side - hi;
        a.hi = side - lo;
    } else {
        a.om = ol;
        a.off = 0;
        a.m0 = c;
        a.lo = lo;
        a.hi = hi;
    }
    return a;
}

/* Crossing time of mirrored plane P: (P_local - ol) / d, exactly as if unmirrored. */
DVT_FN float dvt_time(dvt_axis a, dvt_uint plane)
{
    DVT_PRECISE float t = (DVT_F(DVT_I(plane) + a.off) - a.om) * a.im;
    return t;
}

/* Event (t1, a1, p1) - plane p1 of axis a1 crossed at t1 - comes before (t2, a2, p2). The plane
 * only matters when a far origin or an extreme direction makes neighbouring planes of one axis
 * share a float t: they are still crossed in order. */
DVT_FN dvt_uint dvt_before(float t1, dvt_int a1, dvt_uint p1, float t2, dvt_int a2, dvt_uint p2)
{
    if (t1 != t2) return t1 < t2 ? 1u : 0u;
    if (a1 != a2) return a1 < a2 ? 1u : 0u;
    return p1 < p2 ? 1u : 0u;
}

/* 1 when the ray has crossed mirrored plane P of `axis` at or before event (kt, ka, kp): planes
 * at or behind the origin's cell are crossed from the start. "At": the plane of the event itself
 * is crossed, so a ray entering the box through a plane inside a node starts in the cell behind
 * it, never in the one before it (outside the box). */
DVT_FN dvt_uint dvt_crossed(dvt_axis a, dvt_uint plane, dvt_int axis, float kt, dvt_int ka, dvt_uint kp)
{
    if (DVT_I(plane) <= a.m0) return 1u;
    return dvt_before(kt, ka, kp, dvt_time(a, plane), axis, plane) == 0u ? 1u : 0u;
}

DVT_FN dvt_hit dvt_no_hit(void)
{
    dvt_hit r;
    r.hit = 0u;
    r.t = 0.0f;
    r.cell.x = 0;
    r.cell.y = 0;
    r.cell.z = 0;
    r.normal.x = 0;
    r.normal.y = 0;
    r.normal.z = 0;
    r.color = 0u;
    return r;
}

/* The first solid cell the ray o + t * d enters with t <= t_max, front to back. With
 * occlusion_only, only r.hit and r.t are filled (no colour read).
 *
 * State: the current child (lower corner p in mirrored cells, side 2^h) of the node at depth
 * L - 1 - h, and the event (kt, ka, kp) at which the ray enters it. An occupied child is entered
 * (its first grandchild chosen by comparing the mid-plane crossings with the event); an empty
 * one is left through the plane crossed first, popping while that plane is also the parent's
 * far plane. Positions are integers, so no epsilon and no restart from the root; the stack
 * holds each inner node on the path (mask, rank bases), the leaf lives in registers. */
DVT_FN dvt_hit dvt_trace(DVT_BUF_PARAM dvt_vec3 o, dvt_vec3 d, float t_max, dvt_uint occlusion_only)
{
    dvt_hit r = dvt_no_hit();
    dvt_scene s = dvt_read_scene(DVT_BUF_ONLY_ARG);
    dvt_axis ax, ay, az;
    dvt_uint side, mm, h, half_side, lm;
    float kt, bt, t, t_lim;
    dvt_int ka, ba;
    dvt_uint kp, bp;
    dvt_uvec3 p;
    dvt_uvec3 u; /* in a leaf: the current child's unmirrored cell (or 2^3 block) there */
    dvt_node n;
    dvt_level lv;
    dvt_leaf f;
#ifndef DVT_SHARED_STACK
    dvt_uint stack_mask[DVT_MAX_INNER];
    dvt_uint stack_a[DVT_MAX_INNER];
#if !defined(DACVOX_SVDAG32) && !defined(DVT_NO_UNIQUE)
    dvt_uint stack_b[DVT_MAX_INNER]; /* SVDAG32 nodes need two words */
#endif
#endif
    DVT_CHECK_STEPS_INIT(s);

    DVT_CHECK_SCENE(s);
    if (s.inner == 0u) return r;
    /* crossings at t = +inf (still axes, overflow) never happen; a NaN t_max is no limit */
    t_lim = t_max < DVT_FLT_MAX ? t_max : DVT_FLT_MAX;
    if (dvt_finite(o.x) == 0u || dvt_finite(o.y) == 0u || dvt_finite(o.z) == 0u || dvt_finite(d.x) == 0u ||
        dvt_finite(d.y) == 0u || dvt_finite(d.z) == 0u)
        return r;
    side = 1u << s.levels;
    ax = dvt_axis_setup(o.x, d.x, s.org.x, s.bmin.x, s.bmax.x, side);
    ay = dvt_axis_setup(o.y, d.y, s.org.y, s.bmin.y, s.bmax.y, side);
    az = dvt_axis_setup(o.z, d.z, s.org.z, s.bmin.z, s.bmax.z, side);
    /* past the box on an axis the ray moves away from (or along) */
    if (DVT_I(ax.hi) <= ax.m0 || DVT_I(ay.hi) <= ay.m0 || DVT_I(az.hi) <= az.m0) return r;
    /* entry event: the last near box plane crossed; (0, -1, 0) when the origin is inside */
    kt = 0.0f;
    ka = -1;
    kp = 0u;
    if (DVT_I(ax.lo) > ax.m0) {
        t = dvt_time(ax, ax.lo);
        if (dvt_before(kt, ka, kp, t, 0, ax.lo) != 0u) { kt = t; ka = 0; kp = ax.lo; }
    }
    if (DVT_I(ay.lo) > ay.m0) {
        t = dvt_time(ay, ay.lo);
        if (dvt_before(kt, ka, kp, t, 1, ay.lo) != 0u) { kt = t; ka = 1; kp = ay.lo; }
    }
    if (DVT_I(az.lo) > az.m0) {
        t = dvt_time(az, az.lo);
        if (dvt_before(kt, ka, kp, t, 2, az.lo) != 0u) { kt = t; ka = 2; kp = az.lo; }
    }
    /* exit event: the first far box plane crossed (ties: lowest axis) */
    bt = dvt_time(ax, ax.hi);
    ba = 0;
    bp = ax.hi;
    t = dvt_time(ay, ay.hi);
    if (t < bt) { bt = t; ba = 1; bp = ay.hi; }
    t = dvt_time(az, az.hi);
    if (t < bt) { bt = t; ba = 2; bp = az.hi; }
    if (dvt_before(kt, ka, kp, bt, ba, bp) == 0u || kt > t_lim) return r;

    mm = ax.neg | (ay.neg << 1) | (az.neg << 2);
    lm = (1u << s.leaf_log2) - 1u;
    lv = dvt_level_get(DVT_BUF_ARG 0u);
    n = dvt_root(DVT_BUF_ARG lv, s);
    DVT_STACK_MASK(0) = n.mask;
    DVT_STACK_A(0) = n.a;
#if !defined(DACVOX_SVDAG32) && !defined(DVT_NO_UNIQUE)
    DVT_STACK_B(0) = n.b;
#endif
    f.lo = 0u;
    f.hi = 0u;
    f.c0 = 0u;
    f.c1 = 0u;
    u.x = 0u;
    u.y = 0u;
    u.z = 0u;
    h = s.levels - 1u;
    half_side = 1u << h;
    p.x = dvt_crossed(ax, half_side, 0, kt, ka, kp) != 0u ? half_side : 0u;
    p.y = dvt_crossed(ay, half_side, 1, kt, ka, kp) != 0u ? half_side : 0u;
    p.z = dvt_crossed(az, half_side, 2, kt, ka, kp) != 0u ? half_side : 0u;
    for (;;) {
        /* depth of the current child's parent; it is an inner node while h >= leaf_log2, as
         * levels = inner + leaf_log2 (validated) */
        dvt_uint dp = s.levels - 1u - h;
        dvt_uint co = (((p.x >> h) & 1u) | (((p.y >> h) & 1u) << 1) | (((p.z >> h) & 1u) << 2)) ^ mm;
        dvt_uint occupied;
        DVT_CHECK_STEP();
        DVT_STEP();
        if (h >= s.leaf_log2) {
#ifdef DVT_NODE_IN_REGISTERS
            occupied = (n.mask >> co) & 1u;
#else
            occupied = (DVT_STACK_MASK(dp) >> co) & 1u;
#endif
        } else {
            /* inside a leaf: the child's unmirrored cell (or 2^3 block) in the leaf */
            u.x = (ax.neg != 0u ? ~p.x : p.x) & lm;
            u.y = (ay.neg != 0u ? ~p.y : p.y) & lm;
            u.z = (az.neg != 0u ? ~p.z : p.z) & lm;
            if (h == 0u) {
                occupied = dvt_leaf_cell_bit(s.leaf_log2, s.kind, f, u);
            } else {
                /* a 2^3 block of a 4^3 leaf: bits x + 4y + 16z of its 8 cells */
                dvt_uint w = (u.z >> 1) != 0u ? f.hi : f.lo;
                occupied = ((w >> (2u * (u.x >> 1) + 8u * (u.y >> 1))) & 0x00330033u) != 0u ? 1u : 0u;
            }
        }
        if (occupied != 0u) {
            if (h == 0u) {
                r.hit = 1u;
                r.t = kt;
                if (occlusion_only == 0u) {
                    r.cell.x = s.org.x + DVT_I(ax.neg != 0u ? side - 1u - p.x : p.x);
                    r.cell.y = s.org.y + DVT_I(ay.neg != 0u ? side - 1u - p.y : p.y);
                    r.cell.z = s.org.z + DVT_I(az.neg != 0u ? side - 1u - p.z : p.z);
                    r.normal.x = ka == 0 ? (ax.neg != 0u ? 1 : -1) : 0;
                    r.normal.y = ka == 1 ? (ay.neg != 0u ? 1 : -1) : 0;
                    r.normal.z = ka == 2 ? (az.neg != 0u ? 1 : -1) : 0;
                    r.color = dvt_leaf_color(DVT_BUF_ARG s, f, u);
                }
                return r;
            }
            if (h >= s.leaf_log2) {
                dvt_uint v;
#ifndef DVT_NODE_IN_REGISTERS
                n.mask = DVT_STACK_MASK(dp);
                n.a = DVT_STACK_A(dp);
#ifdef DVT_NO_UNIQUE
                n.b = 0u;
#else
                n.b = DVT_STACK_B(dp);
#endif
#endif
                /* read again at every descent, not kept from the last: a descriptor carried
                 * across steps costs registers, and our blob traced 1.2x slower on an H100 with it
                 * (docs/PERFORMANCE.md); its words are the same for every ray, so cached */
                lv = dvt_level_get(DVT_BUF_ARG dp);
                v = dvt_child(DVT_BUF_ARG lv, n, co);
                if (h > s.leaf_log2) { /* the child is an inner node too */
                    lv = dvt_level_get(DVT_BUF_ARG dp + 1u);
                    n = dvt_fetch_node(DVT_BUF_ARG lv, v);
                    DVT_STACK_MASK(dp + 1u) = n.mask;
                    DVT_STACK_A(dp + 1u) = n.a;
#if !defined(DACVOX_SVDAG32) && !defined(DVT_NO_UNIQUE)
                    DVT_STACK_B(dp + 1u) = n.b;
#endif
                } else {
                    f = dvt_fetch_leaf(DVT_BUF_ARG s, v);
                }
            }
            h = h - 1u;
            half_side = 1u << h;
            if (dvt_crossed(ax, p.x + half_side, 0, kt, ka, kp) != 0u) p.x = p.x + half_side;
            if (dvt_crossed(ay, p.y + half_side, 1, kt, ka, kp) != 0u) p.y = p.y + half_side;
            if (dvt_crossed(az, p.z + half_side, 2, kt, ka, kp) != 0u) p.z = p.z + half_side;
            continue;
        }
        /* empty: leave through the far plane crossed first (ties: lowest axis) */
        {
            dvt_uint size = 1u << h;
            dvt_uint pa = p.x;
            float xt = dvt_time(ax, p.x + size);
            dvt_int xa = 0;
            t = dvt_time(ay, p.y + size);
            if (t < xt) { xt = t; xa = 1; pa = p.y; }
            t = dvt_time(az, p.z + size);
            if (t < xt) { xt = t; xa = 2; pa = p.z; }
            if (xt > t_lim || dvt_before(xt, xa, pa + size, bt, ba, bp) == 0u) return r;
            kt = xt;
            ka = xa;
            kp = pa + size;
            /* up while that plane is also the parent's far plane: to the lowest clear bit of
             * the coordinate at or above h (pa < 2^L, so one exists) */
            if (((pa >> h) & 1u) != 0u) {
                h = h + DVT_FIND_LSB(~(pa >> h));
                if (h >= s.levels) return r;
#ifdef DVT_NODE_IN_REGISTERS
                dp = s.levels - 1u - h; /* the node there comes back from the stack */
                if (h >= s.leaf_log2) {
                    n.mask = DVT_STACK_MASK(dp);
                    n.a = DVT_STACK_A(dp);
#if !defined(DACVOX_SVDAG32) && !defined(DVT_NO_UNIQUE)
                    n.b = DVT_STACK_B(dp);
#endif
                }
#endif
                size = 1u << h;
                p.x = p.x & ~(size - 1u);
                p.y = p.y & ~(size - 1u);
                p.z = p.z & ~(size - 1u);
            }
            if (xa == 0) p.x = p.x + size;
            else if (xa == 1) p.y = p.y + size;
            else p.z = p.z + size;
        }
    }
    return r;
}

/* Palette index of world cell `cell` (0 = empty or outside the box; 1 for any solid cell of a
 * geometry-only scene): one descent, the same readers as the traversal. */
DVT_FN dvt_uint dvt_lookup(DVT_BUF_PARAM dvt_ivec3 cell)
{
    dvt_scene s = dvt_read_scene(DVT_BUF_ONLY_ARG);
    dvt_uvec3 r, u;
    dvt_node n;
    dvt_level lv;
    dvt_leaf f;
    dvt_uint v = 0u;
    dvt_uint lm;
    DVT_CHECK_SCENE(s);
    if (s.inner == 0u) return 0u;
    if (cell.x < s.bmin.x || cell.x > s.bmax.x || cell.y < s.bmin.y || cell.y > s.bmax.y || cell.z < s.bmin.z ||
        cell.z > s.bmax.z)
        return 0u;
    r.x = DVT_U(cell.x - s.org.x);
    r.y = DVT_U(cell.y - s.org.y);
    r.z = DVT_U(cell.z - s.org.z);
    lv = dvt_level_get(DVT_BUF_ARG 0u);
    n = dvt_root(DVT_BUF_ARG lv, s);
    for (dvt_uint k = 0u; k < s.inner; k++) {
        dvt_uint bit = s.levels - 1u - k;
        dvt_uint c = ((r.x >> bit) & 1u) | (((r.y >> bit) & 1u) << 1) | (((r.z >> bit) & 1u) << 2);
        if (((n.mask >> c) & 1u) == 0u) return 0u;
        v = dvt_child(DVT_BUF_ARG lv, n, c);
        if (k + 1u < s.inner) {
            lv = dvt_level_get(DVT_BUF_ARG k + 1u);
            n = dvt_fetch_node(DVT_BUF_ARG lv, v);
        }
    }
    f = dvt_fetch_leaf(DVT_BUF_ARG s, v);
    lm = (1u << s.leaf_log2) - 1u;
    u.x = r.x & lm;
    u.y = r.y & lm;
    u.z = r.z & lm;
    if (dvt_leaf_cell_bit(s.leaf_log2, s.kind, f, u) == 0u) return 0u;
    return dvt_leaf_color(DVT_BUF_ARG s, f, u);
}

/* ============================== GLSL entry points ============================== */
#ifndef DACVOX_C
/* First solid cell entered by origin + t * dir with 0 <= t <= t_max (world cells). */
dacvox_hit dacvox_first_hit(vec3 origin, vec3 dir, float t_max) { return dvt_trace(origin, dir, t_max, 0u); }
/* Whether any solid cell is entered with 0 <= t <= t_max (shadow rays). */
bool dacvox_any_hit(vec3 origin, vec3 dir, float t_max) { return dvt_trace(origin, dir, t_max, 1u).hit != 0u; }
/* Palette index of a world cell, 0 when empty. */
uint dacvox_lookup(ivec3 cell) { return dvt_lookup(cell); }
#endif

#endif /* DACVOX_GLSL_INCLUDED */
