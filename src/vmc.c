/* vmc.c: the mouth over the VMC protocol. */
#include "config.h"

#include "vmc.h"

#include <errno.h>
#include <netdb.h>
#include <netinet/in.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

const char *const vmc_names_words[] = { "vrm0", "vrm1", "arkit", NULL };

static const char *const vowel_names[2][VMC_VOWELS] = {
	{ "A", "I", "U", "E", "O" },
	{ "aa", "ih", "ou", "ee", "oh" },
};

/*
 * What each viseme (in cues' order) gives the five vowels A, I, U, E,
 * O: the vowels their own, the consonants a little of the vowel their
 * lips look like (a mouth slightly open, spread or rounded), the
 * closed lips none. No row sums past 1. avanim-live(1) lists the same
 * table.
 */
static const struct {
	const char *viseme;
	double v[VMC_VOWELS];
} viseme_vowels[] = {
	/*		  A    I    U    E    O */
	{ "sil",	{ 0,   0,   0,   0,   0 } },
	{ "PP",		{ 0,   0,   0,   0,   0 } },
	{ "FF",		{ 0,   0,   0,   0,   0 } },
	{ "TH",		{ .2,  0,   0,   .1,  0 } },
	{ "DD",		{ 0,   .2,  0,   .1,  0 } },
	{ "kk",		{ .2,  0,   0,   .2,  0 } },
	{ "CH",		{ 0,   0,   .4,  0,   0 } },
	{ "SS",		{ 0,   .3,  0,   0,   0 } },
	{ "nn",		{ .1,  .2,  0,   0,   0 } },
	{ "RR",		{ 0,   0,   .3,  0,   .1 } },
	{ "aa",		{ 1,   0,   0,   0,   0 } },
	{ "E",		{ 0,   0,   0,   1,   0 } },
	{ "ih",		{ 0,   1,   0,   0,   0 } },
	{ "oh",		{ 0,   0,   0,   0,   1 } },
	{ "ou",		{ 0,   0,   1,   0,   0 } },
};
_Static_assert(sizeof viseme_vowels / sizeof viseme_vowels[0] ==
    CUES_VISEMES, "a row for each of the CUES_VISEMES visemes");

const char *
vmc_vowel_name(enum vmc_names names, size_t k)
{
	if (k >= VMC_VOWELS || (names != VMC_NAMES_VRM0 &&
	    names != VMC_NAMES_VRM1))
		return NULL;
	return vowel_names[names][k];
}

double
vmc_viseme_vowel(size_t vis, size_t k)
{
	return vis < CUES_VISEMES && k < VMC_VOWELS ?
	    viseme_vowels[vis].v[k] : 0;
}

void
vmc_vowel_weights(const double wt[CUES_VISEMES], double out[VMC_VOWELS])
{
	for (size_t k = 0; k < VMC_VOWELS; k++) {
		out[k] = 0;
		for (size_t v = 0; v < CUES_VISEMES; v++)
			out[k] += wt[v] * viseme_vowels[v].v[k];
		out[k] = out[k] < 0 ? 0 : out[k] > 1 ? 1 : out[k];
	}
}

size_t
vmc_shape_count(enum vmc_names names)
{
	switch (names) {
	case VMC_NAMES_VRM0:
	case VMC_NAMES_VRM1:
		return VMC_VOWELS;
	case VMC_NAMES_ARKIT:
		return ARKIT_SHAPES;
	}
	return 0;
}

const char *
vmc_shape_name(enum vmc_names names, size_t k)
{
	return names == VMC_NAMES_ARKIT ? arkit_clip_name(k) :
	    vmc_vowel_name(names, k);
}

void
vmc_shape_weights(enum vmc_names names, const double p[3], double scale,
    double out[VMC_SHAPES_MAX])
{
	double wt[CUES_VISEMES];

	if (names == VMC_NAMES_ARKIT) {
		arkit_weights(p, scale, out);
		return;
	}
	cues_viseme_weights(p, scale, wt);
	vmc_vowel_weights(wt, out);
}

/* --- OSC 1.0 ---------------------------------------------------------- */

