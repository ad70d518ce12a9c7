// The _dacvox extension: libdacvox's scenes, builder, blobs, traversal and renderer for numpy.
// The pure-Python package `dacvox` re-exports it; its exception classes live in dacvox/_errors.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "dacvox/dacvox.h"

namespace py = pybind11;

namespace {

// ---- errors -------------------------------------------------------------------------------

// A failed library call, carried out of the GIL-free section and turned into a dacvox.Error.
struct failure {
    dacvox_status status;
    dacvox_error detail;
};

// The Python class of each status (dacvox/_errors.py), looked up once at import. Kept for the
// life of the process on purpose: module objects outlive every call that could raise.
PyObject *g_error_classes[DACVOX_ERROR_INTERNAL + 1];
PyObject *g_error_base;

[[noreturn]] void raise_status(dacvox_status s, const dacvox_error &e)
{
    throw failure{s, e};
}

void check(dacvox_status s, const dacvox_error &e)
{
    if (s != DACVOX_OK) raise_status(s, e);
}

// A failure made here (not by the library) for a status with its own exception class.
[[noreturn]] void raise_here(dacvox_status s, const std::string &message)
{
    dacvox_error e;
    std::memset(&e, 0, sizeof e);
    e.status = s;
    e.offset = DACVOX_NO_OFFSET;
    std::snprintf(e.message, sizeof e.message, "%s", message.c_str());
    raise_status(s, e);
}

void translate_failure(const failure &f)
{
    const dacvox_error &e = f.detail;
    std::string message = (e.status == f.status && e.message[0]) ? e.message : dacvox_status_string(f.status);
    PyObject *cls = (f.status > DACVOX_OK && f.status <= DACVOX_ERROR_INTERNAL) ? g_error_classes[f.status]
                                                                               : g_error_base;
    py::object where = (e.status == f.status) ? py::str(e.where) : py::str("");
    py::object offset = (e.status == f.status && e.offset != DACVOX_NO_OFFSET) ? py::object(py::int_(e.offset))
                                                                              : py::object(py::none());
    py::object exc = py::reinterpret_borrow<py::object>(cls)(message, static_cast<int>(f.status), where, offset);
    PyErr_SetObject(cls, exc.ptr());
}

// ---- array inputs ---------------------------------------------------------------------------

char dtype_kind(const py::array &a)
{
    return a.dtype().kind();
}

// An (N, cols) array of any integer dtype, as a C-contiguous int64 copy or view.
py::array_t<int64_t, py::array::c_style | py::array::forcecast> int_rows(const py::handle &obj, py::ssize_t cols,
                                                                         const char *what)
{
    py::array a = py::array::ensure(obj);
    if (!a) throw py::type_error(std::string(what) + ": expected an array-like of integers");
    char k = dtype_kind(a);
    if (k != 'i' && k != 'u')
        throw py::type_error(std::string(what) + ": expected an integer dtype, got " +
                             std::string(py::str(a.dtype())));
    if (a.ndim() != 2 || a.shape(1) != cols)
        throw py::value_error(std::string(what) + ": expected shape (N, " + std::to_string(cols) + "), got " +
                              std::string(py::str(py::tuple(py::cast(std::vector<py::ssize_t>(
                                  a.shape(), a.shape() + a.ndim()))))));
    return py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
}

// An (N, 3) array of real numbers as C-contiguous float32.
py::array_t<float, py::array::c_style | py::array::forcecast> float_rows3(const py::handle &obj, const char *what)
{
    py::array a = py::array::ensure(obj);
    if (!a) throw py::type_error(std::string(what) + ": expected an array-like of numbers");
    char k = dtype_kind(a);
    if (k != 'f' && k != 'i' && k != 'u')
        throw py::type_error(std::string(what) + ": expected a float or integer dtype, got " +
                             std::string(py::str(a.dtype())));
    if (a.ndim() != 2 || a.shape(1) != 3)
        throw py::value_error(std::string(what) + ": expected shape (N, 3)");
    return py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
}

std::vector<double> vec3(const py::handle &obj, const char *what)
{
    std::vector<double> v;
    try {
        v = obj.cast<std::vector<double>>();
    } catch (const py::cast_error &) {
        throw py::type_error(std::string(what) + ": expected three numbers");
    }
    if (v.size() != 3) throw py::value_error(std::string(what) + ": expected three numbers");
    for (double x : v)
        if (!std::isfinite(x)) throw py::value_error(std::string(what) + ": values must be finite");
    return v;
}

py::array readonly(py::array a)
{
    a.attr("setflags")(py::arg("write") = false);
    return a;
}

// Threads for a parallel call: 0 means one per processor.
unsigned thread_count(int threads)
{
    if (threads < 0) throw py::value_error("threads must be >= 0");
    if (threads > 0) return static_cast<unsigned>(threads);
    unsigned n = std::thread::hardware_concurrency();
    return n ? n : 1u;
}

// Runs body(begin, end) over [0, count) in contiguous parts on up to `threads` threads.
template <class F> void parallel_for(size_t count, unsigned threads, F body)
{
    const size_t min_part = 4096;
    size_t parts = std::min<size_t>(threads, (count + min_part - 1) / min_part);
    if (parts <= 1) {
        body(size_t{0}, count);
        return;
    }
    std::vector<std::thread> pool;
    size_t step = (count + parts - 1) / parts;
    for (size_t p = 0; p < parts; p++) {
        size_t b = p * step, e = std::min(count, b + step);
        if (b < e) pool.emplace_back([=] { body(b, e); });
    }
    for (auto &t : pool) t.join();
}

// The bytes of a C-contiguous buffer (bytes, bytearray, memoryview, numpy array).
std::pair<const void *, size_t> contiguous_bytes(py::buffer data, const char *what)
{
    py::buffer_info info = data.request();
    py::ssize_t expect = info.itemsize;
    for (py::ssize_t k = info.ndim - 1; k >= 0; k--) {
        if (info.shape[k] > 1 && info.strides[k] != expect)
            throw py::value_error(std::string(what) + ": expected a C-contiguous buffer");
        expect *= info.shape[k];
    }
    return {info.ptr, static_cast<size_t>(info.size * info.itemsize)};
}

// A str or os.PathLike path as the file system's bytes.
std::string path_of(const py::handle &obj)
{
    py::object p = py::module_::import("os").attr("fsencode")(obj);
    return p.cast<std::string>();
}

// ---- scenes ---------------------------------------------------------------------------------

struct scene_deleter {
    void operator()(dacvox_scene *s) const { dacvox_scene_destroy(s); }
};

class Scene {
public:
    explicit Scene(dacvox_scene *s) : scene_(s) {}
    const dacvox_scene *get() const { return scene_.get(); }

