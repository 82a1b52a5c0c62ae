/*
 * FMI 2.0 runtime of the hevcool FMUs: Model Exchange and Co-Simulation in one binary.
 *
 * The model itself comes from the code generator as "model.h": CasADi functions of the states x,
 * inputs u, parameters p and tear variables z, plus tables that map value references to them.
 *
 *   model_calc(p_independent) -> p_dependent        parameter bindings
 *   model_start(p, u)         -> x0, z0              start values, Newton start
 *   model_resid(x, u, p, z)   -> r, dr/dz            torn algebraic loop (dense, column-major)
 *   model_ode(x, u, p, z)     -> dx/dt
 *   model_vars(x, u, p, z)    -> y                   every algebraic variable
 *
 * Co-Simulation integrates with CVODE (BDF, Newton, KLU sparse direct solver) to each communication
 * point; inputs are held over a step, and the integrator is re-initialised when an input change
 * makes the derivatives jump by much more than the tolerance (see derivative_jump).
 * All state lives in the instance, so several instances can run in one process.
 *
 * Status and states follow FMI 2.0 (sections 2.1.3, 3.2.3 and 4.2.4): a value outside its declared
 * range passed to fmi2SetReal, a torn loop that does not converge in a Model Exchange call, and a
 * communication step that CVODE cannot complete return fmi2Discard (the last one leaves the slave
 * in stepFailed, with fmi2LastSuccessfulTime where the integrator stopped); misuse returns
 * fmi2Error and puts the instance in the error state, where only getters (for debugging),
 * fmi2Reset and fmi2FreeInstance remain. Modelica Booleans and Integers are kept as doubles.
 * Builds against SUNDIALS 6 and 7.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

/* What a value reference points to (model.h maps each one to a kind, an index and a type). */
enum { VR_PARAMETER, VR_CALCULATED, VR_INPUT, VR_STATE, VR_DERIVATIVE, VR_VARIABLE };
enum { VR_REAL, VR_BOOLEAN, VR_INTEGER };

#include "model.h"

/* Arrays of zero length are not standard C. */
#define DIM(n) ((n) > 0 ? (n) : 1)

#ifdef HEVCOOL_PIN_GLIBC_SYMBOLS
/* The link redirects these libm functions here (--wrap, see hevcool.fmu_builder.compile) so that the
 * binary needs no glibc symbol newer than 2.17: each wrapper calls the oldest version of the same
 * function, which computes the same result (glibc 2.29 only dropped the SVID error handling). */
