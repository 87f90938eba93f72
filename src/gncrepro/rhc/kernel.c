/* The compiled C/GMRES, written once for every problem (C99; the template of
 * gncrepro/rhc/codegen.py).
 *
 * This file is a template: gncrepro.rhc.codegen.compile_problem writes a C file that starts
 * with one problem's generated functions (the block between the <problem> markers below is
 * replaced) followed by the code of this file after the markers, and builds it with the C
 * compiler into a shared library beside it, so that the compiler sees the problem's functions
 * (static inline) inside the algorithm.
 *
 * The algorithm is gncrepro.rhc.cgmres.CGMRES (the numpy reference; see its module docstring
 * for the equations): Euler prediction over N steps, backward costates, stacked
 * F = [H_w(x_i, w_i, lam_{i+1})], dF/dt = -zeta F by forward differences of step h, kmax GMRES
 * iterations (modified Gram-Schmidt, Givens rotations) from the previous dU/dt, and
 * U <- U + dt dU/dt.  The operations are those of the reference, in the same order.
 *
 * The entry points (gnc_*) take one double array mem holding, in order, the settings cfg (9)
 * [mode, T_f, alpha, zeta, h, kmax, f_bound, N, kcap] (mode 0: receding, 1: fixed final time;
 * kcap >= kmax the Krylov dimension the workspace holds), the parameters p (NP), the unknowns
 * U and their rate Udot (N NW each) and the workspace ws (gnc_memory_size doubles in all), plus
 * VA (rows x N NW, row-major): the Krylov basis V in all rows but the last two, a scratch aux
 * in those two.  Every vector is addressed by a pointer into its array.  Strict IEEE
 * arithmetic (the build disables contraction into fused multiply-adds): a zero divisor gives
 * inf or NaN, which the divergence check (||F|| NaN or above the bound) reports.
 */
#include <math.h>
#include <stdlib.h>

/* <problem> */
#define NX 1     /* states */
#define NU 1     /* physical inputs (the first NU unknowns of a step) */
#define NW 1     /* unknowns per horizon step (inputs, then multipliers / dummy inputs) */
#define NP 0     /* parameters */
#define PROJECT 0 /* map dummy inputs and their multipliers to their minimising branch */
#define NQ 0     /* values the forward step stores per step for the costate step */
#define NT 0     /* values of the time alone (sin t...) the steps read from a table */

/* ct[0 : NT] = the time-dependent values at the time t (filled once per horizon pass) */
static inline void prob_time(double t, const double *p, double *ct);
/* out[0 : NX] = f(x, w, t; p) (t: time, read only by problems that use it) */
static inline void prob_f(const double *x, const double *w, const double *p, double t,
                          double *out);
/* xt <- xt + dtau f(xt, w, t; p) in place; stores the NQ shared values at cq[0 : NQ]; ct: the
 * step's NT time values */
static inline void prob_euler(double *xt, const double *w, const double *p, double t,
                              double dtau, double *cq, const double *ct);
/* hw[0 : NW] = H_w(x, w, lam, t); lt <- lam + dtau H_x(x, w, lam, t) in place (lt = lam),
 * reading the forward step's shared values at cq[0 : NQ] */
static inline void prob_costate(const double *x, const double *w, double *lt, const double *p,
                                double t, double dtau, double *hw, const double *cq,
                                const double *ct);
/* lt = phi_x(xt, t; p) */
static inline void prob_phix(const double *xt, const double *p, double t, double *lt,
                             const double *ct);
/* in place on U[0 : n], only if PROJECT */
static inline void prob_project(double *U, long n);
#define NB 0 /* bounds condensed by kernel_cb.c; NG unknowns per step left to GMRES */
#define NG 1
/* kernel_cb.c's: the bounds' local derivatives J (6 per bound); hg[0 : NG] = the rows GIDX of
 * H_w and lt as prob_costate; hb[0 : 2 NB] = the bounds' own rows (of w and p only) */
static inline void prob_local(const double *w, const double *p, double *J);
static inline void prob_costate_g(const double *x, const double *w, double *lt,
                                  const double *p, double t, double dtau, double *hg,
                                  const double *cq, const double *ct);
