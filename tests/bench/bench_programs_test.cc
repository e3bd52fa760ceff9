// wbc-bench and wbc-self-collision-bench as processes: --help exits 0 and
// says what the exit status means; a bad option or value exits 2. (Neither
// takes an input file: both read the project's COMAN and squat stack.)

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/support/program_run.h"

#ifndef WBC_BENCH_EXE
#error "WBC_BENCH_EXE must be the path of wbc-bench"
#endif
#ifndef WBC_SELF_COLLISION_BENCH_EXE
#error "WBC_SELF_COLLISION_BENCH_EXE must be the path of wbc-self-collision-bench"
#endif

namespace {

TEST_CASE("wbc-bench --help exits 0, bad options and values exit 2", "[bench][process]") {
  const auto help = wbc::test::RunProgram({WBC_BENCH_EXE, "--help"}, 30.0);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--back-end NAME") && Catch::Contains("Exit status:"));
  wbc::test::CheckUsageErrors(WBC_BENCH_EXE,
                   {{{"--no-such-option"}, "unknown argument '--no-such-option'"},
                    {{"--ticks", "0"}, "--ticks: expected an integer > 0, got '0'"},
                    {{"--ticks"}, "--ticks needs a value"},
                    {{"--back-end", "simplex"}, "--back-end: expected active-set or ipopt"},
                    {{"--ticks=0"}, "--ticks: expected an integer > 0, got '0'"},
                    {{"--json=yes"}, "--json takes no value"}}, true);
}

TEST_CASE("wbc-self-collision-bench --help exits 0, bad options and values exit 2",
          "[bench][process]") {
  const auto help = wbc::test::RunProgram({WBC_SELF_COLLISION_BENCH_EXE, "--help"}, 30.0);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--repeat N") && Catch::Contains("Exit status:"));
  wbc::test::CheckUsageErrors(WBC_SELF_COLLISION_BENCH_EXE,
                   {{{"--no-such-option"}, "unknown argument '--no-such-option'"},
                    {{"--repeat", "0"}, "--repeat: expected an integer > 0, got '0'"},
                    {{"--d-detect", "0"}, "--d-detect: expected a distance > d_safe"},
                    {{"--repeat=-1"}, "--repeat: expected an integer > 0, got '-1'"},
                    {{"--max-pairs"}, "--max-pairs needs a value"}}, true);
}

}  // namespace