    py::array voxels()
    {
        if (!voxels_) {
            const dacvox_scene *s = scene_.get();
            py::array_t<int32_t> a({static_cast<py::ssize_t>(s->num_voxels), py::ssize_t{4}});
            auto m = a.mutable_unchecked<2>();
            for (uint64_t i = 0; i < s->num_voxels; i++) {
                const dacvox_voxel &v = s->voxels[i];
                m(i, 0) = v.x;
                m(i, 1) = v.y;
                m(i, 2) = v.z;
                m(i, 3) = v.c;
            }
            voxels_ = readonly(a);
        }
        return py::reinterpret_borrow<py::array>(voxels_);
    }

    py::array palette() const
    {
        py::array_t<uint8_t> a({py::ssize_t{256}, py::ssize_t{4}});
        std::memcpy(a.mutable_data(), scene_->palette, sizeof scene_->palette);
        return a;
    }

    py::list materials() const
    {
        py::list out;
        static const char *type_names[] = {"diffuse", "metal", "glass", "emit", "blend", "media", "cloud"};
        for (uint32_t i = 0; i < scene_->num_materials; i++) {
            const dacvox_material &m = scene_->materials[i];
            py::dict d;
            d["index"] = m.index;
            d["type"] = (m.type >= 0 && m.type <= DACVOX_MATERIAL_CLOUD) ? type_names[m.type] : "unknown";
            d["weight"] = m.weight;
            d["rough"] = m.rough;
            d["spec"] = m.spec;
            d["ior"] = m.ior;
            d["att"] = m.att;
            d["flux"] = m.flux;
            d["emit"] = m.emit;
            d["ldr"] = m.ldr;
            d["metal"] = m.metal;
            d["alpha"] = m.alpha;
            d["trans"] = m.trans;
            py::dict props;
            for (uint32_t k = 0; k < m.num_properties; k++)
                props[py::str(m.properties[k].key)] = py::str(m.properties[k].value);
            d["properties"] = props;
            out.append(d);
        }
        return out;
    }

    py::list models() const
    {
        py::list out;
        for (uint32_t i = 0; i < scene_->num_models; i++) {
            const dacvox_model &m = scene_->models[i];
            py::array_t<uint8_t> xyzi({static_cast<py::ssize_t>(m.num_voxels), py::ssize_t{4}});
            if (m.num_voxels) std::memcpy(xyzi.mutable_data(), m.xyzi, static_cast<size_t>(m.num_voxels) * 4u);
            py::dict d;
            d["size"] = py::make_tuple(m.size[0], m.size[1], m.size[2]);
            d["voxels"] = xyzi;
            out.append(d);
        }
        return out;
    }

    py::list instances() const
    {
        py::list out;
        for (uint32_t i = 0; i < scene_->num_instances; i++) {
            const dacvox_instance &in = scene_->instances[i];
            py::array_t<int8_t> r({py::ssize_t{3}, py::ssize_t{3}});
            std::memcpy(r.mutable_data(), in.matrix, 9);
            py::dict d;
            d["model"] = in.model;
            d["rotation"] = r;
            d["rotation_byte"] = in.rotation;
            d["translation"] = py::make_tuple(in.translation[0], in.translation[1], in.translation[2]);
            d["hidden"] = in.hidden != 0;
            d["layer"] = in.layer;
            d["name"] = py::str(in.name ? in.name : "");
            d["node_id"] = in.node_id == UINT32_MAX ? py::object(py::none()) : py::object(py::int_(in.node_id));
            out.append(d);
        }
        return out;
    }

    py::list layers() const
    {
        py::list out;
        for (uint32_t i = 0; i < scene_->num_layers; i++) {
            const dacvox_layer &l = scene_->layers[i];
            py::dict d;
            d["id"] = l.id;
            d["name"] = py::str(l.name ? l.name : "");
            d["hidden"] = l.hidden != 0;
            d["color"] = py::make_tuple(l.color.r, l.color.g, l.color.b, l.color.a);
            out.append(d);
        }
        return out;
    }

    py::object bbox() const
    {
        if (!scene_->num_voxels) return py::none();
        const int32_t *a = scene_->bbox_min, *b = scene_->bbox_max;
        return py::make_tuple(py::make_tuple(a[0], a[1], a[2]), py::make_tuple(b[0], b[1], b[2]));
    }

    void save_vox(py::handle path_like, uint32_t version) const
    {
        std::string path = path_of(path_like);
        dacvox_vox_write_options o;
        dacvox_vox_write_options_defaults(&o);
        o.version = version;
        dacvox_error e;
        dacvox_status s;
        {
            py::gil_scoped_release nogil;
            s = dacvox_vox_write_scene_file(path.c_str(), scene_.get(), &o, &e);
        }
        check(s, e);
    }

private:
    std::unique_ptr<dacvox_scene, scene_deleter> scene_;
    py::object voxels_;
};

Scene read_vox_file(py::handle path_like, bool include_hidden, py::object frame)
{
    std::string path = path_of(path_like);
    dacvox_vox_options o;
    dacvox_vox_options_defaults(&o);
    o.include_hidden = include_hidden;
    if (!frame.is_none()) {
        long f = frame.cast<long>();
        if (f < 0 || f > INT32_MAX) throw py::value_error("frame must be None (static) or an int >= 0");
        o.frame = static_cast<int32_t>(f);
    }
    dacvox_scene *sc = nullptr;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_vox_read_file(path.c_str(), &o, &sc, &e);
    }
    check(s, e);
    return Scene(sc);
}

Scene read_vox_bytes(py::buffer data, bool include_hidden, py::object frame)
{
    auto bytes = contiguous_bytes(data, "read_vox");
    dacvox_vox_options o;
    dacvox_vox_options_defaults(&o);
    o.include_hidden = include_hidden;
    if (!frame.is_none()) {
        long f = frame.cast<long>();
        if (f < 0 || f > INT32_MAX) throw py::value_error("frame must be None (static) or an int >= 0");
        o.frame = static_cast<int32_t>(f);
    }
    size_t size = bytes.second;
    const void *ptr = bytes.first;
    dacvox_scene *sc = nullptr;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_vox_read_memory(size ? ptr : nullptr, size, &o, &sc, &e);
    }
    check(s, e);
    return Scene(sc);
}

