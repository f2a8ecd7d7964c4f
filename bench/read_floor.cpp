// The floor of reading a text mesh: the file's bytes read into memory and
// every number in them parsed with std::from_chars, nothing else. For
// bench/cli_bench.py. Prints the seconds taken.
//   read_floor FILE [FILE ...]
#include <charconv>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  double sum = 0;
  std::size_t numbers = 0;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string s = buf.str();
    const char* p = s.data();
    const char* end = p + s.size();
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
      const char* word = p;
      while (p < end && !(*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
      double v = 0;
      if (std::from_chars(word, p, v).ptr == p && p > word) {
        sum += v;
        ++numbers;
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%.6f %zu %g\n", seconds, numbers, sum);
  return 0;
}