#if defined(__x86_64__)
#define GLIBC_OLDEST "GLIBC_2.2.5"
#else
#define GLIBC_OLDEST "GLIBC_2.17"
#endif
#define PIN1(f)                                                   \
    double f##_oldest(double);                                    \
    __asm__(".symver " #f "_oldest," #f "@" GLIBC_OLDEST);        \
    double __wrap_##f(double a);                                  \
    double __wrap_##f(double a) { return f##_oldest(a); }
PIN1(exp)
PIN1(log)
PIN1(exp2)
PIN1(log2)
double pow_oldest(double, double);
__asm__(".symver pow_oldest,pow@" GLIBC_OLDEST);
double __wrap_pow(double a, double b);
double __wrap_pow(double a, double b) { return pow_oldest(a, b); }
#endif

/* CVODE's counters kept in the instance (see add_cvode_counts) */
enum { STAT_STEPS, STAT_RHS, STAT_NEWTON_ITERS, STAT_NEWTON_FAILS, STAT_ERROR_FAILS, STAT_SETUPS,
       STAT_JACOBIANS, N_STATS };

/* stepFailed: fmi2DoStep returned fmi2Discard; Failed: the FMI error state */
typedef enum { Instantiated, InitializationMode, Running, StepFailed, Terminated, Failed } Phase;

typedef struct {
    fmi2CallbackFunctions cb;
    char *name;
    fmi2Type type;
    fmi2Boolean logging;
    Phase phase;
    double time, tolerance;

    double p[DIM(N_P)], u[DIM(N_U)], x[DIM(N_X)], xdot[DIM(N_X)];
    double xdot_step[DIM(N_X)]; /* derivatives at the end of the last step, before the inputs changed */
    double z[DIM(N_Z)], z_start[DIM(N_Z)], y[DIM(N_Y)];
    int z_valid, xdot_valid, y_valid, inputs_changed;
    char failure[1024], step_failure[2048];

    /* CasADi work memory, sized for the largest function */
    const double *arg[MODEL_SZ_ARG];
    double *res[MODEL_SZ_RES];
    long long iw[DIM(MODEL_SZ_IW)];
    double w[DIM(MODEL_SZ_W)];
    double newton_r[DIM(N_Z)], newton_J[DIM(N_Z * N_Z)], newton_dz[DIM(N_Z)];
    double newton_trial[DIM(N_Z)];
    int newton_piv[DIM(N_Z)], jac_piv[DIM(N_Z)];
    double jac_fx[DIM(N_X * N_X)], jac_fz[DIM(N_X * N_Z)], jac_gx[DIM(N_Z * N_X)];
    double jac_gz[DIM(N_Z * N_Z)], jac_w[DIM(N_Z)];
    double jac_values[DIM(N_NEWTON_NZ)]; /* CVODE's Jacobian on the Newton matrix's pattern */
    int jac_saved;                       /* jac_values belong to this solver's last evaluation */

    /* work counted since the solver was created, logged when it is freed (see log_statistics) */
    long loop_solves, residual_evaluations, restarts, cvode_counts[N_STATS];

    SUNContext sun;
    void *cvode;
    N_Vector nv, atol;
    SUNMatrix A;
    SUNLinearSolver LS;
} Instance;

static void logf_(Instance *c, fmi2Status status, const char *category, const char *fmt, ...) {
    if (!c->cb.logger || (status == fmi2OK && !c->logging)) return;
    char buf[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    c->cb.logger(c->cb.componentEnvironment, c->name, status, category, "%s", buf);
}

/* Logs the message under logStatusError and returns `status`. */
static fmi2Status report(Instance *c, fmi2Status status, const char *fmt, va_list ap) {
    char buf[2048];
    vsnprintf(buf, sizeof buf, fmt, ap);
    logf_(c, status, "logStatusError", "%s", buf);
    return status;
}

/* fmi2Error: the instance enters the error state */
static fmi2Status fail(Instance *c, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    report(c, fmi2Error, fmt, ap);
    va_end(ap);
    c->phase = Failed;
    return fmi2Error;
}

/* fmi2Discard: the call did not do what was asked, the instance stays usable (FMI 2.0, 2.1.3) */
static fmi2Status discard(Instance *c, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fmi2Status status = report(c, fmi2Discard, fmt, ap);
    va_end(ap);
    return status;
}

static int all_finite(const double *v, int n) {
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* ---- model evaluation ------------------------------------------------------------------ */

static void call4(Instance *c, int (*f)(const double **, double **, long long *, double *, int),
                  const double *x, double *out0, double *out1) {
    c->arg[0] = x;
    c->arg[1] = c->u;
    c->arg[2] = c->p;
    c->arg[3] = c->z;
    c->res[0] = out0;
    c->res[1] = out1;
    f(c->arg, c->res, c->iw, c->w, 0);
}

/* Modelica's time is the last input when the model uses it. */
static void set_model_time(Instance *c, double t) {
    if (MODEL_TIME_INDEX >= 0) c->u[MODEL_TIME_INDEX] = t;
}

static void compute_parameters(Instance *c) {
    c->arg[0] = c->p;
    c->res[0] = c->p + N_P_INDEPENDENT;
    model_calc(c->arg, c->res, c->iw, c->w, 0);
}

static void compute_start(Instance *c) {
    set_model_time(c, c->time);
    c->arg[0] = c->p;
    c->arg[1] = c->u;
    c->res[0] = c->x;
    c->res[1] = c->z_start;
    model_start(c->arg, c->res, c->iw, c->w, 0);
    memcpy(c->z, c->z_start, sizeof c->z);
}

static double residual_norm(const double *r) {
    double s = 0;
    for (int i = 0; i < N_Z; i++) s += r[i] * r[i];
    return sqrt(s);
}

/* LU factorisation with partial pivoting of the n x n column-major matrix A, in place: the unit
 * lower triangle's multipliers below the diagonal, U on and above it; row k was swapped with row
 * piv[k]. Returns -1 if a pivot is zero or not finite. */
static int lu_factor(double *A, int *piv, int n) {
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(A[k * n + i]) > fabs(A[k * n + p])) p = i;
        if (A[k * n + p] == 0.0 || !isfinite(A[k * n + p])) return -1;
        piv[k] = p;
        if (p != k)
            for (int j = 0; j < n; j++) {
                double t = A[j * n + k];
                A[j * n + k] = A[j * n + p];
                A[j * n + p] = t;
            }
        for (int i = k + 1; i < n; i++) {
            A[k * n + i] /= A[k * n + k];
            for (int j = k + 1; j < n; j++) A[j * n + i] -= A[k * n + i] * A[j * n + k];
        }
    }
    return 0;
}

/* Solve A v = b with the factors from lu_factor; b is overwritten by v. */
static void lu_solve(const double *LU, const int *piv, double *b, int n) {
    for (int k = 0; k < n; k++) {
        if (piv[k] != k) {
            double t = b[k];
            b[k] = b[piv[k]];
            b[piv[k]] = t;
        }
        for (int i = k + 1; i < n; i++) b[i] -= LU[k * n + i] * b[k];
    }
    for (int k = n - 1; k >= 0; k--) {
        for (int j = k + 1; j < n; j++) b[k] -= LU[j * n + k] * b[j];
        b[k] /= LU[k * n + k];
    }
}

/* Largest fraction of the Newton step dz that keeps every tear variable inside its declared
 * bounds (Modelica min/max), leaving a tenth of the distance: outside them the model may be
 * undefined or flat (a clamped property fit), which would stall the iteration. */
static double step_limit(const double *z, const double *dz) {
    double lambda = 1.0;
    for (int i = 0; i < N_Z; i++) {
        double room = dz[i] < 0.0 ? model_z_min[i] - z[i] : model_z_max[i] - z[i];
        if (isfinite(room) && room * dz[i] > 0.0 && dz[i] / room > 0.9)
            lambda = fmin(lambda, 0.9 * room / dz[i]);
    }
    return lambda;
}

/* Damped Newton on the tear variables from the current z. Returns 0 on success; otherwise -1,
 * with the last residual norm in *norm_out. */
static int newton_iterate(Instance *c, const double *x, double *norm_out) {
    call4(c, model_resid, x, c->newton_r, c->newton_J);
    c->residual_evaluations++;
    double norm = residual_norm(c->newton_r), last_step = INFINITY;
    for (int it = 0; it < 60; it++) {
        if (!isfinite(norm) || !all_finite(c->newton_J, N_Z * N_Z)) break;
        if (norm == 0.0) return 0;
        if (lu_factor(c->newton_J, c->newton_piv, N_Z)) break;
        for (int i = 0; i < N_Z; i++) c->newton_dz[i] = -c->newton_r[i];
        lu_solve(c->newton_J, c->newton_piv, c->newton_dz, N_Z);
        double step = 0.0;
        for (int i = 0; i < N_Z; i++) {
            double scale = fabs(c->z[i]) > model_z_nominal[i] ? fabs(c->z[i]) : model_z_nominal[i];
            double s = fabs(c->newton_dz[i]) / scale;
            if (s > step) step = s;
        }
        /* Converged when the error left after this step is below 1e-10 (relative): the step
         * itself is that small, or the contraction rate of the last two full steps says so
         * (error after the step <= step * rate / (1 - rate)). */
        double rate = isfinite(last_step) ? step / last_step : 1.0;
        if (step < 1e-10 || (rate < 0.5 && step * rate / (1.0 - rate) < 1e-10)) {
            for (int i = 0; i < N_Z; i++) c->z[i] += c->newton_dz[i];
            return 0;
        }
        /* Damping: halve the step until the residual decreases and stays finite; the residual
         * and Jacobian at the accepted point start the next iteration. */
        memcpy(c->newton_trial, c->z, sizeof c->z);
        double lambda = step_limit(c->z, c->newton_dz), trial = INFINITY;
        int accepted = 0;
        for (int halving = 0; halving < 12 && !accepted; halving++) {
            if (halving > 0) lambda *= 0.5;
            for (int i = 0; i < N_Z; i++) c->z[i] = c->newton_trial[i] + lambda * c->newton_dz[i];
            call4(c, model_resid, x, c->newton_r, c->newton_J);
            c->residual_evaluations++;
            trial = residual_norm(c->newton_r);
            accepted = isfinite(trial) && trial < norm;
        }
        if (!accepted) break;
        norm = trial;
        last_step = lambda == 1.0 ? step : INFINITY; /* a damped step says nothing of the rate */
    }
    *norm_out = norm;
    return -1;
}

/* Newton from the current z (warm start); if that fails, once more from the start values.
 * Returns 0 on success, leaves a message naming the model time t in c->failure otherwise. */
static int newton(Instance *c, const double *x, double t) {
    double norm = NAN;
    c->loop_solves++;
    if (newton_iterate(c, x, &norm) == 0) return 0;
    memcpy(c->z, c->z_start, sizeof c->z);
    if (newton_iterate(c, x, &norm) == 0) return 0;
    snprintf(c->failure, sizeof c->failure,
             "the algebraic loop in %s did not converge at t = %.17g s (residual norm %g)", MODEL_TEARS,
             t, norm);
    return -1;
}

static int solve_loop(Instance *c, const double *x, double t) {
    if (N_Z == 0) return 0;
    return newton(c, x, t);
}

static int ensure_derivatives(Instance *c) {
    if (c->xdot_valid) return 0;
    if (!c->z_valid) {
        if (solve_loop(c, c->x, c->time)) return -1;
        c->z_valid = 1;
    }
    call4(c, model_ode, c->x, c->xdot, NULL);
    c->xdot_valid = 1;
    return 0;
}

static int ensure_variables(Instance *c) {
    if (c->y_valid) return 0;
    if (ensure_derivatives(c)) return -1;
    call4(c, model_vars, c->x, c->y, NULL);
    c->y_valid = 1;
    return 0;
}

static void invalidate(Instance *c) { c->z_valid = c->xdot_valid = c->y_valid = 0; }

/* ---- CVODE ---------------------------------------------------------------------------- */

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user) {
    Instance *c = (Instance *)user;
    set_model_time(c, t);
    const double *x = N_VGetArrayPointer(y);
    double *dx = N_VGetArrayPointer(ydot);
    if (solve_loop(c, x, t)) return 1; /* recoverable: CVODE retries with a smaller step */
    call4(c, model_ode, x, dx, NULL);
    return all_finite(dx, N_X) ? 0 : 1;
}

