/* load-fftw.c: FFTW, loaded when sound is first analysed. */
#include "config.h"

#include "libload.h"

#include <fftw3.h>

#include "dynload.h"

static struct {
	__typeof__(fftw_malloc) *malloc;
	__typeof__(fftw_free) *free;
	__typeof__(fftw_plan_dft_r2c_1d) *plan_r2c;
	__typeof__(fftw_plan_dft_c2r_1d) *plan_c2r;
	__typeof__(fftw_execute) *execute;
	__typeof__(fftw_destroy_plan) *destroy;
} fn;

static const struct dynload_sym syms[] = {
	DYNLOAD_SYM("fftw_malloc", fn.malloc),
	DYNLOAD_SYM("fftw_free", fn.free),
	DYNLOAD_SYM("fftw_plan_dft_r2c_1d", fn.plan_r2c),
	DYNLOAD_SYM("fftw_plan_dft_c2r_1d", fn.plan_c2r),
	DYNLOAD_SYM("fftw_execute", fn.execute),
	DYNLOAD_SYM("fftw_destroy_plan", fn.destroy),
};
static struct dynload_lib lib = DYNLOAD_LIB(LIBLOAD_FFTW_SONAME, syms);

int
libload_fftw(struct averr *err)
{
	return dynload_need(&lib, err);
}

void *
fftw_malloc(size_t n)
{
	dynload_require(&lib);
	return fn.malloc(n);
}

void
fftw_free(void *p)
{
	dynload_require(&lib);
	fn.free(p);
}

fftw_plan
fftw_plan_dft_r2c_1d(int n, double *in, fftw_complex *out, unsigned flags)
{
	dynload_require(&lib);
	return fn.plan_r2c(n, in, out, flags);
}

fftw_plan
fftw_plan_dft_c2r_1d(int n, fftw_complex *in, double *out, unsigned flags)
{
	dynload_require(&lib);
	return fn.plan_c2r(n, in, out, flags);
}

void
fftw_execute(const fftw_plan p)
{
	dynload_require(&lib);
	fn.execute(p);
}

void
fftw_destroy_plan(fftw_plan p)
{
	dynload_require(&lib);
	fn.destroy(p);
}
