/* CRC32C (Castagnoli polynomial 0x1EDC6F41, reflected 0x82F63B78), slicing-by-8 tables
 * built on first use. Standard check value: crc32c("123456789") = 0xE3069283. */
#include "util.h"

static uint32_t crc_table[8][256];
static volatile int crc_ready;

static void crc_init(void)
{
    unsigned i, k;
    for (i = 0; i < 256; i++) {
        uint32_t c = i;
        for (k = 0; k < 8; k++) c = (c >> 1) ^ (0x82F63B78u & (0u - (c & 1u)));
        crc_table[0][i] = c;
    }
    for (i = 0; i < 256; i++)
        for (k = 1; k < 8; k++)
            crc_table[k][i] = (crc_table[k - 1][i] >> 8) ^ crc_table[0][crc_table[k - 1][i] & 0xFF];
    /* Racing initialisers write identical values, so a second thread is harmless. */
    crc_ready = 1;
}

uint32_t dv_crc32c(uint32_t crc, const void *data, size_t size)
{
    const uint8_t *p = (const uint8_t *)data;
    if (!crc_ready) crc_init();
    crc = ~crc;
    while (size >= 8) {
        uint32_t lo = crc ^ dv_load_le32(p);
        uint32_t hi = dv_load_le32(p + 4);
        crc = crc_table[7][lo & 0xFF] ^ crc_table[6][(lo >> 8) & 0xFF] ^ crc_table[5][(lo >> 16) & 0xFF] ^
              crc_table[4][lo >> 24] ^ crc_table[3][hi & 0xFF] ^ crc_table[2][(hi >> 8) & 0xFF] ^
              crc_table[1][(hi >> 16) & 0xFF] ^ crc_table[0][hi >> 24];
        p += 8;
        size -= 8;
    }
    while (size--) crc = (crc >> 8) ^ crc_table[0][(crc ^ *p++) & 0xFF];
    return ~crc;
}
