ACLOCAL_AMFLAGS = -I m4
# The libFuzzer targets build in their own folder (tests/fuzz/Makefile.am).
SUBDIRS = . tests/fuzz

# One block per area: the libraries (core, store, app, workbench), the
# program, the man pages, the tests, the benchmarks. Each area appends its
# files in its own lines ("# --- area ---"), so that work on one area
# never touches another's lines. Flags are set once, per area.

# --- flags ---
AM_CPPFLAGS = -D_POSIX_C_SOURCE=200809L \
	-I$(top_srcdir)/src -I$(top_srcdir)/db -I$(top_srcdir)/app
# What every object is compiled with; an area adds its libraries' flags.
BASE_CFLAGS = -std=c11 $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = -Wl,--as-needed $(SAN_LDFLAGS)
# CORE_LIBS (what libavcore.a needs to link) is set by configure.

# The core (src/, no store, no curses), the store (db/) and the operations
# that join them (app/) are libraries that the unit tests link without
# curses.
noinst_LIBRARIES = libavcore.a libavstore.a libavapp.a libavtui.a
# Where avanim-facedetect is installed (src/mouthfind.c).
libavcore_a_CPPFLAGS = $(AM_CPPFLAGS) -DAVANIM_LIBEXECDIR='"$(libexecdir)"'
libavcore_a_CFLAGS = $(BASE_CFLAGS) $(MATIO_CFLAGS) $(ZLIB_CFLAGS) $(PNG_CFLAGS) \
	$(JPEG_CFLAGS) $(NETTLE_CFLAGS) $(LAPACKE_CFLAGS) $(FFTW_CFLAGS) \
	$(SNDFILE_CFLAGS) $(SOXR_CFLAGS) $(ESPEAK_CFLAGS) $(POCKETSPHINX_CFLAGS) \
	$(SPHINXBASE_CFLAGS) $(ALSA_CFLAGS)
# images' EXIF orientation (src/image.c)
libavcore_a_CFLAGS += $(EXIF_CFLAGS)
libavcore_a_SOURCES = \
	src/error.c src/error.h src/fault.c src/fault.h src/fault-alloc.c \
	src/matrix.c src/matrix.h \
	src/fileio.c src/fileio.h src/outfile.c src/outfile.h \
	src/text.c src/text.h \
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
	src/strlist.c src/strlist.h src/strbuf.c src/strbuf.h \
	src/cpus.c src/cpus.h src/dynload.c src/dynload.h src/linalg.c src/linalg.h \
	src/libload.h src/load-matio.c src/load-sndfile.c src/load-espeak.c \
	src/load-fftw.c src/load-soxr.c
# --- training core ---
libavcore_a_SOURCES += src/rng.c src/rng.h src/mlp.c src/mlp.h \
	src/model.c src/model.h src/predict.c src/predict.h \
	src/train.c src/train.h src/train-model.c \
	src/inputs.c src/inputs.h
# How much memory a command may take (training's refusal).
libavcore_a_SOURCES += src/memory.c src/memory.h
# --- evaluation core ---
libavcore_a_SOURCES += src/utterance.c src/utterance.h \
	src/metrics.c src/metrics.h src/evalreport.c src/evalreport.h \
	src/jsonread.c src/jsonread.h
# --- rendering core ---
libavcore_a_SOURCES += src/rig.c src/rig.h src/warp.c src/warp.h \
	src/y4m.c src/y4m.h src/mp4.c src/mp4.h src/font.c src/font.h \
	src/sheet.c src/sheet.h src/render.c src/render.h \
	src/meshfit.c src/meshfit.h src/resample.c src/resample.h \
	src/interior.c src/interior.h src/frame.c src/frame.h \
	src/meshdraw.c src/meshdraw.h
# --- finding the mouth in a photo ---
libavcore_a_SOURCES += src/mouthfind.c src/mouthfind.h
# --- audio and demo core ---
libavcore_a_SOURCES += src/frontend.c src/frontend.h \
	src/audio.c src/audio.h src/synth.c src/synth.h \
	src/viseme.c src/viseme.h src/mouth.c src/mouth.h src/demo.c src/demo.h
