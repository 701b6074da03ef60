/* vmc.h: the mouth over the VMC protocol: the five vowel blendshapes of
 * a VRM avatar or ARKit's mouth blendshapes, their OSC bundle, and a UDP
 * socket to send it on. */
#ifndef AVANIM_VMC_H
#define AVANIM_VMC_H

#include <stddef.h>

#include "arkit.h"
#include "cues.h"
#include "error.h"

/* The vowel blendshapes of a VRM avatar's mouth, in the order A, I, U,
 * E, O (VRM 1.0: aa, ih, ou, ee, oh). */
#define VMC_VOWELS 5

/* Which blendshapes go, by which names. */
enum vmc_names {
	VMC_NAMES_VRM0,		/* VRM 0.x: A, I, U, E, O */
	VMC_NAMES_VRM1,		/* VRM 1.0: aa, ih, ou, ee, oh */
	VMC_NAMES_ARKIT		/* ARKit's mouth (src/arkit.h), by the
				 * perfect-sync clip names: JawOpen, ... */
};

/* The most blendshapes a frame sends. */
#define VMC_SHAPES_MAX (ARKIT_SHAPES > VMC_VOWELS ? ARKIT_SHAPES : VMC_VOWELS)

/* The words of enum vmc_names, in its order, NULL-terminated, for an
 * option's row. */
extern const char *const vmc_names_words[];

/* The name of vowel k (0 to VMC_VOWELS - 1) in names, static; NULL past
 * the last. */
const char *vmc_vowel_name(enum vmc_names names, size_t k);

/* The blend of vowel k a viseme stands for (row vis of cues' order,
 * cues_viseme_name): what vmc_vowel_weights weighs it by. */
double vmc_viseme_vowel(size_t vis, size_t k);

/*
 * The five vowels' weights, 0 to 1, for the visemes' weights wt (as
 * cues_viseme_weights gives them, summing to 1): each viseme's weight
 * times its row of the table (avanim-live(1) lists it), summed. Closed
 * lips (sil, PP, FF) give none; every row sums to at most 1, so the
 * five do too.
 */
void vmc_vowel_weights(const double wt[CUES_VISEMES],
    double out[VMC_VOWELS]);

/* The blendshapes names sends a frame: VMC_VOWELS, or ARKIT_SHAPES for
 * VMC_NAMES_ARKIT; 0 for another value. */
size_t vmc_shape_count(enum vmc_names names);

/* The name blendshape k (0 to vmc_shape_count - 1) goes by in names
 * (vmc_vowel_name, arkit_clip_name), static; NULL past the last. */
const char *vmc_shape_name(enum vmc_names names, size_t k);

/*
 * The weights, 0 to 1, of the vmc_shape_count(names) blendshapes for
 * lips p (w, h1, h2) at scale (as cues_shape takes them): the vowels of
 * the visemes' weights (cues_viseme_weights, vmc_vowel_weights), or
 * ARKit's mouth (arkit_weights).
 */
void vmc_shape_weights(enum vmc_names names, const double p[3],
    double scale, double out[VMC_SHAPES_MAX]);

/* The most bytes vmc_bundle writes. */
#define VMC_BUNDLE_MAX 1024

/*
 * One frame's OSC 1.0 bundle into buf (size bytes): the time tag 1
 * (at once), then for each of the vmc_shape_count(names) blendshapes,
 * weights w, a message /VMC/Ext/Blend/Val with its name (a string) and
 * its weight (a 32-bit float, clamped to 0..1), then
 * /VMC/Ext/Blend/Apply with no arguments. Every part is padded to 4
 * bytes, numbers big-endian. The bundle's bytes, or 0 when size is too
 * small (VMC_BUNDLE_MAX is enough) or names is no value of the enum.
 */
size_t vmc_bundle(const double *w, enum vmc_names names,
    unsigned char *buf, size_t size);

/* The port the VMC protocol's receivers (its Marionettes: VSeeFace's
 * and Warudo's VMC receiver, Virtual Motion Capture) listen on unless
 * told otherwise. */
#define VMC_PORT "39539"

/* The most bytes of a destination's host and port. */
#define VMC_HOST_MAX 256
#define VMC_PORT_MAX 6

/*
 * Split dest, "HOST[:PORT]" ("[IPv6]:PORT" for an IPv6 address), into
 * host and port (VMC_PORT when not given): 0, or -1 with "--to DEST:
 * what is wrong" in err. Nothing is resolved.
 */
int vmc_dest_parse(const char *dest, char host[VMC_HOST_MAX],
    char port[VMC_PORT_MAX], struct averr *err);

/* Where the bundles go: a UDP socket connected to the receiver. */
struct vmc_sender {
	int fd;
	char dest[VMC_HOST_MAX + VMC_PORT_MAX + 4];	/* "HOST:PORT" */
	char addr[64];		/* the address connected to when HOST is a
				 * name (localhost: 127.0.0.1 or ::1), ""
				 * when it is one */
	size_t refused;		/* sends the receiver's host refused (no
				 * one listening) or could not reach */
};

/*
 * Resolve dest (as vmc_dest_parse takes it) and open a non-blocking
 * UDP socket connected to it, the first of its addresses that takes
 * one: 0, or -1 with "--to DEST: ..." in err (a host that cannot be
 * resolved is named). Nothing is sent. vmc_close frees it.
 */
int vmc_open(struct vmc_sender *s, const char *dest, struct averr *err);

/*
 * Send one datagram without waiting: 0 sent, 1 not sent because the
 * socket's buffer is full (the frame is dropped), -1 an error in err.
 * A refusal (an ICMP port unreachable for an earlier datagram: nothing
 * listens) or an unreachable host or network is counted in s->refused
 * and the datagram sent again once; that it goes nowhere is no error.
 */
int vmc_send(struct vmc_sender *s, const void *buf, size_t n,
    struct averr *err);

/* Close the socket of a vmc_open (also of one that failed). */
void vmc_close(struct vmc_sender *s);

#endif
