# humpdyn: vehicle ride models in Lua -> Lagrange -> optimised C -> GSL odeiv2.
#
#   make              build/humpdyn (with every in-tree model compiled in)
#                     and its manual page build/humpdyn.1
#   make test         build and run every test; ends with "N passed, N failed"
#   make check        the fast tier: unit, Lua and CLI smoke tests (under a minute)
#   make update-golden  write the golden data anew (review with git diff)
#   make check-asan   the tests again on a build with AddressSanitizer and
#                     UndefinedBehaviorSanitizer (build-asan/)
#   make fuzz         a short libFuzzer campaign on the parsers (tools/fuzz)
#   make check-slurm  a sharded study on a single-node Slurm cluster (root)
#   make bench        measured performance figures (humpdyn bench)
#   make thesis       the thesis reproduction (studies/thesis)
#   make install      PREFIX=/usr/local DESTDIR= (the binary, and the manual
#                     page in $(PREFIX)/share/man/man1)
#   make clean
#
# The in-tree models need the generator before the binary exists, so the
# build has two stages (Premake's bootstrap): build/humpdyn0 is the program
# without models; it generates build/models/*.c from models/*.lua with the
# same embedded Lua modules the final binary carries, so the two cannot
# drift.  Generated C is never committed.

PREFIX ?= /usr/local
DESTDIR ?=
CC ?= cc
PKG_CONFIG ?= pkg-config
PKGS := lua5.4 gsl matio

PKG_CFLAGS := $(shell $(PKG_CONFIG) --cflags $(PKGS) 2>/dev/null)
PKG_LIBS := $(shell $(PKG_CONFIG) --libs $(PKGS) 2>/dev/null)
# GSL's linear algebra (the implicit steppers' LU) through OpenBLAS where
# it is installed, else GSL's own reference CBLAS.  OpenBLAS runs
# single-threaded (main.c): the cases are the threads.  Its serial build
# (libopenblas-serial-dev; tools/deps.sh installs it) is linked by its own
# directory and found there at run time: the default (pthread) build starts
# a thread server at load time whose thread spins on sched_yield for about
# 0.1 s of a core in every process, single-threaded or not (make check took
# 37 s with it, 28 s without).  Without the serial build, the default one.
# BLAS_LIBS set by the user (command line or environment) is taken as it is.
ifeq ($(origin BLAS_LIBS),undefined)
MULTIARCH := $(shell $(CC) -print-multiarch 2>/dev/null)
OPENBLAS_SERIAL := /usr/lib/$(MULTIARCH)/openblas-serial
ifneq ($(MULTIARCH),)
ifneq ($(wildcard $(OPENBLAS_SERIAL)/libopenblas.so),)
BLAS_LIBS := -L$(OPENBLAS_SERIAL) -Wl,-rpath,$(OPENBLAS_SERIAL) -lopenblas
endif
endif
ifeq ($(origin BLAS_LIBS),undefined)
BLAS_LIBS := $(shell $(PKG_CONFIG) --libs openblas 2>/dev/null)
endif
endif
ifneq ($(BLAS_LIBS),)
PKG_LIBS := $(filter-out -lgslcblas,$(PKG_LIBS)) $(BLAS_LIBS)
CPPFLAGS += -DHD_OPENBLAS
endif

OPT ?= -O2
CFLAGS ?= $(OPT) -g
# ISO C11 with no floating-point contraction (GCC's default in ISO mode,
# not clang's): a * b + c is two roundings on every machine, so the vector
# kernels' two versions (src/vector.c) and every target give the same bits.
WARN := -std=c11 -ffp-contract=off -Wall -Wextra -Werror
CPPFLAGS += -D_POSIX_C_SOURCE=200809L -Iinclude -Isrc $(PKG_CFLAGS)
LDLIBS += $(PKG_LIBS) -ldl -lpthread -lm
DEPFLAGS = -MMD -MP

B ?= build

