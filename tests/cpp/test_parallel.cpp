// The parallel helpers (detail/parallel.hpp) against serial oracles, and
// meshes large enough for the parallel paths (more than 2^17 faces).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <numeric>
#include <random>
#include <tuple>
#include <vector>

#include "detail/parallel.hpp"
#include "shapequery/angle_deficits.hpp"
#include "shapequery/topology.hpp"
#include "shapequery/vertex_normals.hpp"

using namespace shapequery;

namespace {
// A triangulated torus of a x b quads, each split in two: chi = 0, genus 1.
struct Torus {
  std::vector<double> vertices;
  std::vector<index_t> triangles;
  Torus(int a, int b) {
    const double pi = std::acos(-1.0);
    for (int i = 0; i < a; ++i)
      for (int j = 0; j < b; ++j) {
        const double u = 2 * pi * i / a, w = 2 * pi * j / b, r = 1 + 0.4 * std::cos(w);
        vertices.insert(vertices.end(), {r * std::cos(u), r * std::sin(u), 0.4 * std::sin(w)});
      }
    const auto at = [&](int i, int j) { return static_cast<index_t>((i % a) * b + (j % b)); };
    for (int i = 0; i < a; ++i)
      for (int j = 0; j < b; ++j)
        triangles.insert(triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                           at(i + 1, j + 1), at(i, j + 1)});
  }
  MeshView view() const {
    return triangle_mesh_view(vertices.data(), static_cast<index_t>(vertices.size() / 3),
                              triangles.data(), static_cast<index_t>(triangles.size() / 3));
  }
};
}  // namespace

TEST_CASE("large torus: topology, Descartes and unit normals on the parallel paths") {
  const Torus torus(400, 200);  // 160,000 triangles
  const Topology t = topology(torus.view());
  CHECK(t.euler_characteristic == 0);
  CHECK(t.components == 1);
  CHECK(t.is_closed);
  CHECK(t.is_oriented);
  CHECK(t.genus == 1);
  const auto bonnet = angle_deficits(torus.view());
  const auto closed = angle_deficits(torus.view(), {BoundaryRule::ignore});
  CHECK(std::abs(std::accumulate(bonnet.begin(), bonnet.end(), 0.0)) < 1e-8);
  for (std::size_t v = 0; v < bonnet.size(); ++v) REQUIRE(bonnet[v] == Approx(closed[v]).margin(1e-12));
  const auto n = vertex_normals(torus.view());
  for (index_t v = 0; v < n.rows; ++v)
    REQUIRE(n(v, 0) * n(v, 0) + n(v, 1) * n(v, 1) + n(v, 2) * n(v, 2) == Approx(1.0));
}

TEST_CASE("large torus cut open: boundary loops and edge-connected components") {
  Torus torus(400, 200);
  // Remove the ring of quads i = 0: two boundary loops, still one component.
  torus.triangles.erase(torus.triangles.begin(), torus.triangles.begin() + 6 * 200);
  const Topology t = topology(torus.view());
  CHECK(t.boundary_loops == 2);
  CHECK(t.boundary_edges == 400);
  CHECK(t.components == 1);
  CHECK(t.edge_connected_components == 1);
  CHECK(t.euler_characteristic == 0);  // an annulus
  CHECK(t.genus == 0);
  const auto d = angle_deficits(torus.view());
  CHECK(std::abs(std::accumulate(d.begin(), d.end(), 0.0)) < 1e-8);
}

