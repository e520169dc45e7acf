# mvtools: one non-recursive GNU Makefile.  See README.
# User-overridable: CC, CFLAGS, LDFLAGS, PREFIX, DESTDIR.  The project's own
# required flags live in MV_CFLAGS so a user's CFLAGS cannot drop them.

CC      ?= cc
CFLAGS  ?= -O2 -g
PREFIX  ?= /usr/local
MANDIR  ?= $(PREFIX)/share/man
OPENMP  ?= -fopenmp

MV_CFLAGS = -std=c11 -D_XOPEN_SOURCE=700 -Wall -Wextra -Werror \
            -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
            -I/usr/include/suitesparse -Ilib $(OPENMP) \
            -DMV_DATADIR=\"$(PREFIX)/share/mvtools\"
MV_LIBS   = -lumfpack -lcholmod -lfftw3_omp -lfftw3 -lgsl -lgslcblas -lm $(OPENMP)
# libmicrohttpd: only mv-tune's server (lib/tune/tunesrv.c) uses it
HTTP_CFLAGS = $(shell pkg-config --cflags libmicrohttpd 2>/dev/null)
HTTP_LIBS   = $(shell pkg-config --libs libmicrohttpd 2>/dev/null || echo -lmicrohttpd) -pthread

ifeq ($(SANITIZE),1)
O        = build/san
BIN      = build/san/bin
MV_CFLAGS += -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
MV_LIBS   += -fsanitize=address,undefined
else
O        = build/obj
BIN      = bin
endif

LIB_SRC  = $(sort $(wildcard lib/*/*.c))
LIB_OBJ  = $(LIB_SRC:lib/%.c=$(O)/lib/%.o)
LIB_A    = $(if $(filter 1,$(SANITIZE)),$(O)/libmv.a,lib/libmv.a)
CMD_SRC  = $(sort $(wildcard cmd/mv-*.c))
PROGS    = $(CMD_SRC:cmd/%.c=$(BIN)/%)
TEST_SRC = $(sort $(wildcard tests/unit/test_*.c))
TESTS    = $(TEST_SRC:tests/unit/%.c=$(O)/tests/%)
BENCH_SRC = $(sort $(wildcard bench/*.c))
BENCHES  = $(BENCH_SRC:bench/%.c=$(O)/bench/%)
MAN1     = $(wildcard man/*.1)
MAN5     = $(wildcard man/*.5)
MAN7     = $(wildcard man/*.7)

all: $(LIB_A) $(PROGS)

$(O)/lib/%.o: lib/%.c
	@mkdir -p $(@D)
	$(CC) $(MV_CFLAGS) $(CFLAGS) -MMD -MP -c -o $@ $<

$(O)/lib/tune/tunesrv.o: MV_CFLAGS += $(HTTP_CFLAGS)
$(BIN)/mv-tune: MV_LIBS += $(HTTP_LIBS)
# NLopt: only mv-fit's optimizer (lib/fitopt.c) uses it
$(BIN)/mv-fit: MV_LIBS += -lnlopt

$(LIB_A): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BIN)/%: cmd/%.c $(LIB_A)
	@mkdir -p $(@D) $(O)/cmd
	$(CC) $(MV_CFLAGS) $(CFLAGS) $(LDFLAGS) -MMD -MP -MF $(O)/cmd/$*.d -MT $@ -o $@ $< $(LIB_A) $(MV_LIBS)

$(O)/tests/%: tests/unit/%.c $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(MV_CFLAGS) $(CFLAGS) $(LDFLAGS) -MMD -MP -MF $@.d -MT $@ -Itests/unit -o $@ $< $(LIB_A) $(MV_LIBS)

$(O)/bench/%: bench/%.c $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(MV_CFLAGS) $(CFLAGS) $(LDFLAGS) -MMD -MP -MF $@.d -MT $@ -o $@ $< $(LIB_A) $(MV_LIBS)

# each object and program depends on the headers it includes: the
# compiler's dependency files (-MMD -MP) beside the objects
-include $(wildcard $(O)/lib/*/*.d $(O)/cmd/*.d $(O)/tests/*.d $(O)/bench/*.d)

deps:
	@sh scripts/deps

check:
	@sh scripts/deps --check
	@$(MAKE) --no-print-directory all-tests
	@MVBIN=$(BIN) MVTESTBIN=$(O)/tests MVCC="$(CC)" MVCFLAGS="$(MV_CFLAGS) $(CFLAGS)" sh tests/run

all-tests: all $(TESTS)

# the readers' fuzzer at length (make check runs 300 cases per reader)
fuzz: deps
	@$(MAKE) --no-print-directory all $(O)/tests/test_fuzz
	@MV_FUZZ_CASES=$${MV_FUZZ_CASES:-20000} $(O)/tests/test_fuzz

bench: deps
	@$(MAKE) --no-print-directory all $(BENCHES)
	@MVBIN=$(BIN) MVBENCHBIN=$(O)/bench sh bench/run

demo: deps
	@$(MAKE) --no-print-directory all
	@MVBIN=$(BIN) sh scripts/demo

figures: all
	@MVBIN=$(BIN) sh scripts/figures

# the study of data/chamber.mk (its variables, OUT=, GRID=, ..., pass through)
chamber: deps
	@$(MAKE) --no-print-directory all
	@$(MAKE) --no-print-directory -f data/chamber.mk MVBIN=$(BIN)

# mandoc's lint, then what it does not see: a number given to Fl, and
# groff (man -l) rendering a page otherwise than mandoc (scripts/lint-man.py)
lint-man:
	mandoc -Tlint -W warning $(MAN1) $(MAN5) $(MAN7)
	python3 scripts/lint-man.py $(MAN1) $(MAN5) $(MAN7)

install: all
	mkdir -p $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(MANDIR)/man1 \
	         $(DESTDIR)$(MANDIR)/man5 $(DESTDIR)$(MANDIR)/man7 \
	         $(DESTDIR)$(PREFIX)/share/mvtools
	cp $(PROGS) $(DESTDIR)$(PREFIX)/bin/
	cp $(MAN1) $(DESTDIR)$(MANDIR)/man1/
	cp $(MAN5) $(DESTDIR)$(MANDIR)/man5/
	cp $(MAN7) $(DESTDIR)$(MANDIR)/man7/
	cp -R data/. $(DESTDIR)$(PREFIX)/share/mvtools/

clean:
	rm -rf build bin lib/libmv.a demo-out figures

.PHONY: all deps check all-tests fuzz bench demo figures chamber lint-man install clean
.SUFFIXES:
