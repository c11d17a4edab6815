// Geogram's 3-D triangulations of points read from a binary file (n x 3
// float64, then n float64 weights for "regular"), the way geogram's own
// programs build them: PDEL (parallel) with THREADS > 1, BDEL otherwise, and
// BPOW (sequential; the points lifted to sqrt(W - w_i), W the largest weight,
// as geogram asks) for "regular". Prints one JSON line like cgal_raw: the build
// time and the time to copy the finite cells out as int64 vertex indices, and
// the time to copy their neighbours too (int64, -1 across the hull), which an
// engine behind shapequery.delaunay would also pay. GEOGRAM_ENGINE in the
// environment (PDEL, BDEL) overrides the choice by thread count.
//
//   geogram_raw delaunay|regular FILE N THREADS
#include <geogram/basic/command_line.h>
#include <geogram/basic/command_line_args.h>
#include <geogram/basic/common.h>
#include <geogram/basic/logger.h>
#include <geogram/basic/process.h>
#include <geogram/delaunay/delaunay.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "../raw_input.hpp"

using Clock = std::chrono::steady_clock;

static double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

int main(int argc, char** argv) {
  RawInput input;
  if (const int status = read_raw_input(argc, argv, "geogram_raw", input)) return status;
  const long n = input.n;
  const int threads = input.threads;
  const bool weighted = input.weighted;
  const std::vector<double>& data = input.data;
  GEO::initialize(GEO::GEOGRAM_INSTALL_NONE);
  GEO::CmdLine::import_arg_group("standard");
  GEO::CmdLine::import_arg_group("algo");
  GEO::Logger::instance()->set_quiet(true);
  GEO::Process::set_max_threads(static_cast<GEO::index_t>(std::max(threads, 1)));
  GEO::Process::enable_multithreading(threads > 1);

  std::vector<double> lifted;  // BPOW's input: x, y, z, sqrt(W - w)
  const double* vertices = data.data();
  if (weighted) {
    const double* w = data.data() + 3 * n;
    const double top = n > 0 ? *std::max_element(w, w + n) : 0.0;
    lifted.resize(static_cast<std::size_t>(4 * n));
    for (long i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) lifted[4 * i + c] = data[3 * i + c];
      lifted[4 * i + 3] = std::sqrt(top - w[i]);
    }
    vertices = lifted.data();
  }
  const char* forced = std::getenv("GEOGRAM_ENGINE");
  const std::string engine =
      weighted ? "BPOW" : forced != nullptr ? forced : threads > 1 ? "PDEL" : "BDEL";
  const auto t0 = Clock::now();
  GEO::Delaunay_var tr = GEO::Delaunay::create(weighted ? 4 : 3, engine);
  tr->set_vertices(static_cast<GEO::index_t>(n), vertices);
  const auto t1 = Clock::now();
  const GEO::index_t n_cells = tr->nb_cells();  // finite ones only: keeps_infinite is off
  std::vector<std::int64_t> cells(4 * static_cast<std::size_t>(n_cells));
  for (GEO::index_t c = 0; c < n_cells; ++c)
    for (GEO::index_t i = 0; i < 4; ++i) cells[4 * c + i] = tr->cell_vertex(c, i);
  const auto t2 = Clock::now();
  std::vector<std::int64_t> neighbours(4 * static_cast<std::size_t>(n_cells));
  for (GEO::index_t c = 0; c < n_cells; ++c)
    for (GEO::index_t f = 0; f < 4; ++f) {
      const GEO::index_t d = tr->cell_adjacent(c, f);  // NO_CELL past the hull
      neighbours[4 * c + f] = d >= n_cells ? -1 : static_cast<std::int64_t>(d);
    }
  const auto t3 = Clock::now();
  std::printf("{\"build\": %.6f, \"copy_out\": %.6f, \"copy_neighbours\": %.6f, "
              "\"cells\": %zu, \"engine\": \"%s\"}\n",
              seconds(t0, t1), seconds(t1, t2), seconds(t2, t3),
              static_cast<std::size_t>(n_cells), engine.c_str());
  GEO::terminate();
  return 0;
}
