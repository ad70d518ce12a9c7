/* Version macros, status strings and the error-detail helper. */
#include "harness.h"
#include "util.h"

#include <string.h>

int main(void)
{
    int s;
    dacvox_error e;
    CHECK(dacvox_version() == DACVOX_VERSION);
    CHECK(strcmp(dacvox_version_string(), DACVOX_VERSION_STRING) == 0);
    for (s = 0; s <= DACVOX_ERROR_INTERNAL; s++) {
        const char *str = dacvox_status_string((dacvox_status)s);
        CHECK(str && *str && strcmp(str, "unknown status") != 0);
    }
    CHECK(strcmp(dacvox_status_string((dacvox_status)999), "unknown status") == 0);
    CHECK(dv_error(&e, DACVOX_ERROR_MALFORMED, "XYZI", 12, "voxel %d outside", 3) == DACVOX_ERROR_MALFORMED);
    CHECK(e.status == DACVOX_ERROR_MALFORMED && e.offset == 12 && !strcmp(e.where, "XYZI"));
    CHECK(!strcmp(e.message, "voxel 3 outside"));
    CHECK(dv_error(NULL, DACVOX_ERROR_IO, NULL, 0, "x") == DACVOX_ERROR_IO);
    /* CRC32C check value */
    CHECK(dv_crc32c(0, "123456789", 9) == 0xE3069283u);
    CHECK(dv_crc32c(dv_crc32c(0, "1234", 4), "56789", 5) == 0xE3069283u);
    return tu_finish("test_status");
}