# Sound libsndfile does not read (M4A, WebM, a video's), through ffmpeg.
libavcore_a_SOURCES += src/ffaudio.c src/ffaudio.h
# --- phonetic track and mouth cues core ---
libavcore_a_SOURCES += src/phonetic.c src/phonetic.h src/cues.c src/cues.h \
	src/cueread.c src/cueread.h src/align.c src/align.h \
	src/langguess.c src/langguess.h \
	src/load-pocketsphinx.c src/phonetic-ps.h src/livephones.c \
	src/livephones.h
libavcore_a_SOURCES += src/child.c src/child.h src/diskspace.c src/diskspace.h

libavstore_a_CFLAGS = $(BASE_CFLAGS) $(SQLITE_CFLAGS)
libavstore_a_SOURCES = \
	db/store.c db/store.h db/store-internal.h \
	db/store-tx.c db/store-dump.c db/store-check.c db/store-names.c \
	db/store-fault.c \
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

libavapp_a_CFLAGS = $(BASE_CFLAGS)
libavapp_a_SOURCES = \
	app/eval.c app/eval.h \
	app/run.c app/run.h \
	app/present.c app/present.h \
	app/train-opts.c app/train-opts.h \
	app/import.c app/import.h \
	app/export.c app/export.h app/look-opts.c app/look-opts.h \
	app/cue-opts.c app/cue-opts.h
# --- phonetic track and animate operations ---
libavapp_a_SOURCES += app/animate.c app/animate.h
# --- faces, run tracks and renders for the commands and the workbench ---
libavapp_a_SOURCES += app/face-load.c app/face-load.h app/admin.c app/admin.h \
	app/listing.c app/listing.h app/showing.c app/showing.h \
	app/checking.c app/checking.h app/sets.c app/sets.h \
	app/train-job.c app/train-job.h app/cv.c app/cv.h \
	app/merge.c app/merge.h app/demo-run.c app/demo-run.h \
	app/catalog.c app/catalog.h \
	app/render-job.c app/render-job.h

libavtui_a_CFLAGS = $(BASE_CFLAGS) $(CURSES_CFLAGS)
libavtui_a_SOURCES = tui/tui.h
# --- workbench ---
libavtui_a_SOURCES += tui/workbench.c tui/workbench.h tui/keys.c tui/keys.h \
	tui/colour.c tui/colour.h tui/draw.c tui/draw.h tui/list.c tui/list.h \
	tui/screen-data.c tui/screen-runs.c tui/screen-eval.c \
	tui/screen-preview.c tui/screen-export.c \
	tui/screen-face.c tui/view.c tui/view.h

# --- the program ---
bin_PROGRAMS = avanim
avanim_CFLAGS = $(BASE_CFLAGS)
# The counted fault points wrap avanim's allocations and store calls.
avanim_LDFLAGS = $(FAULT_LDFLAGS)
avanim_SOURCES = cli/main.c
# The commands and their table are a library of their own, which the
# unit test of the help (tests/test-help) links too.
noinst_LIBRARIES += libavcli.a
libavcli_a_CFLAGS = $(BASE_CFLAGS)
libavcli_a_SOURCES = \
	cli/cmd.c cli/cmd.h \
	cli/cmd-init.c cli/cmd-import.c cli/cmd-list.c cli/cmd-show.c \
	cli/cmd-delete.c cli/cmd-help.c cli/cmd-check.c
# --- training commands ---
libavcli_a_SOURCES += cli/cmd-train.c cli/cmd-predict.c cli/cmd-weights.c
# --- evaluation commands ---
libavcli_a_SOURCES += cli/cmd-segment.c cli/cmd-split.c cli/cmd-eval.c \
	cli/cmd-compare.c cli/cmd-cv.c
# --- rendering commands ---
libavcli_a_SOURCES += cli/cmd-render.c
# --- audio and demo commands ---
libavcli_a_SOURCES += cli/cmd-demo.c
# --- workbench command ---
libavcli_a_SOURCES += cli/cmd-tui.c
libavcli_a_SOURCES += cli/cmd-sweep.c cli/cmd-merge.c
# --- phonetic track and animate ---
libavcli_a_SOURCES += cli/cmd-animate.c
avanim_LDADD = libavcli.a libavtui.a libavapp.a libavstore.a libavcore.a \
	$(CURSES_LIBS) $(SQLITE_LIBS) $(CORE_LIBS)