/* An OSC packet being written: its bytes so far, and whether it still
 * fits. */
struct osc {
	unsigned char *b;
	size_t n, size;
	int full;
};

static void
osc_u32(struct osc *o, uint32_t v)
{
	if (o->full || o->size - o->n < 4) {
		o->full = 1;
		return;
	}
	o->b[o->n++] = (unsigned char)(v >> 24);
	o->b[o->n++] = (unsigned char)(v >> 16);
	o->b[o->n++] = (unsigned char)(v >> 8);
	o->b[o->n++] = (unsigned char)v;
}

/* An OSC-string: its bytes, then 1 to 4 NULs to a multiple of 4. */
static void
osc_str(struct osc *o, const char *s)
{
	size_t len = strlen(s), pad = 4 - len % 4;

	if (o->full || o->size - o->n < len + pad) {
		o->full = 1;
		return;
	}
	memcpy(o->b + o->n, s, len);
	memset(o->b + o->n + len, 0, pad);
	o->n += len + pad;
}

static void
osc_float(struct osc *o, float f)
{
	uint32_t u;

	memcpy(&u, &f, sizeof u);
	osc_u32(o, u);
}

/* A bundle element begins: room for its size, filled by elem_end. */
static size_t
elem_begin(struct osc *o)
{
	size_t at = o->n;

	osc_u32(o, 0);
	return at;
}

static void
elem_end(struct osc *o, size_t at)
{
	size_t n = o->n, len = n - at - 4;

	if (o->full)
		return;
	o->n = at;
	osc_u32(o, (uint32_t)len);
	o->n = n;
}

size_t
vmc_bundle(const double *w, enum vmc_names names, unsigned char *buf,
    size_t size)
{
	struct osc o = { buf, 0, size, 0 };
	size_t at, n = vmc_shape_count(names);

	if (n == 0)
		return 0;
	osc_str(&o, "#bundle");
	/* the time tag 1: at once */
	osc_u32(&o, 0);
	osc_u32(&o, 1);
	for (size_t k = 0; k < n; k++) {
		double v = w[k] > 0 ? w[k] < 1 ? w[k] : 1 : 0;
		const char *name = vmc_shape_name(names, k);

		if (name == NULL)
			return 0;
		at = elem_begin(&o);
		osc_str(&o, "/VMC/Ext/Blend/Val");
		osc_str(&o, ",sf");
		osc_str(&o, name);
		osc_float(&o, (float)v);
		elem_end(&o, at);
	}
	at = elem_begin(&o);
	osc_str(&o, "/VMC/Ext/Blend/Apply");
	osc_str(&o, ",");
	elem_end(&o, at);
	return o.full ? 0 : o.n;
}

/* --- the socket ------------------------------------------------------- */

int
vmc_dest_parse(const char *dest, char host[VMC_HOST_MAX],
    char port[VMC_PORT_MAX], struct averr *err)
{
	const char *h = dest, *end, *p = NULL;
	size_t hlen;
	long num = 0;

	if (dest[0] == '[') {
		/* [IPv6]:PORT */
		h = dest + 1;
		if ((end = strchr(h, ']')) == NULL)
			return averr_set(err, "--to %s: no ']' after the IPv6 "
			    "address", dest);
		if (end[1] == ':')
			p = end + 2;
		else if (end[1] != '\0')
			return averr_set(err, "--to %s: ':PORT' or nothing "
			    "goes after ']'", dest);
	} else {
		end = strrchr(dest, ':');
		if (end != NULL && memchr(dest, ':', (size_t)(end - dest)))
			return averr_set(err, "--to %s: write an IPv6 address "
			    "in brackets: [ADDRESS]:PORT", dest);
		if (end != NULL)
			p = end + 1;
		else
			end = dest + strlen(dest);
	}
	hlen = (size_t)(end - h);
	if (hlen == 0)
		return averr_set(err, "--to %s: no host (give HOST:PORT, such "
		    "as 127.0.0.1:%s)", dest, VMC_PORT);
	if (hlen >= VMC_HOST_MAX)
		return averr_set(err, "--to: the host is longer than %d "
		    "characters", VMC_HOST_MAX - 1);
	if (p != NULL) {
		if (*p == '\0')
			return averr_set(err, "--to %s: no port after ':'",
			    dest);
		for (const char *c = p; *c != '\0'; c++) {
			if (*c < '0' || *c > '9' || num > 65535)
				return averr_set(err, "--to %s: the port is a "
				    "number from 1 to 65535", dest);
			num = num * 10 + (*c - '0');
		}
		if (num < 1 || num > 65535)
			return averr_set(err, "--to %s: the port is a number "
			    "from 1 to 65535", dest);
		snprintf(port, VMC_PORT_MAX, "%ld", num);
	} else {
		snprintf(port, VMC_PORT_MAX, "%s", VMC_PORT);
	}
	memcpy(host, h, hlen);
	host[hlen] = '\0';
	return 0;
}

