#pragma once
// FUZZ_CHECK: a contract the fuzz targets assert, in every build type (a
// failed check prints the condition and aborts, which libFuzzer and the
// replay runner both report with the input).

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(condition)                                                          \
  do {                                                                                 \
    if (!(condition)) {                                                                \
      std::fprintf(stderr, "%s:%d: FUZZ_CHECK failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                    \
    }                                                                                  \
  } while (0)
