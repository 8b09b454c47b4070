"""The stance kernel's C driver, a template that :func:`rslip.kernel.source` fills (the @-delimited
fields) from the model's generated functions and the DOP853 tableau of :mod:`rslip.dop853`.

Kept as a Python string so that it installs with the package like any module.
"""

TEMPLATE = r"""/* rslip stance kernel: whole strides of many lanes in one call (template; rslip/kernel.py fills
   the @-delimited fields from the model's generated functions and the DOP853 tableau in rslip/dop853.py).

   A call takes cells from a queue shared by all threads (an atomic counter) and runs a block of
   W lanes: every iteration advances every active lane by one DOP853 trial step (stage evaluations
   vectorised over lanes, structure of arrays), then each lane is checked on its own: step
   control as scipy's DOP853, the failure rules of rslip/accurate.py in its order, lift-off located
   by a root-find on the step's 7th-order dense output, ballistic flight, and either the next
   stride in place or a new cell from the queue. It returns when the queue is empty and every
   lane has finished. Units are those of the parameters; angles in rad. */
#include <math.h>
#include <string.h>

@MATH_DECLS@

#define NX @NX@
#define NQ @NQ@
#define NL @NL@
#define W @W@
#define VEC 8

enum { ST_OK = @ST_OK@, ST_TENSION = @ST_TENSION@, ST_SINGULAR = @ST_SINGULAR@, ST_NO_LIFTOFF = @ST_NO_LIFTOFF@,
       ST_BACKWARD = @ST_BACKWARD@, ST_APEX = @ST_APEX@ };

/* cfg: the run's settings, in this order */
enum { C_RTOL, C_ATOL, C_H0, C_HMAX, C_TMAX, C_MINSTEP, C_LEGEPS, C_MAXRATE, C_G, C_TENSION, C_ESCALE, C_NCFG };

@FUNCTIONS@

typedef struct {
  double c_ode[ODE_NC], c_guard[GUARD_NC], c_leg[LEG_GUARD_NC], c_com[COM_NC], c_energy[ENERGY_NC],
         c_contact[CONTACT_NC], c_td[TD_NC], c_htd[HTD_NC];
} hoisted;

/* one touchdown: fills the lane's state or returns the failure code (-1 when it starts) */
static int start_stride(const double* p, const hoisted* hc, const double* cfg, double v, double alpha, double beta,
                        double* x0, double* f0, double* g0, double* e0, double* xc0) {
  double in_v[1] = {v}, in_a[1] = {alpha}, in_b[1] = {beta}, gr[2], leg[NL], e[1], maxq = 0.0;
  int i, finite = 1;
  td(in_v, in_a, in_b, p, hc->c_td, x0);
  guard(x0, p, hc->c_guard, gr, gr + 1);
  for (i = NQ; i < NX; ++i) maxq = fmax(maxq, fabs(x0[i]));
  if (gr[1] > cfg[C_TENSION] * fmax(1.0, maxq)) return ST_TENSION;
  leg_guard(x0, p, hc->c_leg, leg);
  for (i = 0; i < NL; ++i) if (leg[i] <= cfg[C_LEGEPS]) return ST_SINGULAR;
  ode(x0, p, hc->c_ode, f0);
  for (i = 0; i < NX; ++i) finite &= isfinite(x0[i]) && isfinite(f0[i]);
  if (!finite || !(maxq <= cfg[C_MAXRATE])) return ST_SINGULAR;
  *g0 = gr[0];
  energy(x0, p, hc->c_energy, e);
  *e0 = e[0];
  contact(x0, p, hc->c_contact, xc0);
  return -1;
}

static double min_leg(const double* x, const double* p, const hoisted* hc) {
  double leg[NL], m;
  int i;
  leg_guard(x, p, hc->c_leg, leg);
  m = leg[0];
  for (i = 1; i < NL; ++i) m = fmin(m, leg[i]);
  return m;
}

/* the 7th-order interpolant of one step at s in [0, 1] (F: 7 x NX coefficients) */
static void interp(const double F[7][NX], const double* y0, double s, double* y) {
  int i, j;
  for (i = 0; i < NX; ++i) {
    double acc = 0.0;
    for (j = 6; j >= 0; --j) {
      acc += F[j][i];
      acc *= ((6 - j) % 2 == 0) ? s : 1.0 - s;
    }
    y[i] = acc + y0[i];
  }
}

/* one DOP853 step of one lane, from y0 (with f0 = f(y0)) over h */
@RESTEP@

/* per-lane state, structure of arrays */
typedef struct {
  double X[NX][W], XN[NX][W], K[13][NX][W];
  double HS[W], H[W], T[W], G[W], GN[W], LEGN[W], ERR[W], E0[W], XC[W], HTD[W];
  long long cell[W];
  int rejected[W];
} block;

static void copy_lane(block* b, int to, int from) {
  int i, s;
  for (i = 0; i < NX; ++i) {
    b->X[i][to] = b->X[i][from];
    for (s = 0; s < 13; ++s) b->K[s][i][to] = b->K[s][i][from];
  }
  b->H[to] = b->H[from]; b->T[to] = b->T[from]; b->G[to] = b->G[from]; b->E0[to] = b->E0[from];
  b->XC[to] = b->XC[from]; b->HTD[to] = b->HTD[from]; b->cell[to] = b->cell[from];
  b->rejected[to] = b->rejected[from];
}

/* the trial step of lanes [0, nv): stages, new state, error norm, guards at the new state */
static void trial_steps(block* restrict b, int nv, const double* restrict p, const hoisted* restrict hc,
                        double rtol, double atol) {
  @STAGES@
}

int @NAME@_run(long long n, const double* v, const double* alpha0, const double* beta, const double* p,
               const double* cfg, long long cap, long long* next,
               long long* steps, long long* status, double* alpha_next, double* stance_time,
               double* flight_time, double* liftoff, double* energy_err, double* alpha_last,
               long long* counters) {
  block b;  /* about 60 x NX x W doubles, on this thread's stack */
  hoisted hc;
  int nact = 0, k, i, s;
  long long stances = 0, trials = 0, accepted = 0, locates = 0, evals = 0;
  const double rtol = cfg[C_RTOL], atol = cfg[C_ATOL], g = cfg[C_G];
  ode_hoist(p, hc.c_ode); guard_hoist(p, hc.c_guard); leg_guard_hoist(p, hc.c_leg); com_hoist(p, hc.c_com);
  energy_hoist(p, hc.c_energy); contact_hoist(p, hc.c_contact); td_hoist(p, hc.c_td); htd_hoist(p, hc.c_htd);
  int queue_open = 1;
  for (;;) {
    /* fill free lanes from the queue; a cell whose touchdown fails is finished at once */
    while (queue_open && nact < W) {
      long long c = __atomic_fetch_add(next, 1, __ATOMIC_RELAXED);
      if (c >= n) { queue_open = 0; break; }
      double x0[NX], f0[NX], g0, e0, xc0, in_b[1] = {beta[c]}, z[1];
      int st = start_stride(p, &hc, cfg, v[c], alpha_last[c], beta[c], x0, f0, &g0, &e0, &xc0);
      ++evals;
      if (st >= 0) { status[c] = st; continue; }
      htd(in_b, p, hc.c_htd, z);
      k = nact++;
      for (i = 0; i < NX; ++i) { b.X[i][k] = x0[i]; b.K[0][i][k] = f0[i]; }
      b.H[k] = cfg[C_H0]; b.T[k] = 0.0; b.G[k] = g0; b.E0[k] = e0; b.XC[k] = xc0; b.HTD[k] = z[0];
      b.cell[k] = c; b.rejected[k] = 0;
      ++stances;
    }
    if (nact == 0) break;
    /* lanes [nact, nv) repeat lane 0 (whole vectors only: every lane takes the same code path) */
    int nv = (nact + VEC - 1) / VEC * VEC;
    if (nv > W) nv = W;
    for (k = nact; k < nv; ++k) copy_lane(&b, k, 0);
    for (k = 0; k < nv; ++k) b.HS[k] = fmin(b.H[k], cfg[C_TMAX] - b.T[k]);
    trial_steps(&b, nv, p, &hc, rtol, atol);
    trials += nact;
    evals += 12LL * nact;
    for (k = 0; k < nact;) {
      const double hs = b.HS[k], err = b.ERR[k];
      const long long c = b.cell[k];
      int done = -1;  /* >= 0: the lane's stride ended with this status */
      int restart = 0;
      if (isfinite(err) && err < 1.0) {
        double factor = err == 0.0 ? @MAX_FACTOR@ : fmin(@MAX_FACTOR@, @SAFETY@ * pow(err, @ERROR_EXPONENT@));
        double maxq = 0.0;
        int finite = 1;
        if (b.rejected[k]) factor = fmin(1.0, factor);
        ++accepted;
        for (i = 0; i < NX; ++i) finite &= isfinite(b.XN[i][k]);
        for (i = NQ; i < NX; ++i) maxq = fmax(maxq, fabs(b.XN[i][k]));
        const double t_old = b.T[k];
        b.T[k] = t_old + hs;
        if (hs < cfg[C_MINSTEP]) done = ST_SINGULAR;  /* a stall at a singular leg */
        else if (b.G[k] < 0.0 && b.GN[k] >= 0.0) {
          /* lift-off inside the step: root of the guard on the dense output */
          double y0[NX], yn[NX], K[16][NX], F[7][NX], ys[NX], gr[2];
          for (i = 0; i < NX; ++i) {
            y0[i] = b.X[i][k]; yn[i] = b.XN[i][k];
            for (s = 0; s < 13; ++s) K[s][i] = b.K[s][i][k];
          }
          @EXTRA_STAGES@
          for (i = 0; i < NX; ++i) {
            const double dy = yn[i] - y0[i];
            F[0][i] = dy; F[1][i] = hs * K[0][i] - dy; F[2][i] = 2.0 * dy - hs * (K[12][i] + K[0][i]);
            @DENSE_D@
          }
          evals += 3; ++locates;
          double a = 0.0, fa = b.G[k], bb = 1.0, fb = b.GN[k];
          int side = 0, it;
          for (it = 0; it < 200; ++it) {
            double sm = (a * fb - bb * fa) / (fb - fa);
            if (!(sm > a && sm < bb)) sm = 0.5 * (a + bb);
            interp((const double (*)[NX])F, y0, sm, ys);
            guard(ys, p, hc.c_guard, gr, gr + 1);
            if (gr[0] == 0.0) { a = bb = sm; break; }
            if (gr[0] < 0.0) { a = sm; fa = gr[0]; if (side == -1) fb *= 0.5; side = -1; }
            else { bb = sm; fb = gr[0]; if (side == 1) fa *= 0.5; side = 1; }
            if ((bb - a) * hs <= 1e-15 + 8.9e-16 * fabs(t_old + sm * hs)) break;
          }
          /* the interpolant is less accurate than the step (measured: 1.7e-9 relative energy error
             inside a step whose ends have 4e-11 at 1e-10): re-step to the root from the step's
             start, Newton on the step length with the guard rate, kept inside the bracket */
          double lo = 0.0, hi = hs, tau = bb * hs;
          for (it = 0; it < 12; ++it) {
            double mq = 0.0;
            restep(y0, K[0], tau, p, &hc, ys);
            evals += 11;
            guard(ys, p, hc.c_guard, gr, gr + 1);
            for (i = 0; i < NX; ++i) mq = fmax(mq, fabs(ys[i]));
            if (fabs(gr[0]) <= 1e-15 * (1.0 + mq) || hi - lo <= 4e-16 * (1.0 + tau)) break;
            if (gr[0] < 0.0) lo = tau; else hi = tau;
            double tn = tau - gr[0] / gr[1];
            tau = (tn > lo && tn < hi) ? tn : 0.5 * (lo + hi);
          }
          const double t_lo = t_old + tau;
          double mq = 0.0;
          int fin = 1;
          for (i = 0; i < NX; ++i) fin &= isfinite(ys[i]);
          for (i = NQ; i < NX; ++i) mq = fmax(mq, fabs(ys[i]));
          /* judged at the lift-off (the step's end lies beyond it): the leg guard wins */
          if (!fin || min_leg(ys, p, &hc) <= cfg[C_LEGEPS] || mq > cfg[C_MAXRATE]) done = ST_SINGULAR;
          else {
            double pos[2], vel[2], e[1];
            com(ys, p, hc.c_com, pos, vel);
            const double z = pos[1], xd = vel[0], zd = vel[1], h_td = b.HTD[k];
            const double apex = z + fmax(zd, 0.0) * fmax(zd, 0.0) / (2.0 * g);
            double t_f = NAN, a_next = NAN;
            int st = ST_OK;
            if (xd <= 0.0) st = ST_BACKWARD;
            else if (!(apex > h_td)) st = ST_APEX;
            else {
              const double zd_td = -sqrt(fmax(zd * zd + 2.0 * g * (z - h_td), 0.0));
              t_f = (zd - zd_td) / g;
              a_next = atan2(-zd_td, xd);
              if (!(a_next >= 0.0 && a_next <= 1.5707963267948966)) { st = ST_BACKWARD; t_f = a_next = NAN; }
            }
            if (steps[c] == 0) {
              energy(ys, p, hc.c_energy, e);
              stance_time[c] = t_lo; flight_time[c] = t_f; alpha_next[c] = a_next;
              liftoff[4 * c] = pos[0] - b.XC[k]; liftoff[4 * c + 1] = z; liftoff[4 * c + 2] = xd;
              liftoff[4 * c + 3] = zd;
              energy_err[c] = fabs(e[0] - b.E0[k]) / cfg[C_ESCALE];  /* m g l: no potential's zero */
            }
            if (st != ST_OK) done = st;
            else {
              steps[c] += 1;
              alpha_last[c] = a_next;
              if (steps[c] >= cap) done = ST_OK;
              else restart = 1;
            }
          }
        } else if (!finite || b.LEGN[k] <= cfg[C_LEGEPS] || maxq > cfg[C_MAXRATE]) done = ST_SINGULAR;
        else if (b.T[k] >= cfg[C_TMAX]) done = ST_NO_LIFTOFF;
        else {
          for (i = 0; i < NX; ++i) { b.X[i][k] = b.XN[i][k]; b.K[0][i][k] = b.K[12][i][k]; }
          b.G[k] = b.GN[k];
          b.H[k] = fmin(hs * factor, cfg[C_HMAX]);
          b.rejected[k] = 0;
        }
      } else {
        /* rejected (or a non-finite trial: shrink the step as scipy does) */
        const double factor = isfinite(err) ? fmax(@MIN_FACTOR@, @SAFETY@ * pow(err, @ERROR_EXPONENT@)) : @MIN_FACTOR@;
        b.H[k] = hs * factor;
        b.rejected[k] = 1;
        if (!(b.H[k] >= cfg[C_MINSTEP])) done = ST_SINGULAR;
      }
      if (restart) {
        double x0[NX], f0[NX], g0, e0, xc0;
        int st = start_stride(p, &hc, cfg, v[c], alpha_last[c], beta[c], x0, f0, &g0, &e0, &xc0);
        ++evals;
        if (st >= 0) done = st;
        else {
          for (i = 0; i < NX; ++i) { b.X[i][k] = x0[i]; b.K[0][i][k] = f0[i]; }
          b.H[k] = cfg[C_H0]; b.T[k] = 0.0; b.G[k] = g0; b.E0[k] = e0; b.XC[k] = xc0; b.rejected[k] = 0;
          ++stances;
        }
      }
      if (done >= 0) {
        status[c] = done;
        /* keep the lanes compact: the last active lane moves here (its trial step too) */
        --nact;
        if (k != nact) {
          copy_lane(&b, k, nact);
          for (i = 0; i < NX; ++i) b.XN[i][k] = b.XN[i][nact];
          b.HS[k] = b.HS[nact]; b.ERR[k] = b.ERR[nact]; b.GN[k] = b.GN[nact]; b.LEGN[k] = b.LEGN[nact];
        }
        continue;  /* lane k now holds the moved lane: examine it */
      }
      ++k;
    }
  }
  counters[0] += stances; counters[1] += trials; counters[2] += accepted; counters[3] += locates;
  counters[4] += evals;
  return 0;
}
"""
