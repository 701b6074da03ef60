ACLOCAL_AMFLAGS = -I m4

# Each area appends its sources in its own block below, so that work on
# one area never touches another's lines.

AM_CPPFLAGS = -D_POSIX_C_SOURCE=200809L \
	-I$(top_srcdir)/src -I$(top_srcdir)/db -I$(top_srcdir)/app
AM_CFLAGS = -std=c11 $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = -Wl,--as-needed $(SAN_LDFLAGS)

# The core (src/, no store, no curses), the store (db/) and the operations
# that join them (app/) are libraries that the unit tests link without
# curses.
noinst_LIBRARIES = libavcore.a libavstore.a libavapp.a libavtui.a
libavcore_a_CFLAGS = $(AM_CFLAGS) $(MATIO_CFLAGS) $(ZLIB_CFLAGS) $(PNG_CFLAGS) \
	$(JPEG_CFLAGS) $(NETTLE_CFLAGS) $(LAPACKE_CFLAGS) $(FFTW_CFLAGS) \
	$(SNDFILE_CFLAGS) $(ESPEAK_CFLAGS) $(POCKETSPHINX_CFLAGS) \
	$(SPHINXBASE_CFLAGS) $(SAMPLERATE_CFLAGS)
libavcore_a_SOURCES = \
	src/error.c src/error.h src/fault.c src/fault.h \
	src/matrix.c src/matrix.h \
	src/fileio.c src/fileio.h \
	src/image.c src/image.h \
	src/mesh.c src/mesh.h \
	src/csv.c src/csv.h \
	src/matfile.c src/matfile.h \
	src/mat5check.c src/mat5check.h \
	src/featureset.c src/featureset.h \
	src/segment.c src/segment.h \
	src/face.c src/face.h \
	src/json.c src/json.h \
	src/table.c src/table.h src/spark.c src/spark.h \
	src/progress.c src/progress.h \
	src/optdef.c src/optdef.h \
	src/suggest.c src/suggest.h \
	src/vec.c src/vec.h \
	src/strlist.c src/strlist.h \
	src/dynload.c src/dynload.h src/linalg.c src/linalg.h \
	src/libload.h src/load-matio.c src/load-sndfile.c src/load-espeak.c
# --- training core ---
libavcore_a_SOURCES += src/rng.c src/rng.h src/mlp.c src/mlp.h \
	src/model.c src/model.h src/predict.c src/predict.h \
	src/train.c src/train.h
# --- evaluation core ---
libavcore_a_SOURCES += src/utterance.c src/utterance.h \
	src/metrics.c src/metrics.h src/evalreport.c src/evalreport.h \
	src/jsonread.c src/jsonread.h
# --- rendering core ---
libavcore_a_SOURCES += src/rig.c src/rig.h src/warp.c src/warp.h \
	src/y4m.c src/y4m.h src/mp4.c src/mp4.h src/font.c src/font.h \
	src/sheet.c src/sheet.h src/render.c src/render.h
# --- audio and demo core ---
libavcore_a_SOURCES += src/audio.c src/audio.h src/synth.c src/synth.h \
	src/viseme.c src/viseme.h src/mouth.c src/mouth.h src/demo.c src/demo.h
# --- phonetic track and mouth cues core ---
libavcore_a_SOURCES += src/phonetic.c src/phonetic.h src/cues.c src/cues.h \
	src/load-pocketsphinx.c

libavstore_a_CFLAGS = $(AM_CFLAGS) $(SQLITE_CFLAGS)
libavstore_a_SOURCES = \
	db/store.c db/store.h db/store-internal.h \
	db/schema.c \
	db/store-set.c db/store-set.h db/store-face.c db/store-face.h
# --- training store ---
libavstore_a_SOURCES += db/store-run.c db/store-run.h
# --- evaluation store ---
libavstore_a_SOURCES += db/store-eval.c db/store-eval.h
# --- rendering store ---
libavstore_a_SOURCES += db/store-export.c db/store-export.h
# --- phonetic track store ---
libavstore_a_SOURCES += db/store-track.c db/store-track.h

libavapp_a_CFLAGS = $(AM_CFLAGS)
libavapp_a_SOURCES = \
	app/eval.c app/eval.h \
	app/run.c app/run.h \
	app/present.c app/present.h \
	app/train-opts.c app/train-opts.h \
	app/import.c app/import.h
# --- phonetic track and animate operations ---
libavapp_a_SOURCES += app/animate.c app/animate.h app/export.c app/export.h