// A (256, 3|4) integer array of 0..255 as a palette; alpha 255 when only RGB is given.
std::vector<dacvox_rgba> palette_from(const py::handle &obj)
{
    py::array a = py::array::ensure(obj);
    if (!a || (dtype_kind(a) != 'i' && dtype_kind(a) != 'u'))
        throw py::type_error("palette: expected an integer array of shape (256, 4) or (256, 3)");
    if (a.ndim() != 2 || a.shape(0) != 256 || (a.shape(1) != 3 && a.shape(1) != 4))
        throw py::value_error("palette: expected shape (256, 4) or (256, 3)");
    auto p = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
    auto u = p.unchecked<2>();
    py::ssize_t cols = a.shape(1);
    std::vector<dacvox_rgba> out(256);
    for (py::ssize_t i = 0; i < 256; i++) {
        int64_t ch[4] = {0, 0, 0, 255};
        for (py::ssize_t k = 0; k < cols; k++) {
            ch[k] = u(i, k);
            if (ch[k] < 0 || ch[k] > 255) throw py::value_error("palette: values must be in 0..255");
        }
        out[i] = dacvox_rgba{static_cast<uint8_t>(ch[0]), static_cast<uint8_t>(ch[1]), static_cast<uint8_t>(ch[2]),
                             static_cast<uint8_t>(ch[3])};
    }
    return out;
}

// (N, 4) cells and colours, or (N, 3) cells with `colors` (None: 1; an int; or an (N,) array).
std::vector<dacvox_voxel> voxels_from(const py::handle &voxels, const py::handle &colors)
{
    py::array a = py::array::ensure(voxels);
    if (!a) throw py::type_error("voxels: expected an array-like of integers");
    py::ssize_t cols = a.ndim() == 2 ? a.shape(1) : 0;
    if (cols != 3 && cols != 4) throw py::value_error("voxels: expected shape (N, 3) or (N, 4)");
    auto rows = int_rows(a, cols, "voxels");
    auto r = rows.unchecked<2>();
    py::ssize_t n = rows.shape(0);
    std::vector<int64_t> c(static_cast<size_t>(n), 1);
    if (cols == 4) {
        if (!colors.is_none()) throw py::value_error("colors: give colours in the 4th column or in colors, not both");
        for (py::ssize_t i = 0; i < n; i++) c[i] = r(i, 3);
    } else if (!colors.is_none()) {
        py::array ca = py::array::ensure(colors);
        if (!ca || (dtype_kind(ca) != 'i' && dtype_kind(ca) != 'u'))
            throw py::type_error("colors: expected an int or an integer array");
        auto cv = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(ca);
        if (cv.ndim() == 0) {
            std::fill(c.begin(), c.end(), *cv.data());
        } else if (cv.ndim() == 1 && cv.shape(0) == n) {
            for (py::ssize_t i = 0; i < n; i++) c[i] = cv.data()[i];
        } else {
            throw py::value_error("colors: expected an int or shape (N,) matching voxels");
        }
    }
    std::vector<dacvox_voxel> out(static_cast<size_t>(n));
    for (py::ssize_t i = 0; i < n; i++) {
        for (int k = 0; k < 3; k++)
            if (r(i, k) < INT32_MIN || r(i, k) > INT32_MAX)
                throw py::value_error("voxels: row " + std::to_string(i) + " has a coordinate outside int32");
        if (c[i] < 1 || c[i] > 255)
            throw py::value_error("voxels: row " + std::to_string(i) + " has colour index " + std::to_string(c[i]) +
                                  " (must be 1..255)");
        dacvox_voxel &v = out[i];
        v.x = static_cast<int32_t>(r(i, 0));
        v.y = static_cast<int32_t>(r(i, 1));
        v.z = static_cast<int32_t>(r(i, 2));
        v.c = static_cast<uint8_t>(c[i]);
        v.reserved[0] = v.reserved[1] = v.reserved[2] = 0;
    }
    return out;
}

Scene from_voxels(py::handle voxels, py::handle colors, py::handle palette)
{
    std::vector<dacvox_voxel> v = voxels_from(voxels, colors);
    std::vector<dacvox_rgba> pal;
    if (!palette.is_none()) pal = palette_from(palette);
    dacvox_scene *sc = nullptr;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_scene_from_voxels(v.empty() ? nullptr : v.data(), v.size(), pal.empty() ? nullptr : pal.data(),
                                     nullptr, &sc, &e);
    }
    check(s, e);
    return Scene(sc);
}

dacvox_generator generator_from(const std::string &kind, uint32_t size, uint32_t level, uint64_t seed)
{
    dacvox_generator_kind k;
    if (dacvox_generator_kind_from_name(kind.c_str(), &k) != DACVOX_OK)
        throw py::value_error("generate: unknown kind '" + kind + "' (menger, terrain, sphere, shell or color)");
    dacvox_generator g;
    dacvox_generator_defaults(&g, k);
    g.size = size;
    g.level = level;
    g.seed = seed;
    return g;
}

Scene generate(const std::string &kind, uint32_t size, uint32_t level, uint64_t seed, uint64_t max_voxels)
{
    dacvox_generator g = generator_from(kind, size, level, seed);
    if (max_voxels == 0) throw py::value_error("generate: max_voxels must be > 0");
    g.max_voxels = max_voxels;
    dacvox_scene *sc = nullptr;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_generate_scene(&g, &sc, &e);
    }
    check(s, e);
    return Scene(sc);
}

// ---- blobs ----------------------------------------------------------------------------------

struct words_deleter {
    void operator()(uint32_t *w) const { dacvox_free(nullptr, w); }
};

// A validated blob: the words (made with malloc by the library) and its traversal tables.
class Blob {
public:
    // Takes ownership of words and validates them; raises (freeing them) when they are invalid.
    Blob(uint32_t *words, size_t n) : words_(words), n_(n)
    {
        dacvox_error e;
        dacvox_status s;
        {
            py::gil_scoped_release nogil;
            s = dacvox_traversal_init(&tr_, words_.get(), n_, &e);
        }
        check(s, e);
    }

    const uint32_t *words() const { return words_.get(); }
    size_t num_words() const { return n_; }
    size_t nbytes() const { return n_ * 4u; }
    const dacvox_traversal *traversal() const { return &tr_; }

    void validate() const
    {
        dacvox_error e;
        dacvox_status s;
        {
            py::gil_scoped_release nogil;
            s = dacvox_blob_validate(words_.get(), n_, &e);
        }
        check(s, e);
    }

