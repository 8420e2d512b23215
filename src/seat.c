/*
** src/seat.c: the multi-axis evaluation of a seat (include/humpdyn/evaluate.h):
** ISO 2631-1's vibration total value and the axes' VDVs with the k
** factors of health and of comfort, the health guidance caution zone,
** the exposure values of Directive 2002/44/EC as crossings a day, and
** the seat's effective amplitude transmissibility.  Every threshold is a
** constant of include/humpdyn/catalogue.h (docs/metrics.md cites each).
*/
#include <math.h>
#include <stddef.h>

#include "humpdyn/evaluate.h"

/* A channel row's value of metric m, 0 for an absent axis. */
static double axis(const double *row, int m)
{
  return row != NULL ? row[m] : 0.0;
}

/* N crossings a day, each of VDV v, give a daily VDV of N^(1/4) v (VDVs
   add as fourth powers): the N at which the daily VDV reaches limit. */
static double crossings_vdv(double limit, double v)
{
  return v > 0.0 ? pow(limit / v, 4.0) : HUGE_VAL;
}

void hd_seat_evaluate(const double *x, const double *y, const double *z, const double *floor, double T, double *values)
{
  const double kh = HD_K_HEALTH_XY, kc = HD_K_COMFORT;
  double ax = axis(x, HD_M_RMS_W), ay = axis(y, HD_M_RMS_W), az = axis(z, HD_M_RMS_W);
  double vx = axis(x, HD_M_VDV_W), vy = axis(y, HD_M_VDV_W), vz = axis(z, HD_M_VDV_W);
  values[HD_M_AW_X] = x != NULL ? ax : NAN;
  values[HD_M_AW_Y] = y != NULL ? ay : NAN;
  values[HD_M_AW_Z] = az;
  values[HD_M_VDV_X] = x != NULL ? vx : NAN;
  values[HD_M_VDV_Y] = y != NULL ? vy : NAN;
  values[HD_M_VDV_Z] = vz;
  values[HD_M_AV] = sqrt(kc * kc * (ax * ax + ay * ay + az * az));
  values[HD_M_AV_HEALTH] = sqrt(kh * kh * (ax * ax + ay * ay) + az * az);
  double amax = fmax(fmax(kh * ax, kh * ay), az);
  values[HD_M_AW_HEALTH_MAX] = amax;
  values[HD_M_VDV_TOTAL] = pow(pow(kh * vx, 4) + pow(kh * vy, 4) + pow(vz, 4), 0.25);
  double vmax = fmax(fmax(kh * vx, kh * vy), vz);
  values[HD_M_VDV_HEALTH_MAX] = vmax;
  values[HD_M_COMFORT] = NAN; /* classes: named from av and vdvmax_health (hd_metric_class) */
  values[HD_M_HGCZ_SEAT] = NAN;
  values[HD_M_HGCZ_N] = crossings_vdv(HD_HGCZ_VDV_LOW, vmax);
  values[HD_M_EU_ACTION_N] = crossings_vdv(HD_EU_ACTION_VDV, vmax);
  values[HD_M_EU_LIMIT_N] = crossings_vdv(HD_EU_LIMIT_VDV, vmax);
  /* A(8) = (N T amax^2 / 8 h)^(1/2) over N crossings of T seconds each */
  double dose = amax * amax * T;
  values[HD_M_EU_ACTION_N_A8] = dose > 0.0 ? HD_EU_ACTION_A8 * HD_EU_ACTION_A8 * HD_EU_REFERENCE_S / dose : HUGE_VAL;
  values[HD_M_EU_LIMIT_N_A8] = dose > 0.0 ? HD_EU_LIMIT_A8 * HD_EU_LIMIT_A8 * HD_EU_REFERENCE_S / dose : HUGE_VAL;
  double vf = floor != NULL ? floor[HD_M_VDV_W] : NAN;
  values[HD_M_SEAT] = floor != NULL && vf > 0.0 ? 100.0 * vz / vf : NAN;
}