libavtui_a_CFLAGS = $(AM_CFLAGS) $(CURSES_CFLAGS)
libavtui_a_SOURCES = tui/tui.h
# --- workbench ---
libavtui_a_SOURCES += tui/workbench.c tui/workbench.h tui/keys.c tui/keys.h \
	tui/colour.c tui/colour.h tui/draw.c tui/draw.h tui/list.c tui/list.h \
	tui/screen-data.c tui/screen-runs.c tui/screen-eval.c \
	tui/screen-preview.c tui/screen-export.c tui/track.c tui/track.h

CORE_LIBS = $(ZLIB_LIBS) $(PNG_LIBS) $(JPEG_LIBS) $(NETTLE_LIBS) \
	$(FFTW_LIBS) $(LIBS)

bin_PROGRAMS = avanim
avanim_SOURCES = \
	src/main.c src/cmd.c src/cmd.h \
	src/cmd-init.c src/cmd-import.c src/cmd-list.c src/cmd-show.c \
	src/cmd-delete.c src/cmd-help.c src/cmd-check.c
# --- training commands ---
avanim_SOURCES += src/cmd-train.c src/cmd-predict.c src/cmd-weights.c
# --- evaluation commands ---
avanim_SOURCES += src/cmd-segment.c src/cmd-split.c src/cmd-eval.c \
	src/cmd-compare.c src/cmd-cv.c
# --- rendering commands ---
avanim_SOURCES += src/cmd-render.c
# --- audio and demo commands ---
avanim_SOURCES += src/cmd-demo.c
# --- workbench command ---
avanim_SOURCES += src/cmd-tui.c
# --- phonetic track and animate ---
avanim_SOURCES += src/cmd-animate.c
avanim_LDADD = libavtui.a libavapp.a libavstore.a libavcore.a $(CURSES_LIBS) \
	$(SQLITE_LIBS) $(CORE_LIBS)

# --- man pages ---
dist_man_MANS = man/avanim.1 man/avanim.5 man/avanim-init.1 \
	man/avanim-import.1 man/avanim-list.1 man/avanim-show.1 \
	man/avanim-delete.1 man/avanim-help.1 man/avanim-check.1
# --- training man pages ---
dist_man_MANS += man/avanim-train.1 man/avanim-predict.1 man/avanim-weights.1
# --- evaluation man pages ---
dist_man_MANS += man/avanim-segment.1 man/avanim-split.1 man/avanim-eval.1 \
	man/avanim-compare.1 man/avanim-cv.1
# --- rendering man pages ---
dist_man_MANS += man/avanim-render.1
# --- audio and demo man pages ---
dist_man_MANS += man/avanim-demo.1
# --- workbench man pages ---
dist_man_MANS += man/avanim-tui.1
# --- phonetic track and animate man pages ---
dist_man_MANS += man/avanim-animate.1

# --- tests ---
# Unit tests are cmocka programs; end-to-end tests are shell scripts that
# run the built binary. Tests that need the ECE417 data find it through
# ECE417_DIR and skip (exit 77) when it is missing.
TEST_EXTENSIONS = .sh
SH_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = \
	AVANIM="$(abs_top_builddir)/avanim"; export AVANIM; \
	top_srcdir="$(abs_top_srcdir)"; export top_srcdir; \
	ECE417_DIR="$${ECE417_DIR:-$(abs_top_srcdir)/../shared/data/ece417}"; \
	export ECE417_DIR; \
	PYTHON3_SYSTEM="$(PYTHON3_SYSTEM)"; export PYTHON3_SYSTEM; \
	AVANIM_SANITIZED="$(AVANIM_SANITIZED)"; export AVANIM_SANITIZED; \
	AVANIM_FAULTS="$(AVANIM_FAULTS)"; export AVANIM_FAULTS;

SH_TESTS = tests/layout.sh tests/e2e-import.sh tests/e2e-bad-input.sh \
	tests/e2e-concurrent.sh tests/man-help.sh tests/e2e-crash.sh \
	tests/e2e-valgrind.sh tests/e2e-concurrent-train.sh \
	tests/e2e-hostile.sh tests/e2e-cli.sh tests/e2e-startup.sh
# mkdata writes MAT-files and PNGs for the shell tests (not a test).
noinst_PROGRAMS = tests/mkdata
tests_mkdata_CFLAGS = $(AM_CFLAGS) $(MATIO_CFLAGS)
tests_mkdata_LDADD = libavcore.a $(CORE_LIBS) $(MATIO_LIBS)
check_PROGRAMS =
if HAVE_CMOCKA
UNIT_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS) $(MATIO_CFLAGS) $(SQLITE_CFLAGS)
UNIT_LDADD = libavstore.a libavcore.a $(CMOCKA_LIBS) $(SQLITE_LIBS) \
	$(CORE_LIBS)
