/* dynload.c: shared libraries loaded when a command first needs them. */
#include "config.h"

#include "dynload.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
dynload_open(const char *soname, const struct dynload_sym *syms, size_t n,
    struct averr *err)
{
	void *h = dlopen(soname, RTLD_NOW | RTLD_LOCAL), *addr[64];

	if (h == NULL)
		return averr_set(err, "cannot load %s: %s", soname, dlerror());
	if (n > sizeof addr / sizeof *addr) {
		dlclose(h);
		return averr_set(err, "%s: %zu symbols, at most %zu", soname,
		    n, sizeof addr / sizeof *addr);
	}
	for (size_t k = 0; k < n; k++) {
		dlerror();
		addr[k] = dlsym(h, syms[k].name);
		if (addr[k] == NULL) {
			averr_set(err, "%s has no %s", soname, syms[k].name);
			dlclose(h);
			return -1;
		}
	}
	for (size_t k = 0; k < n; k++)
		memcpy(syms[k].slot, &addr[k], syms[k].size);
	return 0;
}

int
dynload_need(struct dynload_lib *lib, struct averr *err)
{
	int state;

	pthread_mutex_lock(&lib->lock);
	if (lib->state == 0)
		lib->state = dynload_open(lib->soname, lib->syms, lib->nsyms,
		    &lib->err) == 0 ? 1 : -1;
	state = lib->state;
	pthread_mutex_unlock(&lib->lock);
	if (state < 0 && err != NULL)
		*err = lib->err;
	return state > 0 ? 0 : -1;
}

void
dynload_require(struct dynload_lib *lib)
{
	if (dynload_need(lib, NULL) != 0) {
		fprintf(stderr, "avanim: %s\n", lib->err.msg);
		abort();
	}
}