static inline void prob_brows(const double *w, const double *p, double *hb);
/* </problem> */

/* Offsets in the workspace: states along the horizon, f, costate, H_x, xdot, x + h xdot, an
 * RK4 state and its four stages, F, F(x + h xdot), a residual, b, U + h v, the new dU/dt, a
 * plant input, room for the Krylov basis, the Hessenberg matrix, Givens cosines and sines, the
 * rotated right-hand side, the small solution, the forward pass's shared values, the time
 * table and the (t0, dtau) it holds; end the size. */
typedef struct {
    long oxs, ofv, olam, ohx, oxdot, oxh, oxt, ok, oF, oFxh, oFt, ob, oUh, onew, ow, oV, oH,
        ocs, osn, og, oy, oq, ot, okey, end;
} layout_t;

static layout_t layout(long N, long kcap)
{
    layout_t L;
    long n = N * NW;
    long k = kcap < n ? kcap : n;
    L.oxs = 0;
    L.ofv = L.oxs + (N + 1) * NX;
    L.olam = L.ofv + NX;
    L.ohx = L.olam + NX;
    L.oxdot = L.ohx + NX;
    L.oxh = L.oxdot + NX;
    L.oxt = L.oxh + NX;
    L.ok = L.oxt + NX;
    L.oF = L.ok + 4 * NX;
    L.oFxh = L.oF + n;
    L.oFt = L.oFxh + n;
    L.ob = L.oFt + n;
    L.oUh = L.ob + n;
    L.onew = L.oUh + n;
    L.ow = L.onew + n;
    L.oV = L.ow + NW;
    L.oH = L.oV + (k + 1) * n;
    L.ocs = L.oH + (k + 1) * k;
    L.osn = L.ocs + k;
    L.og = L.osn + k;
    L.oy = L.og + k + 1;
    L.oq = L.oy + k + 1;
    L.ot = L.oq + N * NQ;
    L.okey = L.ot + (N + 1) * NT;
    L.end = L.okey + 2;
    return L;
}

/* The views of mem: cfg, p, U, Udot, ws (every entry point starts here: the time table is
 * marked stale, since the parameters may have changed since the last call). */
typedef struct {
    double *cfg, *p, *U, *Udot, *ws;
    long N;
} mem_t;

static mem_t unpack(double *mem)
{
    mem_t m;
    long n = (long)mem[7] * NW;
    long o = 9 + NP;
    m.cfg = mem;
    m.p = mem + 9;
    m.U = mem + o;
    m.Udot = mem + o + n;
    m.ws = mem + o + 2 * n;
    m.N = (long)mem[7];
    m.ws[layout(m.N, (long)mem[8]).okey] = NAN;
    return m;
}

/* T(t): receding T_f (1 - exp(-alpha t)) (alpha <= 0: T_f), or max(t_f - t, 0) in the
 * fixed-final-time mode. */
static double horizon_at(double t, const double *cfg)
{
    if (cfg[0] == 1.0) {
        double r = cfg[1] - t;
        return 0.0 > r ? 0.0 : r;
    }
    if (cfg[2] <= 0.0)
        return cfg[1];
    return cfg[1] * (1.0 - exp(-cfg[2] * t));
}

/* The table of the NT time values of the steps 0 .. N (prob_time at t0 + i dtau into
 * ct + i NT), refilled only when (t0, dtau) differ from those it holds: the GMRES products of
 * an update share one. */
static const double *time_table(double t0, double dtau, long N, const double *p, double *ws,
                                const layout_t *L)
{
    double *ct = ws + L->ot, *key = ws + L->okey;
    if (NT > 0 && !(key[0] == t0 && key[1] == dtau)) {
        for (long i = 0; i <= N; i++)
            prob_time(t0 + (double)i * dtau, p, ct + i * NT);
        key[0] = t0;
        key[1] = dtau;
    }
    return ct;
}

