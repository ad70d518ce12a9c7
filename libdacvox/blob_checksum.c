/* The blob's two CRC32C checksums: a small one over header and directory (a reader can check
 * what it needs to locate everything cheaply) and one over the payload. Computed over the
 * little-endian bytes of the words, whatever the host's byte order. */
#include "blob_internal.h"

/* CRC32C of words [from, to), continuing crc. */
static uint32_t crc_words(uint32_t crc, const uint32_t *words, size_t from, size_t to)
{
    uint8_t buf[256];
    size_t i = from;
    while (i < to) {
        size_t n = to - i < sizeof buf / 4 ? to - i : sizeof buf / 4, k;
        for (k = 0; k < n; k++) dv_store_le32(buf + 4 * k, words[i + k]);
        crc = dv_crc32c(crc, buf, 4 * n);
        i += n;
    }
    return crc;
}

uint32_t dv_blob_header_crc(const uint32_t *words, size_t payload_offset)
{
    static const uint8_t zero[4] = {0, 0, 0, 0};
    uint32_t crc = crc_words(0, words, 0, DV_BLOB_HDR_HEADER_CRC);
    crc = dv_crc32c(crc, zero, sizeof zero);
    return crc_words(crc, words, DV_BLOB_HDR_HEADER_CRC + 1u, payload_offset);
}

uint32_t dv_blob_payload_crc(const uint32_t *words, size_t payload_offset, size_t total)
{
    return crc_words(0, words, payload_offset, total);
}

void dv_blob_seal(uint32_t *words, size_t num_words)
{
    size_t payload = words[DV_BLOB_HDR_PAYLOAD_OFFSET];
    words[DV_BLOB_HDR_FLAGS] |= DV_BLOB_FLAG_CHECKSUMS;
    /* the payload CRC first: the header CRC covers it */
    words[DV_BLOB_HDR_PAYLOAD_CRC] = dv_blob_payload_crc(words, payload, num_words);
    words[DV_BLOB_HDR_HEADER_CRC] = dv_blob_header_crc(words, payload);
}