    // The blob never changes, so its stats and shader defines are computed once (each call
    // validates the words again: linear in the blob) and kept; the GIL is held while they are
    // stored.
    dacvox_blob_stats raw_stats() const
    {
        dacvox_blob_stats st;
        dacvox_error e;
        dacvox_status s;
        if (have_stats_) return stats_;
        {
            py::gil_scoped_release nogil;
            s = dacvox_blob_get_stats(words_.get(), n_, &st, &e);
        }
        check(s, e);
        stats_ = st;
        have_stats_ = true;
        return st;
    }

    std::string glsl_defines() const
    {
        char text[DACVOX_GLSL_DEFINES_SIZE];
        dacvox_error e;
        dacvox_status s;
        if (!defines_.empty()) return defines_;
        {
            py::gil_scoped_release nogil;
            s = dacvox_blob_glsl_defines(words_.get(), n_, text, sizeof text, &e);
        }
        check(s, e);
        defines_ = text;
        return defines_;
    }

    // palette[c] = colour of index c for each stored entry, zeros for the others.
    std::vector<dacvox_rgba> palette() const
    {
        std::vector<dacvox_rgba> out(256);
        dacvox_blob_get_palette(words_.get(), out.data());
        return out;
    }

private:
    std::unique_ptr<uint32_t, words_deleter> words_;
    size_t n_;
    dacvox_traversal tr_;
    mutable bool have_stats_ = false; // raw_stats()' cache
    mutable dacvox_blob_stats stats_;
    mutable std::string defines_;     // glsl_defines()' ("" until computed: the text never is)
};

std::unique_ptr<Blob> blob_from_words(uint32_t *w, size_t n)
{
    return std::unique_ptr<Blob>(new Blob(w, n));
}

void build_options_from(bool geometry_only, uint32_t leaf, dacvox_build_options *bo)
{
    if (leaf != 2 && leaf != 4) throw py::value_error("leaf must be 2 or 4");
    dacvox_build_options_defaults(bo);
    bo->geometry_only = geometry_only;
    bo->leaf_side = leaf;
}

void blob_options_from(py::object read_cost, dacvox_blob_options *o)
{
    dacvox_blob_options_defaults(o);
    if (!read_cost.is_none()) {
        double rc = read_cost.cast<double>();
        if (!std::isfinite(rc) || rc < 0) throw py::value_error("read_cost must be a finite number >= 0");
        o->read_cost = rc;
    }
}

std::unique_ptr<Blob> build(const Scene &scene, bool geometry_only, uint32_t leaf, py::object read_cost)
{
    dacvox_build_options bo;
    dacvox_blob_options o;
    build_options_from(geometry_only, leaf, &bo);
    blob_options_from(read_cost, &o);
    uint32_t *w = nullptr;
    size_t n = 0;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_blob_from_scene(scene.get(), &bo, &o, &w, &n, &e);
    }
    check(s, e);
    return blob_from_words(w, n);
}

// A generated scene built brick by brick (memory follows the unique nodes, not the voxels), as
// the CLI's `convert gen:KIND...` does.
std::unique_ptr<Blob> build_generated(const std::string &kind, uint32_t size, uint32_t level, uint64_t seed,
                                      bool geometry_only, uint32_t leaf, uint32_t brick, py::object read_cost)
{
    dacvox_generator g = generator_from(kind, size, level, seed);
    dacvox_build_options bo;
    dacvox_blob_options o;
    build_options_from(geometry_only, leaf, &bo);
    blob_options_from(read_cost, &o);
    dacvox_rgba palette[256];
    int32_t lo[3], hi[3];
    dacvox_dag *dag = nullptr;
    uint32_t *w = nullptr;
    size_t n = 0;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_generator_palette(&g, palette, &e);
        if (s == DACVOX_OK) s = dacvox_generator_bounds(&g, lo, hi, &e);
        if (s == DACVOX_OK) s = dacvox_dag_build_bricks(lo, hi, brick, dacvox_generate_brick, &g, &bo, &dag, &e);
        if (s == DACVOX_OK) s = dacvox_blob_encode(dag, geometry_only ? nullptr : palette, nullptr, 0, &o, &w, &n, &e);
        dacvox_dag_destroy(dag);
    }
    check(s, e);
    return blob_from_words(w, n);
}

std::unique_ptr<Blob> blob_load(py::handle path_like)
{
    std::string path = path_of(path_like);
    uint32_t *w = nullptr;
    size_t n = 0;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_blob_read_file(path.c_str(), nullptr, &w, &n, &e);
    }
    check(s, e);
    return blob_from_words(w, n);
}

// Little-endian bytes -> words, validated. A size that is not whole words is TRUNCATED, unless
// the bytes are not a blob at all (then NOT_BLOB says so).
std::unique_ptr<Blob> blob_from_bytes(py::buffer data)
{
    auto bytes = contiguous_bytes(data, "from_bytes");
    size_t size = bytes.second;
    const unsigned char *b = static_cast<const unsigned char *>(bytes.first);
    size_t n = size / 4;
    if (n == 0) raise_here(DACVOX_ERROR_NOT_BLOB, "not a .dacvox blob (" + std::to_string(size) + " bytes)");
    uint32_t *w = static_cast<uint32_t *>(std::malloc(n * 4));
    if (!w) throw std::bad_alloc();
    for (size_t i = 0; i < n; i++)
        w[i] = static_cast<uint32_t>(b[4 * i]) | static_cast<uint32_t>(b[4 * i + 1]) << 8 |
               static_cast<uint32_t>(b[4 * i + 2]) << 16 | static_cast<uint32_t>(b[4 * i + 3]) << 24;
    if (size % 4) {
        dacvox_error e;
        dacvox_status s = dacvox_blob_validate(w, n, &e);
        std::free(w);
        if (s == DACVOX_ERROR_NOT_BLOB) raise_status(s, e);
        raise_here(DACVOX_ERROR_TRUNCATED,
                   "blob size " + std::to_string(size) + " bytes is not a whole number of 32-bit words");
    }
    return blob_from_words(w, n);
}

py::bytes blob_to_bytes(const Blob &b)
{
    std::string out(b.nbytes(), '\0');
    const uint32_t *w = b.words();
    for (size_t i = 0; i < b.num_words(); i++)
        for (int k = 0; k < 4; k++) out[4 * i + k] = static_cast<char>((w[i] >> (8 * k)) & 0xffu);
    return py::bytes(out);
}

void blob_save(const Blob &b, py::handle path_like)
{
    std::string path = path_of(path_like);
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_blob_write_file(path.c_str(), b.words(), b.num_words(), &e);
    }
    check(s, e);
}

