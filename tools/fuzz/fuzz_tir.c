/*
** tools/fuzz/fuzz_tir.c: libFuzzer on the tyre property file parser
** (src/tir.c) without Lua: any bytes are parsed; the parser must accept
** them or refuse them with a terminated message and a line within the
** text, and what it accepts must hold every required key, finite and in
** the range tir.h promises.
*/
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "humpdyn/tir.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define check(cond)                                                          \
  do {                                                                       \
    if (!(cond)) {                                                           \
      fprintf(stderr, "fuzz_tir.c:%d: check failed: %s\n", __LINE__, #cond); \
      abort();                                                               \
    }                                                                        \
  } while (0)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  hd_tir t;
  int line = -1;
  char msg[256];
  memset(msg, 'x', sizeof msg);
  hd_status st = hd_tir_parse((const char *)data, size, &t, &line, msg, sizeof msg);
  check(st == HD_OK || st == HD_EINPUT);
  check(memchr(msg, '\0', sizeof msg) != NULL);
  size_t lines = 1;
  for (size_t i = 0; i < size; i++)
    lines += data[i] == '\n';
  check(line >= 0 && (size_t)line <= lines);
  if (st != HD_OK) {
    check(msg[0] != '\0');
    return 0;
  }
  for (int k = 0; k < HD_TIR_KEY_COUNT; k++) {
    if (hd_tir_keys[k].required)
      check(t.line[k] > 0);
    if (t.line[k] > 0)
      check(isfinite(t.value[k]) && (size_t)t.line[k] <= lines);
  }
  check(t.value[HD_TIR_UNLOADED_RADIUS] > 0 && t.value[HD_TIR_VERTICAL_STIFFNESS] > 0 && t.value[HD_TIR_FNOMIN] > 0);
  check(t.value[HD_TIR_ELLIPS_SHIFT] > 0 && t.value[HD_TIR_ELLIPS_SHIFT] <= 1);
  check(t.value[HD_TIR_ELLIPS_LENGTH] > 0 && t.value[HD_TIR_ELLIPS_LENGTH] <= HD_TIR_RATIO_MAX);
  check(t.value[HD_TIR_ELLIPS_HEIGHT] > 0 && t.value[HD_TIR_ELLIPS_HEIGHT] <= HD_TIR_RATIO_MAX);
  check(t.value[HD_TIR_ELLIPS_ORDER] >= 1);
  check(t.value[HD_TIR_Q_RA1] >= 0 && t.value[HD_TIR_Q_RA2] >= 0 && t.value[HD_TIR_Q_RA1] + t.value[HD_TIR_Q_RA2] > 0);
  return 0;
}
