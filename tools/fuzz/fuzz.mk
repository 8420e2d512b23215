# tools/fuzz/fuzz.mk: `make fuzz` builds the libFuzzer targets with clang
# (AddressSanitizer, UndefinedBehaviorSanitizer, coverage) in build-fuzz/
# and runs each for FUZZ_SECONDS; crashing inputs land in
# build-fuzz/crashes/ and fail the run.  Keep what they teach as
# regression inputs in tests/fuzz/TARGET/ (replayed by `make test`).
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := model road csv envelope tir journal manifest pattern
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_OBJ = $(filter-out $(B)/obj/main.o,$(CORE_OBJ)) $(B)/obj/embedded.o $(MODEL_OBJ) $(B)/models/registry.o

fuzz: deps-fuzz
	$(MAKE) B=build-fuzz CC=clang CFLAGS="-O1 -g -fsanitize=fuzzer-no-link $(FUZZ_SAN)" LDFLAGS="$(FUZZ_SAN)" \
	  $(patsubst %,build-fuzz/fuzz_%,$(FUZZ_TARGETS))
	sh tools/fuzz/run.sh $(FUZZ_SECONDS) $(FUZZ_TARGETS)

$(B)/fuzz_envelope: tools/fuzz/fuzz_envelope.c $(LIB_OBJ)
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) -fsanitize=fuzzer -o $@ $^ $(LDLIBS)

$(B)/fuzz_tir: tools/fuzz/fuzz_tir.c $(LIB_OBJ)
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) -fsanitize=fuzzer -o $@ $^ $(LDLIBS)

$(B)/fuzz_%: tools/fuzz/fuzz_lua.c $(FUZZ_OBJ)
	$(CC) $(WARN) $(CPPFLAGS) $(CFLAGS) -DFUZZ_TARGET='"$*"' -fsanitize=fuzzer -o $@ $^ $(LDLIBS)