py::array blob_voxels(const Blob &b, uint64_t max_voxels)
{
    if (max_voxels == 0) throw py::value_error("max_voxels must be > 0");
    dacvox_blob_read_options o;
    dacvox_blob_read_options_defaults(&o);
    o.max_voxels = max_voxels;
    dacvox_voxel *v = nullptr;
    uint64_t count = 0;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_blob_decode_voxels(b.words(), b.num_words(), &o, &v, &count, &e);
    }
    check(s, e);
    std::unique_ptr<dacvox_voxel, void (*)(dacvox_voxel *)> owned(v, [](dacvox_voxel *p) { dacvox_free(nullptr, p); });
    py::array_t<int32_t> a({static_cast<py::ssize_t>(count), py::ssize_t{4}});
    int32_t *out = a.mutable_data();
    for (uint64_t i = 0; i < count; i++) {
        out[4 * i] = v[i].x;
        out[4 * i + 1] = v[i].y;
        out[4 * i + 2] = v[i].z;
        out[4 * i + 3] = v[i].c;
    }
    return a;
}

py::array blob_lookup(const Blob &b, py::handle cells)
{
    auto rows = int_rows(cells, 3, "cells");
    size_t n = static_cast<size_t>(rows.shape(0));
    py::array_t<uint8_t> out(static_cast<py::ssize_t>(n));
    const int64_t *c = rows.data();
    uint8_t *o = out.mutable_data();
    {
        py::gil_scoped_release nogil;
        for (size_t i = 0; i < n; i++) {
            const int64_t *p = c + 3 * i;
            bool in32 = p[0] >= INT32_MIN && p[0] <= INT32_MAX && p[1] >= INT32_MIN && p[1] <= INT32_MAX &&
                        p[2] >= INT32_MIN && p[2] <= INT32_MAX;
            // A cell beyond int32 lies outside every blob's scene: empty.
            o[i] = in32 ? static_cast<uint8_t>(dacvox_blob_lookup(b.words(), static_cast<int32_t>(p[0]),
                                                                  static_cast<int32_t>(p[1]),
                                                                  static_cast<int32_t>(p[2])))
                        : uint8_t{0};
        }
    }
    return out;
}

// The cells of a cube (dacvox_blob_decode_cube) as a (side, side, side) uint8 array indexed [z, y, x].
py::array blob_cube(const Blob &b, py::handle corner, int64_t side)
{
    std::vector<int64_t> p;
    try {
        p = corner.cast<std::vector<int64_t>>();
    } catch (const py::cast_error &) {
        throw py::type_error("corner: expected three integers");
    }
    if (p.size() != 3) throw py::value_error("corner: expected three integers");
    for (int a = 0; a < 3; a++)
        if (p[a] < INT32_MIN || p[a] > INT32_MAX) throw py::value_error("corner: each coordinate must fit in int32");
    if (side < 1 || side > int64_t{DACVOX_BUILD_MAX_BRICK_SIDE})
        throw py::value_error("side must be 1.." + std::to_string(DACVOX_BUILD_MAX_BRICK_SIDE));
    py::array_t<uint8_t> out({side, side, side});
    uint64_t occupied = 0;
    dacvox_error e;
    dacvox_status s;
    {
        py::gil_scoped_release nogil;
        s = dacvox_blob_decode_cube(b.words(), static_cast<int32_t>(p[0]), static_cast<int32_t>(p[1]),
                                    static_cast<int32_t>(p[2]), static_cast<uint32_t>(side), out.mutable_data(),
                                    &occupied, &e);
    }
    check(s, e);
    return out;
}

PyObject *g_trace_result; // collections.namedtuple TraceResult, made at import

struct ray_arrays {
    py::array_t<float, py::array::c_style | py::array::forcecast> o, d;
    size_t n;
};

ray_arrays rays_from(py::handle origins, py::handle dirs)
{
    ray_arrays r{float_rows3(origins, "origins"), float_rows3(dirs, "dirs"), 0};
    if (r.o.shape(0) != r.d.shape(0)) throw py::value_error("origins and dirs must have the same number of rows");
    r.n = static_cast<size_t>(r.o.shape(0));
    return r;
}

py::object blob_trace(const Blob &b, py::handle origins, py::handle dirs, float t_max, int threads)
{
    ray_arrays r = rays_from(origins, dirs);
    unsigned nt = thread_count(threads);
    py::ssize_t n = static_cast<py::ssize_t>(r.n);
    py::array_t<bool> hit(n);
    py::array_t<float> t(n);
    py::array_t<int32_t> cell({n, py::ssize_t{3}});
    py::array_t<int8_t> normal({n, py::ssize_t{3}});
    py::array_t<uint8_t> c(n);
    bool *ph = hit.mutable_data();
    float *pt = t.mutable_data();
    int32_t *pc = cell.mutable_data();
    int8_t *pn = normal.mutable_data();
    uint8_t *pcol = c.mutable_data();
    const float *po = r.o.data(), *pd = r.d.data();
    const dacvox_traversal *tr = b.traversal();
    {
        py::gil_scoped_release nogil;
        parallel_for(r.n, nt, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; i++) {
                dacvox_hit h;
                dacvox_trace_first_hit(tr, po + 3 * i, pd + 3 * i, t_max, &h);
                ph[i] = h.hit != 0;
                pt[i] = h.hit ? h.t : std::numeric_limits<float>::infinity();
                pcol[i] = static_cast<uint8_t>(h.color);
                for (int k = 0; k < 3; k++) {
                    pc[3 * i + k] = h.cell[k];
                    pn[3 * i + k] = static_cast<int8_t>(h.normal[k]);
                }
            }
        });
    }
    return py::reinterpret_borrow<py::object>(g_trace_result)(hit, t, cell, normal, c);
}

py::array blob_occluded(const Blob &b, py::handle origins, py::handle dirs, float t_max, int threads)
{
    ray_arrays r = rays_from(origins, dirs);
    unsigned nt = thread_count(threads);
    py::array_t<bool> out(static_cast<py::ssize_t>(r.n));
    bool *po = out.mutable_data();
    const float *o = r.o.data(), *d = r.d.data();
    const dacvox_traversal *tr = b.traversal();
    {
        py::gil_scoped_release nogil;
        parallel_for(r.n, nt, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; i++) po[i] = dacvox_trace_any_hit(tr, o + 3 * i, d + 3 * i, t_max) != 0;
        });
    }
    return out;
}

// ---- cameras and rendering ------------------------------------------------------------------