int
vmc_open(struct vmc_sender *s, const char *dest, struct averr *err)
{
	char host[VMC_HOST_MAX], port[VMC_PORT_MAX];
	struct addrinfo hints, *ai, *a;
	int rc, saved = 0;

	s->fd = -1;
	s->refused = 0;
	s->addr[0] = '\0';
	if (vmc_dest_parse(dest, host, port, err) != 0)
		return -1;
	snprintf(s->dest, sizeof s->dest, strchr(host, ':') != NULL ?
	    "[%s]:%s" : "%s:%s", host, port);
	memset(&hints, 0, sizeof hints);
	hints.ai_family = AF_UNSPEC;
	hints.ai_socktype = SOCK_DGRAM;
	hints.ai_protocol = IPPROTO_UDP;
	hints.ai_flags = AI_NUMERICSERV;
	if ((rc = getaddrinfo(host, port, &hints, &ai)) != 0)
		return averr_set(err, "--to %s: the host %s cannot be "
		    "resolved: %s", dest, host, rc == EAI_SYSTEM ?
		    strerror(errno) : gai_strerror(rc));
	for (a = ai; a != NULL; a = a->ai_next) {
		int fd = socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK |
		    SOCK_CLOEXEC, a->ai_protocol);

		if (fd < 0) {
			saved = errno;
			continue;
		}
		/* connected: the kernel tells of a refusal on a later send */
		if (connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
			s->fd = fd;
			/* a name's address said, as a receiver listening
			 * on the other family (IPv4 alone, ::1 first)
			 * refuses all */
			if (getnameinfo(a->ai_addr, a->ai_addrlen, s->addr,
			    sizeof s->addr, NULL, 0, NI_NUMERICHOST) != 0 ||
			    strcmp(s->addr, host) == 0)
				s->addr[0] = '\0';
			break;
		}
		saved = errno;
		close(fd);
	}
	freeaddrinfo(ai);
	if (s->fd < 0)
		return averr_set(err, "--to %s: no socket to it: %s", dest,
		    strerror(saved ? saved : EADDRNOTAVAIL));
	return 0;
}

/* Whether a send's error says the datagram goes nowhere, which a take
 * goes on after: no one listens, or the host or its network is not
 * reachable now. */
static int
unheard(int e)
{
	return e == ECONNREFUSED || e == EHOSTUNREACH || e == ENETUNREACH ||
	    e == EHOSTDOWN || e == ENETDOWN;
}

int
vmc_send(struct vmc_sender *s, const void *buf, size_t n, struct averr *err)
{
	int again = 1;

	for (;;) {
		ssize_t w = send(s->fd, buf, n, MSG_NOSIGNAL);

		if (w >= 0)
			return 0;
		if (errno == EINTR)
			continue;
		if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)
			return 1;
		if (unheard(errno)) {
			/* an earlier datagram's refusal, reported (and
			 * cleared) on this send, which it kept from going */
			s->refused++;
			if (again--)
				continue;
			return 0;
		}
		return averr_set(err, "--to %s: %s", s->dest, strerror(errno));
	}
}

void
vmc_close(struct vmc_sender *s)
{
	if (s->fd >= 0)
		close(s->fd);
	s->fd = -1;
}