# --- the face detector ---
# OpenCV's cascade detector runs as a program of its own, so that avanim
# never loads OpenCV (nor the BLAS and threads it brings) but to find a
# face (import face --fit auto).
if HAVE_OPENCV
libexec_PROGRAMS = avanim-facedetect
avanim_facedetect_SOURCES = src/facedetect.cpp
avanim_facedetect_CXXFLAGS = $(OPENCV_CFLAGS)
avanim_facedetect_LDADD = $(OPENCV_LIBS)
endif

# --- man pages ---
dist_man_MANS = man/avanim.1 man/avanim.5 man/avanim-init.1 \
	man/avanim-import.1 man/avanim-list.1 man/avanim-show.1 \
	man/avanim-delete.1 man/avanim-help.1 man/avanim-check.1
# --- training man pages ---
dist_man_MANS += man/avanim-train.1 man/avanim-predict.1 man/avanim-weights.1
# --- evaluation man pages ---
dist_man_MANS += man/avanim-segment.1 man/avanim-split.1 man/avanim-eval.1 \
	man/avanim-compare.1 man/avanim-cv.1 man/avanim-sweep.1 man/avanim-merge.1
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
# ECE417_DIR and skip (exit 77) when it is missing. The lists of the areas
# follow; TESTS is made from them at the end of this block.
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

# The programs of tests/ and bench/ (the unit tests, mkdata, the fuzz
# replayer, the benchmarks' helpers) compile with AM_CFLAGS; the unit
# tests link LDADD. Set once here, for all of them.
AM_CFLAGS = $(BASE_CFLAGS) $(CMOCKA_CFLAGS) $(MATIO_CFLAGS) $(SQLITE_CFLAGS) \
	$(ZLIB_CFLAGS) $(SNDFILE_CFLAGS)
LDADD = libavapp.a libavstore.a libavcore.a $(CMOCKA_LIBS) $(SQLITE_LIBS) \
	$(CORE_LIBS) $(SNDFILE_LIBS)
# mkdata writes MAT-files, PNGs and course-shaped data for the shell
# tests (it is not a test).
noinst_PROGRAMS = tests/mkdata
tests_mkdata_LDADD = libavcore.a $(CORE_LIBS) $(MATIO_LIBS)
# features compares the front end's output across files and times it.
noinst_PROGRAMS += tests/features
tests_features_LDADD = libavcore.a $(CORE_LIBS)

SH_TESTS = tests/layout.sh tests/e2e-import.sh tests/e2e-bad-input.sh \
	tests/e2e-concurrent.sh tests/man-help.sh tests/e2e-crash.sh \
	tests/e2e-concurrent-train.sh \
	tests/e2e-hostile.sh tests/e2e-cli.sh tests/e2e-startup.sh
check_PROGRAMS =
if HAVE_CMOCKA
check_PROGRAMS += tests/test-matrix tests/test-csv tests/test-mesh \
	tests/test-store tests/test-matfile tests/test-image
endif
# --- option rows ---
if HAVE_CMOCKA
check_PROGRAMS += tests/test-optdef
endif
# --- help text ---
if HAVE_CMOCKA
# every command's help within 80 columns, each option's words kept
check_PROGRAMS += tests/test-help
tests_test_help_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/cli
tests_test_help_LDADD = libavcli.a libavtui.a $(LDADD) $(CURSES_LIBS)
endif
# --- training tests ---
SH_TESTS += tests/e2e-train.sh tests/e2e-train-real.sh \
	tests/e2e-runs-stopped.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-mlp tests/test-train
endif
# --- evaluation tests ---
SH_TESTS += tests/e2e-segment.sh tests/e2e-eval.sh
SH_TESTS += tests/e2e-sweep.sh tests/e2e-accuracy.sh tests/e2e-leak.sh \
	tests/e2e-ridge-scale.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-metrics