dacvox_camera camera_from(const Blob &b, uint32_t width, uint32_t height, py::handle eye, py::handle target,
                          py::handle up, double fov, double azimuth, double elevation, double distance)
{
    dacvox_camera cam;
    std::memset(&cam, 0, sizeof cam);
    cam.width = width;
    cam.height = height;
    cam.fov_y_deg = fov;
    std::vector<double> u = vec3(up, "up");
    if (eye.is_none()) {
        // No eye: orbit the scene's bounding box (target and up as orbit gives them).
        if (!target.is_none()) throw py::value_error("target needs an eye (or give neither to orbit the scene)");
        dacvox_blob_stats st = b.raw_stats();
        int32_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        if (st.voxels) {
            std::memcpy(lo, st.bbox_min, sizeof lo);
            std::memcpy(hi, st.bbox_max, sizeof hi);
        }
        dacvox_error e;
        check(dacvox_camera_orbit(&cam, lo, hi, azimuth, elevation, distance, &e), e);
        return cam;
    }
    if (target.is_none()) throw py::value_error("an eye needs a target");
    std::vector<double> ev = vec3(eye, "eye"), tv = vec3(target, "target");
    for (int k = 0; k < 3; k++) {
        cam.eye[k] = ev[k];
        cam.target[k] = tv[k];
        cam.up[k] = u[k];
    }
    return cam;
}

py::tuple blob_camera_rays(const Blob &b, uint32_t width, uint32_t height, py::handle eye, py::handle target,
                           py::handle up, double fov, double azimuth, double elevation, double distance)
{
    dacvox_camera cam = camera_from(b, width, height, eye, target, up, fov, azimuth, elevation, distance);
    dacvox_ray_frame f;
    dacvox_error e;
    check(dacvox_camera_frame(&cam, &f, &e), e);
    py::ssize_t h = height, w = width;
    py::array_t<float> o({h, w, py::ssize_t{3}}), d({h, w, py::ssize_t{3}});
    float *po = o.mutable_data(), *pd = d.mutable_data();
    for (uint32_t y = 0; y < height; y++)
        for (uint32_t x = 0; x < width; x++) {
            size_t i = (static_cast<size_t>(y) * width + x) * 3;
            dacvox_camera_ray(&f, x, y, po + i, pd + i);
        }
    return py::make_tuple(o, d);
}

py::array blob_render(const Blob &b, uint32_t width, uint32_t height, py::handle eye, py::handle target,
                      py::handle up, double fov, bool shadows, double azimuth, double elevation, double distance,
                      py::handle light, py::object ambient, py::handle background, int threads)
{
    dacvox_camera cam = camera_from(b, width, height, eye, target, up, fov, azimuth, elevation, distance);
    dacvox_render_options ro;
    dacvox_render_options_defaults(&ro);
    ro.shadows = shadows;
    if (!light.is_none()) {
        std::vector<double> l = vec3(light, "light");
        for (int k = 0; k < 3; k++) ro.light_dir[k] = static_cast<float>(l[k]);
    }
    if (!ambient.is_none()) ro.ambient = ambient.cast<float>();
    if (!background.is_none()) {
        std::vector<double> bg = vec3(background, "background");
        for (double v : bg)
            if (v < 0 || v > 255) throw py::value_error("background: values must be in 0..255");
        ro.background = dacvox_rgba{static_cast<uint8_t>(bg[0]), static_cast<uint8_t>(bg[1]),
                                    static_cast<uint8_t>(bg[2]), 255};
    }
    dacvox_ray_frame frame;
    dacvox_error e;
    check(dacvox_camera_frame(&cam, &frame, &e), e);
    unsigned nt = thread_count(threads);
    dacvox_tracer tracer;
    dacvox_tracer_blob(&tracer, b.traversal());
    std::vector<uint8_t> rgba(static_cast<size_t>(width) * height * 4);
    std::vector<dacvox_status> status(nt, DACVOX_OK);
    std::vector<dacvox_error> errors(nt);
    {
        py::gil_scoped_release nogil;
        // Bands of rows, one per thread: shading is per pixel, so any split gives the same image.
        std::vector<std::thread> pool;
        uint32_t band = (height + nt - 1) / nt;
        for (unsigned t = 0; t < nt; t++) {
            uint32_t y0 = t * band;
            if (y0 >= height) break;
            uint32_t h = std::min(band, height - y0);
            auto job = [&, t, y0, h] {
                status[t] = dacvox_render_rect(&tracer, &cam, &ro, 0, y0, width, h,
                                               rgba.data() + static_cast<size_t>(y0) * width * 4, width * 4u,
                                               nullptr, &errors[t]);
            };
            if (t + 1 == nt || y0 + h >= height) job();
            else pool.emplace_back(job);
        }
        for (auto &th : pool) th.join();
    }
    for (unsigned t = 0; t < nt; t++) check(status[t], errors[t]);
    py::array_t<uint8_t> img({py::ssize_t{height}, py::ssize_t{width}, py::ssize_t{3}});
    uint8_t *out = img.mutable_data();
    for (size_t i = 0, n = static_cast<size_t>(width) * height; i < n; i++)
        for (int k = 0; k < 3; k++) out[3 * i + k] = rgba[4 * i + k];
    return img;
}

// ---- stats: the keys and values of `dacvox info --json`, in its order ----------------------

// The #define lines that specialise glsl/dacvox.glsl for this blob (dacvox_blob_glsl_defines).
std::string blob_glsl_defines(const Blob &b) { return b.glsl_defines(); }

