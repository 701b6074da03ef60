/* linalg.c: BLAS and LAPACKE, loaded when a command first needs them. */
#include "config.h"

#include "linalg.h"

#include <cblas.h>
#include <lapacke.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cpus.h"
#include "dynload.h"

/* The loaded functions: written once under pthread_once, then only
 * read. */
static struct {
	__typeof__(cblas_dgemm) *dgemm;
	__typeof__(cblas_dsyrk) *dsyrk;
	__typeof__(cblas_dgemv) *dgemv;
	__typeof__(cblas_dnrm2) *dnrm2;
	__typeof__(LAPACKE_dposv) *dposv;
	void (*set_threads)(int);	/* OpenBLAS's, or NULL */
	int cpus;
	int rc;
	struct averr err;
} la;
static pthread_once_t la_once = PTHREAD_ONCE_INIT;
static pthread_mutex_t la_threads_lock = PTHREAD_MUTEX_INITIALIZER;

/* OpenBLAS reads OPENBLAS_NUM_THREADS when it loads and starts that many
 * threads at once; with 1 it starts none. The caller's value is put back
 * after, so that programs avanim runs do not inherit ours. */
static void
la_open(void)
{
	const struct dynload_sym blas[] = {
		DYNLOAD_SYM("cblas_dgemm", la.dgemm),
		DYNLOAD_SYM("cblas_dsyrk", la.dsyrk),
		DYNLOAD_SYM("cblas_dgemv", la.dgemv),
		DYNLOAD_SYM("cblas_dnrm2", la.dnrm2),
	};
	const struct dynload_sym lapack[] = {
		DYNLOAD_SYM("LAPACKE_dposv", la.dposv),
	};
	const struct dynload_sym threads[] = {
		DYNLOAD_SYM("openblas_set_num_threads", la.set_threads),
	};
	const char *old = getenv("OPENBLAS_NUM_THREADS");
	char *keep = old != NULL ? strdup(old) : NULL;

	if (old != NULL && keep == NULL) {
		la.rc = averr_set(&la.err, "out of memory loading BLAS");
		return;
	}
	setenv("OPENBLAS_NUM_THREADS", "1", 1);
	la.rc = dynload_open(LINALG_BLAS_SONAME, blas,
	    sizeof blas / sizeof *blas, &la.err);
	if (la.rc == 0)
		la.rc = dynload_open(LINALG_LAPACKE_SONAME, lapack,
		    sizeof lapack / sizeof *lapack, &la.err);
	if (la.rc == 0 && dynload_open(LINALG_BLAS_SONAME, threads, 1,
	    NULL) != 0)
		la.set_threads = NULL;	/* not OpenBLAS: its own threads */
	if (keep != NULL)
		setenv("OPENBLAS_NUM_THREADS", keep, 1);
	else
		unsetenv("OPENBLAS_NUM_THREADS");
	free(keep);
	la.cpus = cpus_usable();
}

int
linalg_load(struct averr *err)
{
	pthread_once(&la_once, la_open);
	if (la.rc != 0) {
		if (err != NULL)
			*err = la.err;
		return -1;
	}
	return 0;
}

/* For the forwarders: linalg_load must have succeeded; a call that skips
 * it is a bug in avanim, stopped here rather than jumping to NULL. */
static void
la_need(void)
{
	if (linalg_load(NULL) != 0) {
		fprintf(stderr, "avanim: %s\n", la.err.msg);
		abort();
	}
}

/* One thread below LINALG_THREAD_FLOPS, every processor above; the
 * change is made only around the big products. Returns whether it
 * changed. */
static int
la_threads_begin(double flops)
{
	if (la.set_threads == NULL || la.cpus == 1 ||
	    flops < LINALG_THREAD_FLOPS)
		return 0;
	pthread_mutex_lock(&la_threads_lock);
	la.set_threads(la.cpus);
	return 1;
}

static void
la_threads_end(int changed)
{
	if (!changed)
		return;
	la.set_threads(1);
	pthread_mutex_unlock(&la_threads_lock);
}

void
cblas_dgemm(OPENBLAS_CONST enum CBLAS_ORDER Order,
    OPENBLAS_CONST enum CBLAS_TRANSPOSE TransA,
    OPENBLAS_CONST enum CBLAS_TRANSPOSE TransB, OPENBLAS_CONST blasint M,
    OPENBLAS_CONST blasint N, OPENBLAS_CONST blasint K,
    OPENBLAS_CONST double alpha, OPENBLAS_CONST double *A,
    OPENBLAS_CONST blasint lda, OPENBLAS_CONST double *B,
    OPENBLAS_CONST blasint ldb, OPENBLAS_CONST double beta, double *C,
    OPENBLAS_CONST blasint ldc)
{
	int t;

	la_need();
	t = la_threads_begin(2.0 * M * N * K);
	la.dgemm(Order, TransA, TransB, M, N, K, alpha, A, lda, B, ldb, beta,
	    C, ldc);
	la_threads_end(t);
}

void
cblas_dsyrk(OPENBLAS_CONST enum CBLAS_ORDER Order,
    OPENBLAS_CONST enum CBLAS_UPLO Uplo,
    OPENBLAS_CONST enum CBLAS_TRANSPOSE Trans, OPENBLAS_CONST blasint N,
    OPENBLAS_CONST blasint K, OPENBLAS_CONST double alpha,
    OPENBLAS_CONST double *A, OPENBLAS_CONST blasint lda,
    OPENBLAS_CONST double beta, double *C, OPENBLAS_CONST blasint ldc)
{
	int t;

	la_need();
	t = la_threads_begin(1.0 * N * N * K);
	la.dsyrk(Order, Uplo, Trans, N, K, alpha, A, lda, beta, C, ldc);
	la_threads_end(t);
}

void
cblas_dgemv(OPENBLAS_CONST enum CBLAS_ORDER order,
    OPENBLAS_CONST enum CBLAS_TRANSPOSE trans, OPENBLAS_CONST blasint m,
    OPENBLAS_CONST blasint n, OPENBLAS_CONST double alpha,
    OPENBLAS_CONST double *a, OPENBLAS_CONST blasint lda,
    OPENBLAS_CONST double *x, OPENBLAS_CONST blasint incx,
    OPENBLAS_CONST double beta, double *y, OPENBLAS_CONST blasint incy)
{
	la_need();
	la.dgemv(order, trans, m, n, alpha, a, lda, x, incx, beta, y, incy);
}

double
cblas_dnrm2(OPENBLAS_CONST blasint N, OPENBLAS_CONST double *X,
    OPENBLAS_CONST blasint incX)
{
	la_need();
	return la.dnrm2(N, X, incX);
}

lapack_int
LAPACKE_dposv(int matrix_layout, char uplo, lapack_int n, lapack_int nrhs,
    double *a, lapack_int lda, double *b, lapack_int ldb)
{
	la_need();
	return la.dposv(matrix_layout, uplo, n, nrhs, a, lda, b, ldb);
}