endif
# --- rendering tests ---
SH_TESTS += tests/e2e-render.sh tests/e2e-crop.sh
# --- face tests ---
SH_TESTS += tests/e2e-face.sh tests/e2e-face-ece417.sh tests/e2e-tui-face.sh \
	tests/e2e-fit-auto.sh tests/e2e-tui-face-zoom.sh \
	tests/e2e-face-open.sh
SH_TESTS += tests/e2e-face-scale.sh
SH_TESTS += tests/e2e-face-exif.sh tests/e2e-tui-face-exif.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-rig tests/test-warp tests/test-interior \
	tests/test-meshdraw
# The same tests on the plain C warp that machines without AVX2 use.
check_PROGRAMS += tests/test-warp-scalar
tests_test_warp_scalar_SOURCES = tests/test-warp.c src/warp.c
tests_test_warp_scalar_CFLAGS = $(AM_CFLAGS) -DWARP_NO_SIMD
endif
# --- audio and demo tests ---
SH_TESTS += tests/e2e-wav.sh tests/e2e-demo.sh tests/e2e-frontend.sh
SH_TESTS += tests/e2e-raw.sh
SH_TESTS += tests/e2e-sound-containers.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-audio tests/test-demo
endif
# --- workbench tests ---
SH_TESTS += tests/e2e-tui.sh tests/tui-keys.sh \
	tests/e2e-tui-rows.sh tests/e2e-tui-sound.sh tests/e2e-tui-export-file.sh
if HAVE_CMOCKA
# The list and key code alone, with curses and without the store, and the
# core's string list the screens keep their names in.
check_PROGRAMS += tests/test-tui
tests_test_tui_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tui
tests_test_tui_CFLAGS = $(AM_CFLAGS) $(CURSES_CFLAGS)
tests_test_tui_SOURCES = tests/test-tui.c tui/list.c tui/keys.c
tests_test_tui_LDADD = libavcore.a $(CMOCKA_LIBS) $(CURSES_LIBS)
endif
# --- reliability tests ---
SH_TESTS += tests/e2e-store-safety.sh tests/e2e-output-safety.sh \
	tests/e2e-limits.sh tests/e2e-refusals.sh
# --- store fault tests ---
SH_TESTS += tests/e2e-faults.sh
# --- valgrind tests ---
# The tests under valgrind take most of the suite's time: they run in
# make check-valgrind (.ci/run's own step), not in make check, with their
# own log (test-suite-valgrind.log).
VALGRIND_TESTS = tests/e2e-valgrind.sh tests/e2e-tui-valgrind.sh
check-valgrind: all
	@$(MAKE) $(AM_MAKEFLAGS) check TESTS="$(VALGRIND_TESTS)" \
	    TEST_SUITE_LOG=test-suite-valgrind.log
.PHONY: check-valgrind
SH_TESTS += tests/e2e-safety-outputs.sh tests/e2e-safety-replace.sh \
	tests/e2e-output-file.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-outfile
endif
# --- process and merge reliability tests ---
SH_TESTS += tests/e2e-child-stop.sh tests/e2e-child-death.sh tests/e2e-pid-owner.sh \
	tests/e2e-merge.sh \
	tests/e2e-full-disk.sh tests/e2e-sweep-opts.sh tests/e2e-phonetic-edge.sh \
	tests/e2e-sweep-labels.sh
# --- usability tests ---
SH_TESTS += tests/e2e-sheet.sh tests/e2e-tui-80x24.sh tests/e2e-tui-runs.sh \
	tests/e2e-ux.sh tests/e2e-tui-eval.sh tests/e2e-tui-form.sh tests/e2e-json.sh
# --- fuzz replay tests ---
# make check replays every fuzz target (tests/fuzz/) over its seeds and
# the kept regression inputs; ./configure --enable-fuzzing builds them as
# libFuzzer programs too (tests/fuzz/Makefile.am, make fuzz-smoke).
SH_TESTS += tests/fuzz-replay.sh
# --- phonetic track tests ---
SH_TESTS += tests/e2e-phonetic.sh tests/e2e-phonetic-prons.sh tests/e2e-phonetic-long.sh \
	tests/e2e-phonetic-progress.sh