py::dict blob_stats(const Blob &b)
{
    dacvox_blob_stats st = b.raw_stats();
    auto per_level = [&](auto get) {
        py::list l;
        for (uint32_t k = 0; k < st.inner_levels; k++) l.append(get(st.level[k]));
        return l;
    };
    py::dict d;
    d["format"] = "dacvox";
    d["version"] = std::to_string(st.format_major) + "." + std::to_string(st.format_minor);
    d["mode"] = st.geometry_only ? "geometry" : "colour";
    d["leaf_side"] = st.leaf_side;
    d["leaf_masks_inline"] = st.leaf_masks_inline != 0;
    d["checksums"] = st.checksums != 0;
    d["voxels"] = st.voxels;
    if (st.voxels) {
        d["bbox_min"] = py::list(py::make_tuple(st.bbox_min[0], st.bbox_min[1], st.bbox_min[2]));
        d["bbox_max"] = py::list(py::make_tuple(st.bbox_max[0], st.bbox_max[1], st.bbox_max[2]));
    } else {
        d["bbox_min"] = py::none();
        d["bbox_max"] = py::none();
    }
    d["levels"] = st.levels;
    d["inner_levels"] = st.inner_levels;
    d["nodes_total"] = st.nodes_total;
    d["nodes_per_level"] = per_level([](const dacvox_blob_level_stats &l) { return l.nodes; });
    d["pointers_per_level"] = per_level([](const dacvox_blob_level_stats &l) { return l.pointers; });
    d["unique_per_level"] = per_level([](const dacvox_blob_level_stats &l) { return l.unique; });
    d["pointer_encoding"] = per_level(
        [](const dacvox_blob_level_stats &l) { return std::string(l.encoding == DACVOX_BLOB_DAC ? "dac" : "plain"); });
    d["dac_widths"] = per_level([](const dacvox_blob_level_stats &l) {
        py::list w;
        for (uint32_t i = 0; i < l.dac_levels; i++) w.append(l.dac_widths[i]);
        return w;
    });
    d["leaves"] = st.leaves;
    d["materials"] = st.materials;
    d["palette"] = st.has_palette != 0;
    py::dict bytes;
    bytes["total"] = st.bytes_total;
    bytes["header"] = st.bytes_header;
    bytes["directory"] = st.bytes_directory;
    bytes["masks_rank"] = st.bytes_masks_rank;
    bytes["pointers"] = st.bytes_pointers;
    bytes["leaves"] = st.bytes_leaves;
    bytes["palette"] = st.bytes_palette;
    bytes["materials"] = st.bytes_materials;
    bytes["padding"] = st.bytes_padding;
    bytes["masks_rank_by_level"] = per_level([](const dacvox_blob_level_stats &l) { return l.masks_rank_bytes; });
    bytes["pointers_by_level"] = per_level([](const dacvox_blob_level_stats &l) { return l.pointer_bytes; });
    d["bytes"] = bytes;
    d["bits_per_voxel"] = st.bits_per_voxel;
    py::dict defines; // the "#define NAME VALUE" lines of blob_glsl_defines, in order
    std::string text;
    try {
        text = blob_glsl_defines(b);
    } catch (const failure &f) {
        // a later format minor's layout: no specialisation, an empty dict (the generic shader)
        if (f.status != DACVOX_ERROR_UNSUPPORTED) throw;
    }
    for (size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1) {
        std::string line = text.substr(at + 8, end - at - 8); // after "#define "
        size_t space = line.find(' ');
        defines[py::str(line.substr(0, space))] = std::stoul(line.substr(space + 1));
    }
    d["glsl_defines"] = defines;
    return d;
}

// The words as a read-only numpy array that shares the blob's memory (and keeps it alive).
py::array blob_words(py::object self)
{
    const Blob &b = self.cast<const Blob &>();
    py::array a(py::dtype::of<uint32_t>(), {static_cast<py::ssize_t>(b.num_words())}, {py::ssize_t{4}},
                b.words(), self);
    return readonly(a);
}

void load_error_classes()
{
    py::module_ errors = py::module_::import("dacvox._errors");
    g_error_base = py::object(errors.attr("Error")).release().ptr();
    py::dict by_status = errors.attr("_BY_STATUS");
    for (int s = 1; s <= DACVOX_ERROR_INTERNAL; s++) {
        py::int_ key(s);
        g_error_classes[s] = by_status.contains(key) ? by_status[key].cast<py::object>().release().ptr() : g_error_base;
        if (g_error_classes[s] == g_error_base) Py_INCREF(g_error_base);
    }
}

} // namespace