check_PROGRAMS += tests/test-matrix tests/test-csv tests/test-mesh \
	tests/test-store tests/test-matfile tests/test-image
tests_test_image_CFLAGS = $(UNIT_CFLAGS) $(ZLIB_CFLAGS)
tests_test_image_LDADD = $(UNIT_LDADD)
tests_test_matrix_CFLAGS = $(UNIT_CFLAGS)
tests_test_matrix_LDADD = $(UNIT_LDADD)
tests_test_csv_CFLAGS = $(UNIT_CFLAGS)
tests_test_csv_LDADD = $(UNIT_LDADD)
tests_test_mesh_CFLAGS = $(UNIT_CFLAGS)
tests_test_mesh_LDADD = $(UNIT_LDADD)
tests_test_store_CFLAGS = $(UNIT_CFLAGS)
tests_test_store_LDADD = $(UNIT_LDADD)
tests_test_matfile_CFLAGS = $(UNIT_CFLAGS)
tests_test_matfile_LDADD = $(UNIT_LDADD)
# --- training unit tests ---
check_PROGRAMS += tests/test-mlp tests/test-train
tests_test_mlp_CFLAGS = $(UNIT_CFLAGS)
tests_test_mlp_LDADD = $(UNIT_LDADD)
tests_test_train_CFLAGS = $(UNIT_CFLAGS)
tests_test_train_LDADD = $(UNIT_LDADD)
# --- evaluation unit tests ---
check_PROGRAMS += tests/test-metrics
tests_test_metrics_CFLAGS = $(UNIT_CFLAGS)
tests_test_metrics_LDADD = $(UNIT_LDADD)
# --- phonetic track and cues unit tests ---
check_PROGRAMS += tests/test-cues
tests_test_cues_CFLAGS = $(UNIT_CFLAGS)
tests_test_cues_LDADD = $(UNIT_LDADD)
# --- rendering unit tests ---
check_PROGRAMS += tests/test-rig tests/test-warp
tests_test_rig_CFLAGS = $(UNIT_CFLAGS)
tests_test_rig_LDADD = $(UNIT_LDADD)
tests_test_warp_CFLAGS = $(UNIT_CFLAGS)
tests_test_warp_LDADD = $(UNIT_LDADD)
# The same tests on the plain C warp that machines without AVX2 use.
check_PROGRAMS += tests/test-warp-scalar
tests_test_warp_scalar_SOURCES = tests/test-warp.c src/warp.c
tests_test_warp_scalar_CFLAGS = $(UNIT_CFLAGS) -DWARP_NO_SIMD
tests_test_warp_scalar_LDADD = $(UNIT_LDADD)
# --- audio and demo unit tests ---
check_PROGRAMS += tests/test-audio tests/test-demo
tests_test_audio_CFLAGS = $(UNIT_CFLAGS) $(SNDFILE_CFLAGS)
tests_test_audio_LDADD = $(UNIT_LDADD) $(SNDFILE_LIBS)
tests_test_demo_CFLAGS = $(UNIT_CFLAGS)
tests_test_demo_LDADD = $(UNIT_LDADD)
# --- workbench unit tests ---
check_PROGRAMS += tests/test-tui
tests_test_tui_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tui
tests_test_tui_CFLAGS = $(UNIT_CFLAGS) $(CURSES_CFLAGS)
tests_test_tui_SOURCES = tests/test-tui.c tui/list.c tui/keys.c
tests_test_tui_LDADD = $(CMOCKA_LIBS) $(CURSES_LIBS)
endif
TESTS = $(SH_TESTS) $(check_PROGRAMS)
# --- training e2e tests ---
SH_TESTS += tests/e2e-train.sh tests/e2e-train-real.sh
# --- evaluation e2e tests ---
SH_TESTS += tests/e2e-segment.sh tests/e2e-eval.sh
# --- rendering e2e tests ---
SH_TESTS += tests/e2e-render.sh
# The warp benchmark's program (make bench runs it, not make check).
noinst_PROGRAMS += bench/bench-warp
bench_bench_warp_SOURCES = bench/bench-warp.c
bench_bench_warp_LDADD = libavcore.a $(CORE_LIBS)
# A whole render's frames per second (bench/bench-speed.sh).
noinst_PROGRAMS += bench/bench-render
bench_bench_render_SOURCES = bench/bench-render.c
bench_bench_render_LDADD = libavcore.a $(CORE_LIBS)
# BLAS threads on avanim's products (bench/bench-speed.sh); linked with
# BLAS itself, not through src/linalg.c.
noinst_PROGRAMS += bench/bench-blas
bench_bench_blas_SOURCES = bench/bench-blas.c
bench_bench_blas_CFLAGS = $(AM_CFLAGS) $(BLAS_CFLAGS)
bench_bench_blas_LDADD = $(BLAS_LIBS) $(LIBS)
# --- audio and demo e2e tests ---
SH_TESTS += tests/e2e-wav.sh tests/e2e-demo.sh
# --- phonetic track tests ---
SH_TESTS += tests/e2e-phonetic.sh
# --- workbench e2e tests ---
SH_TESTS += tests/e2e-tui.sh tests/tui-keys.sh tests/e2e-tui-valgrind.sh \
	tests/e2e-tui-rows.sh
