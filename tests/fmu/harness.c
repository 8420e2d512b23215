/*
** tests/fmu/harness.c: an FMI 2.0 Model Exchange importer, small enough to
** read: it loads an FMU's shared library with dlopen, drives it through
** the FMI API over a haversine hump and writes the outputs as CSV, for
** tests/cli/test_fmu.sh to compare with `humpdyn simulate`.
**
** It knows nothing of humpdyn: value references come from the command
** line (the test reads them from modelDescription.xml by name), the
** road is its own closed form, and it integrates with the classical
** fourth-order Runge-Kutta method at a fixed step, stopping exactly at
** the road's breakpoints (the ends of each axle's hump) and at the
** samples, and at state events: when an event indicator changes sign
** over a step, the step is redone shorter (bisection on its length) to
** end at the crossing, and the FMU goes through event mode there.
**
** Built against the official FMI 2.0 headers where they are (through
** src/fmu/fmi2.h with -DHD_FMI2_OFFICIAL), else against humpdyn's own.
**
** usage: harness LIB.so GUID OUT.csv
**          --nx N --nz N --speed KMH --height H --length L --t-end T --rate HZ --step H
**          --input VR_U:VR_X[:VR_RATE]...   (a road input, where it acts, its rate)
**          --slope VR_U:VR_X[:VR_RATE]...   (a slope input: the road's dh/ds there, its rate)
**          --output NAME:VR...  --param VR=VALUE...  --expect-error TEXT
*/
#define _XOPEN_SOURCE 700 /* M_PI, strndup */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2.h"

#define MAXV 64

static char last_log[1024];
static int saw_error;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
  va_list ap;
  (void)env;
  va_start(ap, message);
  vsnprintf(last_log, sizeof last_log, message, ap);
  va_end(ap);
  if (status >= fmi2Error)
    saw_error = 1;
  fprintf(stderr, "harness: log [%s, %s, status %d]: %s\n", name, category, (int)status, last_log);
}

static void die(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "harness: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
  exit(1);
}

/* the FMI functions this importer calls */
static struct {
  __typeof__(fmi2Instantiate) *instantiate;
  __typeof__(fmi2FreeInstance) *free_instance;
  __typeof__(fmi2SetupExperiment) *setup;
  __typeof__(fmi2EnterInitializationMode) *enter_init;
  __typeof__(fmi2ExitInitializationMode) *exit_init;
  __typeof__(fmi2SetReal) *set_real;
  __typeof__(fmi2GetReal) *get_real;
  __typeof__(fmi2SetTime) *set_time;
  __typeof__(fmi2SetContinuousStates) *set_states;
  __typeof__(fmi2GetContinuousStates) *get_states;
  __typeof__(fmi2GetDerivatives) *get_derivatives;
  __typeof__(fmi2GetEventIndicators) *get_indicators;
  __typeof__(fmi2EnterEventMode) *enter_event;
  __typeof__(fmi2NewDiscreteStates) *new_discrete;
  __typeof__(fmi2EnterContinuousTimeMode) *enter_continuous;
  __typeof__(fmi2CompletedIntegratorStep) *completed_step;
  __typeof__(fmi2Terminate) *terminate;
  __typeof__(fmi2GetVersion) *version;
  __typeof__(fmi2GetTypesPlatform) *platform;
} F;

static void *need(void *lib, const char *name)
{
  void *p = dlsym(lib, name);
  if (p == NULL)
    die("the FMU does not export %s", name);
  return p;
}

#define LOAD(field, name) (*(void **)&F.field = need(lib, name))

/* the case */
static int nx, nz, n_in, n_out;
static double v, height, length, t_end, rate, step;
static fmi2ValueReference vr_u[MAXV], vr_x[MAXV], vr_rate[MAXV], vr_out[MAXV];
static int has_rate[MAXV], is_slope[MAXV];
static char *out_name[MAXV];
static double x_in[MAXV], x_front;
static fmi2Component comp;

/* The road under input j at time t: haversine h (1 - cos 2 pi s/L)/2 on
   [0, L], flat elsewhere; s = v t - (x_front - x_j) (the front at s = 0
   at t = 0). */
