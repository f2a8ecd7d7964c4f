// The replay runner: the fuzz targets built with any compiler (GCC in the
// normal build), run once on every file named or found in the directories
// named on the command line. This keeps the harnesses compiling and every
// regression input passing in the ordinary test run.
//   replay_TARGET [--budget SECONDS] [FILE|DIR]...
// With --budget, an input that takes longer fails the run (naming it): the
// fuzz gate's 10 s per-input timeout is only far away when every committed
// input runs in a tenth of it.

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  double budget = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--budget" && i + 1 < argc) {
      budget = std::atof(argv[++i]);
      continue;
    }
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file()) inputs.push_back(e.path());
    } else {
      inputs.push_back(p);
    }
  }
  std::sort(inputs.begin(), inputs.end());
  double slowest = 0;
  std::string slowest_input;
  for (const fs::path& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "replay: cannot open %s\n", p.c_str());
      return 1;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", p.c_str(), bytes.size());
    const auto t0 = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (took > slowest) slowest = took, slowest_input = p.string();
    if (budget > 0 && took > budget) {
      std::fprintf(stderr, "replay: %s took %.3f s, over the budget of %.3f s\n", p.c_str(), took, budget);
      return 1;
    }
  }
  std::fprintf(stderr, "replay: %zu inputs, all passed; the slowest %.3f s (%s)\n", inputs.size(), slowest,
               slowest_input.c_str());
  return 0;
}
