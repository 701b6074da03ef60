/* dynload.h: shared libraries loaded when a command first needs them. */
#ifndef AVANIM_DYNLOAD_H
#define AVANIM_DYNLOAD_H

#include <stddef.h>

#include "error.h"

/* One symbol to resolve: its name, and where its address goes (a
 * function pointer of the symbol's type, written through memcpy). */
struct dynload_sym {
	const char *name;
	void *slot;
	size_t size;		/* sizeof the pointer at slot */
};

#define DYNLOAD_SYM(name, ptr) { (name), &(ptr), sizeof(ptr) }

/*
 * Open the shared library soname (dlopen, symbols kept local) and
 * resolve the n symbols of syms into their slots. Commands that never
 * need the library never pay its start-up (its dependencies, its
 * relocations, its constructors). The library stays loaded for the
 * process's life. On failure err names the library and the dynamic
 * loader's reason, and no slot is written.
 */
int dynload_open(const char *soname, const struct dynload_sym *syms,
    size_t n, struct averr *err);

#endif
