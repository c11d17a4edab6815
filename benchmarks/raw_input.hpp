// The input of the peer programs of bench_delaunay.py (cgal_raw, geogram_raw):
//   PROGRAM delaunay|regular FILE N THREADS
// FILE holds n x 3 float64 points, then n float64 weights for "regular".
#pragma once

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

struct RawInput {
  long n = 0;
  int threads = 1;
  bool weighted = false;
  std::vector<double> data;  // the points, then the weights
};

/// Reads the arguments and the file; on bad arguments or a short file prints
/// why and returns the exit status (2, 1), else 0.
inline int read_raw_input(int argc, char** argv, const char* program, RawInput& input) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s delaunay|regular FILE N THREADS\n", program);
    return 2;
  }
  input.weighted = std::string(argv[1]) == "regular";
  input.n = std::atol(argv[3]);
  input.threads = std::atoi(argv[4]);
  input.data.resize(static_cast<std::size_t>(input.n) * (input.weighted ? 4 : 3));
  std::ifstream in(argv[2], std::ios::binary);
  in.read(reinterpret_cast<char*>(input.data.data()),
          static_cast<std::streamsize>(input.data.size() * 8));
  if (!in) {
    std::fprintf(stderr, "cannot read %ld points from %s\n", input.n, argv[2]);
    return 1;
  }
  return 0;
}
