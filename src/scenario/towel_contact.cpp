#include "scenario/towel_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <immintrin.h>

namespace sticky::scenario {

namespace {

// Adds force F (N, world) acting at `arm` (m, world, from the body's centre of mass)
// to a body's wrench w (force, then torque arm x F; 6 values).
inline void addWrench(double* w, const double arm[3], const double F[3]) {
  for (int a = 0; a < 3; ++a) w[a] += F[a];
  w[3] += arm[1] * F[2] - arm[2] * F[1];
  w[4] += arm[2] * F[0] - arm[0] * F[2];
  w[5] += arm[0] * F[1] - arm[1] * F[0];
}

constexpr int kMaxContacts = 6;  // per particle; more (a particle in a crevice) are ignored
constexpr int kChunk = 16;       // particles per broad-phase chunk

// Distance and outward normal in the geom's own frame for point q (geom frame).
double localDistance(int type, const double* size, const double q[3], double n[3]) {
  auto ball = [&](double x, double y, double z, double r) {
    const double l = std::sqrt(x * x + y * y + z * z);
    if (l > 1e-12) {
      n[0] = x / l, n[1] = y / l, n[2] = z / l;
    } else {
      n[0] = 0, n[1] = 0, n[2] = 1;
    }
    return l - r;
  };
  switch (type) {
    case mjGEOM_PLANE:
      n[0] = 0, n[1] = 0, n[2] = 1;
      return q[2];
    case mjGEOM_SPHERE:
      return ball(q[0], q[1], q[2], size[0]);
    case mjGEOM_CAPSULE: {
      const double z = std::clamp(q[2], -size[1], size[1]);
      return ball(q[0], q[1], q[2] - z, size[0]);
    }
    case mjGEOM_CYLINDER: {
      const double rho = std::hypot(q[0], q[1]);
      const double ex = rho > 1e-12 ? q[0] / rho : 1.0, ey = rho > 1e-12 ? q[1] / rho : 0.0;
      const double sz = q[2] >= 0 ? 1.0 : -1.0;
      const double dr = rho - size[0], dz = std::fabs(q[2]) - size[1];
      if (dr > 0 && dz > 0) return ball(dr * ex, dr * ey, dz * sz, 0.0);  // rim
      if (dr >= dz) {
        n[0] = ex, n[1] = ey, n[2] = 0;
        return dr;
      }
      n[0] = 0, n[1] = 0, n[2] = sz;
      return dz;
    }
    case mjGEOM_HFIELD:
      n[0] = 0, n[1] = 0, n[2] = 1;
      return std::numeric_limits<double>::infinity();
    default: {  // box; ellipsoid and mesh as their box
      double v[3], dmax = -1e300;
      int kmax = 0;
      bool outside = false;
      for (int k = 0; k < 3; ++k) {
        const double dk = std::fabs(q[k]) - size[k];
        const double s = q[k] >= 0 ? 1.0 : -1.0;
        v[k] = dk > 0 ? dk * s : 0.0;
        outside = outside || dk > 0;
        if (dk > dmax) dmax = dk, kmax = k;
      }
      if (outside) return ball(v[0], v[1], v[2], 0.0);
      n[0] = n[1] = n[2] = 0;
      n[kmax] = q[kmax] >= 0 ? 1.0 : -1.0;
      return dmax;
    }
  }
}

// One contact of one particle during the solve.
struct Contact {
  int slot = 0;         // index into the model's geom arrays
  double n[3];          // outward normal of the geom, world
  double dn = 0;        // normal correction applied, m (>= 0)
  double dq = 0;        // of it, taken back off the velocity (x_prev moved along n), m
  double t[3]{0, 0, 0};  // accumulated tangential correction, m
  double u[3]{0, 0, 0};  // the geom surface's velocity at the contact, world, m/s
  double limit = 0;     // mu · dn
  bool stick = false;
};


// Gauss-Seidel over a particle's contacts, accumulated corrections clamped to each
// contact's limit. Exact for one contact; for several it converges in about
// limit / slip passes, so it serves only contacts whose normals disagree.
void frictionPasses(Contact* c, int nc, double p[3], const double q[3], double h_s, int passes) {
  for (int pass = 0; pass < passes; ++pass) {
    for (int j = 0; j < nc; ++j) {
      Contact& k = c[j];
      double rel[3];
      for (int a = 0; a < 3; ++a) rel[a] = p[a] - q[a] - k.u[a] * h_s;
      const double rn = rel[0] * k.n[0] + rel[1] * k.n[1] + rel[2] * k.n[2];
      double want[3], w2 = 0;
      for (int a = 0; a < 3; ++a) {
        want[a] = k.t[a] - (rel[a] - rn * k.n[a]);  // cancels all relative slip
        w2 += want[a] * want[a];
      }
      const double w = std::sqrt(w2);
      const double scale = w > k.limit ? k.limit / w : 1.0;
      k.stick = w <= k.limit;
      for (int a = 0; a < 3; ++a) {
        const double t = want[a] * scale;
        p[a] += t - k.t[a];
        k.t[a] = t;
      }
    }
  }
}

// Friction of one particle's contacts: tangential corrections t_k, |t_k| <= limit_k,
// with the particle at x = p + sum t_k and each contact either sticking (no slip
// relative to its geom, x = g_k) or sliding with t_k = -limit_k (x - g_k)/|x - g_k|.
// That is the minimum of |x - p|^2/2 + sum limit_k |x - g_k| over x in the tangent
// plane. When all normals are parallel (a squeeze: fingertip on a towel on the
// table, a pinch between two tips) it is solved exactly by trying "stick at g_k" for
// each k (the contact with the larger limit wins a squeeze at once, where passes
// would take limit / slip of them); otherwise, or if no contact sticks, passes.
void solveFriction(Contact* c, int nc, double p[3], const double q[3], double h_s, int passes) {
  if (nc == 1) {  // one pass is exact
    frictionPasses(c, nc, p, q, h_s, 1);
    return;
  }
  bool parallel = true;
  for (int j = 1; j < nc && parallel; ++j)
    parallel = std::fabs(c[j].n[0] * c[0].n[0] + c[j].n[1] * c[0].n[1] + c[j].n[2] * c[0].n[2]) > 0.999;
  if (!parallel) {
    frictionPasses(c, nc, p, q, h_s, passes);
    return;
  }
  const double* n = c[0].n;
  auto tangential = [&](double v[3]) {
    const double vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
    for (int a = 0; a < 3; ++a) v[a] -= vn * n[a];
  };
  double g[kMaxContacts][3];  // where the particle has no slip relative to contact k
  for (int j = 0; j < nc; ++j) {
    double rel[3];
    for (int a = 0; a < 3; ++a) rel[a] = p[a] - q[a] - c[j].u[a] * h_s;
    tangential(rel);
    for (int a = 0; a < 3; ++a) g[j][a] = p[a] - rel[a];
  }
  constexpr double kSame = 1e-12;  // m: two contacts with the same target stick together
  for (int k = 0; k < nc; ++k) {
    // Candidate x = g_k: the others that differ slide towards it; the rest must come
    // from the contacts sticking at g_k, within their pooled limit.
    double need[3];  // sum of the sticking contacts' corrections
    for (int a = 0; a < 3; ++a) need[a] = g[k][a] - p[a];
    tangential(need);
    double pool = 0;
    for (int j = 0; j < nc; ++j) {
      double dgj[3] = {g[k][0] - g[j][0], g[k][1] - g[j][1], g[k][2] - g[j][2]};
      const double l = std::sqrt(dgj[0] * dgj[0] + dgj[1] * dgj[1] + dgj[2] * dgj[2]);
      if (l <= kSame) {
        pool += c[j].limit;
        continue;
      }
      for (int a = 0; a < 3; ++a) need[a] += c[j].limit * dgj[a] / l;  // minus its t_j
    }
    const double need_len = std::sqrt(need[0] * need[0] + need[1] * need[1] + need[2] * need[2]);
    if (need_len > pool) continue;
    for (int j = 0; j < nc; ++j) {
      double dgj[3] = {g[k][0] - g[j][0], g[k][1] - g[j][1], g[k][2] - g[j][2]};
      const double l = std::sqrt(dgj[0] * dgj[0] + dgj[1] * dgj[1] + dgj[2] * dgj[2]);
      if (l <= kSame) {  // sticking: its share of need, by limit
        const double share = pool > 0 ? c[j].limit / pool : 0.0;
        for (int a = 0; a < 3; ++a) c[j].t[a] = need[a] * share;
        c[j].stick = true;
      } else {
        for (int a = 0; a < 3; ++a) c[j].t[a] = -c[j].limit * dgj[a] / l;
        c[j].stick = false;
      }
    }
    for (int a = 0; a < 3; ++a) p[a] = g[k][a];  // p + sum t_j (g_k - p is tangential)
    return;
  }
  frictionPasses(c, nc, p, q, h_s, passes);  // every contact slides
}

// Steps 2-4 for a particle whose one contact is with a static geom (the towel lying
// on the table, most particles in most steps): the general path's operations in its
// order with the geom's surface at rest (u = 0, so p - q - u h is p - q exactly) and
// nothing to share or to squeeze, so bit for bit what the general path gives, without
// its loops over contacts.
void restOnStatic(const TowelContactModel& tm, TowelContactState& ts, const mjData* d, Contact& k, int i,
                  double mass, double p[3], double q[3], const double p0[3], float* x, float* xp, double h_s) {
  const double r = tm.radius_m;
  const double* n = k.n;
  // 2. normal (a lone contact's push reaches the convex surface: no second push)
  for (int a = 0; a < 3; ++a) p[a] += 0.0 + k.dn * n[a];
  // 2c. inelastic
  double v0 = 0, v1 = 0;
  for (int a = 0; a < 3; ++a) {
    v0 += (p0[a] - q[a]) * n[a];
    v1 += (p[a] - q[a]) * n[a];
  }
  const double take = std::clamp(v1 - std::max(v0, 0.0), 0.0, k.dn);
  for (int a = 0; a < 3; ++a) q[a] += take * n[a];
  k.dq = take;
  // 3. friction: one pass is exact for one contact
  k.limit = tm.mu[static_cast<size_t>(k.slot)] * std::max(0.0, k.dn - k.dq);
  double rel[3];
  for (int a = 0; a < 3; ++a) rel[a] = p[a] - q[a];
  const double rn = rel[0] * n[0] + rel[1] * n[1] + rel[2] * n[2];
  double want[3], w2 = 0;
  for (int a = 0; a < 3; ++a) {
    want[a] = 0.0 - (rel[a] - rn * n[a]);
    w2 += want[a] * want[a];
  }
  const double wl = std::sqrt(w2);
  const double scale = wl > k.limit ? k.limit / wl : 1.0;
  k.stick = wl <= k.limit;
  double t[3];
  for (int a = 0; a < 3; ++a) {
    t[a] = want[a] * scale;
    p[a] += t[a] - 0.0;
    t[a] += 0.0;  // the tangential account from step 2b: none
  }
  // 4. store and the impulse (the rounding of the store to this, the only contact)
  double J[3];
  for (int a = 0; a < 3; ++a) {
    const float before = x[3 * i + a], before_prev = xp[3 * i + a];
    x[3 * i + a] = static_cast<float>(p[a]);
    xp[3 * i + a] = static_cast<float>(q[a]);
    const double moved = (static_cast<double>(x[3 * i + a]) - before) - (static_cast<double>(xp[3 * i + a]) - before_prev);
    const double dx = (k.dn - k.dq) * n[a] + t[a];
    const double sum = 0.0 + dx;
    J[a] = mass * (dx + (moved - sum)) / h_s;
    ts.particle_impulse[static_cast<size_t>(a)] += J[a];
    ts.body_impulse[static_cast<size_t>(a)] -= J[a];
  }
  const int b = tm.body[static_cast<size_t>(k.slot)];
  const double* com = d->xipos + 3 * b;
  const double arm[3] = {p[0] - r * n[0] - com[0], p[1] - r * n[1] - com[1], p[2] - r * n[2] - com[2]};
  const double F[3] = {-J[0] / h_s, -J[1] / h_s, -J[2] / h_s};
  addWrench(ts.body_wrench.data() + 6 * b, arm, F);
  if (tm.tip[static_cast<size_t>(k.slot)] && k.stick && k.dn > k.dq) ts.tip_stick[static_cast<size_t>(i)] = 1;
  ts.contacts += 1;
  ts.sticking += ts.tip_stick[static_cast<size_t>(i)];
}

// Four particles against one static, unrotated box (the table): the vector path.
// Lanes outside the bounding spheres of the chunk's other candidates (`others`, none a
// plane) and whose one contact is the box's top face (the particle above the face or sunk
// into it, within its x and y extent) get steps 1c-4 of restOnStatic, operation by
// operation in double lanes (AVX: correctly rounded like the scalar ones; no fused
// multiply-add, this file is built without), so the same bits; the caller stores
// them and adds their impulses in particle order. Other lanes: -1 no contact (the
// general path would find none), 0 for the general path.
struct Box4 {
  int lane[4];
  float x[3][4], xp[3][4];        // positions to store
  double J[3][4], F[3][4], tq[3][4];  // impulse on the particle, force and torque on the body
};

__attribute__((target("avx"))) inline __m256d stdMax(__m256d a, __m256d b) {  // std::max: a < b ? b : a
  return _mm256_blendv_pd(a, b, _mm256_cmp_pd(a, b, _CMP_LT_OQ));
}

__attribute__((target("avx"))) void restOnBox4(const TowelContactModel& tm, const mjModel* m, const mjData* d,
                                               int slot, const std::vector<int>& others,
                                               const cloth::ClothModel& cm, const cloth::ClothState& cs, int i,
                                               double h_s, Box4& out) {
  const int g = tm.geom[static_cast<size_t>(slot)];
  const double r = tm.radius_m;
  const double* gc = d->geom_xpos + 3 * g;
  const double* size = m->geom_size + 3 * g;
  const double rb = m->geom_rbound[g] + r;
  alignas(32) double P[3][4], Q[3][4], inv[4];
  int general = 0;  // lanes the general path takes whatever the geometry
  for (int l = 0; l < 4; ++l) {
    const float inv_m = cm.inv_mass[static_cast<size_t>(i + l)];
    if (!(inv_m > 0) || cs.n_stuck[static_cast<size_t>(i + l)] > 0) general |= 1 << l;
    inv[l] = inv_m;
    for (int a = 0; a < 3; ++a) {
      P[a][l] = cs.x[3 * static_cast<size_t>(i + l) + a];
      Q[a][l] = cs.x_prev[3 * static_cast<size_t>(i + l) + a];
    }
  }
  for (int o : others) {  // the general path's bounding-sphere test for the other candidates
    if (o == slot) continue;
    const int go = tm.geom[static_cast<size_t>(o)];
    const double* oc = d->geom_xpos + 3 * go;
    const double rbo = m->geom_rbound[go] + r;
    __m256d e2 = _mm256_setzero_pd();
    for (int a = 0; a < 3; ++a) {
      const __m256d e = _mm256_sub_pd(_mm256_load_pd(P[a]), _mm256_set1_pd(oc[a]));
      e2 = a == 0 ? _mm256_mul_pd(e, e) : _mm256_add_pd(e2, _mm256_mul_pd(e, e));
    }
    int inside = _mm256_movemask_pd(_mm256_cmp_pd(e2, _mm256_set1_pd(rbo * rbo), _CMP_NGE_UQ)) & ~general;
    // Inside its bounding sphere: the general path measures the distance too, and a
    // particle not touching the geom has the box as its one contact all the same.
    for (int l = 0; inside; ++l, inside >>= 1) {
      if (!(inside & 1)) continue;
      const double pl[3] = {P[0][l], P[1][l], P[2][l]};
      double nn[3];
      if (!(geomDistance(m, d, go, pl, nn) >= r)) general |= 1 << l;
    }
  }
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), vr = _mm256_set1_pd(r);
  const __m256d hs = _mm256_set1_pd(h_s);
  __m256d p[3], q[3], p0[3];
  for (int a = 0; a < 3; ++a) p[a] = _mm256_load_pd(P[a]), q[a] = _mm256_load_pd(Q[a]), p0[a] = p[a];
  // 1c. the bounding sphere, then the box's distance (localDistance)
  __m256d rel[3];
  for (int a = 0; a < 3; ++a) rel[a] = _mm256_sub_pd(p[a], _mm256_set1_pd(gc[a]));
  const __m256d d2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(rel[0], rel[0]), _mm256_mul_pd(rel[1], rel[1])),
                                   _mm256_mul_pd(rel[2], rel[2]));
  const __m256d in_sphere = _mm256_cmp_pd(d2, _mm256_set1_pd(rb * rb), _CMP_LT_OQ);
  const __m256d absmask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFFLL));
  __m256d dk[3];
  for (int a = 0; a < 3; ++a) dk[a] = _mm256_sub_pd(_mm256_and_pd(rel[a], absmask), _mm256_set1_pd(size[a]));
  const __m256d xy_in = _mm256_and_pd(_mm256_cmp_pd(dk[0], zero, _CMP_LE_OQ), _mm256_cmp_pd(dk[1], zero, _CMP_LE_OQ));
  const __m256d top = _mm256_cmp_pd(rel[2], zero, _CMP_GE_OQ);
  const __m256d above = _mm256_cmp_pd(dk[2], zero, _CMP_GT_OQ);  // outside, over the face: v = (0, 0, dz)
  const __m256d sunk = _mm256_and_pd(_mm256_cmp_pd(dk[2], dk[0], _CMP_GT_OQ),
                                     _mm256_cmp_pd(dk[2], dk[1], _CMP_GT_OQ));  // inside, the top face nearest
  const __m256d face = _mm256_and_pd(_mm256_and_pd(in_sphere, xy_in), _mm256_and_pd(top, _mm256_or_pd(above, sunk)));
  // above: ball(0, 0, dz): l = sqrt((0·0 + 0·0) + dz·dz), n = (0/l, 0/l, dz/l) or (0, 0, 1); dist = l - 0
  const __m256d l = _mm256_sqrt_pd(_mm256_add_pd(zero, _mm256_mul_pd(dk[2], dk[2])));
  const __m256d l_ok = _mm256_cmp_pd(l, _mm256_set1_pd(1e-12), _CMP_GT_OQ);
  const __m256d nz_above = _mm256_blendv_pd(one, _mm256_div_pd(dk[2], l), l_ok);
  const __m256d nx_above = _mm256_blendv_pd(zero, _mm256_div_pd(zero, l), l_ok);
  const __m256d dist = _mm256_blendv_pd(dk[2], _mm256_sub_pd(l, zero), above);
  __m256d n[3];
  n[0] = n[1] = _mm256_blendv_pd(zero, nx_above, above);  // inside: n = e_z (+0 elsewhere)
  n[2] = _mm256_blendv_pd(one, nz_above, above);
  const __m256d touching = _mm256_cmp_pd(dist, vr, _CMP_LT_OQ);
  const int face_mask = _mm256_movemask_pd(face), touch_mask = _mm256_movemask_pd(touching);
  int work = 0;  // lanes the rest of this function serves: on the face, touching, not general
  for (int k = 0; k < 4; ++k) {
    const bool gen = (general >> k & 1) || !(face_mask >> k & 1);
    out.lane[k] = gen ? 0 : (touch_mask >> k & 1) ? 1 : -1;
    work |= out.lane[k] == 1 ? 1 << k : 0;
  }
  if (work == 0) return;  // lifted off the table, or all for the general path
  const __m256d dn = _mm256_sub_pd(vr, dist);
  // 2. normal; 2c. inelastic
  for (int a = 0; a < 3; ++a) p[a] = _mm256_add_pd(p[a], _mm256_add_pd(zero, _mm256_mul_pd(dn, n[a])));
  __m256d v0 = zero, v1 = zero;
  for (int a = 0; a < 3; ++a) {
    v0 = _mm256_add_pd(v0, _mm256_mul_pd(_mm256_sub_pd(p0[a], q[a]), n[a]));
    v1 = _mm256_add_pd(v1, _mm256_mul_pd(_mm256_sub_pd(p[a], q[a]), n[a]));
  }
  __m256d take = _mm256_sub_pd(v1, stdMax(v0, zero));  // std::clamp(take, 0, dn)
  take = _mm256_blendv_pd(_mm256_blendv_pd(take, dn, _mm256_cmp_pd(dn, take, _CMP_LT_OQ)), zero,
                          _mm256_cmp_pd(take, zero, _CMP_LT_OQ));
  for (int a = 0; a < 3; ++a) q[a] = _mm256_add_pd(q[a], _mm256_mul_pd(take, n[a]));
  const __m256d dq = take;
  // 3. friction, one pass
  const __m256d limit = _mm256_mul_pd(_mm256_set1_pd(tm.mu[static_cast<size_t>(slot)]), stdMax(zero, _mm256_sub_pd(dn, dq)));
  __m256d rl[3];
  for (int a = 0; a < 3; ++a) rl[a] = _mm256_sub_pd(p[a], q[a]);
  const __m256d rn = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(rl[0], n[0]), _mm256_mul_pd(rl[1], n[1])),
                                   _mm256_mul_pd(rl[2], n[2]));
  __m256d want[3], w2 = zero;
  for (int a = 0; a < 3; ++a) {
    want[a] = _mm256_sub_pd(zero, _mm256_sub_pd(rl[a], _mm256_mul_pd(rn, n[a])));
    w2 = _mm256_add_pd(w2, _mm256_mul_pd(want[a], want[a]));
  }
  const __m256d wl = _mm256_sqrt_pd(w2);
  const __m256d scale = _mm256_blendv_pd(one, _mm256_div_pd(limit, wl), _mm256_cmp_pd(wl, limit, _CMP_GT_OQ));
  __m256d t[3];
  for (int a = 0; a < 3; ++a) {
    t[a] = _mm256_mul_pd(want[a], scale);
    p[a] = _mm256_add_pd(p[a], _mm256_sub_pd(t[a], zero));
    t[a] = _mm256_add_pd(t[a], zero);
  }
  // 4. store (as floats) and the impulses
  const __m256d mass = _mm256_div_pd(one, _mm256_load_pd(inv));
  const __m256d dnq = _mm256_sub_pd(dn, dq);
  const double* com = d->xipos + 3 * tm.body[static_cast<size_t>(slot)];
  __m256d J[3], F[3], arm[3];
  for (int a = 0; a < 3; ++a) {
    const __m128 xf = _mm256_cvtpd_ps(p[a]), xpf = _mm256_cvtpd_ps(q[a]);
    _mm_storeu_ps(out.x[a], xf), _mm_storeu_ps(out.xp[a], xpf);
    const __m256d moved = _mm256_sub_pd(_mm256_sub_pd(_mm256_cvtps_pd(xf), _mm256_load_pd(P[a])),
                                        _mm256_sub_pd(_mm256_cvtps_pd(xpf), _mm256_load_pd(Q[a])));
    const __m256d dx = _mm256_add_pd(_mm256_mul_pd(dnq, n[a]), t[a]);
    const __m256d sum = _mm256_add_pd(zero, dx);
    J[a] = _mm256_div_pd(_mm256_mul_pd(mass, _mm256_add_pd(dx, _mm256_sub_pd(moved, sum))), hs);
    _mm256_storeu_pd(out.J[a], J[a]);
    arm[a] = _mm256_sub_pd(_mm256_sub_pd(p[a], _mm256_mul_pd(vr, n[a])), _mm256_set1_pd(com[a]));
    F[a] = _mm256_div_pd(_mm256_xor_pd(J[a], _mm256_set1_pd(-0.0)), hs);
    _mm256_storeu_pd(out.F[a], F[a]);
  }
  _mm256_storeu_pd(out.tq[0], _mm256_sub_pd(_mm256_mul_pd(arm[1], F[2]), _mm256_mul_pd(arm[2], F[1])));
  _mm256_storeu_pd(out.tq[1], _mm256_sub_pd(_mm256_mul_pd(arm[2], F[0]), _mm256_mul_pd(arm[0], F[2])));
  _mm256_storeu_pd(out.tq[2], _mm256_sub_pd(_mm256_mul_pd(arm[0], F[1]), _mm256_mul_pd(arm[1], F[0])));
}