/* The prediction of the unknowns U from the state x at the time t0 with steps dtau: x_{i+1} =
 * x_i + dtau f(x_i, u_i) (plus R's state residuals if R) at ws + oxs (N + 1 rows), the shared
 * values at ws + oq, and lt = lam_N = phi_x(x_N) (plus R's); returns the time table. */
static const double *predict(const double *U, const double *x, double dtau, double t0, long N,
                             const double *p, double *ws, const layout_t *L, const double *R,
                             double *lt)
{
    double xt[NX];
    double *xs = ws + L->oxs, *cq = ws + L->oq;
    const double *ct = time_table(t0, dtau, N, p, ws, L);
    for (long j = 0; j < NX; j++) {
        xt[j] = x[j];
        xs[j] = xt[j];
    }
    for (long i = 0; i < N; i++) { /* x_{i+1} = x_i + dtau f(x_i, u_i) */
        prob_euler(xt, U + i * NW, p, t0 + (double)i * dtau, dtau, cq + i * NQ, ct + i * NT);
        for (long j = 0; j < NX; j++)
            xs[(i + 1) * NX + j] = R ? (xt[j] += R[i * NX + j]) : xt[j];
    }
    prob_phix(xt, p, t0 + (double)N * dtau, lt, ct + N * NT); /* lam_N = phi_x(x_N) */
    for (long j = 0; R && j < NX; j++)
        lt[j] += R[(2 * N - 1) * NX + j];
    return ct;
}

/* Stacked stationarity residual F[0 : N NW] of the unknowns U at the state x[0 : NX] and the
 * time t0 for horizon length T (step i of the prediction at the time t0 + i dtau).  R (NULL in
 * single shooting): the state and costate residuals the prediction keeps (kernel_ms.c). */
static void residual(const double *U, const double *x, double T, double t0, long N,
                     const double *p, double *ws, const layout_t *L, double *F, const double *R)
{
    double dtau = T / (double)N;
    double lt[NX];
    double *xs = ws + L->oxs, *cq = ws + L->oq;
    const double *ct = predict(U, x, dtau, t0, N, p, ws, L, R, lt);
    for (long i = N - 1; i >= 0; i--) { /* F_i = H_w(x_i, w_i, lam_{i+1}), lam_i = ... */
        prob_costate(xs + i * NX, U + i * NW, lt, p, t0 + (double)i * dtau, dtau, F + i * NW,
                     cq + i * NQ, ct + i * NT);
        for (long j = 0; R && i > 0 && j < NX; j++)
            lt[j] += R[(N + i - 1) * NX + j];
    }
}

/* kernel_cb.c's */
static void cb_perturb(const double *E, const double *v, const double *U, double h, double *Uh,
                       long N);
static void residual_g(const double *U, const double *x, double T, double t0, long N,
                       const double *p, double *ws, const layout_t *L, double *Fg,
                       const double *F0, double ih);

/* Ft = (F(U + h v, xh, Th, th) - F(U, xh, Th, th)) / h for v = src (F(U, xh, Th, th) at
 * ws + oFxh; Uh is scratch); with the bounds condensed (E: their unknowns' directions,
 * kernel_cb.c; else NULL) v, Ft and F(U, xh, Th, th) are the GMRES unknowns' and rows' (N NG,
 * residual_g) and the direction is cb_expand(v). */
static void matvec(const double *U, double *ws, const layout_t *L, const double *xh, double Th,
                   double th, long N, const double *p, double h, const double *src, double *Uh,
                   double *Ft, const double *R, const double *E)
{
    long n = N * NW;
    const double *Fxh = ws + L->oFxh;
    double ih = 1.0 / h;
    if (E) {
        cb_perturb(E, src, U, h, Uh, N);
        residual_g(Uh, xh, Th, th, N, p, ws, L, Ft, Fxh, ih);
        return;
    }
    for (long i = 0; i < n; i++)
        Uh[i] = U[i] + h * src[i];
    residual(Uh, xh, Th, th, N, p, ws, L, Ft, R);
    for (long i = 0; i < n; i++)
        Ft[i] = (Ft[i] - Fxh[i]) * ih;
}

