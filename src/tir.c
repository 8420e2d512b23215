/*
** src/tir.c: the TNO / MF-Tyre property file (include/humpdyn/tir.h).
**
** One pass over the lines, without copies or fixed buffers: each line is
** a span of the text; comments are cut, then it is a section header, an
** assignment or nothing.  Values of the keys of hd_tir_keys are converted
** and checked as they come, so a message can name the line.
*/
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "humpdyn/tir.h"

const hd_tir_key_info hd_tir_keys[HD_TIR_KEY_COUNT] = {
  [HD_TIR_UNLOADED_RADIUS] = {"DIMENSION", "UNLOADED_RADIUS", 1, 1, "free tyre radius R0"},
  [HD_TIR_VERTICAL_STIFFNESS] = {"VERTICAL", "VERTICAL_STIFFNESS", 3, 1, "vertical stiffness at the nominal load"},
  [HD_TIR_VERTICAL_DAMPING] = {"VERTICAL", "VERTICAL_DAMPING", 4, 0, "vertical (radial) damping"},
  [HD_TIR_FNOMIN] = {"VERTICAL", "FNOMIN", 2, 1, "nominal wheel load"},
  [HD_TIR_Q_RA1] = {"CONTACT_PATCH", "Q_RA1", 0, 1, "square-root term of the contact length"},
  [HD_TIR_Q_RA2] = {"CONTACT_PATCH", "Q_RA2", 0, 1, "linear term of the contact length"},
  [HD_TIR_ELLIPS_SHIFT] = {"CONTACT_PATCH", "ELLIPS_SHIFT", 0, 1, "tandem base l_s over the contact length 2a"},
  [HD_TIR_ELLIPS_LENGTH] = {"CONTACT_PATCH", "ELLIPS_LENGTH", 0, 1, "cam semi-axis a_e over R0"},
  [HD_TIR_ELLIPS_HEIGHT] = {"CONTACT_PATCH", "ELLIPS_HEIGHT", 0, 1, "cam semi-axis b_e over R0"},
  [HD_TIR_ELLIPS_ORDER] = {"CONTACT_PATCH", "ELLIPS_ORDER", 0, 1, "cam exponent c_e"},
  [HD_TIR_ELLIPS_MAX_STEP] = {"CONTACT_PATCH", "ELLIPS_MAX_STEP", 1, 0, "largest road step the cams are meant for"},
  [HD_TIR_ELLIPS_NWIDTH] = {"CONTACT_PATCH", "ELLIPS_NWIDTH", 0, 0, "parallel cams across the width (3-D)"},
  [HD_TIR_ELLIPS_NLENGTH] = {"CONTACT_PATCH", "ELLIPS_NLENGTH", 0, 0, "cams at the sides of the contact patch (3-D)"},
};

/* A span of the text. */
typedef struct span {
  const char *p;
  size_t n;
} span;

static span trim(span s)
{
  while (s.n > 0 && isspace((unsigned char)s.p[0])) {
    s.p++;
    s.n--;
  }
  while (s.n > 0 && isspace((unsigned char)s.p[s.n - 1]))
    s.n--;
  return s;
}

/* s equals the word w, ignoring case. */
static int is_word(span s, const char *w)
{
  size_t n = strlen(w);
  if (s.n != n)
    return 0;
  for (size_t i = 0; i < n; i++)
    if (toupper((unsigned char)s.p[i]) != toupper((unsigned char)w[i]))
      return 0;
  return 1;
}

/* The line without its comment: from a '$' outside quotes on, or all of
   it when it starts with '!'. */
static span uncomment(span s)
{
  s = trim(s);
  if (s.n > 0 && s.p[0] == '!')
    s.n = 0;
  int quoted = 0;
  for (size_t i = 0; i < s.n; i++) {
    if (s.p[i] == '\'')
      quoted = !quoted;
    else if (s.p[i] == '$' && !quoted) {
      s.n = i;
      break;
    }
  }
  return trim(s);
}