/* CVODE's Jacobian d(xdot)/dx = f_x - f_z (g_z)^-1 g_x from the generated partial derivatives
 * (dense, column-major; g_z factorised once for all columns), into c->jac_values on the Newton
 * matrix's pattern (model_newton_colptr, model_newton_row). */
static int jacobian(Instance *c, double t, const double *x) {
    c->jac_saved = 0;
    set_model_time(c, t);
    if (solve_loop(c, x, t)) return 1;
    c->arg[0] = x;
    c->arg[1] = c->u;
    c->arg[2] = c->p;
    c->arg[3] = c->z;
    c->res[0] = c->jac_fx;
    c->res[1] = c->jac_fz;
    c->res[2] = c->jac_gx;
    model_jac(c->arg, c->res, c->iw, c->w, 0);
    if (N_Z > 0) {
        call4(c, model_resid, x, c->newton_r, c->jac_gz);
        if (lu_factor(c->jac_gz, c->jac_piv, N_Z)) return 1;
    }
    for (int j = 0; j < N_X; j++) {
        if (N_Z > 0) { /* w = (g_z)^-1 g_x[:, j] */
            memcpy(c->jac_w, c->jac_gx + j * N_Z, N_Z * sizeof(double));
            lu_solve(c->jac_gz, c->jac_piv, c->jac_w, N_Z);
        }
        for (int e = model_newton_colptr[j]; e < model_newton_colptr[j + 1]; e++) {
            int i = model_newton_row[e];
            double v = c->jac_fx[j * N_X + i];
            for (int k = 0; k < N_Z; k++) v -= c->jac_fz[k * N_X + i] * c->jac_w[k];
            if (!isfinite(v)) return 1;
            c->jac_values[e] = v;
        }
    }
    c->jac_saved = 1;
    return 0;
}

