// wbc-model-info and wbc-urdf2mjcf as processes: --help exits 0 and says
// what the exit status means; a bad option, an old spelling or a bad value
// exits 2; an unreadable or invalid URDF or MJCF exits 2 naming the file; a
// failure after the input was read (an output that cannot be written) exits 1.

#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/support/coman.h"
#include "tests/support/program_run.h"

#ifndef WBC_MODEL_INFO_EXE
#error "WBC_MODEL_INFO_EXE must be the path of wbc-model-info"
#endif
#ifndef WBC_URDF2MJCF_EXE
#error "WBC_URDF2MJCF_EXE must be the path of wbc-urdf2mjcf"
#endif

namespace {

using wbc::test::RunProgram;
using wbc::test::SourcePath;
using wbc::test::TemporaryFile;

constexpr const char* kNotXml = "<robot name='x'><link name=\n";

TEST_CASE("wbc-model-info --help exits 0 with the options and the exit status", "[model][process]") {
  const auto run = RunProgram({WBC_MODEL_INFO_EXE, "--help"}, 30.0);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("--mjcf PATH") && Catch::Contains("--duration S") &&
                          Catch::Contains("Exit status:"));
}

TEST_CASE("wbc-model-info refuses bad options, old spellings and bad values with status 2",
          "[model][process]") {
  wbc::test::CheckUsageErrors(WBC_MODEL_INFO_EXE,
                   {{{"--no-such-option", "x"}, "unknown option --no-such-option"},
                    {{"--no-such-option"}, "unknown option --no-such-option"},
                    {{"--scene", SourcePath("mjcf/coman_scene.xml")}, "--scene is now --mjcf"},
                    {{"--stand-s", "1"}, "--stand-s is now --duration"},
                    {{"--duration", "soon"}, "--duration: expected seconds >= 0, got 'soon'"},
                    {{"--duration", "-1"}, "--duration: expected seconds >= 0"},
                    {{"--urdf"}, "--urdf needs a value"},
                    {{"--duration=soon"}, "--duration: expected seconds >= 0, got 'soon'"},
                    {{"--help=1"}, "--help takes no value"}}, false);
}

TEST_CASE("wbc-model-info with an unreadable or invalid URDF or MJCF exits 2 naming the file",
          "[model][process]") {
  const TemporaryFile bad("model_info_bad.xml", kNotXml);
  for (const std::string option : {"--urdf", "--mjcf"}) {
    for (const std::string& path : {bad.path(), std::string("/nonexistent/robot.xml")}) {
      const auto run = RunProgram({WBC_MODEL_INFO_EXE, option, path, "--duration", "0"}, 30.0);
      INFO(option << " " << path << "\nstderr: " << run.err);
      CHECK(run.exit_code == 2);
      CHECK_THAT(run.err, Catch::Contains(path));
      CHECK(run.out.empty());
    }
  }
}

TEST_CASE("wbc-model-info loads COMAN and stands it", "[model][process]") {
  const auto run = RunProgram({WBC_MODEL_INFO_EXE, "--mjcf", SourcePath("mjcf/coman_scene.xml"),
                               "--duration", "0.2"},
                              60.0);
  INFO("stderr: " << run.err);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("29 actuated joints") && Catch::Contains("stood 0.2 s"));
}

TEST_CASE("wbc-urdf2mjcf --help exits 0 with the options and the exit status", "[model][process]") {
  const auto run = RunProgram({WBC_URDF2MJCF_EXE, "--help"}, 30.0);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("-o, --out OUT.xml") && Catch::Contains("Exit status:"));
}

TEST_CASE("wbc-urdf2mjcf refuses bad options, old spellings and bad values with status 2",
          "[model][process]") {
  const std::string urdf = SourcePath("model/coman/coman.urdf");
  wbc::test::CheckUsageErrors(WBC_URDF2MJCF_EXE,
                   {{{urdf, "--no-such-option", "-o", "/tmp/x.xml"}, "unknown option '--no-such-option'"},
                    {{urdf, "--output", "/tmp/x.xml"}, "--output is now --out"},
                    {{urdf}, "no output file given"},
                    {{"-o", "/tmp/x.xml"}, "no URDF given"},
                    {{urdf, "--timestep", "fast", "-o", "/tmp/x.xml"}, "--timestep: expected a number"},
                    {{urdf, "--timestep", "0", "-o", "/tmp/x.xml"}, "timestep must be > 0"},
                    {{urdf, "--timestep=0", "-o", "/tmp/x.xml"}, "timestep must be > 0"},
                    {{urdf, "--scene=yes", "-o", "/tmp/x.xml"}, "--scene takes no value"}}, false);
}

TEST_CASE("wbc-urdf2mjcf: a bad URDF or SRDF exits 2, an unwritable output 1, a good run 0",
          "[model][process]") {
  const std::string urdf = SourcePath("model/coman/coman.urdf");
  const std::string srdf = SourcePath("model/coman/coman.srdf");
  const TemporaryFile bad("urdf2mjcf_bad.xml", kNotXml);
  const std::string out =
      (std::filesystem::temp_directory_path() /
       ("wbc_urdf2mjcf_programs_test_" + std::to_string(::getpid()) + ".xml"))
          .string();
  std::filesystem::remove(out);

  for (const auto& args : std::vector<std::vector<std::string>>{
           {bad.path(), "-o", out},
           {"/nonexistent/robot.urdf", "-o", out},
           {urdf, "--srdf", bad.path(), "-o", out}}) {
    std::vector<std::string> full{WBC_URDF2MJCF_EXE};
    full.insert(full.end(), args.begin(), args.end());
    const auto run = RunProgram(full, 30.0);
    INFO(args[0] << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_FALSE(std::filesystem::exists(out));
  }

  const auto unwritable =
      RunProgram({WBC_URDF2MJCF_EXE, urdf, "--srdf", srdf, "-o", "/nonexistent/dir/coman.xml"}, 30.0);
  CHECK(unwritable.exit_code == 1);
  CHECK_THAT(unwritable.err, Catch::Contains("cannot write '/nonexistent/dir/coman.xml'"));

  const auto good = RunProgram({WBC_URDF2MJCF_EXE, urdf, "--srdf=" + srdf, "--out", out}, 30.0);
  INFO("stderr: " << good.err);
  CHECK(good.exit_code == 0);
  CHECK(std::filesystem::file_size(out) > 1000);
  std::filesystem::remove(out);
}

}  // namespace
