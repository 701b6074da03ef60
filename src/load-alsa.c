/* load-alsa.c: libasound (ALSA capture), loaded when live listens to a
 * sound card. */
#include "config.h"

#include "libload.h"

#ifdef HAVE_ALSA

#include <alsa/asoundlib.h>

#include "dynload.h"

static struct {
	__typeof__(snd_pcm_open) *open;
	__typeof__(snd_pcm_set_params) *set_params;
	__typeof__(snd_pcm_readi) *readi;
	__typeof__(snd_pcm_recover) *recover;
	__typeof__(snd_pcm_poll_descriptors_count) *poll_count;
	__typeof__(snd_pcm_poll_descriptors) *poll_fds;
	__typeof__(snd_pcm_poll_descriptors_revents) *poll_revents;
	__typeof__(snd_pcm_close) *close;
	__typeof__(snd_strerror) *strerror;
	__typeof__(snd_lib_error_set_handler) *set_handler;
} fn;

static const struct dynload_sym syms[] = {
	DYNLOAD_SYM("snd_pcm_open", fn.open),
	DYNLOAD_SYM("snd_pcm_set_params", fn.set_params),
	DYNLOAD_SYM("snd_pcm_readi", fn.readi),
	DYNLOAD_SYM("snd_pcm_recover", fn.recover),
	DYNLOAD_SYM("snd_pcm_poll_descriptors_count", fn.poll_count),
	DYNLOAD_SYM("snd_pcm_poll_descriptors", fn.poll_fds),
	DYNLOAD_SYM("snd_pcm_poll_descriptors_revents", fn.poll_revents),
	DYNLOAD_SYM("snd_pcm_close", fn.close),
	DYNLOAD_SYM("snd_strerror", fn.strerror),
	DYNLOAD_SYM("snd_lib_error_set_handler", fn.set_handler),
};
static struct dynload_lib lib = DYNLOAD_LIB(LIBLOAD_ALSA_SONAME, syms);

int
libload_alsa(struct averr *err)
{
	struct averr why;

	if (dynload_need(&lib, &why) != 0)
		return averr_set(err, "%s (install the Debian package "
		    "libasound2)", why.msg);
	return 0;
}

int
snd_pcm_open(snd_pcm_t **pcm, const char *name, snd_pcm_stream_t stream,
    int mode)
{
	dynload_require(&lib);
	return fn.open(pcm, name, stream, mode);
}

int
snd_pcm_set_params(snd_pcm_t *pcm, snd_pcm_format_t format,
    snd_pcm_access_t access, unsigned int channels, unsigned int rate,
    int soft_resample, unsigned int latency)
{
	dynload_require(&lib);
	return fn.set_params(pcm, format, access, channels, rate,
	    soft_resample, latency);
}

snd_pcm_sframes_t
snd_pcm_readi(snd_pcm_t *pcm, void *buffer, snd_pcm_uframes_t size)
{
	dynload_require(&lib);
	return fn.readi(pcm, buffer, size);
}

int
snd_pcm_recover(snd_pcm_t *pcm, int err, int silent)
{
	dynload_require(&lib);
	return fn.recover(pcm, err, silent);
}

int
snd_pcm_poll_descriptors_count(snd_pcm_t *pcm)
{
	dynload_require(&lib);
	return fn.poll_count(pcm);
}

int
snd_pcm_poll_descriptors(snd_pcm_t *pcm, struct pollfd *pfds,
    unsigned int space)
{
	dynload_require(&lib);
	return fn.poll_fds(pcm, pfds, space);
}

int
snd_pcm_poll_descriptors_revents(snd_pcm_t *pcm, struct pollfd *pfds,
    unsigned int nfds, unsigned short *revents)
{
	dynload_require(&lib);
	return fn.poll_revents(pcm, pfds, nfds, revents);
}

int
snd_pcm_close(snd_pcm_t *pcm)
{
	dynload_require(&lib);
	return fn.close(pcm);
}

const char *
snd_strerror(int errnum)
{
	dynload_require(&lib);
	return fn.strerror(errnum);
}

#else

int
libload_alsa(struct averr *err)
{
	return averr_set(err, "this avanim was built without ALSA: install "
	    "the Debian package libasound2-dev and build it again");
}

#endif

#ifdef HAVE_ALSA
int
snd_lib_error_set_handler(snd_lib_error_handler_t handler)
{
	dynload_require(&lib);
	return fn.set_handler(handler);
}
#endif
