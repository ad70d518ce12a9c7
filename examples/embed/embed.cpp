// The same host-engine integration as embed.c through the C++17 wrapper <dacvox/dacvox.hpp>:
// RAII owners, exceptions for errors, the blob as a word view for the GPU upload.
//
//     embed_cpp [scene.vox | scene.dacvox]      (none: a generated 32^3 sphere)
#include <dacvox/dacvox.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

// Stand-in for the engine's renderer: glBufferData(GL_SHADER_STORAGE_BUFFER, bytes, data, ...).
static unsigned long engine_upload_checksum(const void *data, std::size_t bytes)
{
    const unsigned char *p = static_cast<const unsigned char *>(data);
    unsigned long h = 5381;
    for (std::size_t i = 0; i < bytes; i++) h = (h * 33u + p[i]) & 0xFFFFFFFFul;
    return h;
}

static dacvox::blob load(int argc, char **argv)
{
    std::string path = argc > 1 ? argv[1] : "";
    if (path.size() > 7 && path.compare(path.size() - 7, 7, ".dacvox") == 0) return dacvox::blob::read_file(path);
    if (!path.empty()) return dacvox::blob::from_scene(dacvox::scene::read_vox(path));
    dacvox_generator gen;
    dacvox_generator_defaults(&gen, DACVOX_GEN_SPHERE);
    gen.size = 32;
    return dacvox::blob::from_scene(dacvox::scene::generate(gen));
}

int main(int argc, char **argv)
{
    try {
        dacvox::blob blob = load(argc, argv);
        if (!std::ifstream(DACVOX_GLSL_DIR "/dacvox.glsl")) throw std::runtime_error("no traversal include in " DACVOX_GLSL_DIR);
        // the lines to put before the include in the engine's shader
        std::string defines = blob.glsl_defines();
        unsigned spec[4];
        if (std::sscanf(defines.c_str(), "#define DACVOX_LEAF_KIND %u\n#define DACVOX_DAC_LEVELS %u\n#define DACVOX_UNIQUE_CHILDREN %u\n"
                        "#define DACVOX_INNER_LEVELS %u",
                        &spec[0], &spec[1], &spec[2], &spec[3]) != 4)
            throw std::runtime_error("unexpected shader defines: " + defines);
        dacvox_blob_stats st = blob.stats();
        dacvox_traversal tr;
        dacvox_error e{};
        dacvox::check(dacvox_traversal_init(&tr, blob.data(), blob.size(), &e), e);
        float origin[3] = {float(st.bbox_min[0] + st.bbox_max[0] + 1) * 0.5f,
                           float(st.bbox_min[1] + st.bbox_max[1] + 1) * 0.5f, float(st.bbox_max[2]) + 10.0f};
        float dir[3] = {0.0f, 0.0f, -1.0f};
        dacvox_hit hit{};
        dacvox_trace_first_hit(&tr, origin, dir, 1e30f, &hit);
        std::vector<std::uint8_t> cube = blob.cube(st.bbox_min[0], st.bbox_min[1], st.bbox_min[2], 8);
        unsigned long long occupied = 0;
        for (std::uint8_t c : cube) occupied += c != 0;
        std::printf("blob %lu bytes (upload %08lx), %llu voxels, pick (%d, %d, %d) colour %u, corner cube %llu cells, "
                    "include ok, shader for %u %u %u %u\n",
                    static_cast<unsigned long>(blob.bytes()), engine_upload_checksum(blob.data(), blob.bytes()),
                    static_cast<unsigned long long>(st.voxels), int(hit.cell[0]), int(hit.cell[1]), int(hit.cell[2]),
                    unsigned(hit.color), occupied, spec[0], spec[1], spec[2], spec[3]);
        return 0;
    } catch (const dacvox::error &e) {
        std::fprintf(stderr, "embed_cpp: %s\n", e.what());
    } catch (const std::exception &e) {
        std::fprintf(stderr, "embed_cpp: %s\n", e.what());
    }
    return 1;
}