namespace {
// Items with 0 to 3 keys each, skewed towards the low keys (so that some keys
// have many items and many have none).
std::vector<std::vector<index_t>> random_keys(index_t n_items, index_t n_keys, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<index_t>> keys(static_cast<std::size_t>(n_items));
  for (auto& k : keys) {
    k.resize(rng() % 4);
    for (auto& key : k) {
      const double u = std::uniform_real_distribution<double>(0, 1)(rng);
      key = std::min(n_keys - 1, static_cast<index_t>(u * u * static_cast<double>(n_keys)));
    }
  }
  return keys;
}

struct Placed {
  index_t key, item, which;  // the which-th key of the item
  bool operator==(const Placed& o) const {
    return std::tie(key, item, which) == std::tie(o.key, o.item, o.which);
  }
};

// The oracle: every (key, item, which) in item order, stably sorted by key.
std::vector<Placed> stable_sorted(const std::vector<std::vector<index_t>>& keys) {
  std::vector<Placed> all;
  for (std::size_t i = 0; i < keys.size(); ++i)
    for (std::size_t j = 0; j < keys[i].size(); ++j)
      all.push_back({keys[i][j], static_cast<index_t>(i), static_cast<index_t>(j)});
  std::stable_sort(all.begin(), all.end(),
                   [](const Placed& a, const Placed& b) { return a.key < b.key; });
  return all;
}

template <class Count>
std::vector<Placed> place_all(detail::CountingSort<Count>& sort,
                              const std::vector<std::vector<index_t>>& keys) {
  std::vector<Placed> out(static_cast<std::size_t>(sort.total()), Placed{-1, -1, -1});
  sort.place([&](int, index_t begin, index_t end, Count* next) {
    for (index_t i = begin; i < end; ++i)
      for (std::size_t j = 0; j < keys[i].size(); ++j)
        out[next[keys[i][j]]++] = {keys[i][j], i, static_cast<index_t>(j)};
  });
  return out;
}

template <class Count>
void count_keys(const std::vector<std::vector<index_t>>& keys, index_t begin, index_t end,
                Count* counts) {
  for (index_t i = begin; i < end; ++i)
    for (index_t key : keys[i]) ++counts[key];
}

template <class Count>
void check_starts(detail::CountingSort<Count>& sort, const std::vector<Placed>& expected,
                  index_t n_keys) {
  const auto& starts = sort.starts();
  REQUIRE(static_cast<index_t>(starts.size()) == n_keys + 1);
  for (index_t k = 0; k <= n_keys; ++k) {
    const auto before = std::lower_bound(expected.begin(), expected.end(), k,
                                         [](const Placed& p, index_t key) { return p.key < key; });
    REQUIRE(static_cast<std::size_t>(starts[k]) == static_cast<std::size_t>(before - expected.begin()));
  }
}
// Sets SHAPEQUERY_NUM_THREADS (the core count worker_count assumes) for its
// lifetime: on a machine of few cores, more blocks of keys for the prefix sums.
class AssumedCores {
 public:
  explicit AssumedCores(const char* cores) {
    if (const char* old = std::getenv("SHAPEQUERY_NUM_THREADS")) old_ = old, had_ = true;
    set(cores);
  }
  ~AssumedCores() { had_ ? set(old_.c_str()) : set(""); }

 private:
  static void set(const char* value) {
#ifdef _WIN32
    _putenv_s("SHAPEQUERY_NUM_THREADS", value);
#else
    if (*value) setenv("SHAPEQUERY_NUM_THREADS", value, 1);
    else unsetenv("SHAPEQUERY_NUM_THREADS");
#endif
  }
  std::string old_;
  bool had_ = false;
};
}  // namespace

TEST_CASE("CountingSort: the stable sort by key, for any worker count") {
  std::uint64_t seed = 1;
  // 200,000 keys: the prefix sum runs on several blocks of keys
  for (const index_t n_keys : {index_t{1}, index_t{13}, index_t{5000}, index_t{200000}})
    for (const index_t n_items : {index_t{0}, index_t{1}, index_t{2}, index_t{999}, index_t{60000}}) {
      const auto keys = random_keys(n_items, n_keys, seed++);
      const std::vector<Placed> expected = stable_sorted(keys);
      for (const char* cores : {"1", "8"})  // prefix sums in one pass, or in blocks
        for (const int workers : {1, 2, 3, 8}) {
          CAPTURE(n_keys, n_items, cores, workers);
          const AssumedCores assumed(cores);
          detail::CountingSort<index_t> sort(n_items, workers, n_keys,
                                             [&](int, index_t begin, index_t end, index_t* counts) {
                                               count_keys(keys, begin, end, counts);
                                             });
          REQUIRE(static_cast<std::size_t>(sort.total()) == expected.size());
          check_starts(sort, expected, n_keys);
          REQUIRE(place_all(sort, keys) == expected);
        }
    }
}
