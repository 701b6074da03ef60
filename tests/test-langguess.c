/* test-langguess.c: which language a transcript reads as, by the
 * function words: right transcripts pass, a sentence of another
 * language is named, short ones never are. */
#include "config.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "langguess.h"

/* Sentences of each language, as a speaker would write them, and those
 * of tests/e2e-lang-check.sh and bench/bench-lang.sh. */
static const struct {
	const char *lang, *text;
} sentences[] = {
	{ "en", "The quick brown fox jumps over the lazy dog while the "
	    "children play in the garden." },
	{ "en", "I went to the market on Sunday and bought some apples for "
	    "my mother." },
	{ "en", "She said that they would come back after the meeting, but "
	    "nobody believed her." },
	{ "de", "Heute regnet es in Berlin und morgen scheint vielleicht die "
	    "Sonne über dem Meer." },
	{ "de", "Der schnelle braune Fuchs springt über den faulen Hund, "
	    "während die Kinder im Garten spielen." },
	{ "de", "Ich habe gestern mit meiner Schwester telefoniert, aber sie "
	    "war nicht zu Hause." },
	{ "es", "¿Dónde está la estación? El tren sale a las 8 y cuarto." },
	{ "es", "Mi hermana trabaja en Madrid y viene a casa cada domingo." },
	{ "es", "El perro come la comida que le dimos por la mañana en el "
	    "jardín." },
	{ "fr", "Le petit chat dort sur le canapé pendant que la pluie "
	    "tombe." },
	{ "fr", "Demain matin, nous partirons à la montagne avec nos amis." },
	{ "fr", "Demain, John et Mary vont à Manchester avec leurs amis." },
	{ "fr", "Ce weekend, on fait du shopping et un barbecue avec le "
	    "team." },
	{ "fr", "Je crois qu'il n'est pas venu parce qu'il était malade." },
	{ "it", "Il gatto dorme sul divano mentre la pioggia cade sulla "
	    "città." },
	{ "it", "Domani mattina andiamo in montagna con i nostri amici di "
	    "Roma." },
	{ "it", "Non so se lui è già arrivato alla stazione, ma lo spero." },
	{ "pt", "O gato dorme no sofá enquanto a chuva cai sobre a cidade." },
	{ "pt", "Amanhã de manhã vamos para a praia com os nossos amigos." },
	{ "pt", "Eu não sei se ele já chegou à estação, mas espero que sim." },
	{ "nl", "De kat slaapt op de bank terwijl de regen op het dak valt." },
	{ "nl", "Morgen gaan we met onze vrienden naar het strand in "
	    "Zeeland." },
	{ "nl", "Ik weet niet of hij al op het station is aangekomen." },
	{ "pl", "Kot śpi na kanapie, a deszcz pada na dach domu." },
	{ "pl", "Jutro rano jedziemy w góry z naszymi przyjaciółmi." },
	{ "pl", "Nie wiem, czy on już przyjechał na dworzec, ale mam "
	    "nadzieję." },
	{ "sv", "Katten sover på soffan medan regnet faller på taket." },
	{ "sv", "I morgon åker vi till stranden med våra vänner från "
	    "Göteborg." },
	{ "sv", "Jag vet inte om han redan har kommit till stationen." },
	{ "fi", "Hyvää huomenta, tänään on kaunis päivä ja lapset leikkivät "
	    "järven rannalla." },
	{ "fi", "Kissa nukkuu sohvalla, kun sade ropisee ikkunaan koko pitkän "
	    "illan." },
	{ "fi", "En tiedä, onko hän jo tullut asemalle, mutta toivon niin." },
	{ "cs", "Kočka spí na gauči a déšť padá na střechu domu." },
	{ "cs", "Zítra ráno jedeme do hor s našimi přáteli z Brna." },
	{ "cs", "Nevím, jestli už přijel na nádraží, ale doufám, že ano." },
	{ "ro", "Pisica doarme pe canapea în timp ce ploaia cade pe "
	    "acoperiș." },
	{ "ro", "Mâine dimineață mergem la munte cu prietenii noștri din "
	    "Cluj." },
	{ "ro", "Nu știu dacă el a ajuns deja la gară, dar sper că da." },
	{ "tr", "Kedi kanepede uyuyor ve yağmur çatıya düşüyor." },
	{ "tr", "Yarın sabah arkadaşlarımızla birlikte dağa gideceğiz." },
	{ "tr", "Onun istasyona gelip gelmediğini bilmiyorum ama umarım "
	    "gelmiştir." },
	{ "hu", "A macska a kanapén alszik, miközben az eső esik a tetőre." },
	{ "hu", "Holnap reggel a hegyekbe megyünk a barátainkkal." },
	{ "hu", "Nem tudom, hogy már megérkezett-e az állomásra, de "
	    "remélem." },
	{ "da", "Katten sover på sofaen, mens regnen falder på taget." },
	{ "da", "I morgen tager vi til stranden med vores venner fra "
	    "Aarhus." },
	{ "da", "Jeg ved ikke, om han allerede er kommet til stationen." },
	{ "nb", "Katten sover på sofaen mens regnet faller på taket." },
	{ "nb", "I morgen drar vi til stranden med vennene våre fra Bergen." },
	{ "nb", "Jeg vet ikke om han allerede har kommet til stasjonen." },
	{ "de", "Heute regnet es in Berlin und morgen scheint vielleicht die "
	    "Sonne über dem Meer. Der schnelle braune Fuchs springt über den "
	    "faulen Hund, während die Kinder im Garten spielen." },
	{ "es", "¿Dónde está la estación? El tren sale a las 8 y cuarto. Mi "
	    "hermana trabaja en Madrid y viene a casa cada domingo." },
	{ "fr", "Le petit chat dort sur le canapé pendant que la pluie tombe. "
	    "Demain matin, nous partirons à la montagne avec nos amis." },
	{ "fi", "Hyvää huomenta, tänään on kaunis päivä ja lapset leikkivät "
	    "järven rannalla. Kissa nukkuu sohvalla, kun sade ropisee "
	    "ikkunaan koko pitkän illan." },
};
#define NSENT (sizeof sentences / sizeof sentences[0])