/* kmax GMRES iterations (modified Gram-Schmidt, Givens rotations) on A v = b (b at ws + ob,
 * A by matvec with the residuals R or the condensed bounds E) from x0; the result at
 * ws + onew.  V holds the Krylov basis (kcap + 1 rows of n), aux two scratch rows. */
static void gmres(const double *U, double *ws, double *V, double *aux, const layout_t *L,
                  const double *xh, double Th, double th, long N, const double *p, double h,
                  const double *x0, long kmax, const double *R, const double *E)
{
    long n = E ? N * NG : N * NW;
    double *b = ws + L->ob, *nw_ = ws + L->onew, *H = ws + L->oH, *cs = ws + L->ocs,
           *sn = ws + L->osn, *g = ws + L->og, *y = ws + L->oy;
    double *Uh = aux, *Ft = aux + N * NW;
    long k = kmax < n ? kmax : n;
    matvec(U, ws, L, xh, Th, th, N, p, h, x0, Uh, Ft, R, E);
    double beta = 0.0;
    for (long i = 0; i < n; i++) {
        double r = b[i] - Ft[i];
        V[i] = r;
        beta += r * r;
    }
    beta = sqrt(beta);
    for (long i = 0; i < n; i++)
        nw_[i] = x0[i];
    if (beta == 0.0)
        return;
    double ib = 1.0 / beta;
    for (long i = 0; i < n; i++)
        V[i] *= ib;
    for (long m = 0; m < k + 1; m++)
        g[m] = 0.0;
    g[0] = beta;
    long used = k;
    for (long j = 0; j < k; j++) {
        double *vj = V + j * n, *vn = V + (j + 1) * n;
        matvec(U, ws, L, xh, Th, th, N, p, h, vj, Uh, Ft, R, E);
        double hij = 0.0; /* modified Gram-Schmidt: H[m][j] = vn . v_m, then vn -= H[m][j] v_m */
        double av = 0.0;  /* ||A v_j||^2: the breakdown test's scale */
        for (long i = 0; i < n; i++) {
            vn[i] = Ft[i];
            hij += vn[i] * V[i];
            av += vn[i] * vn[i];
        }
        for (long m = 0; m < j + 1; m++) { /* each subtraction in one pass with the next product */
            const double *vm = V + m * n, *vq = vm + n; /* v_{m+1}; after v_j, vn itself */
            double acc = 0.0;
            H[m * k + j] = hij;
            for (long i = 0; i < n; i++) {
                vn[i] -= hij * vm[i];
                acc += vn[i] * vq[i];
            }
            hij = acc;
        }
        double nw = sqrt(hij); /* ||vn|| */
        H[(j + 1) * k + j] = nw;
        for (long m = 0; m < j; m++) { /* the previous rotations on column j, then a new one */
            double a = H[m * k + j], bb = H[(m + 1) * k + j];
            H[m * k + j] = cs[m] * a + sn[m] * bb;
            H[(m + 1) * k + j] = -sn[m] * a + cs[m] * bb;
        }
        double a = H[j * k + j], bb = H[(j + 1) * k + j];
        double den = sqrt(a * a + bb * bb);
        if (den == 0.0) {
            used = j;
            break;
        }
        cs[j] = a / den;
        sn[j] = bb / den;
        H[j * k + j] = den;
        H[(j + 1) * k + j] = 0.0;
        g[j + 1] = -sn[j] * g[j];
        g[j] = cs[j] * g[j];
        if (nw <= 1e-14 * sqrt(av)) { /* breakdown: the Krylov space holds the solution */
            used = j + 1;
            break;
        }
        double inw = 1.0 / nw;
        for (long i = 0; i < n; i++)
            vn[i] *= inw;
    }
    for (long m = used - 1; m >= 0; m--) { /* back substitution */
        double acc = g[m];
        for (long q = m + 1; q < used; q++)
            acc -= H[m * k + q] * y[q];
        y[m] = acc / H[m * k + m];
    }
    for (long m = 0; m < used; m++) {
        double ym = y[m];
        const double *vm = V + m * n;
        for (long i = 0; i < n; i++)
            nw_[i] += ym * vm[i];
    }
}