/* A parse: the current section, the units, the message. */
typedef struct parse {
  hd_tir *out;
  span section;
  int used_section; /* the section holds keys of the table (or is [UNITS]) */
  int section_line;
  double unit[3];   /* length (m), force (N), time (s) per file unit */
  int unit_line[3];
  int *line;
  char *msg;
  size_t msglen;
} parse;

static hd_status refuse(parse *ps, int line, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  if (ps->msglen > 0)
    vsnprintf(ps->msg, ps->msglen, fmt, ap);
  va_end(ap);
  *ps->line = line;
  return HD_EINPUT;
}

/* At most 40 characters of s for a message (with "..." when cut). */
#define SHOWN(s) (int)((s).n > 40 ? 40 : (s).n), (s).p, ((s).n > 40 ? "..." : "")

static const char *const unit_keys[3] = {"LENGTH", "FORCE", "TIME"};

/* The factor to SI of a unit name of [UNITS] key k, or 0 if unknown. */
static double unit_factor(int k, span v)
{
  static const struct {
    int k;
    const char *name;
    double f;
  } known[] = {
    {0, "meter", 1.0}, {0, "metre", 1.0}, {0, "m", 1.0}, {0, "mm", 1e-3}, {0, "millimeter", 1e-3},
    {0, "millimetre", 1e-3}, {0, "cm", 1e-2}, {0, "centimeter", 1e-2}, {0, "centimetre", 1e-2},
    {1, "newton", 1.0}, {1, "n", 1.0}, {1, "kn", 1e3}, {1, "kilonewton", 1e3},
    {2, "second", 1.0}, {2, "sec", 1.0}, {2, "s", 1.0}, {2, "ms", 1e-3}, {2, "millisecond", 1e-3},
  };
  for (size_t i = 0; i < sizeof known / sizeof *known; i++)
    if (known[i].k == k && is_word(v, known[i].name))
      return known[i].f;
  return 0.0;
}

/* A value's text without its quotes (for units), or itself. */
static span unquote(span v)
{
  if (v.n >= 2 && v.p[0] == '\'' && v.p[v.n - 1] == '\'') {
    v.p++;
    v.n -= 2;
  }
  return trim(v);
}

/* A number: the whole value must be one, finite. */
static int number(span v, double *x)
{
  if (v.n == 0 || v.n > 64)
    return 0;
  char buf[80];
  memcpy(buf, v.p, v.n);
  buf[v.n] = '\0';
  char *end;
  errno = 0;
  double d = strtod(buf, &end);
  if (end == buf || *end != '\0' || !isfinite(d) || errno == ERANGE)
    return 0;
  *x = d;
  return 1;
}

/* One KEY = VALUE line of the current section: a unit of [UNITS] or one
   of the keys humpdyn reads (hd_tir_keys), each given once and finite;
   other keys are ignored. */
static hd_status assign(parse *ps, span key, span value, int line)
{
  if (is_word(ps->section, "UNITS")) {
    for (int k = 0; k < 3; k++) {
      if (!is_word(key, unit_keys[k]))
        continue;
      if (ps->unit_line[k] != 0)
        return refuse(ps, line, "%s is given twice in [UNITS] (lines %d and %d)", unit_keys[k], ps->unit_line[k], line);
      double f = unit_factor(k, unquote(value));
      if (f == 0.0)
        return refuse(ps, line, "%s = %.*s%s: a unit humpdyn does not know (%s)", unit_keys[k], SHOWN(value),
                      k == 0 ? "meter, mm, cm" : k == 1 ? "newton, N, kN" : "second, s, ms");
      ps->unit[k] = f;
      ps->unit_line[k] = line;
    }
    return HD_OK;
  }
  for (int k = 0; k < HD_TIR_KEY_COUNT; k++) {
    const hd_tir_key_info *e = &hd_tir_keys[k];
    if (!is_word(key, e->name) || !is_word(ps->section, e->section))
      continue;
    if (ps->out->line[k] != 0)
      return refuse(ps, line, "%s is given twice in [%s] (lines %d and %d)", e->name, e->section, ps->out->line[k], line);
    double x;
    if (!number(value, &x))
      return refuse(ps, line, "%s = %.*s%s is not a finite number", e->name, SHOWN(value));
    ps->out->value[k] = x;
    ps->out->line[k] = line;
  }
  return HD_OK;
}

