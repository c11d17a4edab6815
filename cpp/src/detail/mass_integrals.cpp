#include "detail/mass_integrals.hpp"

#include <algorithm>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "detail/checks.hpp"
#include "detail/closure.hpp"
#include "detail/geometry.hpp"
#include "detail/parallel.hpp"
#include "shapequery/mesh.hpp"

namespace shapequery::detail {
namespace {

// Accumulators in the units the kernels produce: volume * 6, first moments
// * 24, squares * 60, products * 120, area * 2, surface moment * 6 (the
// triangle formulas' common denominators, applied once at the end).
struct Raw {
  double v = 0, m[3] = {0, 0, 0}, s[6] = {0, 0, 0, 0, 0, 0}, a = 0, sm[3] = {0, 0, 0};
  void add(const Raw& o) {
    v += o.v;
    for (int i = 0; i < 3; ++i) m[i] += o.m[i], sm[i] += o.sm[i];
    for (int i = 0; i < 6; ++i) s[i] += o.s[i];
    a += o.a;
  }
};

// Mirtich's subexpressions for a triangle's three values of one coordinate
// (Eberly, "Polyhedral Mass Properties (Revisited)", his closed form of
// Mirtich's face integrals for triangles).
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
inline Sub subexpressions(double w0, double w1, double w2) {
  Sub r;
  const double t0 = w0 + w1;
  r.f1 = t0 + w2;
  const double t1 = w0 * w0;
  const double t2 = t1 + w1 * t0;
  r.f2 = t2 + w2 * r.f1;
  r.f3 = w0 * t1 + w1 * t2 + w2 * r.f2;
  r.g0 = r.f2 + w0 * (r.f1 + w0);
  r.g1 = r.f2 + w1 * (r.f1 + w1);
  r.g2 = r.f2 + w2 * (r.f1 + w2);
  return r;
}

/// The divergence-theorem integrals of one triangle (positions relative to the origin).
inline void add_triangle(Raw& acc, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 d = cross(p1 - p0, p2 - p0);
  const Sub x = subexpressions(p0.x, p1.x, p2.x);
  const Sub y = subexpressions(p0.y, p1.y, p2.y);
  const Sub z = subexpressions(p0.z, p1.z, p2.z);
  acc.v += d.x * x.f1;
  acc.m[0] += d.x * x.f2;
  acc.m[1] += d.y * y.f2;
  acc.m[2] += d.z * z.f2;
  acc.s[0] += d.x * x.f3;
  acc.s[1] += d.y * y.f3;
  acc.s[2] += d.z * z.f3;
  acc.s[3] += d.x * (p0.y * x.g0 + p1.y * x.g1 + p2.y * x.g2);
  acc.s[4] += d.y * (p0.z * y.g0 + p1.z * y.g1 + p2.z * y.g2);
  acc.s[5] += d.z * (p0.x * z.g0 + p1.x * z.g1 + p2.x * z.g2);
  const double twice_area = norm(d);
  acc.a += twice_area;
  acc.sm[0] += twice_area * x.f1;
  acc.sm[1] += twice_area * y.f1;
  acc.sm[2] += twice_area * z.f1;
}

inline double coord(const Vec3& p, int i) { return i == 0 ? p.x : (i == 1 ? p.y : p.z); }

/// Mirtich's algorithm on one planar polygon p[0..k) with unit normal n and
/// twice-area `twice_area`: projection integrals over the edges (Green), face
/// integrals through the plane equation, volume integrals (divergence).
void add_planar_polygon(Raw& acc, const Vec3* p, index_t k, const Vec3& n, double twice_area) {
  const double nn[3] = {n.x, n.y, n.z};
  const int C = (std::fabs(n.x) > std::fabs(n.y))
                    ? (std::fabs(n.x) > std::fabs(n.z) ? 0 : 2)
                    : (std::fabs(n.y) > std::fabs(n.z) ? 1 : 2);
  const int A = (C + 1) % 3, B = (A + 1) % 3;
  double P1 = 0, Pa = 0, Pb = 0, Paa = 0, Pab = 0, Pbb = 0, Paaa = 0, Paab = 0, Pabb = 0,
         Pbbb = 0;
  for (index_t i = 0; i < k; ++i) {
    const Vec3& u = p[i];
    const Vec3& v = p[i + 1 < k ? i + 1 : 0];
    const double a0 = coord(u, A), b0 = coord(u, B), a1 = coord(v, A), b1 = coord(v, B);
    const double da = a1 - a0, db = b1 - b0;
    const double a0_2 = a0 * a0, a0_3 = a0_2 * a0, a0_4 = a0_3 * a0;
    const double b0_2 = b0 * b0, b0_3 = b0_2 * b0, b0_4 = b0_3 * b0;
    const double a1_2 = a1 * a1, a1_3 = a1_2 * a1;
    const double b1_2 = b1 * b1, b1_3 = b1_2 * b1;
    const double C1 = a1 + a0;
    const double Ca = a1 * C1 + a0_2, Caa = a1 * Ca + a0_3, Caaa = a1 * Caa + a0_4;
    const double Cb = b1 * (b1 + b0) + b0_2, Cbb = b1 * Cb + b0_3, Cbbb = b1 * Cbb + b0_4;
    const double Cab = 3 * a1_2 + 2 * a1 * a0 + a0_2, Kab = a1_2 + 2 * a1 * a0 + 3 * a0_2;
    const double Caab = a0 * Cab + 4 * a1_3, Kaab = a1 * Kab + 4 * a0_3;
    const double Cabb = 4 * b1_3 + 3 * b1_2 * b0 + 2 * b1 * b0_2 + b0_3;
    const double Kabb = b1_3 + 2 * b1_2 * b0 + 3 * b1 * b0_2 + 4 * b0_3;
    P1 += db * C1;
    Pa += db * Ca;
    Paa += db * Caa;
    Paaa += db * Caaa;
    Pb += da * Cb;
    Pbb += da * Cbb;
    Pbbb += da * Cbbb;
    Pab += db * (b1 * Cab + b0 * Kab);
    Paab += db * (b1 * Caab + b0 * Kaab);
    Pabb += da * (a1 * Cabb + a0 * Kabb);
  }
  P1 /= 2.0;
  Pa /= 6.0;
  Paa /= 12.0;
  Paaa /= 20.0;
  Pb /= -6.0;
  Pbb /= -12.0;
  Pbbb /= -20.0;
  Pab /= 24.0;
  Paab /= 60.0;
  Pabb /= -60.0;

  const double w = -(nn[0] * p[0].x + nn[1] * p[0].y + nn[2] * p[0].z);
  const double na = nn[A], nb = nn[B], nc = nn[C];
  const double k1 = 1 / nc, k2 = k1 * k1, k3 = k2 * k1, k4 = k3 * k1;
  const double Fa = k1 * Pa, Fb = k1 * Pb, Fc = -k2 * (na * Pa + nb * Pb + w * P1);
  const double Faa = k1 * Paa, Fbb = k1 * Pbb;
  const double Fcc =
      k3 * (na * na * Paa + 2 * na * nb * Pab + nb * nb * Pbb + w * (2 * (na * Pa + nb * Pb) + w * P1));
  const double Faaa = k1 * Paaa, Fbbb = k1 * Pbbb;
  const double Fccc =
      -k4 * (na * na * na * Paaa + 3 * na * na * nb * Paab + 3 * na * nb * nb * Pabb +
             nb * nb * nb * Pbbb + 3 * w * (na * na * Paa + 2 * na * nb * Pab + nb * nb * Pbb) +
             w * w * (3 * (na * Pa + nb * Pb) + w * P1));
  const double Faab = k1 * Paab;
  const double Fbbc = -k2 * (na * Pabb + nb * Pbbb + w * Pbb);
  const double Fcca =
      k3 * (na * na * Paaa + 2 * na * nb * Paab + nb * nb * Pabb + w * (2 * (na * Paa + nb * Pab) + w * Pa));

  // Volume integrals (Mirtich's T0, T1, T2, TP), in the accumulators' units.
  const double face_first[3] = {Fa, Fb, Fc};  // indexed by A, B, C
  int which[3];
  which[A] = 0, which[B] = 1, which[C] = 2;
  acc.v += 6 * nn[0] * face_first[which[0]];
  double t1[3], t2[3], tp[3];
  t1[A] = na * Faa, t1[B] = nb * Fbb, t1[C] = nc * Fcc;
  t2[A] = na * Faaa, t2[B] = nb * Fbbb, t2[C] = nc * Fccc;
  tp[A] = na * Faab, tp[B] = nb * Fbbc, tp[C] = nc * Fcca;  // TP[X] = xy, TP[Y] = yz, TP[Z] = zx
  for (int i = 0; i < 3; ++i) {
    acc.m[i] += 24 * t1[i] / 2;
    acc.s[i] += 60 * t2[i] / 3;
    acc.s[3 + i] += 120 * tp[i] / 2;
  }
  acc.a += twice_area;
  for (int i = 0; i < 3; ++i) acc.sm[i] += 6 * face_first[which[i]];
}

/// A polygon: Mirtich directly when planar (to rounding), else the fan of
/// triangles about its vertex centroid (the foundation's rule).
void add_polygon(Raw& acc, std::vector<Vec3>& p, index_t k) {
  Vec3 N;
  for (index_t i = 1; i + 1 < k; ++i) N += cross(p[i] - p[0], p[i + 1] - p[0]);
  const double twice_area = norm(N);
  bool planar = twice_area > 0;
  if (planar) {
    const Vec3 n = (1.0 / twice_area) * N;
    double size = 0, off = 0;
    for (index_t i = 1; i < k; ++i) {
      const Vec3 d = p[i] - p[0];
      size = std::max(size, norm(d));
      off = std::max(off, std::fabs(dot(n, d)));
    }
    planar = off <= 64 * std::numeric_limits<double>::epsilon() * size;
    if (planar) {
      add_planar_polygon(acc, p.data(), k, n, twice_area);
      return;
    }
  }
  Vec3 c;
  for (index_t i = 0; i < k; ++i) c += p[i];
  c = (1.0 / static_cast<double>(k)) * c;
  for (index_t i = 0; i < k; ++i) add_triangle(acc, c, p[i], p[i + 1 < k ? i + 1 : 0]);
}

inline void sqrt_all(double* a, int n) {
#if defined(__SSE2__)
  int i = 0;
  for (; i + 2 <= n; i += 2) _mm_store_pd(a + i, _mm_sqrt_pd(_mm_load_pd(a + i)));
  for (; i < n; ++i) a[i] = std::sqrt(a[i]);
#else
  for (int i = 0; i < n; ++i) a[i] = std::sqrt(a[i]);
#endif
}
inline void prefetch_row(const double* row) {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(row);
  __builtin_prefetch(row + 2);  // a row may straddle two cache lines
#else
  (void)row;
#endif
}

/// The triangle-mesh fast path of face_integrals: faces [begin, end) about
/// `o`. Blocks of faces are gathered into columns (and fingerprinted) in a
/// scalar loop, then integrated in loops over the columns that the compiler
/// vectorises, then summed into per-lane partial sums (which also keeps the
/// rounding error of a million-term sum small).
void triangle_range(const MeshView& mesh, index_t begin, index_t end, const Vec3& o, Raw& sum,
                    std::uint64_t& print_out, EdgeBlocks* edges) {
  constexpr int B = 64, L = 4;  // faces per block, summation lanes
  constexpr index_t ahead = 24;  // faces to prefetch ahead
  constexpr int K = 14;          // integrals per face
  const auto n = static_cast<std::uint64_t>(mesh.n_vertices);
  const double* vertices = mesh.vertices;
  alignas(64) double x[3][B], y[3][B], z[3][B], out[K][B];
  double lanes[K][L] = {};
  std::uint64_t print = 0;
  for (index_t f0 = begin; f0 < end; f0 += B) {
    const int count = static_cast<int>(std::min<index_t>(B, end - f0));
    for (int j = 0; j < count; ++j) {
      const index_t f = f0 + j;
      // The kernel is long enough that out-of-order execution overlaps few
      // faces' vertex fetches: ask for those of a face well ahead.
      if (f + ahead < end) {
        const index_t* next = mesh.indices + 3 * (f + ahead);
        for (int i = 0; i < 3; ++i) {
          const auto v = static_cast<std::uint64_t>(next[i]);
          if (v < n) prefetch_row(vertices + 3 * v);
        }
      }
      const index_t* face = mesh.indices + 3 * f;
      if ((static_cast<std::uint64_t>(face[0]) >= n) | (static_cast<std::uint64_t>(face[1]) >= n) |
          (static_cast<std::uint64_t>(face[2]) >= n))
        fail_face_index(mesh, f);
      for (int i = 0; i < 3; ++i) {
        const double* p = vertices + 3 * face[i];
        x[i][j] = p[0] - o.x;
        y[i][j] = p[1] - o.y;
        z[i][j] = p[2] - o.z;
      }
      print += triangle_hash(fingerprint_mix(face[0]), fingerprint_mix(face[1]),
                             fingerprint_mix(face[2]));
      if (edges) edges->add_face(face, TriangleSize{});
    }
    for (int j = count; j < B; ++j)  // a short last block: zero faces add nothing
      for (int i = 0; i < 3; ++i) x[i][j] = y[i][j] = z[i][j] = 0;
    for (int j = 0; j < B; ++j) {
      const double x0 = x[0][j], x1 = x[1][j], x2 = x[2][j];
      const double y0 = y[0][j], y1 = y[1][j], y2 = y[2][j];
      const double z0 = z[0][j], z1 = z[1][j], z2 = z[2][j];
      const double ax = x1 - x0, ay = y1 - y0, az = z1 - z0;
      const double bx = x2 - x0, by = y2 - y0, bz = z2 - z0;
      const double dx = ay * bz - az * by, dy = az * bx - ax * bz, dz = ax * by - ay * bx;
      const Sub sx = subexpressions(x0, x1, x2), sy = subexpressions(y0, y1, y2),
                sz = subexpressions(z0, z1, z2);
      out[0][j] = dx * sx.f1;
      out[1][j] = dx * sx.f2;
      out[2][j] = dy * sy.f2;
      out[3][j] = dz * sz.f2;
      out[4][j] = dx * sx.f3;
      out[5][j] = dy * sy.f3;
      out[6][j] = dz * sz.f3;
      out[7][j] = dx * (y0 * sx.g0 + y1 * sx.g1 + y2 * sx.g2);
      out[8][j] = dy * (z0 * sy.g0 + z1 * sy.g1 + z2 * sy.g2);
      out[9][j] = dz * (x0 * sz.g0 + x1 * sz.g1 + x2 * sz.g2);
      out[10][j] = dx * dx + dy * dy + dz * dz;  // the square root below
      out[11][j] = sx.f1;
      out[12][j] = sy.f1;
      out[13][j] = sz.f1;
    }
    // Under -frounding-math (which CGAL needs) GCC will not vectorise a loop
    // with sqrt in it: take the roots on their own.
    sqrt_all(out[10], B);
    for (int j = 0; j < B; ++j) {
      out[11][j] *= out[10][j];
      out[12][j] *= out[10][j];
      out[13][j] *= out[10][j];
    }
    for (int k = 0; k < K; ++k)
      for (int j = 0; j < B; j += L)
        for (int l = 0; l < L; ++l) lanes[k][l] += out[k][j + l];
  }
  double t[K];
  for (int k = 0; k < K; ++k) t[k] = (lanes[k][0] + lanes[k][1]) + (lanes[k][2] + lanes[k][3]);
  Raw r;
  r.v = t[0];
  for (int i = 0; i < 3; ++i) r.m[i] = t[1 + i], r.s[i] = t[4 + i], r.s[3 + i] = t[7 + i];
  r.a = t[10];
  for (int i = 0; i < 3; ++i) r.sm[i] = t[11 + i];
  sum.add(r);
  print_out = print;
}

Moments finish(const Raw& r, const std::array<double, 3>& origin) {
  Moments m;
  m.origin = origin;
  m.volume = r.v / 6;
  for (int i = 0; i < 3; ++i) {
    m.first[i] = r.m[i] / 24;
    m.second[i] = r.s[i] / 60;
    m.second[3 + i] = r.s[3 + i] / 120;
    m.surface[i] = r.sm[i] / 6;
  }
  m.area = r.a / 2;
  return m;
}

}  // namespace

Moments Moments::about(const std::array<double, 3>& new_origin) const {
  Moments m = *this;
  const double d[3] = {origin[0] - new_origin[0], origin[1] - new_origin[1],
                       origin[2] - new_origin[2]};
  const int pair[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (int i = 0; i < 3; ++i)
    m.second[i] = second[i] + 2 * first[i] * d[i] + volume * d[i] * d[i];
  for (int j = 0; j < 3; ++j) {
    const int a = pair[j][0], b = pair[j][1];
    m.second[3 + j] = second[3 + j] + first[a] * d[b] + first[b] * d[a] + volume * d[a] * d[b];
  }
  for (int i = 0; i < 3; ++i) {
    m.first[i] = first[i] + volume * d[i];
    m.surface[i] = surface[i] + area * d[i];
  }
  m.origin = new_origin;
  return m;
}

Moments& Moments::operator+=(const Moments& o) {
  volume += o.volume;
  area += o.area;
  for (int i = 0; i < 3; ++i) first[i] += o.first[i], surface[i] += o.surface[i];
  for (int i = 0; i < 6; ++i) second[i] += o.second[i];
  return *this;
}

FaceIntegrals face_integrals(const MeshView& mesh, const index_t* labels, index_t n_labels,
                             bool collect_edges) {
  FaceIntegrals out;
  const index_t m = mesh.n_faces;
  if (m == 0) return out;
  const index_t groups = labels ? n_labels : 1;
  // Origins: the first vertex of each group's first face (a point of the
  // mesh, so coordinates far from zero lose nothing to cancellation).
  std::vector<Vec3> origin(static_cast<std::size_t>(groups));
  std::vector<char> seen(static_cast<std::size_t>(groups), 0);
  const auto vertex0 = [&](index_t f) {
    const index_t v = mesh.indices[mesh.face_begin(f)];
    if (v < 0 || v >= mesh.n_vertices) fail_face_index(mesh, f);
    return position(mesh.vertices, v);
  };
  if (labels) {
    for (index_t f = 0; f < m; ++f)
      if (!seen[labels[f]]) seen[labels[f]] = 1, origin[labels[f]] = vertex0(f);
  } else {
    origin[0] = vertex0(0);
  }

  const int workers = worker_count(m);
  std::vector<std::vector<Raw>> sums(static_cast<std::size_t>(workers));
  std::vector<std::uint64_t> prints(static_cast<std::size_t>(workers), 0);
  if (collect_edges && fits_edge_keys(mesh)) {
    const index_t corners = mesh.is_triangle_mesh() ? 3 * m : mesh.offsets[m];
    out.edge_blocks.reserve(static_cast<std::size_t>(workers));
    for (int w = 0; w < workers; ++w)  // half the corners of a closed mesh have a < b
      out.edge_blocks.emplace_back(mesh.n_vertices, corners / 2 / workers);
  }
  constexpr index_t block = 2048;  // partial sums, for accuracy
  parallel_for(m, workers, [&](int w, index_t begin, index_t end) {
    std::vector<Raw>& sum = sums[w];
    sum.assign(static_cast<std::size_t>(groups), Raw{});
    EdgeBlocks* edges = out.edge_blocks.empty() ? nullptr : &out.edge_blocks[w];
    if (!labels && mesh.is_triangle_mesh()) {
      triangle_range(mesh, begin, end, origin[0], sum[0], prints[w], edges);
      return;
    }
    std::uint64_t print = 0;
    Raw local;
    index_t group = labels ? labels[begin] : 0, in_block = 0;
    Vec3 o = origin[group];
    std::vector<Vec3> polygon;
    visit_faces(mesh, begin, end, [&](index_t f, index_t, const index_t* face, auto size) {
      if (labels && labels[f] != group) {
        sum[group].add(local);
        local = Raw{};
        in_block = 0;
        group = labels[f];
        o = origin[group];
      } else if (++in_block == block) {
        sum[group].add(local);
        local = Raw{};
        in_block = 0;
      }
      if constexpr (is_triangle_size<decltype(size)>) {
        add_triangle(local, position(mesh.vertices, face[0]) - o,
                     position(mesh.vertices, face[1]) - o, position(mesh.vertices, face[2]) - o);
        const std::uint64_t g0 = fingerprint_mix(face[0]), g1 = fingerprint_mix(face[1]),
                            g2 = fingerprint_mix(face[2]);
        print += edge_hash(g0, g1) + edge_hash(g1, g2) + edge_hash(g2, g0);
        if (edges) edges->add_face(face, size);
      } else {
        const index_t k = size;
        polygon.resize(static_cast<std::size_t>(k));
        for (index_t i = 0; i < k; ++i) polygon[i] = position(mesh.vertices, face[i]) - o;
        if (k == 3)
          add_triangle(local, polygon[0], polygon[1], polygon[2]);
        else
          add_polygon(local, polygon, k);
        std::uint64_t first = fingerprint_mix(face[0]), previous = first;
        for (index_t i = 1; i < k; ++i) {
          const std::uint64_t g = fingerprint_mix(face[i]);
          print += edge_hash(previous, g);
          previous = g;
        }
        print += edge_hash(previous, first);
        if (edges) edges->add_face(face, size);
      }
    });
    sum[group].add(local);
    prints[w] = print;
  });

  std::vector<Raw> total(static_cast<std::size_t>(groups));
  for (int w = 0; w < workers; ++w) {
    for (index_t g = 0; g < groups; ++g) total[g].add(sums[w][g]);
    out.fingerprint += prints[w];
  }
  const auto as_array = [](const Vec3& p) { return std::array<double, 3>{p.x, p.y, p.z}; };
  if (!labels) {
    out.total = finish(total[0], as_array(origin[0]));
    return out;
  }
  const std::array<double, 3> global = as_array(vertex0(0));
  out.total.origin = global;
  for (index_t g = 0; g < groups; ++g) {
    out.components.push_back(finish(total[g], as_array(origin[g])));
    out.total += out.components.back().about(global);
  }
  return out;
}

}  // namespace shapequery::detail
