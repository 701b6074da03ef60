/* load-matio.c: libmatio, loaded when a MAT-file is read. */
#include "config.h"

#include "libload.h"

#include <matio.h>

#include "dynload.h"

static struct {
	__typeof__(Mat_LogInitFunc) *log_init;
	__typeof__(Mat_Open) *open;
	__typeof__(Mat_Close) *close;
	__typeof__(Mat_VarReadInfo) *read_info;
	__typeof__(Mat_VarRead) *read;
	__typeof__(Mat_VarFree) *free;
	__typeof__(Mat_VarGetStructFieldByName) *field;
} fn;

static const struct dynload_sym syms[] = {
	DYNLOAD_SYM("Mat_LogInitFunc", fn.log_init),
	DYNLOAD_SYM("Mat_Open", fn.open),
	DYNLOAD_SYM("Mat_Close", fn.close),
	DYNLOAD_SYM("Mat_VarReadInfo", fn.read_info),
	DYNLOAD_SYM("Mat_VarRead", fn.read),
	DYNLOAD_SYM("Mat_VarFree", fn.free),
	DYNLOAD_SYM("Mat_VarGetStructFieldByName", fn.field),
};
static struct dynload_lib lib = DYNLOAD_LIB(LIBLOAD_MATIO_SONAME, syms);

int
libload_matio(struct averr *err)
{
	return dynload_need(&lib, err);
}

int
Mat_LogInitFunc(const char *prog_name,
    void (*log_func)(int log_level, char *message))
{
	dynload_require(&lib);
	return fn.log_init(prog_name, log_func);
}

mat_t *
Mat_Open(const char *matname, int mode)
{
	dynload_require(&lib);
	return fn.open(matname, mode);
}

int
Mat_Close(mat_t *mat)
{
	dynload_require(&lib);
	return fn.close(mat);
}

matvar_t *
Mat_VarReadInfo(mat_t *mat, const char *name)
{
	dynload_require(&lib);
	return fn.read_info(mat, name);
}

matvar_t *
Mat_VarRead(mat_t *mat, const char *name)
{
	dynload_require(&lib);
	return fn.read(mat, name);
}

void
Mat_VarFree(matvar_t *matvar)
{
	dynload_require(&lib);
	fn.free(matvar);
}

matvar_t *
Mat_VarGetStructFieldByName(matvar_t *matvar, const char *field_name,
    size_t index)
{
	dynload_require(&lib);
	return fn.field(matvar, field_name, index);
}