// Whether geom g (its bounding sphere, or for a plane its surface) comes within r of
// the box [lo, hi] (world).
bool geomNearBox(const mjModel* m, const mjData* d, int g, double r, const double lo[3], const double hi[3]) {
  const double* c = d->geom_xpos + 3 * g;
  if (m->geom_type[g] == mjGEOM_PLANE) {  // near if a corner of the box is within r
    const double* R = d->geom_xmat + 9 * g;
    const double nz[3] = {R[2], R[5], R[8]};  // the plane's normal, world
    double lowest = 1e300;
    for (int corner = 0; corner < 8; ++corner) {
      double dist = 0;
      for (int k = 0; k < 3; ++k) dist += ((corner >> k & 1 ? hi[k] : lo[k]) - c[k]) * nz[k];
      lowest = std::min(lowest, dist);
    }
    return lowest < r;
  }
  const double rb = m->geom_rbound[g] + r;
  double e2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::max({lo[k] - c[k], 0.0, c[k] - hi[k]});
    e2 += e * e;
  }
  return e2 < rb * rb;
}
}  // namespace

double geomDistance(const mjModel* m, const mjData* d, int g, const double p[3], double n[3]) {
  const double* x = d->geom_xpos + 3 * g;
  const double* R = d->geom_xmat + 9 * g;  // row-major: world = R · local
  const double r[3] = {p[0] - x[0], p[1] - x[1], p[2] - x[2]};
  // An unrotated geom (the table, as composed) skips both rotations: R = I exactly
  // gives the same values (x·1 + 0·y + 0·z = x; at most a zero's sign differs, and no
  // test here or downstream tells -0 from +0).
  if (R[0] == 1 && R[4] == 1 && R[8] == 1 && R[1] == 0 && R[2] == 0 && R[3] == 0 && R[5] == 0 && R[6] == 0 &&
      R[7] == 0)
    return localDistance(m->geom_type[g], m->geom_size + 3 * g, r, n);
  double q[3], nl[3];
  for (int k = 0; k < 3; ++k) q[k] = R[k] * r[0] + R[3 + k] * r[1] + R[6 + k] * r[2];  // R^T r
  const double dist = localDistance(m->geom_type[g], m->geom_size + 3 * g, q, nl);
  for (int k = 0; k < 3; ++k) n[k] = R[3 * k] * nl[0] + R[3 * k + 1] * nl[1] + R[3 * k + 2] * nl[2];
  return dist;
}