/* One real-time update of U, Udot at the state x; returns ||F|| before it (NaN or above the
 * bound: nothing changed). */
static double update_(double *U, double *Udot, const double *x, double t, double dt,
                      const double *p, const double *cfg, double *ws, double *V, double *aux,
                      const layout_t *L)
{
    long N = (long)cfg[7];
    double h = cfg[4];
    double *F = ws + L->oF, *Fxh = ws + L->oFxh, *b = ws + L->ob, *nw_ = ws + L->onew,
           *xdot = ws + L->oxdot, *xh = ws + L->oxh;
    long n = N * NW;
    double T = horizon_at(t, cfg);
    double Th = horizon_at(t + h, cfg);
    prob_f(x, U, p, t, xdot);
    for (long j = 0; j < NX; j++)
        xh[j] = x[j] + h * xdot[j];
    residual(U, x, T, t, N, p, ws, L, F, NULL);
    double nf = 0.0;
    for (long i = 0; i < n; i++)
        nf += F[i] * F[i];
    nf = sqrt(nf);
    if (!(nf <= cfg[6]))
        return nf;
    residual(U, xh, Th, t + h, N, p, ws, L, Fxh, NULL);
    double ih = 1.0 / h;
    double c = ih - cfg[3];
    for (long i = 0; i < n; i++)
        b[i] = c * F[i] - Fxh[i] * ih;
    gmres(U, ws, V, aux, L, xh, Th, t + h, N, p, h, Udot, (long)cfg[5], NULL, NULL);
    for (long i = 0; i < n; i++) {
        Udot[i] = nw_[i];
        U[i] += dt * nw_[i];
    }
    if (PROJECT)
        prob_project(U, n);
    return nf;
}

/* Floats of mem for N steps and Krylov dimensions up to kcap. */
long gnc_memory_size(long N, long kcap)
{
    return 9 + NP + 2 * N * NW + layout(N, kcap).end;
}

/* The problem's sizes: NX, NU, NW, NP, PROJECT, NQ (checked by the loader). */
void gnc_sizes(long *out)
{
    out[0] = NX;
    out[1] = NU;
    out[2] = NW;
    out[3] = NP;
    out[4] = PROJECT;
    out[5] = NQ;
}

/* residual of U (any unknowns, N NW) at x and the time t for the horizon length T into F
 * (N NW). */
void gnc_residual_into(double *mem, const double *U, const double *x, double T, double t,
                       double *F)
{
    mem_t m = unpack(mem);
    layout_t L = layout(m.N, (long)m.cfg[8]);
    residual(U, x, T, t, m.N, m.p, m.ws, &L, F, NULL);
}

/* One real-time update in place (U, Udot in mem) at the state x; returns ||F|| before it.  If
 * that is NaN or above the bound nothing is changed (the caller raises). */
double gnc_update(double *mem, double *VA, long varows, const double *x, double t, double dt)
{
    mem_t m = unpack(mem);
    layout_t L = layout(m.N, (long)m.cfg[8]);
    long n = m.N * NW;
    double *aux = VA + (varows - 2) * n;
    return update_(m.U, m.Udot, x, t, dt, m.p, m.cfg, m.ws, VA, aux, &L);
}

/* X[k + 1] from X[k] at the time t: the problem's own f over dt with the input held at
 * clip(plant[0] u_j, plant[1 + 2j], plant[2 + 2j]), by classical RK4 (plant[1 + 2 NU] = 0) or
 * one forward-Euler step (1). */
