/*
 * alsa-fifo.c: an ALSA capture device for the tests, without a sound
 * card: a PCM plugin (type avanimfifo) whose samples are the bytes
 * written to a FIFO, mono 16-bit little-endian, as they come. Its poll
 * descriptor is the FIFO, as a card's is its device node, so that when
 * the writer writes nothing (but keeps it open) capture stalls as a card
 * that stopped giving sound does: a blocking read waits on in ALSA, a
 * non-blocking one says -EAGAIN. Built as a shared object and named in
 * an asound.conf the test writes (built with -DPIC, as ALSA's own
 * plugins are, so that ALSA finds its entry point):
 *
 *	pcm_type.avanimfifo { lib "/path/to/tests/alsa-fifo.so" }
 *	pcm.stall { type avanimfifo fifo "/path/to/fifo" }
 */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <alsa/asoundlib.h>
#include <alsa/pcm_external.h>

struct fifo {
	snd_pcm_ioplug_t io;
	int fd;
	int running;
	unsigned char *ring;	/* buffer_size frames */
	snd_pcm_uframes_t size;	/* frames in ring */
	snd_pcm_uframes_t rd, wr, filled;	/* frames */
	snd_pcm_uframes_t hw;	/* frames come, mod size */
	unsigned char odd[1];	/* a frame's first byte, read alone */
	int odd_n;
};

/* Take what the FIFO holds, as far as the ring has room (one frame
 * short of full, so that the pointer never goes round whole between
 * two looks). */
static void
fifo_fill(struct fifo *f)
{
	while (f->filled + 1 < f->size) {
		unsigned char b[4096];
		snd_pcm_uframes_t room = f->size - 1 - f->filled;
		size_t want = room * 2 - (size_t)f->odd_n, at = 0;
		ssize_t r;

		if (want > sizeof b)
			want = sizeof b;
		r = read(f->fd, b, want);
		if (r <= 0)
			return;	/* nothing more now (EAGAIN), or no writer */
		while (at < (size_t)r) {
			if (f->odd_n == 0 && (size_t)r - at == 1) {
				f->odd[0] = b[at++];
				f->odd_n = 1;
				break;
			}
			if (f->odd_n == 1) {
				f->ring[f->wr * 2] = f->odd[0];
				f->ring[f->wr * 2 + 1] = b[at++];
				f->odd_n = 0;
			} else {
				memcpy(f->ring + f->wr * 2, b + at, 2);
				at += 2;
			}
			f->wr = (f->wr + 1) % f->size;
			f->filled++;
			f->hw = (f->hw + 1) % f->size;
		}
	}
}

static int
fifo_start(snd_pcm_ioplug_t *io)
{
	((struct fifo *)io->private_data)->running = 1;
	return 0;
}

static int
fifo_stop(snd_pcm_ioplug_t *io)
{
	((struct fifo *)io->private_data)->running = 0;
	return 0;
}

static snd_pcm_sframes_t
fifo_pointer(snd_pcm_ioplug_t *io)
{
	struct fifo *f = io->private_data;

	if (f->running && f->ring != NULL)
		fifo_fill(f);
	return (snd_pcm_sframes_t)f->hw;
}

static snd_pcm_sframes_t
fifo_transfer(snd_pcm_ioplug_t *io, const snd_pcm_channel_area_t *areas,
    snd_pcm_uframes_t offset, snd_pcm_uframes_t size)
{
	struct fifo *f = io->private_data;
	unsigned char *dst = (unsigned char *)areas[0].addr +
	    (areas[0].first + areas[0].step * offset) / 8;

	if (size > f->filled)
		size = f->filled;
	for (snd_pcm_uframes_t i = 0; i < size; i++) {
		memcpy(dst + i * 2, f->ring + f->rd * 2, 2);
		f->rd = (f->rd + 1) % f->size;
	}
	f->filled -= size;
	return (snd_pcm_sframes_t)size;
}

