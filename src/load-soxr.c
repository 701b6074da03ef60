/* load-soxr.c: libsoxr (and the OpenMP runtime it brings), loaded when
 * sound is first resampled. */
#include "config.h"

#include "libload.h"

#include <soxr.h>

#include "dynload.h"

static struct {
	__typeof__(soxr_io_spec) *io_spec;
	__typeof__(soxr_quality_spec) *quality_spec;
	__typeof__(soxr_runtime_spec) *runtime_spec;
	__typeof__(soxr_oneshot) *oneshot;
	__typeof__(soxr_create) *create;
	__typeof__(soxr_process) *process;
	__typeof__(soxr_delete) *del;
} fn;

static const struct dynload_sym syms[] = {
	DYNLOAD_SYM("soxr_io_spec", fn.io_spec),
	DYNLOAD_SYM("soxr_quality_spec", fn.quality_spec),
	DYNLOAD_SYM("soxr_runtime_spec", fn.runtime_spec),
	DYNLOAD_SYM("soxr_oneshot", fn.oneshot),
	DYNLOAD_SYM("soxr_create", fn.create),
	DYNLOAD_SYM("soxr_process", fn.process),
	DYNLOAD_SYM("soxr_delete", fn.del),
};
static struct dynload_lib lib = DYNLOAD_LIB(LIBLOAD_SOXR_SONAME, syms);

int
libload_soxr(struct averr *err)
{
	return dynload_need(&lib, err);
}

soxr_io_spec_t
soxr_io_spec(soxr_datatype_t itype, soxr_datatype_t otype)
{
	dynload_require(&lib);
	return fn.io_spec(itype, otype);
}

soxr_quality_spec_t
soxr_quality_spec(unsigned long recipe, unsigned long flags)
{
	dynload_require(&lib);
	return fn.quality_spec(recipe, flags);
}

soxr_runtime_spec_t
soxr_runtime_spec(unsigned num_threads)
{
	dynload_require(&lib);
	return fn.runtime_spec(num_threads);
}

soxr_error_t
soxr_oneshot(double irate, double orate, unsigned num_channels,
    soxr_in_t in, size_t ilen, size_t *idone, soxr_out_t out, size_t olen,
    size_t *odone, const soxr_io_spec_t *io, const soxr_quality_spec_t *q,
    const soxr_runtime_spec_t *rt)
{
	dynload_require(&lib);
	return fn.oneshot(irate, orate, num_channels, in, ilen, idone, out,
	    olen, odone, io, q, rt);
}

soxr_t
soxr_create(double irate, double orate, unsigned num_channels,
    soxr_error_t *error, const soxr_io_spec_t *io,
    const soxr_quality_spec_t *q, const soxr_runtime_spec_t *rt)
{
	dynload_require(&lib);
	return fn.create(irate, orate, num_channels, error, io, q, rt);
}

soxr_error_t
soxr_process(soxr_t resampler, soxr_in_t in, size_t ilen, size_t *idone,
    soxr_out_t out, size_t olen, size_t *odone)
{
	dynload_require(&lib);
	return fn.process(resampler, in, ilen, idone, out, olen, odone);
}

void
soxr_delete(soxr_t resampler)
{
	dynload_require(&lib);
	fn.del(resampler);
}
