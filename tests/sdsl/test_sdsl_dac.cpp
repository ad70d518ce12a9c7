// Our DAC against sdsl-lite's dac_vector on the same sequences: every value read back from
// both must be the input value, and the sizes are printed as ratios.
//
// Debian's libsdsl-dev (2.1.1) has dac_vector<t_b> (one chunk width for every level) but not
// dac_vector_dp (optimal widths, added to sdsl-lite later). We therefore compare with the
// best t_b in 1..16 chosen after the fact for each sequence, which is what a user of that
// version could get at best, and with sdsl's default t_b = 4.
//
// Asserted on the sequences a DAG level produces (pointers into a level sorted by reference
// count: Zipf-like, geometric, small with outliers) and, when the shared corpus is present, on
// the real level-local pointer sequences of its DAGs (summed over levels, sdsl's t_b chosen
// per level): ours <= 1.10 x sdsl's best fixed width.
// docs/DAC.md explains where the difference comes from (1.5 vs ~1.06 bits per continuing
// entry for the GPU block layout, against optimal widths per level).
#include <sdsl/dac_vector.hpp>

#include <cstdio>
#include <cstring>
#include <vector>

extern "C" {
#include "harness.h"
#include "dac.h"
#include "dag.h"
}

namespace {

struct sdsl_result {
    uint64_t best_bytes = UINT64_MAX;
    unsigned best_b = 0;
    uint64_t default_bytes = 0;
    bool values_ok = true;
    unsigned misread_widths = 0; /* bit t_b set: sdsl's known misread of values >= 2^31 */
};

template <uint8_t B>
struct sweep {
    static void run(const std::vector<uint64_t> &v, sdsl_result &r)
    {
        sdsl::dac_vector<B> d(v);
        bool known_defect = false;
        for (size_t i = 0; i < v.size(); i++) {
            if (d[i] == v[i]) continue;
            /* sdsl 2.1.1 with t_b = 8 or 16 shifts a promoted (signed) int chunk into bit
             * 24 or 16, so values >= 2^31 come back sign-extended; anything else is ours to
             * report */
            if ((B == 8 || B == 16) && v[i] >= 0x80000000u && d[i] == (v[i] | 0xFFFFFFFF00000000ull)) {
                known_defect = true;
                continue;
            }
            std::fprintf(stderr, "sdsl dac_vector<%u> value %zu is %llu, expected %llu\n", (unsigned)B, i,
                         (unsigned long long)d[i], (unsigned long long)v[i]);
            r.values_ok = false;
            break;
        }
        uint64_t bytes = sdsl::size_in_bytes(d);
        if (known_defect) r.misread_widths |= 1u << B;
        else if (bytes < r.best_bytes) {
            r.best_bytes = bytes;
            r.best_b = B;
        }
        if (B == 4) r.default_bytes = bytes;
        sweep<B + 1>::run(v, r);
    }
};
template <>
struct sweep<17> {
    static void run(const std::vector<uint64_t> &, sdsl_result &) {}
};

uint32_t zipf(tu_rng *r, uint32_t range)
{
    uint32_t u = (uint32_t)(tu_rng_next(r) >> 32) | 1u;
    uint32_t v = (UINT32_MAX / u) - 1u;
    return range ? v % range : v;
}

uint32_t draw(tu_rng *r, int dist, uint32_t *acc)
{
    uint32_t x = (uint32_t)(tu_rng_next(r) >> 32);
    switch (dist) {
    case 0: return zipf(r, 50000);
    case 1: return zipf(r, 5000000);
    case 2: return x >> tu_rng_below(r, 32);
    case 3: return tu_rng_below(r, 1000) ? (x & 15u) : x;
    case 4: return x >> 20;
    case 5: return x;
    default: *acc += tu_rng_below(r, 1000); return *acc;
    }
}

const char *const names[] = {"zipf<50k (DAG pointers)", "zipf<5M", "geometric bit length", "4-bit + 0.1% outliers",
                             "uniform 12-bit", "uniform 32-bit", "sorted, gaps < 1000"};
const bool typical[] = {true, true, true, true, false, false, false};

// Our optimal DAC of one sequence: checked value by value; returns its bytes.
double ours_checked(const std::vector<uint32_t> &v, const char *what, dv_dac_choice *ch)
{
    dv_dac_options opt;
    dv_dac_desc d;
    dacvox_error e;
    dv_dac_options_defaults(&opt);
    CHECK_STATUS(dv_dac_choose(v.data(), v.size(), &opt, ch, &e), DACVOX_OK);
    std::vector<uint32_t> words((size_t)ch->dac.words);
    CHECK_STATUS(dv_dac_serialize(v.data(), v.size(), &ch->dac, words.data(), words.size(), 0, &d, &e), DACVOX_OK);
    for (size_t i = 0; i < v.size(); i++)
        if (dv_dac_get(words.data(), d, (uint32_t)i) != v[i]) {
            CHECK_MSG(0, "%s: our value %zu differs", what, i);
            break;
        }
    return 4.0 * (double)ch->dac.words;
}

// Every inner level of every corpus file's DAG, one structure per level on both sides.
void corpus_levels(const char *dir)
{
    char path[1024], line[4096];
    std::snprintf(path, sizeof path, "%s/MANIFEST.tsv", dir);
    FILE *manifest = std::fopen(path, "r");
    double ours = 0, plain = 0, sdsl_best = 0;
    uint64_t pointers = 0, levels = 0;
    if (!manifest) return;
    while (std::fgets(line, sizeof line, manifest)) {
        char *tab = std::strchr(line, '\t');
        dacvox_scene *scene = NULL;
        dacvox_dag *dag = NULL;
        if (!tab || !std::strncmp(line, "file\t", 5)) continue;
        *tab = '\0';
        std::snprintf(path, sizeof path, "%s/%s", dir, line);
        if (dacvox_vox_read_file(path, NULL, &scene, NULL) == DACVOX_OK &&
            dacvox_dag_build_voxels(scene->voxels, (size_t)scene->num_voxels, NULL, &dag, NULL) == DACVOX_OK) {
            for (uint32_t k = 0; k < dag->inner_levels; k++) {
                const dv_dag_level &lv = dag->level[k];
                std::vector<uint32_t> v(lv.children, lv.children + lv.first[lv.count]);
                std::vector<uint64_t> v64(v.begin(), v.end());
                dv_dac_choice ch;
                sdsl_result s;
                ours += ours_checked(v, line, &ch);
                plain += 4.0 * (double)ch.plain.words;
                sweep<1>::run(v64, s);
                CHECK(s.values_ok);
                sdsl_best += (double)s.best_bytes;
                pointers += v.size();
                levels++;
            }
        }
        dacvox_dag_destroy(dag);
        dacvox_scene_destroy(scene);
    }
    std::fclose(manifest);
    std::printf("%-26s %10.0f %10.0f %10.0f %10s %8.3f %8s %8.3f   (%llu levels, %llu pointers)\n",
                "corpus DAG levels", ours, plain, sdsl_best, "-", ours / sdsl_best, "-", ours / plain,
                (unsigned long long)levels, (unsigned long long)pointers);
    CHECK_MSG(ours <= 1.10 * sdsl_best, "corpus: ours %.0f bytes, sdsl best per level %.0f", ours, sdsl_best);
}

}  // namespace

