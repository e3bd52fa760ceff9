#pragma once
// What a fuzz target asserts: a broken property aborts (libFuzzer and the
// corpus driver both report an abort as a failure), with the reason.

#include <cstdio>
#include <cstdlib>

#define WBC_FUZZ_CHECK(condition)                                                              \
  do {                                                                                         \
    if (!(condition)) {                                                                        \
      std::fprintf(stderr, "%s:%d: fuzz check failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                            \
    }                                                                                          \
  } while (0)