static void road(int j, double t, double *h, double *dh)
{
  double s = v * t - (x_front - x_in[j]);
  if (s <= 0 || s >= length) {
    *h = 0;
    *dh = 0;
    return;
  }
  if (is_slope[j]) { /* the slope dh/ds and its rate v d2h/ds2 */
    *h = height * M_PI / length * sin(2 * M_PI * s / length);
    *dh = height * 2 * M_PI * M_PI / (length * length) * cos(2 * M_PI * s / length) * v;
    return;
  }
  *h = height * (1 - cos(2 * M_PI * s / length)) / 2;
  *dh = height * M_PI / length * sin(2 * M_PI * s / length) * v;
}

static void check(fmi2Status st, const char *what)
{
  if (st != fmi2OK)
    die("%s returned status %d (last log: %s)", what, (int)st, last_log);
}

/* Set time, inputs and state x; the derivatives into f. */
static void eval(double t, const double *x, double *f)
{
  for (int j = 0; j < n_in; j++) {
    double h, dh;
    road(j, t, &h, &dh);
    check(F.set_real(comp, &vr_u[j], 1, &h), "fmi2SetReal (input)");
    if (has_rate[j])
      check(F.set_real(comp, &vr_rate[j], 1, &dh), "fmi2SetReal (input rate)");
  }
  check(F.set_time(comp, t), "fmi2SetTime");
  check(F.set_states(comp, x, (size_t)nx), "fmi2SetContinuousStates");
  if (f != NULL)
    check(F.get_derivatives(comp, f, (size_t)nx), "fmi2GetDerivatives");
}

