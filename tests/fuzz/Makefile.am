# tests/fuzz/Makefile.am: the libFuzzer targets, built when ./configure
# --enable-fuzzing CC=clang; make fuzz-smoke (here or at the top) runs
# each of them. make check replays the same sources' inputs through
# tests/fuzz-replay, which the top Makefile.am builds. Flags are set once,
# for every target.
AM_CPPFLAGS = -D_POSIX_C_SOURCE=200809L -I$(top_srcdir)/src -DAVANIM_FUZZER
AM_CFLAGS = -std=c11 $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = -Wl,--as-needed $(SAN_LDFLAGS) $(FUZZ_LDFLAGS)
LDADD = $(top_builddir)/libavcore.a $(CORE_LIBS)

# Each target is fuzz-NAME.c and fuzz.h.
FUZZ_TARGETS = fuzz-csv fuzz-mesh fuzz-image fuzz-matfile fuzz-rig \
	fuzz-weights fuzz-wav fuzz-mat73 fuzz-cues fuzz-json
if ENABLE_FUZZING
noinst_PROGRAMS = $(FUZZ_TARGETS)
endif
noinst_HEADERS = fuzz.h

# make fuzz-smoke: each target for FUZZ_SECONDS from its seeds; any crash,
# leak or sanitizer report fails, leaving the input in fuzz-work/ (at the
# top of the build).
FUZZ_SECONDS = 60
WORK = $(abs_top_builddir)/fuzz-work
fuzz-smoke: $(noinst_PROGRAMS)
	@if test -z "$(noinst_PROGRAMS)"; then \
	  echo "fuzz-smoke: configure with --enable-fuzzing CC=clang first"; \
	  exit 1; fi
	@rm -rf $(WORK) && \
	sh $(srcdir)/make-seeds.sh $(abs_top_builddir)/tests/mkdata $(WORK)/seeds \
	  $(abs_top_builddir)/avanim && \
	for t in $(noinst_PROGRAMS); do \
	  name=$${t#fuzz-}; \
	  mkdir -p $(WORK)/corpus-$$name; \
	  regress=; test -d $(srcdir)/regress/$$name && \
	    regress=$(srcdir)/regress/$$name; \
	  ./$$t -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 \
	    -malloc_limit_mb=1024 -detect_leaks=1 -print_final_stats=1 \
	    -artifact_prefix=$(WORK)/$$name- $(WORK)/corpus-$$name \
	    $(WORK)/seeds/$$name $$regress >$(WORK)/$$name.log 2>&1 || \
	    { echo "fuzz-$$name: FINDING (see fuzz-work/$$name.log)"; \
	      tail -30 $(WORK)/$$name.log; exit 1; }; \
	  runs=$$(sed -n 's/^stat::number_of_executed_units: *//p' \
	    $(WORK)/$$name.log); \
	  echo "fuzz-$$name: $$runs executions in $(FUZZ_SECONDS) s, no finding"; \
	done
.PHONY: fuzz-smoke
