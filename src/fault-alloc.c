/* fault-alloc.c: avanim's allocations, wrapped at link time
 * (-Wl,--wrap=malloc ...) in a build with --enable-fault-injection, so
 * that AVANIM_FAULT=malloc:N fails the N-th one (src/fault.h). Only the
 * calls in avanim's own objects are wrapped: SQLite's and the C
 * library's allocations go straight to malloc. */
#include "config.h"

#include "fault.h"

#ifdef AVANIM_FAULT_INJECTION
#include <stddef.h>

void *__real_malloc(size_t size);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t size);
char *__real_strdup(const char *s);
char *__real_strndup(const char *s, size_t n);
void *__wrap_malloc(size_t size);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t size);
char *__wrap_strdup(const char *s);
char *__wrap_strndup(const char *s, size_t n);

void *
__wrap_malloc(size_t size)
{
	return fault_alloc_fails() ? NULL : __real_malloc(size);
}

void *
__wrap_calloc(size_t n, size_t size)
{
	return fault_alloc_fails() ? NULL : __real_calloc(n, size);
}

void *
__wrap_realloc(void *p, size_t size)
{
	return fault_alloc_fails() ? NULL : __real_realloc(p, size);
}

char *
__wrap_strdup(const char *s)
{
	return fault_alloc_fails() ? NULL : __real_strdup(s);
}

char *
__wrap_strndup(const char *s, size_t n)
{
	return fault_alloc_fails() ? NULL : __real_strndup(s, n);
}
#endif