/* CVODE's Newton matrix A = I - gamma J, sparse for KLU: CVODE factorises it some 3 500 times in a
 * WLTC pass of the thermal system, where 494 of the 1225 entries can be nonzero and KLU's
 * block-triangular ordering splits off what nothing depends on (the energy counters). J is
 * evaluated afresh when CVODE says so (jok false) and otherwise taken from the instance: forming A
 * from it here spares the zeroing, copying and scaling of a saved matrix that CVODE's default
 * does at every set-up. */
static int linear_system(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix A, sunbooleantype jok,
                         sunbooleantype *jcur, sunrealtype gamma, void *user, N_Vector tmp1, N_Vector tmp2,
                         N_Vector tmp3) {
    Instance *c = (Instance *)user;
    (void)fy; (void)tmp1; (void)tmp2; (void)tmp3;
    *jcur = !jok || !c->jac_saved;
    if (*jcur && jacobian(c, t, N_VGetArrayPointer(y))) return 1;
    sunindextype *colptr = SUNSparseMatrix_IndexPointers(A), *row = SUNSparseMatrix_IndexValues(A);
    double *value = SUNSparseMatrix_Data(A);
    for (int j = 0; j <= N_X; j++) colptr[j] = model_newton_colptr[j];
    for (int j = 0; j < N_X; j++)
        for (int e = model_newton_colptr[j]; e < model_newton_colptr[j + 1]; e++) {
            row[e] = model_newton_row[e];
            value[e] = (row[e] == j ? 1.0 : 0.0) - gamma * c->jac_values[e];
        }
    return 0;
}

/* An input change makes the derivatives jump at the communication point. CVODE's error control
 * steps through a small jump more cheaply than a restart, which drops the BDF history and the
 * Jacobian (measured: WLTC hot with the ThermalSystem FMU, 1800 x 1 s, 0.8 s instead of 1.2 s, fuel
 * within 1e-6); a large jump is restarted. The size of a jump is the change of the state over the
 * current step size in CVODE's weighted RMS norm, i.e. in units of the local error tolerance. */
#define RESTART_JUMP 10.0

static double derivative_jump(Instance *c) {
    sunrealtype h = 0.0;
    CVodeGetCurrentStep(c->cvode, &h);
    double sum = 0.0;
    for (int i = 0; i < N_X; i++) {
        double e = h * (c->xdot[i] - c->xdot_step[i]) / (c->tolerance * (fabs(c->x[i]) + model_x_nominal[i]));
        sum += e * e;
    }
    return sqrt(sum / N_X);
}

/* CVODE's messages go to the FMU's logger: SUNDIALS 7 reports them through the context's error
 * handlers, SUNDIALS 6 through CVodeSetErrHandlerFn (removed in 7.0). */
#if SUNDIALS_VERSION_MAJOR >= 7
static void cvode_message(int line, const char *function, const char *file, const char *msg,
                          SUNErrCode code, void *user, SUNContext sun) {
    (void)line; (void)file; (void)sun;
    logf_((Instance *)user, code < 0 ? fmi2Warning : fmi2OK, "logSolver", "CVODE %s: %s", function, msg);
}
#else
static void cvode_message(int error_code, const char *module, const char *function, char *msg,
                          void *user) {
    Instance *c = (Instance *)user;
    logf_(c, error_code < 0 ? fmi2Warning : fmi2OK, "logSolver", "%s %s: %s", module, function, msg);
}
#endif

