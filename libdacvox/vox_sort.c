/* Stable ordering of voxels by (x, y, z): the voxel stream's order, and how overlaps are
 * resolved (equal cells stay in emission order, so "first wins" and "last wins" are the
 * first or last of a run). Bottom-up merge sort: O(n log n), no recursion. */
#include "vox_internal.h"

#include <string.h>

static int dv_voxel_less(const dacvox_voxel *a, const dacvox_voxel *b)
{
    if (a->x != b->x) return a->x < b->x;
    if (a->y != b->y) return a->y < b->y;
    return a->z < b->z;
}

static int dv_voxel_same_cell(const dacvox_voxel *a, const dacvox_voxel *b)
{
    return a->x == b->x && a->y == b->y && a->z == b->z;
}

void dv_voxels_sort(dacvox_voxel *v, dacvox_voxel *tmp, size_t n)
{
    dacvox_voxel *src = v, *dst = tmp;
    size_t width, i;
    int sorted = 1;
    for (i = 1; i < n && sorted; i++)
        if (dv_voxel_less(&v[i], &v[i - 1])) sorted = 0;
    if (sorted) return; /* flattened models are often in order already */
    for (width = 1; width < n; width *= 2) {
        for (i = 0; i < n; i += 2 * width) {
            size_t mid = i + width < n ? i + width : n;
            size_t hi = mid + width < n ? mid + width : n;
            size_t a = i, b = mid, k = i;
            while (a < mid && b < hi) dst[k++] = dv_voxel_less(&src[b], &src[a]) ? src[b++] : src[a++];
            while (a < mid) dst[k++] = src[a++];
            while (b < hi) dst[k++] = src[b++];
        }
        {
            dacvox_voxel *t = src;
            src = dst;
            dst = t;
        }
    }
    if (src != v) memcpy(v, src, n * sizeof *v);
}

size_t dv_voxels_unique(dacvox_voxel *v, size_t n, int keep_last)
{
    size_t out = 0, i = 0;
    while (i < n) {
        size_t j = i + 1;
        while (j < n && dv_voxel_same_cell(&v[j], &v[i])) j++;
        v[out++] = v[keep_last ? j - 1 : i];
        i = j;
    }
    return out;
}