static void
test_voices(void **state)
{
	static const char *const voices[][2] = {
		{ "de", "de" }, { "de+f3", "de" }, { "en-us", "en" },
		{ "en-gb-x-rp+m3", "en" }, { "pt-br", "pt" },
		{ "es-419", "es" },
		{ "fr-fr", "fr" }, { "es-ES", "es" }, { "nb", "nb" },
		{ "no", "nb" }, { "German", "de" },
		{ "English_(America)", "en" },
		{ "Spanish_(Latin_America)", "es" }, { "ru", NULL },
		{ "cmn", NULL }, { "ca", NULL }, { "el+m3", NULL },
		{ "", NULL }, { "d", NULL }, { "dee", NULL },
	};

	(void)state;
	for (size_t k = 0; k < sizeof voices / sizeof voices[0]; k++) {
		const struct langguess_lang *l = langguess_voice(voices[k][0]);

		if (voices[k][1] == NULL)
			assert_null(l);
		else {
			assert_non_null(l);
			assert_string_equal(l->code, voices[k][1]);
		}
	}
	assert_null(langguess_voice(NULL));
}

/* Each list: 30 to 60 words, each its own fold, none twice. */
static void
test_lists(void **state)
{
	const struct langguess_lang *l;
	size_t k;

	(void)state;
	for (k = 0; (l = langguess_language(k)) != NULL; k++) {
		size_t n = 0;

		for (const char *const *w = l->words; *w != NULL; w++, n++) {
			char f[64];

			assert_true(langguess_fold(*w, strlen(*w), f,
			    sizeof f));
			assert_string_equal(f, *w);
			for (const char *const *v = l->words; v < w; v++)
				assert_string_not_equal(*v, *w);
		}
		assert_in_range(n, 30, 60);
		assert_ptr_equal(langguess_voice(l->code), l);
	}
	assert_true(k >= 16);
}

static void
test_fold(void **state)
{
	char f[64];

	(void)state;
	/* NFD, upper case, the curly apostrophe, a cedilla for a comma */
	assert_true(langguess_fold("U\xcc\x88" "BER", 6, f, sizeof f));
	assert_string_equal(f, "über");
	assert_true(langguess_fold("\xc3\x89L", 3, f, sizeof f));
	assert_string_equal(f, "él");
	assert_true(langguess_fold("QU\xe2\x80\x99", 5, f, sizeof f));
	assert_string_equal(f, "qu'");
	assert_true(langguess_fold("\xc5\x9e" "I", 3, f, sizeof f));
	assert_string_equal(f, "și");
	assert_true(langguess_fold("Z\xcc\x8c" "E", 4, f, sizeof f));
	assert_string_equal(f, "že");
	assert_false(langguess_fold("abcdefgh", 8, f, 8));
}

/* Every sentence under its own language passes. */
static void
test_right_pass(void **state)
{
	struct langguess g;

	(void)state;
	for (size_t k = 0; k < NSENT; k++)
		if (langguess_other(sentences[k].text, sentences[k].lang, &g))
			fail_msg("%s under %s reads as %s: %s",
			    sentences[k].text, sentences[k].lang, g.other.code,
			    g.sample);
}

/* Under another language, a sentence is named when it is at all. */
static void
test_wrong_named(void **state)
{
	const struct langguess_lang *l;
	struct langguess g;
	size_t named = 0, tried = 0;

	(void)state;
	for (size_t k = 0; k < NSENT; k++)
		for (size_t j = 0; (l = langguess_language(j)) != NULL; j++) {
			if (strcmp(l->code, sentences[k].lang) == 0)
				continue;
			tried++;
			if (!langguess_other(sentences[k].text, l->code, &g))
				continue;
			named++;
			if (strcmp(g.other.code, sentences[k].lang) != 0 &&
			    (g.also.code == NULL || strcmp(g.also.code,
			    sentences[k].lang) != 0))
				fail_msg("%s under %s reads as %s",
				    sentences[k].text, l->code, g.other.code);
		}
	/* most of them are named */
	assert_true(named > tried / 2);
}

/* The cases a user meets: Spanish under de, English under es, it, pl
 * and sv. */
static void
test_wrong_cases(void **state)
{
	static const char en[] = "The quick brown fox jumps over the lazy dog "
	    "while the children play in the garden.";
	static const char *const voices[] = { "es", "it", "pl", "sv+m3",
	    "en-us" };
	struct langguess g;

	(void)state;
	assert_true(langguess_other("El perro come la comida que le dimos por "
	    "la mañana en el jardín.", "de", &g));
	assert_string_equal(g.other.code, "es");
	assert_string_equal(g.other.name, "Spanish");
	assert_string_equal(g.given.code, "de");
	assert_null(g.also.code);
	assert_int_equal(g.words, 14);
	assert_int_equal(g.hits, 8);
	assert_int_equal(g.given_hits, 0);
	assert_string_equal(g.sample, "'el', 'la', 'que' ...");
	for (size_t k = 0; k < 4; k++) {
		assert_true(langguess_other(en, voices[k], &g));
		assert_string_equal(g.other.code, "en");
		assert_memory_equal(g.sample, "'the', 'over', 'while'", 22);
	}
	assert_false(langguess_other(en, voices[4], &g));
	/* NFD and upper case read as NFC */
	assert_true(langguess_other("FU\xcc\x88R DICH UND MICH IST ES "
	    "U\xcc\x88" "BER", "en", &g));
	assert_string_equal(g.other.code, "de");
	assert_string_equal(g.sample, "'für', 'und', 'ist' ...");
	/* elisions, with the curly apostrophe too */
	assert_true(langguess_other("L\xe2\x80\x99homme qu'il aime n'est pas "
	    "là.", "en", &g));
	assert_string_equal(g.other.code, "fr");
	assert_string_equal(g.sample, "'l'homme', 'qu'il', 'n'est' ...");
	/* Danish and Norwegian write these alike */
	assert_true(langguess_other("Jeg ved ikke, om han allerede er kommet "
	    "til stationen.", "en", &g));
	assert_string_equal(g.other.code, "da");
	assert_string_equal(g.also.code, "nb");
}

/* 1 to 3 words never warn; 4 may. A long German text with an English
 * clause in it passes. */
static void
test_short_and_mixed(void **state)
{
	struct langguess g;

	(void)state;
	assert_false(langguess_other("the and", "de", &g));
	assert_false(langguess_other("Der und die", "en", &g));
	assert_false(langguess_other("  ...  ", "en", &g));
	assert_false(langguess_other("", "en", &g));
	assert_true(langguess_other("der und die das", "en", &g));
	assert_string_equal(g.other.code, "de");
	assert_int_equal(g.words, 4);
	/* quotation marks are no part of a word, an apostrophe's or not */
	assert_true(langguess_other("\xe2\x80\x98" "der\xe2\x80\x99 'und' "
	    "\xe2\x80\x9c" "die\xe2\x80\x9d das", "en", &g));
	assert_string_equal(g.sample, "'der', 'und', 'die' ...");
	assert_false(langguess_other("Ich habe gestern mit meiner Schwester "
	    "telefoniert, aber sie war nicht zu Hause, und sie sagte: "
	    "\"I will be there in the morning\", und dann kam sie nicht.",
	    "de", &g));
	/* a language the lists lack is never given */
	assert_false(langguess_other("The quick brown fox jumps over the "
	    "lazy dog while the children play in the garden.", "ca", &g));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_voices),
		cmocka_unit_test(test_lists),
		cmocka_unit_test(test_fold),
		cmocka_unit_test(test_right_pass),
		cmocka_unit_test(test_wrong_named),
		cmocka_unit_test(test_wrong_cases),
		cmocka_unit_test(test_short_and_mixed),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