/* What the integrator did: the figures to look at when a simulation is slow (docs/cosimulation.md,
 * "Speed"). CVodeReInit zeroes CVODE's own counters, so a restart adds them to the totals first. */

static void add_cvode_counts(Instance *c) {
    long n[N_STATS] = {0};
    CVodeGetNumSteps(c->cvode, &n[STAT_STEPS]);
    CVodeGetNumRhsEvals(c->cvode, &n[STAT_RHS]);
    CVodeGetNumNonlinSolvIters(c->cvode, &n[STAT_NEWTON_ITERS]);
    CVodeGetNumNonlinSolvConvFails(c->cvode, &n[STAT_NEWTON_FAILS]);
    CVodeGetNumErrTestFails(c->cvode, &n[STAT_ERROR_FAILS]);
    CVodeGetNumLinSolvSetups(c->cvode, &n[STAT_SETUPS]);
    CVodeGetNumJacEvals(c->cvode, &n[STAT_JACOBIANS]);
    for (int i = 0; i < N_STATS; i++) c->cvode_counts[i] += n[i];
}

/* With debug logging on, the totals since the solver was created, when it is freed. */
static void log_statistics(Instance *c) {
    if (!c->cvode || !c->logging) return;
    add_cvode_counts(c);
    const long *n = c->cvode_counts;
    logf_(c, fmi2OK, "logSolver",
          "statistics: %ld steps, %ld right-hand sides, %ld Newton iterations (%ld failed), %ld error test "
          "failures, %ld Newton-matrix set-ups, %ld Jacobians, %ld restarts; torn loop: %ld solves, %ld residual "
          "evaluations", n[STAT_STEPS], n[STAT_RHS], n[STAT_NEWTON_ITERS], n[STAT_NEWTON_FAILS],
          n[STAT_ERROR_FAILS], n[STAT_SETUPS], n[STAT_JACOBIANS], c->restarts, c->loop_solves,
          c->residual_evaluations);
}

static void free_solver(Instance *c) {
    log_statistics(c);
    if (c->cvode) CVodeFree(&c->cvode);
    if (c->LS) SUNLinSolFree(c->LS);
    if (c->A) SUNMatDestroy(c->A);
    if (c->nv) N_VDestroy(c->nv);
    if (c->atol) N_VDestroy(c->atol);
    if (c->sun) SUNContext_Free(&c->sun);
    c->cvode = NULL;
    c->LS = NULL;
    c->A = NULL;
    c->nv = c->atol = NULL;
    c->sun = NULL;
}

static fmi2Status create_solver(Instance *c) {
    if (N_X == 0 || c->type != fmi2CoSimulation) return fmi2OK;
#if SUNDIALS_VERSION_MAJOR >= 7
    if (SUNContext_Create(SUN_COMM_NULL, &c->sun)) return fail(c, "SUNContext_Create failed");
    SUNContext_ClearErrHandlers(c->sun);
    SUNContext_PushErrHandler(c->sun, cvode_message, c);
#else
    if (SUNContext_Create(NULL, &c->sun)) return fail(c, "SUNContext_Create failed");
#endif
    c->nv = N_VNew_Serial(N_X, c->sun);
    c->atol = N_VNew_Serial(N_X, c->sun);
    double *atol = N_VGetArrayPointer(c->atol);
    for (int i = 0; i < N_X; i++) atol[i] = c->tolerance * model_x_nominal[i];
    memcpy(N_VGetArrayPointer(c->nv), c->x, N_X * sizeof(double));
    c->cvode = CVodeCreate(CV_BDF, c->sun);
    if (!c->cvode || CVodeInit(c->cvode, rhs, c->time, c->nv) ||
        CVodeSVtolerances(c->cvode, c->tolerance, c->atol) || CVodeSetUserData(c->cvode, c))
        return fail(c, "CVODE set-up failed");
#if SUNDIALS_VERSION_MAJOR < 7
    CVodeSetErrHandlerFn(c->cvode, cvode_message, c);
#endif
    CVodeSetMaxNumSteps(c->cvode, 20000);
    c->A = SUNSparseMatrix(N_X, N_X, N_NEWTON_NZ, CSC_MAT, c->sun);
    c->LS = SUNLinSol_KLU(c->nv, c->A, c->sun);
    if (CVodeSetLinearSolver(c->cvode, c->LS, c->A) || CVodeSetLinSysFn(c->cvode, linear_system))
        return fail(c, "CVODE linear solver set-up failed");
    c->inputs_changed = 0;
    c->jac_saved = 0;
    c->loop_solves = c->residual_evaluations = c->restarts = 0;
    memset(c->cvode_counts, 0, sizeof c->cvode_counts);
    return fmi2OK;
}

/* ---- instance life cycle --------------------------------------------------------------- */

