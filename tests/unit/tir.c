/*
** tests/unit/tir.c: the tyre property file parser (src/tir.c): the
** example file's keys in SI, the same file in millimetres read alike,
** and every refusal of tests/bad/tyres/ naming its key and line: a
** semi-axis written as a length (ELLIPS_LENGTH = 115 where MF-Swift's
** convention is a ratio to UNLOADED_RADIUS), a missing key, a key given
** twice, a value that is not a number, an unknown unit, a tandem base
** beyond the contact length, a cam exponent below 1, a zero semi-axis,
** a line that is not an assignment.
*/
#include <stdlib.h>
#include <string.h>

#include "humpdyn/tir.h"
#include "tap.h"

/* The file's text (NULL if it cannot be read), its length in *n. */
static char *slurp(const char *path, size_t *n)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL)
    return NULL;
  char *buf = malloc(1 << 16);
  *n = buf != NULL ? fread(buf, 1, 1 << 16, f) : 0;
  fclose(f);
  return buf;
}

static hd_status parse_file(const char *path, hd_tir *t, int *line, char *msg, size_t len)
{
  size_t n;
  char *text = slurp(path, &n);
  if (text == NULL) {
    snprintf(msg, len, "cannot read %s", path);
    return HD_EFAILED;
  }
  hd_status st = hd_tir_parse(text, n, t, line, msg, len);
  free(text);
  return st;
}

static void good(void)
{
  const char *files[2] = {"tyres/205_60R15.tir", "tests/tyres/205_60R15_mm.tir"};
  for (int i = 0; i < 2; i++) {
    hd_tir t;
    int line;
    char msg[256];
    hd_status st = parse_file(files[i], &t, &line, msg, sizeof msg);
    if (!tap_ok(st == HD_OK, "%s parses", files[i]))
      printf("#   %s\n", msg);
    tap_near(t.value[HD_TIR_UNLOADED_RADIUS], 0.3135, 1e-15, "UNLOADED_RADIUS in metres");
    tap_near(t.value[HD_TIR_VERTICAL_STIFFNESS], 209651, 1e-15, "VERTICAL_STIFFNESS in N/m");
    tap_near(t.value[HD_TIR_VERTICAL_DAMPING], 50, 1e-15, "VERTICAL_DAMPING in N s/m");
    tap_near(t.value[HD_TIR_ELLIPS_MAX_STEP], 0.025, 1e-15, "ELLIPS_MAX_STEP in metres");
    tap_near(t.value[HD_TIR_ELLIPS_LENGTH], 1.471, 0, "ELLIPS_LENGTH stays a ratio (no unit)");
    tap_ok(t.line[HD_TIR_ELLIPS_ORDER] == 39, "ELLIPS_ORDER's line is recorded (%d)", t.line[HD_TIR_ELLIPS_ORDER]);
  }
}

static void bad(void)
{
  struct {
    const char *file, *key;
    int line;
  } cases[] = {
    {"ellips_length_as_length.tir", "ELLIPS_LENGTH", 37}, {"missing_q_ra2.tir", "Q_RA2", 0},
    {"duplicate_order.tir", "ELLIPS_ORDER", 40},          {"fnomin_not_a_number.tir", "FNOMIN", 26},
    {"unknown_force_unit.tir", "FORCE", 12},              {"shift_beyond_contact.tir", "ELLIPS_SHIFT", 36},
    {"order_below_one.tir", "ELLIPS_ORDER", 39},          {"height_zero.tir", "ELLIPS_HEIGHT", 38},
    {"not_an_assignment.tir", "Q_RB1", 34},
  };
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
    char path[128], msg[256];
    snprintf(path, sizeof path, "tests/bad/tyres/%s", cases[i].file);
    hd_tir t;
    int line = -1;
    hd_status st = parse_file(path, &t, &line, msg, sizeof msg);
    int ok = st == HD_EINPUT && strstr(msg, cases[i].key) != NULL && line == cases[i].line;
    if (!tap_ok(ok, "%s is refused naming %s at line %d", cases[i].file, cases[i].key, cases[i].line))
      printf("#   status %d, line %d: %s\n", st, line, msg);
  }
  hd_tir t;
  int line;
  char msg[8];
  tap_ok(hd_tir_parse("", 0, &t, &line, msg, sizeof msg) == HD_EINPUT && strlen(msg) == 7,
         "an empty file is refused; a short message buffer is cut and terminated");
}

int main(void)
{
  good();
  bad();
  return tap_done();
}