TowelContactModel makeTowelContactModel(const mjModel* m, const std::vector<int>& geoms,
                                        const std::vector<int>& tips, double particle_area_m2,
                                        const TowelContactSettings& s) {
  TowelContactModel tm;
  tm.nbody = m->nbody;
  tm.radius_m = std::max(0.0f, s.particle_radius_m);
  tm.passes = std::max(1, s.friction_passes);
  tm.damping = std::max(0.0f, s.squeeze_damping);
  tm.compression_k = std::max(0.0, static_cast<double>(s.compression_stiffness_n_per_m3) * particle_area_m2);
  tm.vector_path = s.vector_path;
  // Movable bodies' geoms first, static ones last (their push-out is final).
  std::vector<int> order = geoms;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return (m->body_weldid[m->geom_bodyid[a]] == 0) < (m->body_weldid[m->geom_bodyid[b]] == 0);
  });
  for (int g : order) {
    tm.geom.push_back(g);
    tm.body.push_back(m->geom_bodyid[g]);
    tm.mu.push_back(std::max(s.towel_friction, static_cast<float>(m->geom_friction[3 * g])));
    tm.fixed.push_back(m->body_weldid[m->geom_bodyid[g]] == 0 ? 1 : 0);
    tm.tip.push_back(std::find(tips.begin(), tips.end(), g) != tips.end() ? 1 : 0);
    // The most particles the geom can press at once: its bounding disc over the towel.
    const double footprint = M_PI * m->geom_rbound[g] * m->geom_rbound[g] / std::max(particle_area_m2, 1e-12);
    const double invw = m->body_invweight0[2 * m->geom_bodyid[g]];
    tm.k_cap.push_back(invw > 0 ? s.body_stiffness_ratio / (invw * std::max(1.0, footprint)) : 1e300);
  }
  return tm;
}

