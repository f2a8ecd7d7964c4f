#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "test_util.hpp"

namespace {
// Every test case starts from the same seed, so a failure repeats whether
// the case runs alone (as ctest runs it) or after others.
struct reseed : Catch::TestEventListenerBase {
  using TestEventListenerBase::TestEventListenerBase;
  void testCaseStarting(Catch::TestCaseInfo const&) override { pt_test::rng().seed(pt_test::seed); }
};
}  // namespace
CATCH_REGISTER_LISTENER(reseed)

int main(int argc, char* argv[]) {
  // Print enough digits to see a 1e-16 error (Catch's default shows 0.0).
  Catch::StringMaker<double>::precision = 17;
  Catch::StringMaker<float>::precision = 9;
  return Catch::Session().run(argc, argv);
}