SH_TESTS += tests/e2e-align-synth.sh
SH_TESTS += tests/e2e-live-phones.sh tests/e2e-live-visemes.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-livephones
endif
SH_TESTS += tests/e2e-cue-formats.sh tests/e2e-lang.sh tests/e2e-lang-librivox.sh
SH_TESTS += tests/e2e-lang-scripts.sh tests/e2e-lang-long.sh
SH_TESTS += tests/e2e-lang-check.sh
SH_TESTS += tests/e2e-import-cues.sh
SH_TESTS += tests/e2e-tui-lists.sh tests/man-lint.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-cues
endif
# --- sync score tests ---
libavcore_a_SOURCES += src/sync.c src/sync.h
libavapp_a_SOURCES += app/synceval.c app/synceval.h
SH_TESTS += tests/e2e-sync.sh tests/e2e-sync-ece417.sh tests/e2e-tui-sync.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-sync
endif
FUZZ_SOURCES = tests/fuzz/fuzz.h tests/fuzz/fuzz-csv.c tests/fuzz/fuzz-mesh.c \
	tests/fuzz/fuzz-image.c tests/fuzz/fuzz-matfile.c tests/fuzz/fuzz-rig.c \
	tests/fuzz/fuzz-weights.c
FUZZ_SOURCES += tests/fuzz/fuzz-wav.c
FUZZ_SOURCES += tests/fuzz/fuzz-mat73.c
FUZZ_SOURCES += tests/fuzz/fuzz-cues.c tests/fuzz/fuzz-json.c
noinst_PROGRAMS += tests/fuzz-replay
tests_fuzz_replay_SOURCES = tests/fuzz/replay.c $(FUZZ_SOURCES)
# its own objects' names, apart from the libFuzzer targets' in tests/fuzz/
tests_fuzz_replay_CFLAGS = $(AM_CFLAGS)
tests_fuzz_replay_LDADD = libavcore.a $(CORE_LIBS)

TESTS = $(SH_TESTS) $(check_PROGRAMS)
EXTRA_DIST = README.md tests/lib.sh tests/lsan.supp tests/valgrind.supp \
	$(SH_TESTS) $(VALGRIND_TESTS) tests/tui-lib.sh tests/vmc-recv.sh tests/honest-split.sh tests/mat5.py \
	tests/fuzz/make-seeds.sh tests/fuzz/regress tests/json-schema.jq
# --- extra test files ---
EXTRA_DIST += tests/face.py tests/portrait.py
EXTRA_DIST += tests/orient.py
EXTRA_DIST += contrib/blender/avanim_shapekeys.py tests/espeak-say.py
EXTRA_DIST += HACKING.md
# --- runs' weights in the blob table ---
SH_TESTS += tests/e2e-migrate-weights.sh tests/e2e-tui-runs-refresh.sh
EXTRA_DIST += tests/old-store.sh

# make fuzz-smoke: every libFuzzer target for FUZZ_SECONDS from its seeds
# (tests/fuzz/Makefile.am says how).
fuzz-smoke: tests/mkdata avanim
	@cd tests/fuzz && $(MAKE) $(AM_MAKEFLAGS) fuzz-smoke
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
EXTRA_DIST += bench/run bench/bench-demo.sh bench/bench-tui.sh \
	bench/bench-cv.sh bench/bench-warp.sh bench/bench-warp-peers.py \
	bench/bench-speed.sh bench/bench-choose.sh bench/bench-frontend.sh \
	bench/bench-phonetic.sh bench/bench-sync.sh
