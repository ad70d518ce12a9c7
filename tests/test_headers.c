/* Every public header compiles first in a file, alone and before the others, as C99 with the
 * suite's warnings (-Werror in CI): tests/CMakeLists.txt generates one file per header of
 * include/dacvox/ (header_first.c.in), so a header that needs another one it does not include
 * breaks this build (dacvox/vox.h first did, until base.h). At run time each file answers the
 * version it saw, which must be the library's. */
#include "harness.h"

#include "dacvox/dacvox.h"
#include "test_headers_list.h" /* generated: DV_HEADERS, one DV_H(name) per public header */

#define DV_H(name) unsigned dacvox_test_header_##name(void);
DV_HEADERS
#undef DV_H

int main(void)
{
    int n = 0;
#define DV_H(name)                                                                                          \
    CHECK_MSG(dacvox_test_header_##name() == dacvox_version(), "dacvox/" #name ".h saw version %u", \
              dacvox_test_header_##name());                                                                 \
    n++;
    DV_HEADERS
#undef DV_H
    CHECK_MSG(n >= 8, "%d public headers", n); /* base, blob, build, dacvox, generate, render, traverse, vox */
    printf("headers: %d public headers, each first in its own file\n", n);
    return tu_finish("test_headers");
}