int main()
{
    const size_t n = 200000;
    tu_rng r;
    tu_rng_seed(&r, 77);
    std::printf("%-26s %10s %10s %10s %10s %8s %8s %8s\n", "sequence", "ours B", "plain B", "sdsl-best", "sdsl-b4",
                "/best", "/b4", "/plain");
    for (int dist = 0; dist < 7; dist++) {
        std::vector<uint32_t> v32(n);
        std::vector<uint64_t> v64(n);
        uint32_t acc = 0;
        for (size_t i = 0; i < n; i++) v64[i] = v32[i] = draw(&r, dist, &acc);

        dv_dac_choice ch;
        double ours = ours_checked(v32, names[dist], &ch), plain = 4.0 * (double)ch.plain.words;
        sdsl_result s;
        sweep<1>::run(v64, s);
        CHECK(s.values_ok);
        std::printf("%-26s %10.0f %10.0f %10llu %10llu %8.3f %8.3f %8.3f   widths", names[dist], ours, plain,
                    (unsigned long long)s.best_bytes, (unsigned long long)s.default_bytes, ours / (double)s.best_bytes,
                    ours / (double)s.default_bytes, ours / plain);
        for (unsigned l = 0; l < ch.dac.levels; l++) std::printf(" %u", ch.dac.widths[l]);
        std::printf(" (sdsl best t_b=%u)%s\n", s.best_b,
                    s.misread_widths ? " [sdsl t_b=8/16 misread values >= 2^31: excluded]" : "");
        if (typical[dist])
            CHECK_MSG(ours <= 1.10 * (double)s.best_bytes, "%s: ours %.0f bytes, sdsl best %llu", names[dist], ours,
                      (unsigned long long)s.best_bytes);
    }
    if (tu_corpus_dir()) corpus_levels(tu_corpus_dir());
    else std::printf("corpus absent: real DAG levels not compared\n");
    return tu_finish("test_sdsl_dac");
}
