# tests/tests.mk: `make test` builds the program and the test binaries and
# runs tests/run.sh, which runs every test and prints "N passed, N failed";
# `make check` is the fast tier of the edit loop (unit, Lua and a CLI smoke
# test, under a minute); `make update-golden` writes the golden data anew
# (the emitter's fragments, the thesis reproduction's, docs/metrics.md).
test: deps-test
	$(MAKE) $(B)/humpdyn $(UNIT_BIN)
	BUILD=$(B) HUMPDYN=$(B)/humpdyn sh tests/run.sh

check: deps-build
	$(MAKE) $(B)/humpdyn $(UNIT_BIN)
	BUILD=$(B) HUMPDYN=$(B)/humpdyn sh tests/run.sh --fast

update-golden: deps-test
	$(MAKE) $(B)/humpdyn $(UNIT_BIN)
	BUILD=$(B) HUMPDYN=$(B)/humpdyn sh tests/run.sh --update-golden lua/test_cgen
	BUILD=$(B) HUMPDYN=$(B)/humpdyn sh tests/run.sh --update-golden lua/test_catalogue
	BUILD=$(B) HUMPDYN=$(B)/humpdyn sh tests/run.sh --update-golden thesis/test_reproduction

# The same tests on a sanitized build: any ASan or UBSan report aborts the
# process, so the test that ran it fails.
SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
check-asan: deps-test
	$(MAKE) B=build-asan CFLAGS="-O1 -g $(SAN)" LDFLAGS="$(SAN)" build-asan/humpdyn \
	  $(patsubst $(B)/%,build-asan/%,$(UNIT_BIN))
	BUILD=build-asan HUMPDYN=build-asan/humpdyn ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 sh tests/run.sh --no-references

# C unit tests link the C core (no Lua host: the bindings are src/l*.c),
# the generated models and their table (a test may walk every built-in one).
UNIT_SRC := $(sort $(wildcard tests/unit/*.c))
UNIT_BIN := $(patsubst tests/unit/%.c,$(B)/tests/unit_%,$(UNIT_SRC))
LIB_OBJ := $(filter-out $(B)/obj/main.o $(B)/obj/registry.o $(B)/obj/l%.o,$(CORE_OBJ))

$(B)/tests/unit_%: tests/unit/%.c tests/unit/tap.h $(LIB_OBJ) $(MODEL_OBJ) $(B)/models/registry.o
	@mkdir -p $(@D)
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) $(DEPFLAGS) -MF $(B)/tests/unit_$*.d -o $@ $< $(LIB_OBJ) $(MODEL_OBJ) $(B)/models/registry.o $(LDLIBS)


# A sharded study on a real single-node Slurm cluster (needs root; CI).
check-slurm: deps-slurm
	$(MAKE) $(B)/humpdyn
	HUMPDYN=$(B)/humpdyn sh tests/run.sh slurm/