/* One line (without its comment). */
static hd_status line_of(parse *ps, span s, int line)
{
  if (s.n == 0)
    return HD_OK;
  if (s.p[0] == '[') {
    const char *close = memchr(s.p, ']', s.n);
    if (close == NULL)
      return refuse(ps, line, "a section header without ']': %.*s%s", SHOWN(s));
    span name = {s.p + 1, (size_t)(close - s.p - 1)};
    ps->section = trim(name);
    ps->section_line = line;
    ps->used_section = is_word(ps->section, "UNITS");
    for (int k = 0; k < HD_TIR_KEY_COUNT; k++)
      ps->used_section = ps->used_section || is_word(ps->section, hd_tir_keys[k].section);
    return HD_OK;
  }
  if (!ps->used_section)
    return HD_OK; /* tables and coefficients humpdyn does not read */
  const char *eq = memchr(s.p, '=', s.n);
  if (eq == NULL)
    return refuse(ps, line, "expected KEY = VALUE in [%.*s], got %.*s%s", (int)ps->section.n, ps->section.p, SHOWN(s));
  span key = trim((span){s.p, (size_t)(eq - s.p)});
  span value = trim((span){eq + 1, s.n - (size_t)(eq - s.p) - 1});
  for (size_t i = 0; i < key.n; i++)
    if (!(isalnum((unsigned char)key.p[i]) || key.p[i] == '_'))
      return refuse(ps, line, "'%.*s%s' is not a key name", SHOWN(key));
  if (key.n == 0)
    return refuse(ps, line, "an assignment without a key");
  return assign(ps, key, value, line);
}

/* Each key's value to SI, its range checked. */
static hd_status check_values(parse *ps)
{
  hd_tir *t = ps->out;
  static const int dims[5][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 1, 0}, {-1, 1, 1}};
  for (int k = 0; k < HD_TIR_KEY_COUNT; k++) {
    const hd_tir_key_info *e = &hd_tir_keys[k];
    if (t->line[k] == 0) {
      if (e->required)
        return refuse(ps, 0, "%s is missing (the %s, in [%s])", e->name, e->meaning, e->section);
      continue;
    }
    for (int u = 0; u < 3; u++)
      t->value[k] *= pow(ps->unit[u], dims[e->dimension][u]);
  }
