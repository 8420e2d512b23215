/*
** src/model.c: a model's lifecycle (include/humpdyn/sim.h): its parameter
** vector, the work vector precompute fills from it (or the matrix
** engine's own), and the positions of its road inputs.
*/
#include <stdlib.h>
#include <string.h>

#include "humpdyn/sim.h"

/* Everything is allocated (at least one element each, so a model without
   parameters or inputs still gets valid pointers) before anything is
   computed; on any failure the model is freed again, so the caller has
   nothing to clean up. */
hd_status hd_model_init(hd_model *m, const hd_model_type *type, const double *p, int *failed_check)
{
  int np = type->n_param, ni = type->n_input;
  memset(m, 0, sizeof *m);
  if (failed_check != NULL)
    *failed_check = 0;
  m->type = type;
  m->p = malloc((size_t)(np > 0 ? np : 1) * sizeof(double));
  m->w = malloc((size_t)(type->n_work > 0 ? type->n_work : 1) * sizeof(double));
  m->input_x = malloc((size_t)(ni > 0 ? ni : 1) * sizeof(double));
  m->input_y = malloc((size_t)(ni > 0 ? ni : 1) * sizeof(double));
  if (m->p == NULL || m->w == NULL || m->input_x == NULL || m->input_y == NULL) {
    hd_model_free(m);
    return HD_ENOMEM;
  }
  memcpy(m->p, p != NULL ? p : type->param_defaults, (size_t)np * sizeof(double));
  int check = 0;
  if (type->work_init != NULL)
    memcpy(m->w, type->work_init, (size_t)type->n_work * sizeof(double));
  else
    check = type->precompute(m->p, m->w);
  if (check != 0) {
    if (failed_check != NULL)
      *failed_check = check;
    hd_model_free(m);
    return HD_EINPUT;
  }
  type->input_geometry(m->p, m->input_x, m->input_y);
  return HD_OK;
}

void hd_model_free(hd_model *m)
{
  free(m->p);
  free(m->w);
  free(m->input_x);
  free(m->input_y);
  memset(m, 0, sizeof *m);
}

const char *hd_model_check_message(const hd_model_type *type, int check)
{
  if (type->check_messages == NULL || check < 1 || check > type->n_check)
    return NULL;
  return type->check_messages[check - 1];
}

int hd_model_contact_laws(const hd_model_type *type, const char **names)
{
  int n = 0;
  for (int k = 0; type->event_kinds != NULL && k < type->n_event; k++)
    if (type->event_kinds[k] == 1) {
      if (names != NULL)
        names[n] = type->event_names[k];
      n++;
    }
  return n;
}

/* Whether the type has the variants, and so whether a mask is worth asking for. */
static int has_variants(const hd_model_type *T)
{
  return T->rhs_bilinear_off != NULL && T->state_accel_bilinear_off != NULL && T->event_mask != NULL &&
         T->event_kinds != NULL && T->n_event > 0;
}

int hd_model_bilinear_off_mask(const hd_model_type *T, const int *active)
{
  if (!has_variants(T))
    return 0;
  int off = 1;
  for (int k = 0; k < T->n_event; k++)
    off &= T->event_kinds[k] != 0 || !active[k];
  return off;
}

int hd_model_bilinear_off(const hd_model *m)
{
  const hd_model_type *T = m->type;
  if (!has_variants(T))
    return 0;
  int small[64], *active = T->n_event <= 64 ? small : malloc((size_t)T->n_event * sizeof *active);
  if (active == NULL)
    return 0; /* (the general functions: the same numbers) */
  T->event_mask(m->w, active);
  int off = hd_model_bilinear_off_mask(T, active);
  if (active != small)
    free(active);
  return off;
}