/* One classical Runge-Kutta step of size h from (t, x) into y. */
static void rk4(double t, const double *x, double h, double *y)
{
  double k1[MAXV], k2[MAXV], k3[MAXV], k4[MAXV], tmp[MAXV];
  eval(t, x, k1);
  for (int i = 0; i < nx; i++) tmp[i] = x[i] + h / 2 * k1[i];
  eval(t + h / 2, tmp, k2);
  for (int i = 0; i < nx; i++) tmp[i] = x[i] + h / 2 * k2[i];
  eval(t + h / 2, tmp, k3);
  for (int i = 0; i < nx; i++) tmp[i] = x[i] + h * k3[i];
  eval(t + h, tmp, k4);
  for (int i = 0; i < nx; i++) y[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

static void indicators(double t, const double *x, double *z)
{
  eval(t, x, NULL);
  if (nz > 0)
    check(F.get_indicators(comp, z, (size_t)nz), "fmi2GetEventIndicators");
}

static int crossed(const double *a, const double *b)
{
  for (int k = 0; k < nz; k++)
    if ((a[k] > 0) != (b[k] > 0))
      return 1;
  return 0;
}

static long n_events;

/* Event mode at the current point, then back to continuous time. */
static void handle_event(void)
{
  fmi2EventInfo info;
  n_events++;
  check(F.enter_event(comp), "fmi2EnterEventMode");
  do {
    check(F.new_discrete(comp, &info), "fmi2NewDiscreteStates");
    if (info.terminateSimulation)
      die("the FMU asked to terminate");
  } while (info.newDiscreteStatesNeeded);
  check(F.enter_continuous(comp), "fmi2EnterContinuousTimeMode");
}

/* Integrate from (t0, x) to t1 in steps of at most `step`, stopping at
   state events. */
static void advance(double t0, double t1, double *x)
{
  double t = t0, y[MAXV], z0[MAXV], z1[MAXV];
  while (t < t1) {
    double h = fmin(step, t1 - t);
    if (t1 - t - h < 1e-12)
      h = t1 - t;
    indicators(t, x, z0);
    rk4(t, x, h, y);
    indicators(t + h, y, z1);
    if (nz > 0 && crossed(z0, z1)) {
      /* the shortest step that crosses, to 1e-13 s */
      double lo = 0, hi = h;
      while (hi - lo > 1e-13) {
        double mid = (lo + hi) / 2;
        rk4(t, x, mid, y);
        indicators(t + mid, y, z1);
        if (crossed(z0, z1)) hi = mid; else lo = mid;
      }
      h = hi;
      rk4(t, x, h, y);
      memcpy(x, y, (size_t)nx * sizeof *x);
      t += h;
      eval(t, x, NULL);
      handle_event();
    } else {
      memcpy(x, y, (size_t)nx * sizeof *x);
      t += h;
    }
    fmi2Boolean enter = fmi2False, stop = fmi2False;
    check(F.completed_step(comp, fmi2True, &enter, &stop), "fmi2CompletedIntegratorStep");
    if (enter)
      handle_event();
  }
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
  fmi2ValueReference pvr[MAXV];
  double pval[MAXV];
  int np = 0;
  const char *expect_error = NULL;
  if (argc < 4)
    die("usage: harness LIB.so GUID OUT.csv OPTIONS (see the source)");
  const char *libpath = argv[1], *guid = argv[2], *outpath = argv[3];
  for (int i = 4; i < argc; i++) {
    const char *a = argv[i], *b = i + 1 < argc ? argv[i + 1] : NULL;
    if (b == NULL)
      die("%s needs a value", a);
    i++;
    if (strcmp(a, "--nx") == 0) nx = atoi(b);
    else if (strcmp(a, "--nz") == 0) nz = atoi(b);
    else if (strcmp(a, "--speed") == 0) v = atof(b) / 3.6;
    else if (strcmp(a, "--height") == 0) height = atof(b);
    else if (strcmp(a, "--length") == 0) length = atof(b);
    else if (strcmp(a, "--t-end") == 0) t_end = atof(b);
    else if (strcmp(a, "--rate") == 0) rate = atof(b);
    else if (strcmp(a, "--step") == 0) step = atof(b);
    else if (strcmp(a, "--expect-error") == 0) expect_error = b;
    else if (strcmp(a, "--input") == 0 || strcmp(a, "--slope") == 0) {
      unsigned u, xx, r;
      int k = sscanf(b, "%u:%u:%u", &u, &xx, &r);
      if (k < 2 || n_in >= MAXV) die("%s VR_U:VR_X[:VR_RATE], got %s", a, b);
      is_slope[n_in] = strcmp(a, "--slope") == 0;
      vr_u[n_in] = u;
      vr_x[n_in] = xx;
      has_rate[n_in] = k == 3;
      vr_rate[n_in] = k == 3 ? r : 0;
      n_in++;
    } else if (strcmp(a, "--output") == 0) {
      char *colon = strrchr(b, ':');
      if (colon == NULL || n_out >= MAXV) die("--output NAME:VR, got %s", b);
      out_name[n_out] = strndup(b, (size_t)(colon - b));
      vr_out[n_out++] = (fmi2ValueReference)strtoul(colon + 1, NULL, 10);
    } else if (strcmp(a, "--param") == 0) {
      unsigned r;
      double x;
      if (sscanf(b, "%u=%lf", &r, &x) != 2 || np >= MAXV) die("--param VR=VALUE, got %s", b);
      pvr[np] = r;
      pval[np++] = x;
    } else die("unknown option %s", a);
  }
  if (nx <= 0 || nx > MAXV || nz < 0 || nz > MAXV || v <= 0 || rate <= 0 || step <= 0 || t_end <= 0)
    die("--nx, --speed, --t-end, --rate and --step are required");

  void *lib = dlopen(libpath, RTLD_NOW | RTLD_LOCAL);
  if (lib == NULL)
    die("dlopen %s: %s", libpath, dlerror());
  LOAD(instantiate, "fmi2Instantiate");
  LOAD(free_instance, "fmi2FreeInstance");
  LOAD(setup, "fmi2SetupExperiment");
  LOAD(enter_init, "fmi2EnterInitializationMode");
  LOAD(exit_init, "fmi2ExitInitializationMode");
  LOAD(set_real, "fmi2SetReal");
  LOAD(get_real, "fmi2GetReal");
  LOAD(set_time, "fmi2SetTime");
  LOAD(set_states, "fmi2SetContinuousStates");
  LOAD(get_states, "fmi2GetContinuousStates");
  LOAD(get_derivatives, "fmi2GetDerivatives");
  LOAD(get_indicators, "fmi2GetEventIndicators");
  LOAD(enter_event, "fmi2EnterEventMode");
  LOAD(new_discrete, "fmi2NewDiscreteStates");
  LOAD(enter_continuous, "fmi2EnterContinuousTimeMode");
  LOAD(completed_step, "fmi2CompletedIntegratorStep");
  LOAD(terminate, "fmi2Terminate");
  LOAD(version, "fmi2GetVersion");
  LOAD(platform, "fmi2GetTypesPlatform");
  if (strcmp(F.version(), "2.0") != 0 || strcmp(F.platform(), "default") != 0)
    die("fmi2GetVersion %s, fmi2GetTypesPlatform %s: not FMI 2.0 default", F.version(), F.platform());

  fmi2CallbackFunctions cb = { logger, calloc, free, NULL, NULL };
  comp = F.instantiate("harness", fmi2ModelExchange, guid, "file:///nonexistent", &cb, fmi2False, fmi2False);
  if (comp == NULL)
    die("fmi2Instantiate failed (last log: %s)", last_log);
  check(F.setup(comp, fmi2False, 0, 0, fmi2True, t_end), "fmi2SetupExperiment");
  if (np > 0)
    check(F.set_real(comp, pvr, (size_t)np, pval), "fmi2SetReal (parameters)");
  check(F.enter_init(comp), "fmi2EnterInitializationMode");
  fmi2Status st = F.exit_init(comp);
  if (expect_error != NULL) {
    int ok = st == fmi2Error && saw_error && strstr(last_log, expect_error) != NULL;
    if (ok)
      printf("refused as expected: %s\n", last_log);
    else
      printf("not refused as expected (status %d): %s\n", (int)st, last_log);
    F.free_instance(comp);
    return ok ? 0 : 1;
  }
  check(st, "fmi2ExitInitializationMode");
  /* where each input acts (calculated parameters), the front-most first */
  x_front = -INFINITY;
  for (int j = 0; j < n_in; j++) {
    check(F.get_real(comp, &vr_x[j], 1, &x_in[j]), "fmi2GetReal (input position)");
    if (x_in[j] > x_front) x_front = x_in[j];
  }
  fmi2EventInfo info;
  do {
    check(F.new_discrete(comp, &info), "fmi2NewDiscreteStates");
  } while (info.newDiscreteStatesNeeded);
  check(F.enter_continuous(comp), "fmi2EnterContinuousTimeMode");

  double x[MAXV];
  check(F.get_states(comp, x, (size_t)nx), "fmi2GetContinuousStates");
  /* stops: the samples and every axle's hump ends */
  size_t n_samples = (size_t)floor(t_end * rate + 0.5) + 1;
  size_t n_stops = n_samples + 2 * (size_t)n_in;
  double *stops = malloc(n_stops * sizeof *stops);
  size_t k = 0;
  for (size_t s = 0; s < n_samples; s++) stops[k++] = s == n_samples - 1 ? t_end : (double)s * (t_end / (double)(n_samples - 1));
  for (int j = 0; j < n_in; j++) {
    double t0 = (x_front - x_in[j]) / v, t1 = t0 + length / v;
    if (t0 > 0 && t0 < t_end) stops[k++] = t0;
    if (t1 > 0 && t1 < t_end) stops[k++] = t1;
  }
  qsort(stops, k, sizeof *stops, cmp_double);
  FILE *out = fopen(outpath, "w");
  if (out == NULL)
    die("cannot write %s", outpath);
  fprintf(out, "t_s");
  for (int o = 0; o < n_out; o++) fprintf(out, ",%s", out_name[o]);
  fprintf(out, "\n");
  double t = 0;
  size_t next_sample_i = 0;
  for (size_t i = 0; i < k; i++) {
    if (stops[i] > t)
      advance(t, stops[i], x);
    t = stops[i];
    /* a sample? */
    double ts = next_sample_i == n_samples - 1 ? t_end : (double)next_sample_i * (t_end / (double)(n_samples - 1));
    if (next_sample_i < n_samples && fabs(t - ts) < 1e-12) {
      double y[MAXV];
      eval(t, x, NULL);
      check(F.get_real(comp, vr_out, (size_t)n_out, y), "fmi2GetReal (outputs)");
      fprintf(out, "%.17g", t);
      for (int o = 0; o < n_out; o++) fprintf(out, ",%.17g", y[o]);
      fprintf(out, "\n");
      next_sample_i++;
    }
  }
  fclose(out);
  check(F.terminate(comp), "fmi2Terminate");
  F.free_instance(comp);
  free(stops);
  printf("harness: %zu samples, %ld state events\n", n_samples, n_events);
  return 0;
}