static void set_defaults(Instance *c) {
    memcpy(c->p, model_p_default, sizeof(double) * N_P_INDEPENDENT);
    memcpy(c->u, model_u_default, sizeof c->u);
    c->time = 0.0;
    c->tolerance = 1e-6;
    invalidate(c);
    compute_parameters(c);
    compute_start(c);
    c->phase = Instantiated;
    c->failure[0] = '\0';
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String location, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)location;
    (void)visible;
    if (!functions || !instanceName) return NULL;
    if (!fmuGUID || strcmp(fmuGUID, MODEL_GUID) != 0) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error,
                              "logStatusError", "GUID %s does not match this binary (%s)",
                              fmuGUID ? fmuGUID : "(null)", MODEL_GUID);
        return NULL;
    }
    Instance *c = (Instance *)calloc(1, sizeof(Instance));
    if (!c) return NULL;
    c->cb = *functions;
    c->name = strdup(instanceName);
    c->type = fmuType;
    c->logging = loggingOn;
    set_defaults(c);
    return c;
}

void fmi2FreeInstance(fmi2Component comp) {
    Instance *c = (Instance *)comp;
    if (!c) return;
    free_solver(c);
    free(c->name);
    free(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    Instance *c = (Instance *)comp;
    (void)stopTimeDefined;
    (void)stopTime;
    if (c->phase != Instantiated) return fail(c, "fmi2SetupExperiment is only allowed after instantiation");
    if (toleranceDefined) {
        if (!(tolerance > 0 && tolerance < 1)) return fail(c, "tolerance %g is not in (0, 1)", tolerance);
        c->tolerance = tolerance;
    }
    c->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp) {
    Instance *c = (Instance *)comp;
    if (c->phase != Instantiated) return fail(c, "fmi2EnterInitializationMode called twice");
    c->phase = InitializationMode;
    compute_parameters(c);
    compute_start(c);
    invalidate(c);
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
    Instance *c = (Instance *)comp;
    if (c->phase != InitializationMode) return fail(c, "fmi2ExitInitializationMode outside initialization mode");
    compute_parameters(c);
    compute_start(c);
    invalidate(c);
    if (ensure_variables(c)) return fail(c, "initialization failed: %s", c->failure);
    memcpy(c->xdot_step, c->xdot, sizeof c->xdot);
    if (create_solver(c) != fmi2OK) return fmi2Error;
    c->phase = Running;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp) {
    Instance *c = (Instance *)comp;
    if (c->phase != Running && c->phase != StepFailed)
        return fail(c, "fmi2Terminate is only allowed after initialization and before an error");
    c->phase = Terminated;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp) {
    Instance *c = (Instance *)comp;
    free_solver(c);
    set_defaults(c);
    return fmi2OK;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    (void)nCategories;
    (void)categories;
    ((Instance *)comp)->logging = loggingOn;
    return fmi2OK;
}

/* ---- getters and setters --------------------------------------------------------------- */

static const char *type_name(int type) {
    return type == VR_BOOLEAN ? "Boolean" : type == VR_INTEGER ? "Integer" : "Real";
}

static fmi2Status check_vr(Instance *c, fmi2ValueReference vr, int type, const char *function) {
    if (vr >= N_VR) return fail(c, "%s: unknown value reference %u", function, (unsigned)vr);
    if (model_vr_type[vr] != type)
        return fail(c, "%s: %s is a %s", function, model_vr_name[vr], type_name(model_vr_type[vr]));
    return fmi2OK;
}

/* A model evaluation that failed: in Model Exchange the importer may retry with another state
 * (fmi2Discard); in Co-Simulation the getters only read what the last step computed, so a failure
 * here comes from initialization and is an error. */
static fmi2Status evaluation_failed(Instance *c) {
    if (c->type == fmi2ModelExchange && (c->phase == Running || c->phase == Terminated))
        return discard(c, "%s", c->failure);
    return fail(c, "%s", c->failure);
}

/* Values of nvr variables as doubles. In the error state and after a failed step the values last
 * computed are returned without evaluating the model (FMI 2.0: usable for debugging). */
static fmi2Status get_values(Instance *c, const fmi2ValueReference vr[], size_t nvr, int type,
                             const char *function, double out[]) {
    int evaluate = c->phase != Failed && c->phase != StepFailed;
    if (evaluate && (c->phase == Instantiated || c->phase == InitializationMode)) {
        /* values before initialization is complete follow the parameters set so far */
        compute_parameters(c);
        compute_start(c);
        invalidate(c);
    }
    for (size_t k = 0; k < nvr; k++) {
        if (vr[k] >= N_VR || model_vr_type[vr[k]] != type) {
            if (c->phase == Failed) return fmi2Error;
            return check_vr(c, vr[k], type, function);
        }
        int i = model_vr_index[vr[k]];
        switch (model_vr_kind[vr[k]]) {
        case VR_PARAMETER:
        case VR_CALCULATED: out[k] = c->p[i]; break;
        case VR_INPUT: out[k] = c->u[i]; break;
        case VR_STATE: out[k] = c->x[i]; break;
        case VR_DERIVATIVE:
            if (evaluate && ensure_derivatives(c)) return evaluation_failed(c);
            out[k] = c->xdot[i];
            break;
        default:
            if (evaluate && ensure_variables(c)) return evaluation_failed(c);
            out[k] = c->y[i];
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    return get_values((Instance *)comp, vr, nvr, VR_REAL, "fmi2GetReal", value);
}

/* Booleans and Integers are read into doubles one at a time (a few parameters and flags). */
fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    for (size_t k = 0; k < nvr; k++) {
        double v;
        fmi2Status status = get_values((Instance *)comp, vr + k, 1, VR_BOOLEAN, "fmi2GetBoolean", &v);
        if (status != fmi2OK) return status;
        value[k] = v != 0.0 ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    for (size_t k = 0; k < nvr; k++) {
        double v;
        fmi2Status status = get_values((Instance *)comp, vr + k, 1, VR_INTEGER, "fmi2GetInteger", &v);
        if (status != fmi2OK) return status;
        value[k] = (fmi2Integer)v;
    }
    return fmi2OK;
}

/* Checks the value references and the state first, so that a call either sets every value or none
 * (an out-of-range value is an fmi2Discard that leaves the instance as it was). */
static fmi2Status set_values(Instance *c, const fmi2ValueReference vr[], size_t nvr, int type,
                             const char *function, const double value[]) {
    if (c->phase == Failed || c->phase == StepFailed || c->phase == Terminated)
        return fail(c, "%s after termination, a failed step or an error", function);
    for (size_t k = 0; k < nvr; k++) {
        if (check_vr(c, vr[k], type, function) != fmi2OK) return fmi2Error;
        int kind = model_vr_kind[vr[k]];
        const char *name = model_vr_name[vr[k]];
        if (kind != VR_PARAMETER && kind != VR_INPUT)
            return fail(c, "%s cannot be set (it is calculated by the model)", name);
        if (kind == VR_PARAMETER && c->phase == Running)
            return fail(c, "parameter %s can only be set before initialization", name);
        double v = value[k];
        if (!isfinite(v)) return discard(c, "%s = %g: value is not finite", name, v);
        if (v < model_vr_min[vr[k]] || v > model_vr_max[vr[k]])
            return discard(c, "%s = %g is outside its range [%g, %g]", name, v, model_vr_min[vr[k]],
                           model_vr_max[vr[k]]);
    }
    for (size_t k = 0; k < nvr; k++) {
        int i = model_vr_index[vr[k]];
        if (model_vr_kind[vr[k]] == VR_PARAMETER) {
            c->p[i] = value[k];
        } else if (c->u[i] != value[k]) {
            c->u[i] = value[k];
            c->inputs_changed = 1;
            invalidate(c);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    return set_values((Instance *)comp, vr, nvr, VR_REAL, "fmi2SetReal", value);
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    for (size_t k = 0; k < nvr; k++) {
        double v = value[k] ? 1.0 : 0.0;
        fmi2Status status = set_values((Instance *)comp, vr + k, 1, VR_BOOLEAN, "fmi2SetBoolean", &v);
        if (status != fmi2OK) return status;
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    for (size_t k = 0; k < nvr; k++) {
        double v = (double)value[k];
        fmi2Status status = set_values((Instance *)comp, vr + k, 1, VR_INTEGER, "fmi2SetInteger", &v);
        if (status != fmi2OK) return status;
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : fail((Instance *)comp, "fmi2GetString: the model has no String variables");
}

fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    (void)vr;
    (void)value;
    return nvr == 0 ? fmi2OK : fail((Instance *)comp, "fmi2SetString: the model has no String variables");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return fail((Instance *)c, "FMU state is not supported"); }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)s; return fail((Instance *)c, "FMU state is not supported"); }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)s; return fail((Instance *)c, "FMU state is not supported"); }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)s; (void)n; return fail((Instance *)c, "FMU state is not supported"); }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)s; (void)b; (void)n; return fail((Instance *)c, "FMU state is not supported"); }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)s; (void)b; (void)n; return fail((Instance *)c, "FMU state is not supported"); }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[], fmi2Real dz[]) {
    (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz;
    return fail((Instance *)c, "directional derivatives are not provided");
}

/* ---- Model Exchange -------------------------------------------------------------------- */

fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    (void)c;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0.0;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
    (void)c;
    (void)noSetFMUStatePriorToCurrentPoint;
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component comp, fmi2Real time) {
    Instance *c = (Instance *)comp;
    c->time = time;
    set_model_time(c, time);
    invalidate(c);
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component comp, const fmi2Real x[], size_t nx) {
    Instance *c = (Instance *)comp;
    if (nx != N_X) return fail(c, "fmi2SetContinuousStates: %zu states given, the model has %d", nx, N_X);
    memcpy(c->x, x, nx * sizeof(double));
    invalidate(c);
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component comp, fmi2Real dx[], size_t nx) {
    Instance *c = (Instance *)comp;
    if (nx != N_X) return fail(c, "fmi2GetDerivatives: %zu derivatives asked, the model has %d", nx, N_X);
    if (c->phase == Failed) return fmi2Error;
    if (ensure_derivatives(c)) return evaluation_failed(c);
    memcpy(dx, c->xdot, nx * sizeof(double));
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real e[], size_t n) {
    (void)e;
    return n == 0 ? fmi2OK : fail((Instance *)c, "the model has no event indicators");
}