# --- usability e2e tests ---
SH_TESTS += tests/e2e-sheet.sh tests/e2e-tui-80x24.sh tests/e2e-tui-runs.sh \
	tests/e2e-ux.sh tests/e2e-tui-eval.sh tests/e2e-tui-form.sh

EXTRA_DIST = README.md tests/lib.sh tests/lsan.supp tests/valgrind.supp $(SH_TESTS) bench/run
# --- extra dist ---
EXTRA_DIST += bench/bench-demo.sh
EXTRA_DIST += bench/bench-tui.sh tests/tui-lib.sh
EXTRA_DIST += tests/honest-split.sh
EXTRA_DIST += tests/mat5.py bench/bench-cv.sh
EXTRA_DIST += bench/bench-warp.sh bench/bench-warp-peers.py bench/bench-speed.sh
EXTRA_DIST += bench/bench-phonetic.sh

# --- fuzzing ---
# The fuzz targets (tests/fuzz/) are replayed over their seeds and the kept
# regression inputs by make check; ./configure --enable-fuzzing also
# builds them as libFuzzer programs for make fuzz-smoke.
FUZZ_SOURCES = tests/fuzz/fuzz.h tests/fuzz/fuzz-csv.c tests/fuzz/fuzz-mesh.c \
	tests/fuzz/fuzz-image.c tests/fuzz/fuzz-matfile.c tests/fuzz/fuzz-rig.c \
	tests/fuzz/fuzz-weights.c
FUZZ_SOURCES += tests/fuzz/fuzz-wav.c
noinst_PROGRAMS += tests/fuzz-replay
tests_fuzz_replay_SOURCES = tests/fuzz/replay.c $(FUZZ_SOURCES)
tests_fuzz_replay_LDADD = libavcore.a $(CORE_LIBS)
SH_TESTS += tests/fuzz-replay.sh
EXTRA_DIST += tests/fuzz/make-seeds.sh tests/fuzz/regress
FUZZ_LIBS = libavcore.a $(CORE_LIBS)
FUZZ_TARGETS =
if ENABLE_FUZZING
FUZZ_TARGETS += tests/fuzz/fuzz-csv tests/fuzz/fuzz-mesh \
	tests/fuzz/fuzz-image tests/fuzz/fuzz-matfile tests/fuzz/fuzz-rig \
	tests/fuzz/fuzz-weights