TowelContactState makeTowelContactState(const TowelContactModel& tm, int particles) {
  TowelContactState ts;
  ts.body_wrench.assign(6 * static_cast<size_t>(tm.nbody), 0.0);
  ts.written.assign(6 * static_cast<size_t>(tm.nbody), 0.0);
  ts.tip_stick.assign(static_cast<size_t>(std::max(0, particles)), 0);
  ts.candidates.reserve(tm.geom.size());
  ts.chunk_candidates.reserve(tm.geom.size());
  ts.geom_vel.assign(tm.geom.size(), {0, 0, 0, 0, 0, 0});
  ts.plain_box.assign(tm.geom.size(), 0);
  ts.chunk_box.assign(6 * static_cast<size_t>((std::max(0, particles) + kChunk - 1) / kChunk), 0.0);
  return ts;
}

void collideTowel(const TowelContactModel& tm, TowelContactState& ts, const mjModel* m, const mjData* d,
                  const cloth::ClothModel& cm, cloth::ClothState& cs, double h_s) {
  std::fill(ts.body_wrench.begin(), ts.body_wrench.end(), 0.0);
  std::fill(ts.tip_stick.begin(), ts.tip_stick.end(), 0);
  ts.particle_impulse = ts.body_impulse = {0, 0, 0};
  ts.contacts = ts.sticking = 0;
  ts.candidates.clear();
  const int n = cm.particles();
  if (n == 0 || !(h_s > 0)) return;
  const double r = tm.radius_m;
  float* x = cs.x.data();
  float* xp = cs.x_prev.data();
  // 1a. The chunks' boxes (chunks of consecutive indices: grid rows, compact in
  // space) and the towel's, their union (min and max are exact: the same box as one
  // pass over the particles); the geoms whose bounding sphere reaches into it (planes
  // always); their surface velocities, once per step.
  const int chunks = (n + kChunk - 1) / kChunk;
  if (ts.plain_box.size() < tm.geom.size()) ts.plain_box.resize(tm.geom.size(), 0);
  if (ts.chunk_box.size() < 6 * static_cast<size_t>(chunks))  // a state made for fewer particles
    ts.chunk_box.resize(6 * static_cast<size_t>(chunks));
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int ch = 0; ch < chunks; ++ch) {
    double* clo = ts.chunk_box.data() + 6 * ch;
    double* chi = clo + 3;
    for (int k = 0; k < 3; ++k) clo[k] = 1e300, chi[k] = -1e300;
    for (int i = ch * kChunk; i < std::min(n, (ch + 1) * kChunk); ++i)
      for (int k = 0; k < 3; ++k) {
        clo[k] = std::min(clo[k], static_cast<double>(x[3 * i + k]));
        chi[k] = std::max(chi[k], static_cast<double>(x[3 * i + k]));
      }
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], clo[k]), hi[k] = std::max(hi[k], chi[k]);
  }
  for (size_t s = 0; s < tm.geom.size(); ++s) {
    const int g = tm.geom[s];
    const bool near = geomNearBox(m, d, g, r, lo, hi);
    if (!near) continue;
    ts.candidates.push_back(static_cast<int>(s));
    const mjtNum* R = d->geom_xmat + 9 * g;
    ts.plain_box[s] = tm.fixed[s] && !tm.tip[s] && m->geom_type[g] == mjGEOM_BOX && R[0] == 1 && R[4] == 1 &&
                      R[8] == 1 && R[1] == 0 && R[2] == 0 && R[3] == 0 && R[5] == 0 && R[6] == 0 && R[7] == 0;
    std::array<double, 6>& v = ts.geom_vel[s];
    if (tm.fixed[s]) {
      v = {0, 0, 0, 0, 0, 0};
    } else {
      mjtNum res[6];
      mj_objectVelocity(m, d, mjOBJ_GEOM, g, res, 0);  // world frame, at geom_xpos
      for (int k = 0; k < 6; ++k) v[static_cast<size_t>(k)] = res[k];
    }
  }
  if (ts.candidates.empty()) return;

  Contact c[kMaxContacts];
  // One particle against the chunk's candidates: steps 1c-4 (the general path).
  const auto particle = [&](int i) {
    const float inv_m = cm.inv_mass[i];
    if (!(inv_m > 0) || cs.n_stuck[i] > 0) return;
    const double mass = 1.0 / inv_m;
    double p[3] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
    double q[3] = {xp[3 * i], xp[3 * i + 1], xp[3 * i + 2]};
    const double p0[3] = {p[0], p[1], p[2]};
    // 1c. Detect (at the position the cloth step left).
    int nc = 0;
    double shift[3] = {0, 0, 0};
    for (int s : ts.chunk_candidates) {
      const int g = tm.geom[static_cast<size_t>(s)];
      if (m->geom_type[g] != mjGEOM_PLANE) {
        const double* gc = d->geom_xpos + 3 * g;
        const double dx = p[0] - gc[0], dy = p[1] - gc[1], dz = p[2] - gc[2];
        const double rb = m->geom_rbound[g] + r;
        if (dx * dx + dy * dy + dz * dz >= rb * rb) continue;
      }
      double nn[3];
      const double dist = geomDistance(m, d, g, p, nn);
      if (!(dist < r) || nc == kMaxContacts) continue;
      Contact& k = c[nc++];
      k = Contact{};
      k.slot = s;
      for (int a = 0; a < 3; ++a) k.n[a] = nn[a];
      k.dn = r - dist;
    }
    if (nc == 0) return;
    if (nc == 1 && tm.fixed[static_cast<size_t>(c[0].slot)]) {
      restOnStatic(tm, ts, d, c[0], i, mass, p, q, p0, x, xp, h_s);
      return;
    }
    // 2a. Normal. A particle lying on a static surface (the table) is pressed by a
    // moving geom along that surface's normal: the towel there is a flat sheet, and
    // the geom's own normal at a particle (tilted where a round fingertip meets a
    // particle beside it) would plough the towel ahead of a sliding fingertip, a
    // grip of the particle spacing's bumps, not friction. The static contacts come last.
    const int last = nc - 1;
    if (tm.fixed[static_cast<size_t>(c[last].slot)])
      for (int j = 0; j < last; ++j) {
        if (tm.fixed[static_cast<size_t>(c[j].slot)]) break;
        const double* ns = c[last].n;
        if (c[j].n[0] * ns[0] + c[j].n[1] * ns[1] + c[j].n[2] * ns[2] < 0)
          for (int a = 0; a < 3; ++a) c[j].n[a] = -ns[a];
      }
    // A particle squeezed between two movable geoms (a pinch) is pressed along the
    // squeeze axis, n_a - n_b, for the same reason: the geoms' tilted normals would
    // pop a sheet's particle out of the nip like a pip.
    if (nc == 2 && !tm.fixed[static_cast<size_t>(c[last].slot)] &&
        c[0].n[0] * c[1].n[0] + c[0].n[1] * c[1].n[1] + c[0].n[2] * c[1].n[2] < -0.5) {
      double axis[3] = {c[0].n[0] - c[1].n[0], c[0].n[1] - c[1].n[1], c[0].n[2] - c[1].n[2]};
      const double l = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
      for (int a = 0; a < 3; ++a) c[0].n[a] = axis[a] / l, c[1].n[a] = -axis[a] / l;
    }
    // The surface velocity at each contact (world, m/s).
    for (int j = 0; j < nc; ++j) {
      Contact& k = c[j];
      const std::array<double, 6>& v = ts.geom_vel[static_cast<size_t>(k.slot)];
      const double* gc = d->geom_xpos + 3 * tm.geom[static_cast<size_t>(k.slot)];
      const double arm[3] = {p0[0] - r * k.n[0] - gc[0], p0[1] - r * k.n[1] - gc[1], p0[2] - r * k.n[2] - gc[2]};
      k.u[0] = v[3] + v[1] * arm[2] - v[2] * arm[1];
      k.u[1] = v[4] + v[2] * arm[0] - v[0] * arm[2];
      k.u[2] = v[5] + v[0] * arm[1] - v[1] * arm[0];
    }
    // A squeezed particle (between two geoms whose normals oppose) is a spring of
    // m/h^2 between them; damping: a moving geom's normal correction grows by
    // `damping` times its approach to the other geom over the step (shrinks while they
    // part, never below 0). The particle's own velocity is left out: damping that
    // would throw a light particle from one fingertip to the other.
    if (nc > 1)
      for (int j = 0; j < nc; ++j) {
        Contact& k = c[j];
        if (tm.fixed[static_cast<size_t>(k.slot)]) continue;
        int partner = -1;
        double most = -0.5;  // at least 120 degrees apart
        for (int o = 0; o < nc; ++o) {
          const double cosang = k.n[0] * c[o].n[0] + k.n[1] * c[o].n[1] + k.n[2] * c[o].n[2];
          if (o != j && cosang < most) most = cosang, partner = o;
        }
        if (partner < 0) continue;
        double w = 0;  // approach of the geom towards its partner over the step, m
        for (int a = 0; a < 3; ++a) w += (k.u[a] - c[partner].u[a]) * h_s * k.n[a];
        // Pressed against a static surface, the towel's own compression stiffness
        // (k = stiffness · particle area) where it is stiffer than the m/h^2 of the
        // projection: the correction that gives the impulse k·overlap·h.
        // Capped per geom (k_cap, see the model) so the body's summed stiffness stays
        // within the explicit coupling's stable range.
        double stiffen = 1.0;
        if (tm.fixed[static_cast<size_t>(c[partner].slot)]) {
          const double kc = std::min(tm.compression_k, tm.k_cap[static_cast<size_t>(k.slot)] / (h_s * h_s));
          stiffen = std::max(1.0, kc * h_s * h_s * inv_m);
        }
        k.dn = std::max(0.0, stiffen * (k.dn + tm.damping * w));
      }
    // Summed over the particle's contacts (all from the same position). Squeezed
    // between movable geoms only (a pinch), the particle goes to the middle of the
    // nip: each correction is averaged (Jacobi with mass splitting), where the plain
    // sum would reflect it about the middle every step, from one tip to the other.
    if (nc > 1 && !tm.fixed[static_cast<size_t>(c[last].slot)])
      for (int j = 0; j < nc; ++j) c[j].dn /= nc;
    for (int j = 0; j < nc; ++j)
      for (int a = 0; a < 3; ++a) shift[a] += c[j].dn * c[j].n[a];
    for (int a = 0; a < 3; ++a) p[a] += shift[a];
    // 2b. Static geoms (last in the list) push out once more, along their normal
    // (a lone contact's push already reached its convex surface).
    for (int j = 0; j < nc && nc > 1; ++j) {
      if (!tm.fixed[static_cast<size_t>(c[j].slot)]) continue;
      double nn[3];
      const double dist = geomDistance(m, d, tm.geom[static_cast<size_t>(c[j].slot)], p, nn);
      if (!(dist < r)) continue;
      const double e = r - dist;
      for (int a = 0; a < 3; ++a) p[a] += e * nn[a];
      // Credited to this contact: along its normal (the same face, as a rule) to its
      // normal correction, the rest (if the face changed) to its tangential account.
      const double en = e * (nn[0] * c[j].n[0] + nn[1] * c[j].n[1] + nn[2] * c[j].n[2]);
      c[j].dn += en;
      for (int a = 0; a < 3; ++a) c[j].t[a] += e * nn[a] - en * c[j].n[a];
    }
    // 2c. Inelastic: the push-out leaves the particle no faster away from the geom than
    // it was before (relative normal velocity max(v0, 0), v0 its value before step 2);
    // the particle's velocity is x - x_prev, so x_prev moves along n. Without this a
    // particle found inside a geom pops out at depth/h and bounces between two
    // squeezing fingertips. The normal impulse is then m (dn - dq) / h.
    for (int j = 0; j < nc; ++j) {
      Contact& k = c[j];
      double v0 = 0, v1 = 0;  // relative normal motion over the step, before and after, m
      for (int a = 0; a < 3; ++a) {
        v0 += (p0[a] - q[a] - k.u[a] * h_s) * k.n[a];
        v1 += (p[a] - q[a] - k.u[a] * h_s) * k.n[a];
      }
      const double take = std::clamp(v1 - std::max(v0, 0.0), 0.0, k.dn);
      for (int a = 0; a < 3; ++a) q[a] += take * k.n[a];
      k.dq = take;
    }
    // 3. Friction: limits from the normal impulses, then passes with clamps.
    for (int j = 0; j < nc; ++j)
      c[j].limit = tm.mu[static_cast<size_t>(c[j].slot)] * std::max(0.0, c[j].dn - c[j].dq);
    // Tangential accounts start from what 2b put there (kept, not clamped).
    double t0[kMaxContacts][3];
    for (int j = 0; j < nc; ++j)
      for (int a = 0; a < 3; ++a) t0[j][a] = c[j].t[a], c[j].t[a] = 0;
    solveFriction(c, nc, p, q, h_s, tm.passes);
    for (int j = 0; j < nc; ++j)
      for (int a = 0; a < 3; ++a) c[j].t[a] += t0[j][a];
    // 4. Store, and the impulses: what was stored (float) is what the particle got;
    // the rounding goes to its last contact, so particles and bodies balance exactly.
    double moved[3];  // the change of x - x_prev as stored, m
    for (int a = 0; a < 3; ++a) {
      const float before = x[3 * i + a], before_prev = xp[3 * i + a];
      x[3 * i + a] = static_cast<float>(p[a]);
      xp[3 * i + a] = static_cast<float>(q[a]);
      moved[a] = (static_cast<double>(x[3 * i + a]) - before) - (static_cast<double>(xp[3 * i + a]) - before_prev);
    }
    double sum[3] = {0, 0, 0};
    for (int j = 0; j < nc; ++j)
      for (int a = 0; a < 3; ++a) sum[a] += (c[j].dn - c[j].dq) * c[j].n[a] + c[j].t[a];
    for (int j = 0; j < nc; ++j) {
      Contact& k = c[j];
      double J[3];  // impulse on the particle, N·s
      for (int a = 0; a < 3; ++a) {
        double dx = (k.dn - k.dq) * k.n[a] + k.t[a];
        if (j == nc - 1) dx += moved[a] - sum[a];
        J[a] = mass * dx / h_s;
        ts.particle_impulse[static_cast<size_t>(a)] += J[a];
        ts.body_impulse[static_cast<size_t>(a)] -= J[a];
      }
      const int b = tm.body[static_cast<size_t>(k.slot)];
      const double* com = d->xipos + 3 * b;
      const double arm[3] = {p[0] - r * k.n[0] - com[0], p[1] - r * k.n[1] - com[1], p[2] - r * k.n[2] - com[2]};
      const double F[3] = {-J[0] / h_s, -J[1] / h_s, -J[2] / h_s};
      addWrench(ts.body_wrench.data() + 6 * b, arm, F);
      if (tm.tip[static_cast<size_t>(k.slot)] && k.stick && k.dn > k.dq) ts.tip_stick[static_cast<size_t>(i)] = 1;
    }
    ts.contacts += nc;
    ts.sticking += ts.tip_stick[static_cast<size_t>(i)];
  };
  // 1b. Particles by chunks, each with the candidates near its own box.
  static const bool avx = __builtin_cpu_supports("avx");
  const bool vector_ok = avx && tm.vector_path;
  Box4 box4;
  for (int i0 = 0; i0 < n; i0 += kChunk) {
    const int i1 = std::min(n, i0 + kChunk);
    const double* clo = ts.chunk_box.data() + 6 * (i0 / kChunk);
    const double* chi = clo + 3;
    ts.chunk_candidates.clear();
    for (int sl : ts.candidates)
      if (geomNearBox(m, d, tm.geom[static_cast<size_t>(sl)], r, clo, chi)) ts.chunk_candidates.push_back(sl);
    if (ts.chunk_candidates.empty()) continue;
    // The vector path where the chunk meets one static, unrotated box (the table) and
    // otherwise only geoms with a bounding sphere (no plane): a lane inside any of
    // those spheres goes the general path.
    int box_slot = -1;
    bool on_box = true;
    for (int sl : ts.chunk_candidates) {
      if (ts.plain_box[static_cast<size_t>(sl)] && box_slot < 0)
        box_slot = sl;
      else if (m->geom_type[tm.geom[static_cast<size_t>(sl)]] == mjGEOM_PLANE)
        on_box = false;
    }
    on_box = on_box && box_slot >= 0;
    for (int i = i0; i < i1;) {
      // Four at once where the chunk meets only a static, unrotated box (the table).
      if (on_box && vector_ok && i + 4 <= i1) {
        const int sl = box_slot;
        restOnBox4(tm, m, d, sl, ts.chunk_candidates, cm, cs, i, h_s, box4);
        for (int l = 0; l < 4; ++l, ++i) {  // in particle order, as the general path would go
          if (box4.lane[l] < 0) continue;  // no contact
          if (box4.lane[l] == 0) {
            particle(i);
            continue;
          }
          for (int a = 0; a < 3; ++a) {
            x[3 * i + a] = box4.x[a][l], xp[3 * i + a] = box4.xp[a][l];
            ts.particle_impulse[static_cast<size_t>(a)] += box4.J[a][l];
            ts.body_impulse[static_cast<size_t>(a)] -= box4.J[a][l];
          }
          double* w = ts.body_wrench.data() + 6 * tm.body[static_cast<size_t>(sl)];
          for (int a = 0; a < 3; ++a) w[a] += box4.F[a][l];
          for (int a = 0; a < 3; ++a) w[3 + a] += box4.tq[a][l];
          ts.contacts += 1;
          ts.sticking += ts.tip_stick[static_cast<size_t>(i)];
        }
        continue;
      }
      particle(i++);
    }
  }
}

void applyTowelWrenches(TowelContactState& ts, mjData* d) {
  const size_t n = ts.body_wrench.size();
  for (size_t k = 0; k < n; ++k) {
    d->xfrc_applied[k] += ts.body_wrench[k] - ts.written[k];
    ts.written[k] = ts.body_wrench[k];
  }
}

}  // namespace sticky::scenario