#define V(k) t->value[HD_TIR_##k]
#define L(k) t->line[HD_TIR_##k]
  if (!(V(UNLOADED_RADIUS) > 0.0))
    return refuse(ps, L(UNLOADED_RADIUS), "UNLOADED_RADIUS = %g must be positive", V(UNLOADED_RADIUS));
  if (!(V(VERTICAL_STIFFNESS) > 0.0))
    return refuse(ps, L(VERTICAL_STIFFNESS), "VERTICAL_STIFFNESS = %g must be positive", V(VERTICAL_STIFFNESS));
  if (L(VERTICAL_DAMPING) != 0 && !(V(VERTICAL_DAMPING) >= 0.0))
    return refuse(ps, L(VERTICAL_DAMPING), "VERTICAL_DAMPING = %g must not be negative", V(VERTICAL_DAMPING));
  if (!(V(FNOMIN) > 0.0))
    return refuse(ps, L(FNOMIN), "FNOMIN = %g must be positive", V(FNOMIN));
  if (!(V(Q_RA1) >= 0.0))
    return refuse(ps, L(Q_RA1), "Q_RA1 = %g must not be negative", V(Q_RA1));
  if (!(V(Q_RA2) >= 0.0))
    return refuse(ps, L(Q_RA2), "Q_RA2 = %g must not be negative", V(Q_RA2));
  if (V(Q_RA1) == 0.0 && V(Q_RA2) == 0.0)
    return refuse(ps, L(Q_RA1), "Q_RA1 and Q_RA2 are both zero: the contact patch has no length");
  if (!(V(ELLIPS_SHIFT) > 0.0 && V(ELLIPS_SHIFT) <= 1.0))
    return refuse(ps, L(ELLIPS_SHIFT), "ELLIPS_SHIFT = %g out of range: the tandem base l_s over the contact length 2a "
                                       "must be in (0, 1] (l_s larger than the contact length allows)", V(ELLIPS_SHIFT));
  static const int ratios[2] = {HD_TIR_ELLIPS_LENGTH, HD_TIR_ELLIPS_HEIGHT};
  for (int i = 0; i < 2; i++) {
    int k = ratios[i];
    double x = t->value[k];
    if (!(x > 0.0))
      return refuse(ps, t->line[k], "%s = %g must be positive", hd_tir_keys[k].name, x);
    if (x > HD_TIR_RATIO_MAX)
      return refuse(ps, t->line[k], "%s = %g cannot be MF-Swift's ratio to UNLOADED_RADIUS (%s; 1.0 to 1.5 in "
                                    "published files): it looks like a length; give %s / UNLOADED_RADIUS = %.4g instead",
                    hd_tir_keys[k].name, x, hd_tir_keys[k].meaning, hd_tir_keys[k].name,
                    x * ps->unit[0] / V(UNLOADED_RADIUS));
  }
  if (!(V(ELLIPS_ORDER) >= 1.0))
    return refuse(ps, L(ELLIPS_ORDER), "ELLIPS_ORDER = %g must be at least 1 (the cam's exponent c_e; 2 is an ellipse)",
                  V(ELLIPS_ORDER));
  if (L(ELLIPS_MAX_STEP) != 0 && !(V(ELLIPS_MAX_STEP) > 0.0))
    return refuse(ps, L(ELLIPS_MAX_STEP), "ELLIPS_MAX_STEP = %g must be positive", V(ELLIPS_MAX_STEP));
  static const int counts[2] = {HD_TIR_ELLIPS_NWIDTH, HD_TIR_ELLIPS_NLENGTH};
  for (int i = 0; i < 2; i++) {
    int k = counts[i];
    double x = t->value[k];
    if (t->line[k] != 0 && !(x >= 1.0 && x <= 1000.0 && x == floor(x)))
      return refuse(ps, t->line[k], "%s = %g must be a whole number from 1 to 1000", hd_tir_keys[k].name, x);
  }
#undef V
#undef L
  return HD_OK;
}

hd_status hd_tir_parse(const char *text, size_t len, hd_tir *out, int *line, char *msg, size_t msglen)
{
  parse ps;
  memset(&ps, 0, sizeof ps);
  ps.out = out;
  ps.line = line;
  ps.msg = msg;
  ps.msglen = msglen;
  for (int u = 0; u < 3; u++)
    ps.unit[u] = 1.0;
  for (int k = 0; k < HD_TIR_KEY_COUNT; k++) {
    out->value[k] = NAN;
    out->line[k] = 0;
  }
  *line = 0;
  if (msglen > 0)
    msg[0] = '\0';
  int n = 0;
  size_t i = 0;
  while (i < len) {
    const char *nl = memchr(text + i, '\n', len - i);
    size_t end = nl != NULL ? (size_t)(nl - text) : len;
    n++;
    span s = {text + i, end - i};
    if (memchr(s.p, '\0', s.n) != NULL)
      return refuse(&ps, n, "a NUL byte: not a text file");
    hd_status st = line_of(&ps, uncomment(s), n);
    if (st != HD_OK)
      return st;
    i = end + 1;
  }
  return check_values(&ps);
}