fmi2Status fmi2GetContinuousStates(fmi2Component comp, fmi2Real x[], size_t nx) {
    Instance *c = (Instance *)comp;
    if (nx != N_X) return fail(c, "fmi2GetContinuousStates: %zu states asked, the model has %d", nx, N_X);
    memcpy(x, c->x, nx * sizeof(double));
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component comp, fmi2Real x_nominal[], size_t nx) {
    Instance *c = (Instance *)comp;
    if (nx != N_X) return fail(c, "fmi2GetNominalsOfContinuousStates: wrong number of states");
    for (size_t i = 0; i < nx; i++) x_nominal[i] = model_x_nominal[i];
    return fmi2OK;
}

/* ---- Co-Simulation --------------------------------------------------------------------- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr; (void)nvr; (void)order; (void)value;
    return fail((Instance *)c, "input derivatives are not supported");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    (void)vr; (void)nvr; (void)order; (void)value;
    return fail((Instance *)c, "output derivatives are not supported");
}

/* The step could not be completed: the slave stops at time `reached` (fmi2LastSuccessfulTime) with
 * the state it had there, and only getters, fmi2Terminate and fmi2Reset remain (stepFailed). */
static fmi2Status step_failed(Instance *c, double reached, double t, double h) {
    if (!c->step_failure[0])
        snprintf(c->step_failure, sizeof c->step_failure, "the step from %.17g s to %.17g s failed at t = %.17g s: %s",
                 t, t + h, reached, c->failure);
    c->time = reached;
    set_model_time(c, reached);
    invalidate(c);
    c->phase = StepFailed;
    if (ensure_variables(c)) invalidate(c); /* outputs at `reached`, if the model can be evaluated there */
    return discard(c, "%s", c->step_failure);
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *c = (Instance *)comp;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (c->phase != Running) return fail(c, "fmi2DoStep outside step mode");
    if (!(h > 0)) return fail(c, "fmi2DoStep: communication step %g is not positive", h);
    if (fabs(t - c->time) > 1e-9 * (1.0 + fabs(t)))
        return fail(c, "fmi2DoStep: communication point %.17g differs from the FMU time %.17g", t, c->time);
    if (N_X > 0) {
        if (c->inputs_changed) {
            if (ensure_derivatives(c)) return step_failed(c, t, t, h);
            if (derivative_jump(c) > RESTART_JUMP) {
                /* Restart from the current state; the first step may be as long as the last one
                 * taken, which spares CVODE its initial step-size search. */
                sunrealtype last_step = 0.0;
                CVodeGetLastStep(c->cvode, &last_step);
                memcpy(N_VGetArrayPointer(c->nv), c->x, N_X * sizeof(double));
                add_cvode_counts(c);
                if (CVodeReInit(c->cvode, c->time, c->nv)) return fail(c, "CVodeReInit failed at t = %g s", c->time);
                CVodeSetInitStep(c->cvode, last_step > 0.0 && last_step < h ? last_step : 0.0);
                c->restarts++;
            }
            c->inputs_changed = 0;
        }
        c->failure[0] = '\0';
        c->step_failure[0] = '\0';
        CVodeSetStopTime(c->cvode, t + h);
        sunrealtype reached = t;
        int flag = CVode(c->cvode, t + h, c->nv, &reached, CV_NORMAL);
        memcpy(c->x, N_VGetArrayPointer(c->nv), N_X * sizeof(double));
        if (flag < 0) {
            snprintf(c->step_failure, sizeof c->step_failure, "CVODE failed at t = %.17g s in the step from %.17g s to %.17g s: %s%s%s",
                     reached, t, t + h, CVodeGetReturnFlagName(flag), c->failure[0] ? "; " : "", c->failure);
            return step_failed(c, reached, t, h);
        }
    }
    c->time = t + h;
    set_model_time(c, c->time);
    invalidate(c);
    if (ensure_variables(c)) return step_failed(c, c->time, t, h);
    memcpy(c->xdot_step, c->xdot, sizeof c->xdot);
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) { return fail((Instance *)c, "fmi2CancelStep: steps are synchronous"); }

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value) {
    Instance *c = (Instance *)comp;
    if (s != fmi2DoStepStatus) return fmi2Discard;
    *value = c->phase == Failed ? fmi2Error : c->phase == StepFailed ? fmi2Discard : fmi2OK;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value) {
    Instance *c = (Instance *)comp;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = c->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)c; (void)s; (void)value;
    return fmi2Discard;
}

/* After a failed step the slave cannot go on: it asks to terminate at fmi2LastSuccessfulTime. */
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    if (s != fmi2Terminated) return fmi2Discard;
    *value = ((Instance *)c)->phase == StepFailed ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)c; (void)s; (void)value;
    return fmi2Discard;
}
