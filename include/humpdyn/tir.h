/*
** include/humpdyn/tir.h: the TNO / MF-Tyre tyre property file (.tir),
** the keys the enveloping inputs use.
**
** A .tir file is text: [SECTION] headers, KEY = VALUE lines (numbers, or
** strings in single quotes), comments from '$' to the end of a line and
** lines starting with '!'.  hd_tir_parse reads the keys of the table
** below from their own sections ([UNITS], [DIMENSION], [VERTICAL],
** [CONTACT_PATCH]), converts them to SI by [UNITS] (LENGTH, FORCE, TIME)
** and checks each: a key given twice, a value that is not a number, a
** unit it does not know, a value out of range, a required key missing
** are refused with a message naming the key (and its line).  Lines of
** other sections (tables, coefficients) are skipped unread; in the four
** sections every line must be blank, a comment or KEY = VALUE.
**
** MF-Swift's conventions (docs/tyres.md): ELLIPS_LENGTH and ELLIPS_HEIGHT
** are the cam's semi-axes as multiples of UNLOADED_RADIUS (1.0 to 1.5 in
** published files), so a value above HD_TIR_RATIO_MAX cannot be one and
** is refused (some tools write the semi-axis as a length instead).
*/
#ifndef HUMPDYN_TIR_H
#define HUMPDYN_TIR_H

#include <stddef.h>

#include "humpdyn/status.h"

typedef enum hd_tir_key {
  HD_TIR_UNLOADED_RADIUS,    /* [DIMENSION] R0 (m) */
  HD_TIR_VERTICAL_STIFFNESS, /* [VERTICAL] C_z (N/m) */
  HD_TIR_VERTICAL_DAMPING,   /* [VERTICAL] K_z (N s/m), optional */
  HD_TIR_FNOMIN,             /* [VERTICAL] nominal load (N) */
  HD_TIR_Q_RA1,              /* [CONTACT_PATCH] square-root term of the contact length */
  HD_TIR_Q_RA2,              /* [CONTACT_PATCH] linear term of the contact length */
  HD_TIR_ELLIPS_SHIFT,       /* [CONTACT_PATCH] tandem base over the contact length */
  HD_TIR_ELLIPS_LENGTH,      /* [CONTACT_PATCH] a_e / R0 */
  HD_TIR_ELLIPS_HEIGHT,      /* [CONTACT_PATCH] b_e / R0 */
  HD_TIR_ELLIPS_ORDER,       /* [CONTACT_PATCH] c_e */
  HD_TIR_ELLIPS_MAX_STEP,    /* [CONTACT_PATCH] the largest road step the cams are meant for (m), optional */
  HD_TIR_ELLIPS_NWIDTH,      /* [CONTACT_PATCH] parallel cams across the width (3-D), optional */
  HD_TIR_ELLIPS_NLENGTH,     /* [CONTACT_PATCH] cams at the sides of the contact patch (3-D), optional */
  HD_TIR_KEY_COUNT
} hd_tir_key;

/* The largest ELLIPS_LENGTH / ELLIPS_HEIGHT accepted as a ratio to R0. */
#define HD_TIR_RATIO_MAX 5.0

typedef struct hd_tir_key_info {
  const char *section;  /* "CONTACT_PATCH" */
  const char *name;     /* "ELLIPS_LENGTH" */
  int dimension;        /* 0 none, 1 length, 2 force, 3 force/length, 4 force time/length */
  int required;
  const char *meaning;  /* one line */
} hd_tir_key_info;

extern const hd_tir_key_info hd_tir_keys[HD_TIR_KEY_COUNT];

typedef struct hd_tir {
  double value[HD_TIR_KEY_COUNT]; /* SI; NAN where absent */
  int line[HD_TIR_KEY_COUNT];     /* the line of each key, 0 where absent */
} hd_tir;

/* Parse text (len bytes, need not be terminated).  Returns HD_OK, or
   HD_EINPUT with msg (msglen bytes, always terminated) saying what is
   wrong and *line its line (0 when the problem is a missing key). */
hd_status hd_tir_parse(const char *text, size_t len, hd_tir *out, int *line, char *msg, size_t msglen);

#endif
