/* fuzz-mesh.c: the mesh parser on any bytes. */
#include "config.h"

#include "fuzz.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"

int
fuzz_mesh(const uint8_t *data, size_t size)
{
	struct mesh m;
	struct averr err;

	if (mesh_parse(&m, (const char *)data, size, "fuzz.mesh", &err) != 0)
		return 0;
	/* What parses has valid vertex numbers and no flat triangle. */
	for (int t = 0; t < m.ntris; t++) {
		for (int c = 0; c < 3; c++)
			if (m.tri[3 * t + c] < 0 || m.tri[3 * t + c] >= m.nverts)
				abort();
		if (fabs(mesh_triangle_area2(&m, m.xy, t)) < 1e-6)
			abort();
	}
	mesh_check_fits(&m, 130, 79, "fuzz.img", &err);
	mesh_free(&m);
	return 0;
}

FUZZ_ENTRY(fuzz_mesh)