static void plant_step(double *X, long k, const double *u, double t, double dt,
                       const double *p, const double *plant, double *ws, const layout_t *L)
{
    double *xt = ws + L->oxt, *kk = ws + L->ok, *w = ws + L->ow;
    const double *xk = X + k * NX;
    double *x1 = X + (k + 1) * NX;
    for (long j = 0; j < NW; j++)
        w[j] = 0.0;
    for (long j = 0; j < NU; j++) { /* as Python's min(max(v, lo), hi) */
        double v = plant[0] * u[j], lo = plant[1 + 2 * j], hi = plant[2 + 2 * j];
        v = lo > v ? lo : v;
        w[j] = hi < v ? hi : v;
    }
    if (plant[1 + 2 * NU] == 1.0) {
        prob_f(xk, w, p, t, kk);
        for (long j = 0; j < NX; j++)
            x1[j] = xk[j] + dt * kk[j];
        return;
    }
    for (long j = 0; j < NX; j++)
        xt[j] = xk[j];
    for (int s = 0; s < 4; s++) {
        prob_f(xt, w, p, s == 0 ? t : (s == 3 ? t + dt : t + 0.5 * dt), kk + s * NX);
        if (s < 3) {
            double c = s == 2 ? dt : 0.5 * dt;
            for (long j = 0; j < NX; j++)
                xt[j] = xk[j] + c * kk[s * NX + j];
        }
    }
    for (long j = 0; j < NX; j++)
        x1[j] = xk[j] + dt / 6.0 * (kk[j] + 2.0 * kk[NX + j] + 2.0 * kk[2 * NX + j]
                                    + kk[3 * NX + j]);
}

/* Closed loop from step k0 to k1 (X: rows x NX, Ucmd: rows x NU, row-major): record the
 * commanded first input Ucmd[k], update (||F|| into NF[k]), then one plant step.  Returns the
 * first step whose ||F|| is NaN or above the bound (-1: none). */
long gnc_closed_loop(double *mem, double *VA, long varows, double *X, double *Ucmd, double *NF,
                     long k0, long k1, double dt, const double *plant)
{
    mem_t m = unpack(mem);
    layout_t L = layout(m.N, (long)m.cfg[8]);
    long n = m.N * NW;
    double *aux = VA + (varows - 2) * n;
    for (long k = k0; k < k1; k++) {
        for (long j = 0; j < NU; j++)
            Ucmd[k * NU + j] = m.U[j];
        double nf = update_(m.U, m.Udot, X + k * NX, (double)k * dt, dt, m.p, m.cfg, m.ws, VA,
                            aux, &L);
        NF[k] = nf;
        if (!(nf <= m.cfg[6]))
            return k;
        plant_step(X, k, Ucmd + k * NU, (double)k * dt, dt, m.p, plant, m.ws, &L);
    }
    return -1;
}

/* Stabilized continuation in the horizon length at the frozen state x and time 0, from
 * T = 1e-12 (U solved there) to T_target in steps steps, dU/dT by inner GMRES iterations per
 * step so that dF/dT = -(steps / T_target) F; U (N NW) in place (as
 * gncrepro.rhc.cgmres.CGMRES.continuation_in_horizon).  Returns 0, or -1 if out of memory. */
long gnc_continuation(double *mem, double *VA, long varows, double *U, const double *x,
                      double T_target, long steps, long inner)
{
    mem_t m = unpack(mem);
    long N = m.N;
    double h = m.cfg[4];
    layout_t L = layout(N, (long)m.cfg[8]);
    double *ws = m.ws, *F = ws + L.oF, *Fxh = ws + L.oFxh, *b = ws + L.ob, *nw_ = ws + L.onew;
    long n = N * NW;
    double *aux = VA + (varows - 2) * n;
    double *Udot = calloc((size_t)n, sizeof(double));
    if (!Udot)
        return -1;
    double dT = T_target / (double)steps;
    double zT = 1.0 / dT;
    double T = 1e-12;
    long kc = (long)m.cfg[8];
    long k = inner < n ? inner : n;
    k = k < kc ? k : kc;
    for (long s = 0; s < steps; s++) {
        residual(U, x, T, 0.0, N, m.p, ws, &L, F, NULL);
        residual(U, x, T + h, 0.0, N, m.p, ws, &L, Fxh, NULL);
        for (long i = 0; i < n; i++)
            b[i] = -zT * F[i] - (Fxh[i] - F[i]) / h;
        gmres(U, ws, VA, aux, &L, x, T + h, 0.0, N, m.p, h, Udot, k, NULL, NULL);
        for (long i = 0; i < n; i++) {
            Udot[i] = nw_[i];
            U[i] += dT * nw_[i];
        }
        T += dT;
    }
    free(Udot);
    return 0;
}