PYBIND11_MODULE(_dacvox, m)
{
    m.doc() = "libdacvox bindings (use the `dacvox` package, which re-exports these)";
    load_error_classes();
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const failure &f) {
            translate_failure(f);
        }
    });
    g_trace_result = py::module_::import("collections")
                         .attr("namedtuple")("TraceResult", py::make_tuple("hit", "t", "cell", "normal", "c"))
                         .release()
                         .ptr();
    m.attr("TraceResult") = py::reinterpret_borrow<py::object>(g_trace_result);
    m.def("version_string", [] { return std::string(dacvox_version_string()); },
          "Version of the linked libdacvox, e.g. '0.1.0'.");
    m.def("status_string", [](int s) { return std::string(dacvox_status_string(static_cast<dacvox_status>(s))); },
          py::arg("status"), "The library's short description of a status code.");
    m.def("default_palette", [] {
        py::array_t<uint8_t> a({py::ssize_t{256}, py::ssize_t{4}});
        std::memcpy(a.mutable_data(), dacvox_default_palette(), 256 * 4);
        return a;
    }, "MagicaVoxel's default palette as a (256, 4) uint8 array (row c = colour of index c).");

    py::class_<Scene>(m, "Scene", "A voxel scene: a .vox file read, a generated scene or numpy voxels.")
        .def_property_readonly("voxels", &Scene::voxels,
                               "(N, 4) int32 read-only array of x, y, z, c: distinct world cells sorted by (x, y, z)")
        .def_property_readonly("palette", &Scene::palette, "(256, 4) uint8 RGBA; row c is the colour of index c")
        .def_property_readonly("has_palette", [](const Scene &s) { return s.get()->has_palette != 0; },
                               "True when the file had an RGBA chunk (else the default palette)")
        .def_property_readonly("materials", &Scene::materials, "list of dicts: index, type, weight, rough, ...")
        .def_property_readonly("models", &Scene::models, "list of dicts: size (x, y, z), voxels (n, 4) uint8 XYZI")
        .def_property_readonly("instances", &Scene::instances,
                               "list of dicts: model, rotation (3x3 int8), rotation_byte, translation, hidden, "
                               "layer, name, node_id")
        .def_property_readonly("layers", &Scene::layers, "list of dicts: id, name, hidden, color")
        .def_property_readonly("version", [](const Scene &s) { return s.get()->version; }, ".vox version number")
        .def_property_readonly("bbox", &Scene::bbox, "((x0, y0, z0), (x1, y1, z1)) inclusive, or None when empty")
        .def_property_readonly("num_voxels", [](const Scene &s) { return s.get()->num_voxels; })
        .def("__len__", [](const Scene &s) { return s.get()->num_voxels; })
        .def("save_vox", &Scene::save_vox, py::arg("path"), py::arg("version") = 150,
             "Writes the voxels, palette and materials as a .vox file (atomically).")
        .def("__repr__", [](const Scene &s) {
            return "<dacvox.Scene " + std::to_string(s.get()->num_voxels) + " voxels, " +
                   std::to_string(s.get()->num_models) + " models>";
        });

    py::class_<Blob>(m, "Blob", py::buffer_protocol(),
                     "A validated .dacvox blob: the file bytes and the GPU buffer (uint32 words).")
        .def_buffer([](Blob &b) {
            return py::buffer_info(const_cast<uint32_t *>(b.words()), sizeof(uint32_t),
                                   py::format_descriptor<uint32_t>::format(), 1,
                                   {static_cast<py::ssize_t>(b.num_words())}, {py::ssize_t{4}}, true);
        })
        .def_static("load", &blob_load, py::arg("path"), "Reads and validates a .dacvox file.")
        .def_static("from_bytes", &blob_from_bytes, py::arg("data"),
                    "A blob from little-endian bytes (any bytes-like object), validated.")
        .def("save", &blob_save, py::arg("path"), "Writes the blob to path atomically.")
        .def("to_bytes", &blob_to_bytes, "The blob as little-endian bytes (the file's content).")
        .def("__bytes__", &blob_to_bytes)
        .def("validate", &Blob::validate, "Checks every rule of the format again; raises on failure.")
        .def("voxels", &blob_voxels, py::arg("max_voxels") = uint64_t{1} << 28,
             "Decodes the occupied cells: (N, 4) int32 x, y, z, c sorted by (x, y, z).")
        .def("lookup", &blob_lookup, py::arg("cells"),
             "Colour index (0 = empty) of each (N, 3) integer cell, as an (N,) uint8 array.")
        .def("cube", &blob_cube, py::arg("corner"), py::arg("side"),
             "The cells of the cube of side `side` (1..1024) with minimum corner (x, y, z), as a "
             "(side, side, side) uint8 array indexed [z, y, x] (0 = empty).")
        .def("trace", &blob_trace, py::arg("origins"), py::arg("dirs"),
             py::arg("t_max") = std::numeric_limits<float>::infinity(), py::arg("threads") = 0,
             "First hits of rays o + t d: TraceResult(hit bool, t float32 (inf on a miss), cell (N,3) int32, "
             "normal (N,3) int8, c uint8).")
        .def("occluded", &blob_occluded, py::arg("origins"), py::arg("dirs"),
             py::arg("t_max") = std::numeric_limits<float>::infinity(), py::arg("threads") = 0,
             "Shadow rays: True where a solid cell is met with 0 <= t <= t_max.")
        .def("camera_rays", &blob_camera_rays, py::arg("width"), py::arg("height"), py::arg("eye") = py::none(),
             py::arg("target") = py::none(), py::arg("up") = py::make_tuple(0, 0, 1), py::arg("fov") = 45.0,
             py::arg("azimuth") = 30.0, py::arg("elevation") = 20.0, py::arg("distance") = 0.5,
             "The renderer's primary rays: (origins, dirs), each (H, W, 3) float32.")
        .def("render", &blob_render, py::arg("width"), py::arg("height"), py::arg("eye") = py::none(),
             py::arg("target") = py::none(), py::arg("up") = py::make_tuple(0, 0, 1), py::arg("fov") = 45.0,
             py::arg("shadows") = false, py::arg("azimuth") = 30.0, py::arg("elevation") = 20.0,
             py::arg("distance") = 0.5, py::arg("light") = py::none(), py::arg("ambient") = py::none(),
             py::arg("background") = py::none(), py::arg("threads") = 0,
             "Renders an (H, W, 3) uint8 image; without eye/target the camera orbits the scene.")
        .def("stats", &blob_stats, "The figures of `dacvox info --json` as a dict (same keys, no 'file').")
        .def("glsl_defines", &blob_glsl_defines,
             "The #define lines that specialise glsl/dacvox.glsl for this blob (put them before the include); "
             "UnsupportedError for a later format minor's layout, which only the generic shader reads.")
        .def_property_readonly("palette", [](const Blob &b) {
            py::array_t<uint8_t> a({py::ssize_t{256}, py::ssize_t{4}});
            std::memcpy(a.mutable_data(), b.palette().data(), 256 * 4);
            return a;
        }, "(256, 4) uint8: the blob's palette entries (zeros for entries it does not store)")
        .def_property_readonly("nbytes", &Blob::nbytes, "size in bytes")
        .def_property_readonly("words", &blob_words, "read-only uint32 numpy view of the words (zero-copy)")
        .def("__len__", &Blob::num_words)
        .def("__repr__", [](const Blob &b) { return "<dacvox.Blob " + std::to_string(b.nbytes()) + " bytes>"; });

    m.def("read_vox_file", &read_vox_file, py::arg("path"), py::arg("include_hidden") = false,
          py::arg("frame") = py::none(), "Reads a .vox file (use dacvox.read_vox).");
    m.def("read_vox_bytes", &read_vox_bytes, py::arg("data"), py::arg("include_hidden") = false,
          py::arg("frame") = py::none(), "Reads a .vox from bytes (use dacvox.read_vox).");
    m.def("from_voxels", &from_voxels, py::arg("voxels"), py::arg("colors") = py::none(),
          py::arg("palette") = py::none(),
          "A scene from numpy voxels: (N, 4) integer x, y, z, c, or (N, 3) cells with colors (None: 1,\n"
          "an int, or an (N,) array). c must be 1..255; the last voxel of a cell wins. palette:\n"
          "(256, 4) or (256, 3) integers 0..255 (row c = colour of index c), None for the default.");
    m.def("generate", &generate, py::arg("kind"), py::arg("size") = 64u, py::arg("level") = 3u,
          py::arg("seed") = uint64_t{1}, py::arg("max_voxels") = uint64_t{1} << 28,
          "A built-in scene: kind 'menger' (level 0..12), 'terrain' (size, seed), 'sphere', 'shell'\n"
          "(size) or 'color'. LimitError past max_voxels.");
    m.def("build", &build, py::arg("scene"), py::arg("geometry_only") = false, py::arg("leaf") = 2u,
          py::arg("read_cost") = py::none(),
          "Builds the scene's DAG and encodes it as a blob (leaf 2 or 4; geometry_only drops colours;\n"
          "read_cost: the encoder's price of a read, None for the library default).");
    m.def("build_generated", &build_generated, py::arg("kind"), py::arg("size") = 64u, py::arg("level") = 3u,
          py::arg("seed") = uint64_t{1}, py::arg("geometry_only") = false, py::arg("leaf") = 2u,
          py::arg("brick") = 64u, py::arg("read_cost") = py::none(),
          "A generated scene built brick by brick (memory follows the unique nodes, not the voxels),\n"
          "as `dacvox convert gen:KIND...` does; the same blob as the CLI's.");
}