# --lang's word starts and refusals per language (bench-lang.sh).
EXTRA_DIST += bench/bench-lang.sh
# Training, evaluation, listing and MP4 on more data (bench-scale.sh).
EXTRA_DIST += bench/bench-scale.sh
# The default recipe's train and cv times (bench-train-speed.sh).
EXTRA_DIST += bench/bench-train-speed.sh
noinst_PROGRAMS += bench/bench-forward
bench_bench_forward_LDADD = libavcore.a $(CORE_LIBS)
EXTRA_DIST += bench/tile-mat.py bench/warp-opencv.cpp
# The warp benchmark's program (make bench runs it, not make check).
noinst_PROGRAMS += bench/bench-warp
bench_bench_warp_LDADD = libavcore.a $(CORE_LIBS)
# A whole render's frames per second (bench/bench-speed.sh).
noinst_PROGRAMS += bench/bench-render
bench_bench_render_LDADD = libavcore.a $(CORE_LIBS)
# BLAS threads on avanim's products (bench/bench-speed.sh); linked with
# BLAS itself, not through src/linalg.c.
noinst_PROGRAMS += bench/bench-blas
bench_bench_blas_CFLAGS = $(AM_CFLAGS) $(BLAS_CFLAGS)
bench_bench_blas_LDADD = $(BLAS_LIBS) $(LIBS)
# --- training benchmark ---
# FANN's side of bench/bench-train.sh, built when FANN is there.
if HAVE_FANN
noinst_PROGRAMS += bench/fann-train
bench_fann_train_SOURCES = bench/fann-train.c
bench_fann_train_CFLAGS = $(AM_CFLAGS) $(FANN_CFLAGS)
bench_fann_train_LDADD = libavcore.a $(FANN_LIBS) $(CORE_LIBS)
endif
EXTRA_DIST += bench/bench-train.sh bench/split-csv.py bench/envelope-csv.py bench/cv-fann.py \
	bench/lib.sh

CLEANFILES = tests/*.db tests/*.db-wal tests/*.db-shm
clean-local:
	-rm -rf tests/tmp.* fuzz-work
# --- live core and tests ---
libavcore_a_SOURCES += src/stream.c src/stream.h
SH_TESTS += tests/e2e-live.sh tests/e2e-live-hostile.sh tests/e2e-live-keep.sh \
	tests/e2e-live-reader.sh
SH_TESTS += tests/e2e-live-stall.sh tests/e2e-live-names.sh \
	tests/e2e-live-header.sh tests/e2e-live-short.sh
# The mouth to a VRM avatar over the VMC protocol (live --out vmc), and
# as ARKit's blendshapes (--vmc-names arkit, the arkit cue format).
libavcore_a_SOURCES += src/vmc.c src/vmc.h src/arkit.c src/arkit.h
SH_TESTS += tests/e2e-live-vmc.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-vmc
endif
# A capture device for the tests without a sound card: an ALSA plugin
# whose samples come through a FIFO (tests/e2e-live-stall.sh).
EXTRA_DIST += tests/alsa-fifo.c
CLEANFILES += tests/alsa-fifo.so
if HAVE_ALSA
check_DATA = tests/alsa-fifo.so
tests/alsa-fifo.so: $(srcdir)/tests/alsa-fifo.c
	@$(MKDIR_P) tests
	$(AM_V_CC)$(CC) $(CPPFLAGS) $(ALSA_CFLAGS) $(CFLAGS) -Wall -Wextra \
		-fPIC -DPIC -shared -o $@ $(srcdir)/tests/alsa-fifo.c $(ALSA_LIBS)
endif
EXTRA_DIST += bench/bench-live.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/test-stream
endif
libavcore_a_SOURCES += src/livetrack.c src/livetrack.h src/livein.c src/livein.h \
	src/load-alsa.c
libavcore_a_SOURCES += src/termview.c src/termview.h
libavapp_a_SOURCES += app/live.c app/live.h
libavcli_a_SOURCES += cli/cmd-live.c
dist_man_MANS += man/avanim-live.1
# --- the workbench's Live screen ---
libavtui_a_SOURCES += tui/screen-live.c
SH_TESTS += tests/e2e-tui-live.sh tests/e2e-tui-live-end.sh tests/e2e-tui-record.sh
# --- which language a transcript reads as ---
if HAVE_CMOCKA
check_PROGRAMS += tests/test-langguess
endif
# --- merge given what is no shard of a sweep ---
SH_TESTS += tests/e2e-merge-hostile.sh
SH_TESTS += tests/e2e-replace.sh
