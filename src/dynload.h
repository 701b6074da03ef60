/* dynload.h: shared libraries loaded when a command first needs them. */
#ifndef AVANIM_DYNLOAD_H
#define AVANIM_DYNLOAD_H

#include <pthread.h>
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

/* A library loaded once per process, on first need: a static of each
 * loader file, set up by DYNLOAD_LIB. */
struct dynload_lib {
	const char *soname;
	const struct dynload_sym *syms;
	size_t nsyms;
	pthread_mutex_t lock;
	int state;		/* 0 not tried, 1 loaded, -1 failed */
	struct averr err;	/* why it failed */
};

#define DYNLOAD_LIB(soname, syms) { (soname), (syms), \
	sizeof(syms) / sizeof(syms)[0], PTHREAD_MUTEX_INITIALIZER, 0, { "" } }

/* Load lib unless it is loaded; the first failure is kept and repeated.
 * Safe from any thread. */
int dynload_need(struct dynload_lib *lib, struct averr *err);

/* For the forwarding functions: lib must be loaded; a call that skips
 * dynload_need is a bug in avanim, stopped here (the reason on stderr)
 * rather than jumping to NULL. */
void dynload_require(struct dynload_lib *lib);

#endif
