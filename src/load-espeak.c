/* load-espeak.c: libespeak-ng, loaded when speech is synthesised. */
#include "config.h"

#include "libload.h"

#include <espeak-ng/speak_lib.h>

#include "dynload.h"

static struct {
	__typeof__(espeak_Initialize) *initialize;
	__typeof__(espeak_SetSynthCallback) *set_callback;
	__typeof__(espeak_SetVoiceByName) *set_voice;
	__typeof__(espeak_SetParameter) *set_parameter;
	__typeof__(espeak_Synth) *synth;
	__typeof__(espeak_Synchronize) *synchronize;
	__typeof__(espeak_Terminate) *terminate;
	__typeof__(espeak_ListVoices) *list_voices;
} fn;

static const struct dynload_sym syms[] = {
	DYNLOAD_SYM("espeak_Initialize", fn.initialize),
	DYNLOAD_SYM("espeak_SetSynthCallback", fn.set_callback),
	DYNLOAD_SYM("espeak_SetVoiceByName", fn.set_voice),
	DYNLOAD_SYM("espeak_SetParameter", fn.set_parameter),
	DYNLOAD_SYM("espeak_Synth", fn.synth),
	DYNLOAD_SYM("espeak_Synchronize", fn.synchronize),
	DYNLOAD_SYM("espeak_Terminate", fn.terminate),
	DYNLOAD_SYM("espeak_ListVoices", fn.list_voices),
};
static struct dynload_lib lib = DYNLOAD_LIB(LIBLOAD_ESPEAK_SONAME, syms);

int
libload_espeak(struct averr *err)
{
	return dynload_need(&lib, err);
}

int
espeak_Initialize(espeak_AUDIO_OUTPUT output, int buflength,
    const char *path, int options)
{
	dynload_require(&lib);
	return fn.initialize(output, buflength, path, options);
}

void
espeak_SetSynthCallback(t_espeak_callback *SynthCallback)
{
	dynload_require(&lib);
	fn.set_callback(SynthCallback);
}

espeak_ERROR
espeak_SetVoiceByName(const char *name)
{
	dynload_require(&lib);
	return fn.set_voice(name);
}

espeak_ERROR
espeak_SetParameter(espeak_PARAMETER parameter, int value, int relative)
{
	dynload_require(&lib);
	return fn.set_parameter(parameter, value, relative);
}

espeak_ERROR
espeak_Synth(const void *text, size_t size, unsigned int position,
    espeak_POSITION_TYPE position_type, unsigned int end_position,
    unsigned int flags, unsigned int *unique_identifier, void *user_data)
{
	dynload_require(&lib);
	return fn.synth(text, size, position, position_type, end_position,
	    flags, unique_identifier, user_data);
}

espeak_ERROR
espeak_Synchronize(void)
{
	dynload_require(&lib);
	return fn.synchronize();
}

espeak_ERROR
espeak_Terminate(void)
{
	dynload_require(&lib);
	return fn.terminate();
}

const espeak_VOICE **
espeak_ListVoices(espeak_VOICE *voice_spec)
{
	dynload_require(&lib);
	return fn.list_voices(voice_spec);
}