static int
fifo_prepare(snd_pcm_ioplug_t *io)
{
	struct fifo *f = io->private_data;

	free(f->ring);
	f->size = io->buffer_size;
	f->ring = calloc(f->size, 2);
	if (f->ring == NULL)
		return -ENOMEM;
	f->rd = f->wr = f->filled = f->hw = 0;
	f->running = 0;
	return 0;
}

static int
fifo_close(snd_pcm_ioplug_t *io)
{
	struct fifo *f = io->private_data;

	close(f->fd);
	free(f->ring);
	free(f);
	return 0;
}

static const snd_pcm_ioplug_callback_t fifo_callback = {
	.start = fifo_start,
	.stop = fifo_stop,
	.pointer = fifo_pointer,
	.transfer = fifo_transfer,
	.prepare = fifo_prepare,
	.close = fifo_close,
};

SND_PCM_PLUGIN_DEFINE_FUNC(avanimfifo)
{
	static const unsigned int access[] = { SND_PCM_ACCESS_RW_INTERLEAVED };
	static const unsigned int format[] = { SND_PCM_FORMAT_S16_LE };
	snd_config_iterator_t i, next;
	const char *path = NULL;
	struct fifo *f;
	int err;

	(void)root;
	snd_config_for_each(i, next, conf) {
		snd_config_t *n = snd_config_iterator_entry(i);
		const char *id;

		if (snd_config_get_id(n, &id) < 0)
			continue;
		if (strcmp(id, "comment") == 0 || strcmp(id, "type") == 0 ||
		    strcmp(id, "hint") == 0)
			continue;
		if (strcmp(id, "fifo") == 0 &&
		    snd_config_get_string(n, &path) >= 0)
			continue;
		SNDERR("avanimfifo: unknown field %s", id);
		return -EINVAL;
	}
	if (path == NULL || stream != SND_PCM_STREAM_CAPTURE)
		return -EINVAL;
	if ((f = calloc(1, sizeof *f)) == NULL)
		return -ENOMEM;
	/* never blocks: the reads are the plugin's own, poll says when */
	if ((f->fd = open(path, O_RDONLY | O_NONBLOCK)) < 0) {
		err = -errno;
		free(f);
		return err;
	}
	f->io.version = SND_PCM_IOPLUG_VERSION;
	f->io.name = "avanim's FIFO capture for tests";
	f->io.poll_fd = f->fd;
	f->io.poll_events = POLLIN;
	f->io.callback = &fifo_callback;
	f->io.private_data = f;
	if ((err = snd_pcm_ioplug_create(&f->io, name, stream, mode)) < 0) {
		close(f->fd);
		free(f);
		return err;
	}
	if ((err = snd_pcm_ioplug_set_param_list(&f->io,
	    SND_PCM_IOPLUG_HW_ACCESS, 1, access)) < 0 ||
	    (err = snd_pcm_ioplug_set_param_list(&f->io,
	    SND_PCM_IOPLUG_HW_FORMAT, 1, format)) < 0 ||
	    (err = snd_pcm_ioplug_set_param_minmax(&f->io,
	    SND_PCM_IOPLUG_HW_CHANNELS, 1, 1)) < 0 ||
	    (err = snd_pcm_ioplug_set_param_minmax(&f->io,
	    SND_PCM_IOPLUG_HW_RATE, 8000, 48000)) < 0 ||
	    (err = snd_pcm_ioplug_set_param_minmax(&f->io,
	    SND_PCM_IOPLUG_HW_PERIOD_BYTES, 32, 65536)) < 0 ||
	    (err = snd_pcm_ioplug_set_param_minmax(&f->io,
	    SND_PCM_IOPLUG_HW_PERIODS, 2, 64)) < 0 ||
	    (err = snd_pcm_ioplug_set_param_minmax(&f->io,
	    SND_PCM_IOPLUG_HW_BUFFER_BYTES, 64, 1 << 20)) < 0) {
		snd_pcm_ioplug_delete(&f->io);
		return err;
	}
	*pcmp = f->io.pcm;
	return 0;
}

SND_PCM_PLUGIN_SYMBOL(avanimfifo);