GEN_LUA := $(sort $(wildcard gen/*.lua))
SRC_LUA := $(sort $(wildcard src/lua/*.lua))
MODEL_LUA := $(sort $(wildcard models/*.lua))
FMU_SRC := src/fmu/fmu2.c src/fmu/fmi2.h
ASSETS := src/vendor/uplot/uPlot.iife.min.js src/vendor/uplot/uPlot.min.css src/vendor/uplot/LICENSE src/report/charts.js
MODEL_NAMES := $(patsubst models/%.lua,%,$(MODEL_LUA))
CORE_SRC := $(sort $(wildcard src/*.c))
CORE_OBJ := $(patsubst src/%.c,$(B)/obj/%.o,$(CORE_SRC))
MODEL_C := $(patsubst %,$(B)/models/%.c,$(MODEL_NAMES))
MODEL_OBJ := $(patsubst %,$(B)/models/%.o,$(MODEL_NAMES))

EMBED_ARGS := $(foreach f,$(GEN_LUA),gen.$(basename $(notdir $(f)))=$(f)) \
              $(foreach f,$(SRC_LUA),hd.$(basename $(notdir $(f)))=$(f)) \
              $(foreach f,$(MODEL_LUA),model:$(basename $(notdir $(f)))=$(f)) \
              header:model.h=include/humpdyn/model.h \
              fmu:fmu2.c=src/fmu/fmu2.c fmu:fmi2.h=src/fmu/fmi2.h \
              asset:uPlot.iife.min.js=src/vendor/uplot/uPlot.iife.min.js \
              asset:uPlot.min.css=src/vendor/uplot/uPlot.min.css \
              asset:uPlot.LICENSE=src/vendor/uplot/LICENSE asset:charts.js=src/report/charts.js

.PHONY: FORCE all test check update-golden check-asan fuzz bench thesis install clean check-deps deps-build deps-test deps-thesis deps-fuzz deps-slurm check-slurm
.DELETE_ON_ERROR:
.SECONDARY: $(MODEL_C)

all: $(B)/humpdyn $(B)/humpdyn.1

check-deps:
	@$(PKG_CONFIG) --exists $(PKGS) || { \
	  echo "humpdyn needs the Lua 5.4, GSL and libmatio development files:"; \
	  echo "  apt-get install -y liblua5.4-dev libgsl-dev libmatio-dev pkg-config"; exit 2; }

# install missing Debian packages (as root), or print the apt-get line
deps-build deps-test deps-thesis deps-fuzz deps-slurm:
	@sh tools/deps.sh $(patsubst deps-%,%,$@)

$(B)/embed: tools/embed.c
	@mkdir -p $(@D)
	$(CC) $(WARN) -O2 -o $@ $<

$(B)/embedded.c: $(B)/embed $(GEN_LUA) $(SRC_LUA) $(MODEL_LUA) include/humpdyn/model.h $(FMU_SRC) $(ASSETS)
	$(B)/embed $@ $(EMBED_ARGS)

# the build's identity (src/build.c): a hash of every source of the binary,
# rewritten only when it changes
BUILD_SOURCES = $(CORE_SRC) $(sort $(wildcard include/humpdyn/*.h src/*.h)) $(GEN_LUA) $(SRC_LUA) $(MODEL_LUA) tools/embed.c
$(B)/build-id.h: $(BUILD_SOURCES)
	@mkdir -p $(@D)
	@printf '#define HD_BUILD_HASH "%s"\n' "$$(cat $(BUILD_SOURCES) | sha256sum | cut -c1-16)" > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi
$(B)/obj/build.o: $(B)/build-id.h
$(B)/obj/build.o: CPPFLAGS += -I$(B)

$(B)/obj/%.o: src/%.c | check-deps
	@mkdir -p $(@D)
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) $(DEPFLAGS) -c -o $@ $<

# The simulator's inner loops (the stepper's stages, the dense output, the
# weighting filters over the samples, the wheel inputs, the event
# bisection) are element-wise: -O3 vectorises and inlines them and keeps
# every element's arithmetic (no -ffast-math, no contraction in ISO C), so
# the numbers are those of -O2.  The hottest of them are compiled a second
# time for AVX2 on x86-64 and that version runs where the CPU has AVX2
# (src/vector.c, sim_impl.h): the same bits.
$(B)/obj/rkck.o $(B)/obj/dense.o $(B)/obj/channels.o $(B)/obj/metrics.o $(B)/obj/wheels.o $(B)/obj/events.o: OPT = -O3

$(B)/obj/embedded.o: $(B)/embedded.c
	@mkdir -p $(@D)
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

# the git description of the tree and the date of its commit (the manual
# page's date; SOURCE_DATE_EPOCH when set), rewritten only when they
# change (so only version.o recompiles); "unknown" outside a git checkout
$(B)/git-describe.h: FORCE
	@mkdir -p $(@D)
	@d=$$(git describe --always --dirty --tags 2>/dev/null | tr -cd 'A-Za-z0-9._+-'); \
	  if [ -n "$${SOURCE_DATE_EPOCH:-}" ]; then t=$$(date -u -d "@$$SOURCE_DATE_EPOCH" +%Y-%m-%d 2>/dev/null); \
	  else t=$$(git log -1 --format=%cs 2>/dev/null); fi; t=$$(printf '%s' "$$t" | tr -cd '0-9-'); \
	  printf '#define HD_GIT_DESCRIBE "%s"\n#define HD_GIT_DATE "%s"\n' "$${d:-unknown}" "$${t:-unknown}" > $@.tmp; \
	  if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi

$(B)/obj/version.o: $(B)/git-describe.h
$(B)/obj/version.o: CPPFLAGS += -I$(B)

FORCE:

$(B)/registry0.c:
	@mkdir -p $(@D)
	printf '#include "registry.h"\nconst hd_model_type *const hd_builtin_models[] = { NULL };\n' > $@

$(B)/obj/registry0.o: $(B)/registry0.c
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

# stage 0: the program without models
$(B)/humpdyn0: $(CORE_OBJ) $(B)/obj/embedded.o $(B)/obj/registry0.o
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# stage 1: generate and compile every in-tree model
$(B)/models/%.c: models/%.lua $(B)/humpdyn0
	@mkdir -p $(@D)
	$(B)/humpdyn0 gen $* -o $@

$(B)/models/%.o: $(B)/models/%.c include/humpdyn/model.h
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(B)/models/registry.c: $(MODEL_LUA) Makefile
	@mkdir -p $(@D)
	{ echo '/* generated by the Makefile: the in-tree models */'; \
	  echo '#include "registry.h"'; \
	  for m in $(MODEL_NAMES); do echo "extern const hd_model_type hd_model_$$m;"; done; \
	  echo 'const hd_model_type *const hd_builtin_models[] = {'; \
	  for m in $(MODEL_NAMES); do echo "  &hd_model_$$m,"; done; \
	  echo '  NULL };'; } > $@

$(B)/models/registry.o: $(B)/models/registry.c
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(B)/humpdyn: $(CORE_OBJ) $(B)/obj/embedded.o $(MODEL_OBJ) $(B)/models/registry.o
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

include tests/tests.mk
include tools/fuzz/fuzz.mk

bench: $(B)/humpdyn
	$(B)/humpdyn bench

# the thesis reproduction: every figure of chapters 4 and 5 and report.html
thesis: deps-thesis
	$(MAKE) $(B)/humpdyn
	$(B)/humpdyn run studies/thesis/all.lua --out $(B)/thesis
	@echo "humpdyn: open $(B)/thesis/report.html"

# the manual page, from the option tables the parser uses (humpdyn man)
$(B)/humpdyn.1: $(B)/humpdyn
	$(B)/humpdyn man -o $@

install: $(B)/humpdyn $(B)/humpdyn.1
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1
	install -m 755 $(B)/humpdyn $(DESTDIR)$(PREFIX)/bin/humpdyn
	install -m 644 $(B)/humpdyn.1 $(DESTDIR)$(PREFIX)/share/man/man1/humpdyn.1

clean:
	rm -rf $(B) build-asan build-fuzz

-include $(wildcard $(B)/obj/*.d $(B)/tests/*.d)