noinst_PROGRAMS += $(FUZZ_TARGETS)
FUZZ_COMPILE_FLAGS = $(AM_CFLAGS) -DAVANIM_FUZZER
FUZZ_LINK_FLAGS = $(AM_LDFLAGS) $(FUZZ_LDFLAGS)
tests_fuzz_fuzz_csv_SOURCES = tests/fuzz/fuzz-csv.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_csv_CFLAGS = $(FUZZ_COMPILE_FLAGS)
tests_fuzz_fuzz_csv_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_csv_LDADD = $(FUZZ_LIBS)
tests_fuzz_fuzz_mesh_SOURCES = tests/fuzz/fuzz-mesh.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_mesh_CFLAGS = $(FUZZ_COMPILE_FLAGS)
tests_fuzz_fuzz_mesh_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_mesh_LDADD = $(FUZZ_LIBS)
tests_fuzz_fuzz_image_SOURCES = tests/fuzz/fuzz-image.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_image_CFLAGS = $(FUZZ_COMPILE_FLAGS)
tests_fuzz_fuzz_image_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_image_LDADD = $(FUZZ_LIBS)
tests_fuzz_fuzz_matfile_SOURCES = tests/fuzz/fuzz-matfile.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_matfile_CFLAGS = $(FUZZ_COMPILE_FLAGS)
tests_fuzz_fuzz_matfile_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_matfile_LDADD = $(FUZZ_LIBS)
tests_fuzz_fuzz_rig_SOURCES = tests/fuzz/fuzz-rig.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_rig_CFLAGS = $(FUZZ_COMPILE_FLAGS)
tests_fuzz_fuzz_rig_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_rig_LDADD = $(FUZZ_LIBS)
tests_fuzz_fuzz_weights_SOURCES = tests/fuzz/fuzz-weights.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_weights_CFLAGS = $(FUZZ_COMPILE_FLAGS)
tests_fuzz_fuzz_weights_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_weights_LDADD = $(FUZZ_LIBS)
# --- more fuzz targets ---
FUZZ_TARGETS += tests/fuzz/fuzz-wav
tests_fuzz_fuzz_wav_SOURCES = tests/fuzz/fuzz-wav.c tests/fuzz/fuzz.h
tests_fuzz_fuzz_wav_CFLAGS = $(FUZZ_COMPILE_FLAGS)
tests_fuzz_fuzz_wav_LDFLAGS = $(FUZZ_LINK_FLAGS)
tests_fuzz_fuzz_wav_LDADD = $(FUZZ_LIBS)
endif

# make fuzz-smoke: each target for FUZZ_SECONDS from its seeds; any crash,
# leak or sanitizer report fails, leaving the input in fuzz-work/.
FUZZ_SECONDS = 60
fuzz-smoke: tests/mkdata avanim $(FUZZ_TARGETS)
	@if test -z "$(FUZZ_TARGETS)"; then \
	  echo "fuzz-smoke: configure with --enable-fuzzing CC=clang first"; \
	  exit 1; fi
	@rm -rf fuzz-work && \
	sh $(srcdir)/tests/fuzz/make-seeds.sh tests/mkdata fuzz-work/seeds ./avanim && \
	for t in $(FUZZ_TARGETS); do \
	  name=$${t#tests/fuzz/fuzz-}; \
	  mkdir -p fuzz-work/corpus-$$name; \
	  regress=; test -d $(srcdir)/tests/fuzz/regress/$$name && \
	    regress=$(srcdir)/tests/fuzz/regress/$$name; \
	  ./$$t -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 \
	    -malloc_limit_mb=1024 -detect_leaks=1 -print_final_stats=1 \
	    -artifact_prefix=fuzz-work/$$name- fuzz-work/corpus-$$name \
	    fuzz-work/seeds/$$name $$regress >fuzz-work/$$name.log 2>&1 || \
	    { echo "fuzz-$$name: FINDING (see fuzz-work/$$name.log)"; \
	      tail -30 fuzz-work/$$name.log; exit 1; }; \
	  runs=$$(sed -n 's/^stat::number_of_executed_units: *//p' \
	    fuzz-work/$$name.log); \
	  echo "fuzz-$$name: $$runs executions in $(FUZZ_SECONDS) s, no finding"; \
	done
.PHONY: fuzz-smoke

# --- benchmarks ---
# make bench runs every bench/bench-*.sh in turn and prints its figures.
bench: all
	@AVANIM="$(abs_top_builddir)/avanim" top_srcdir="$(abs_top_srcdir)" \
	 top_builddir="$(abs_top_builddir)" \
	 ECE417_DIR="$${ECE417_DIR:-$(abs_top_srcdir)/../shared/data/ece417}" \
	 PYTHON3_SYSTEM="$(PYTHON3_SYSTEM)" \
	 $(SHELL) $(top_srcdir)/bench/run
.PHONY: bench
# --- training benchmark ---
# FANN's side of bench/bench-train.sh, built when FANN is there.
if HAVE_FANN
noinst_PROGRAMS += bench/fann-train
bench_fann_train_SOURCES = bench/fann-train.c
bench_fann_train_CFLAGS = $(AM_CFLAGS) $(FANN_CFLAGS)
bench_fann_train_LDADD = libavcore.a $(FANN_LIBS) $(CORE_LIBS)
endif
EXTRA_DIST += bench/bench-train.sh bench/split-csv.py

CLEANFILES = tests/*.db tests/*.db-wal tests/*.db-shm
clean-local:
	-rm -rf tests/tmp.* fuzz-work
