// The command-line contract of DESIGN.md: exit codes, one-line errors, JSON keys.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "container/container.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "ergc/decode.h"
#include "ergc/files.h"
#include "ergc/mesh_io.h"
#include "tests/cli_runner.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

using test::CommandResult;
using test::run_ergc;

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Cli, VersionAndHelpOnEveryVerb) {
  EXPECT_EQ(run_ergc("--version").exit_code, 0);
  EXPECT_NE(run_ergc("--version").out.find("ergc"), std::string::npos);
  for (const char* verb : {"", "info ", "graph "}) {
    const CommandResult run = run_ergc(std::string(verb) + "--help");
    EXPECT_EQ(run.exit_code, 0) << verb;
    EXPECT_NE(run.out.find("Usage"), std::string::npos) << verb;
  }
  EXPECT_EQ(run_ergc("").exit_code, 2);
  EXPECT_EQ(run_ergc("frobnicate").exit_code, 2);
  EXPECT_EQ(run_ergc("graph x.off --slices 0").exit_code, 2);
}

TEST(Cli, StageLineOnlyOnATerminalAndNeverUnderJson) {
  const std::string mesh = test::temp_path("stage_torus.off");
  ASSERT_TRUE(ergc::write_mesh(test::make_torus(), mesh).is_ok());
  const CommandResult shown = test::run_ergc_on_terminal("graph " + mesh);
  EXPECT_EQ(shown.exit_code, 0);
  EXPECT_NE(shown.err.find("ergc graph: building the Reeb graph"), std::string::npos) << shown.err;
  EXPECT_NE(shown.out.find("loops       1"), std::string::npos);  // results untouched on stdout
  const CommandResult json = test::run_ergc_on_terminal("graph " + mesh + " --json");
  EXPECT_EQ(json.err, "");
  EXPECT_EQ(nlohmann::json::parse(json.out)["loops"], 1);
  EXPECT_EQ(run_ergc("graph " + mesh).err, "");  // stderr not a terminal
  // An error clears the line first, so the message still starts its own line.
  Mesh open = test::make_torus();
  open.triangles.pop_back();
  const std::string open_mesh = test::temp_path("stage_open.off");
  ASSERT_TRUE(ergc::write_mesh(open, open_mesh).is_ok());
  const CommandResult error = test::run_ergc_on_terminal("graph " + open_mesh);
  EXPECT_EQ(error.exit_code, 4);
  EXPECT_NE(error.err.find("(0:00)\r\033[Kergc: error: " + open_mesh), std::string::npos)
      << error.err;
  std::filesystem::remove(mesh);
  std::filesystem::remove(open_mesh);
}

TEST(Cli, UnreadableInputIsExitThreeWithOneLine) {
  const std::string missing = test::temp_path("missing.off");
  CommandResult run = run_ergc("info " + missing);
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(lines(run.err), 1u) << run.err;
  EXPECT_EQ(run.err.rfind("ergc: error: " + missing, 0), 0u) << run.err;

  const std::string unknown = test::temp_path("mesh.xyz");
  std::ofstream(unknown) << "1 2 3\n";
  run = run_ergc("info " + unknown);
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(lines(run.err), 1u);
  std::filesystem::remove(unknown);

  const std::string garbage = test::temp_path("garbage.off");
  std::ofstream(garbage) << "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n";
  run = run_ergc("graph " + garbage + " --json");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(lines(run.err), 1u) << run.err;
  EXPECT_TRUE(run.out.empty());
  std::filesystem::remove(garbage);
}

TEST(Cli, InfoReportsOpenMeshAndGraphRefusesIt) {
  Mesh mesh = test::make_sphere();
  mesh.triangles.pop_back();
  const std::string path = test::temp_path("open.off");
  ASSERT_TRUE(ergc::write_mesh(mesh, path).is_ok());
  CommandResult run = run_ergc("info " + path + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto info = nlohmann::json::parse(run.out);
  for (const char* key :
       {"vertices", "faces", "edges", "components", "boundary_edges", "nonmanifold_edges", "closed",
        "manifold", "orientable", "euler", "genus"}) {
    EXPECT_TRUE(info.contains(key)) << key;
  }
  EXPECT_EQ(info["boundary_edges"], 3);
  EXPECT_EQ(info["closed"], false);
  run = run_ergc("graph " + path);
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_EQ(lines(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find("1 boundary loops"), std::string::npos) << run.err;
  std::filesystem::remove(path);
}

TEST(Cli, GraphJsonHasTheContractKeysAndWritesEveryExport) {
  const std::string path = test::temp_path("torus.ply");
  ASSERT_TRUE(ergc::write_mesh(test::make_torus(1.0, 0.35, 48, 24, {1, 0, 0}), path).is_ok());
  for (const char* ext : {".json", ".dot", ".glb"}) {
    const std::string out = test::temp_path(std::string("graph") + ext);
    const CommandResult run =
        run_ergc("graph " + path + " --direction z --slices 16 --json -o " + out);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    for (const char* key : {"slices", "levels", "refinements", "nodes", "arcs", "loops", "euler",
                            "genus", "morse_ok", "seconds"}) {
      EXPECT_TRUE(json.contains(key)) << key;
    }
    EXPECT_EQ(json["nodes"]["total"], 4);
    EXPECT_EQ(json["nodes"]["saddle"], 2);
    EXPECT_EQ(json["arcs"], 4);
    EXPECT_EQ(json["loops"], 1);
    EXPECT_EQ(json["morse_ok"], true);
    EXPECT_GT(std::filesystem::file_size(out), 100u);
    if (std::string(ext) == ".json") {
      std::ifstream in(out);
      const auto doc = nlohmann::json::parse(in);
      EXPECT_EQ(doc["nodes"].size(), 4u);
      EXPECT_EQ(doc["arcs"].size(), 4u);
      EXPECT_FALSE(doc["contours"][0]["points"].empty());
    }
    std::filesystem::remove(out);
  }
  // The output never replaces the input.
  const CommandResult same = run_ergc("graph " + path + " -o " + path);
  EXPECT_NE(same.exit_code, 0);
  EXPECT_TRUE(ergc::read_mesh(path).has_value());
  std::filesystem::remove(path);
}

TEST(Cli, LevelsAndDirectionAreParsed) {
  const std::string path = test::temp_path("torus_levels.off");
  ASSERT_TRUE(ergc::write_mesh(test::make_torus(1.0, 0.35, 48, 24, {1, 0, 0}), path).is_ok());
  CommandResult run = run_ergc("graph " + path + " --levels 0 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["nodes"]["handle_like"], 2);
  run = run_ergc("graph " + path + " --direction 0,0,2 --levels 0 --json");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run_ergc("graph " + path + " --direction 0,0,0").exit_code, 2);
  EXPECT_EQ(run_ergc("graph " + path + " --direction w").exit_code, 2);
  EXPECT_EQ(run_ergc("graph " + path + " --levels 1,abc").exit_code, 2);
  EXPECT_EQ(run_ergc("graph " + path + " --levels 5").exit_code, 2);  // outside the mesh
  std::filesystem::remove(path);
}

TEST(Cli, HostileOptionValuesAreUsageErrors) {
  const std::string path = test::temp_path("sphere_options.off");
  ASSERT_TRUE(ergc::write_mesh(test::make_sphere(1.0, 12, 24), path).is_ok());
  const std::string out = test::temp_path("sphere_options.erg");
  // NaN slipped through CLI11's PositiveNumber.
  for (const char* value : {"nan", "-nan", "inf", "1e999", "0x"}) {
    const CommandResult run = run_ergc("encode " + path + " -o " + out + " --tolerance " + value);
    EXPECT_EQ(run.exit_code, 2) << value << ": " << run.err;
    EXPECT_EQ(run_ergc("encode " + path + " -o " + out + " --simplify " + value).exit_code, 2);
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  // Huge and tiny components are a direction like any other; only zero is not.
  CommandResult run = run_ergc("graph " + path + " --direction 1e308,1e308,0 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto direction = nlohmann::json::parse(run.out)["direction"];
  EXPECT_NEAR(direction[0].get<double>(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(direction[1].get<double>(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(run_ergc("graph " + path + " --direction 0,1e-320,0").exit_code, 0);
  run = run_ergc("graph " + path + " --direction 0,-0,0");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("must not be zero"), std::string::npos) << run.err;
  std::filesystem::remove(path);
}

TEST(Cli, FlatToThePrecisionOfItsHeightsIsATopologyRefusal) {
  // A tetrahedron whose heights span one step of the doubles at 1: every
  // uniform level rounds onto a vertex height. Like any flat mesh: exit 4.
  const std::string path = test::temp_path("flat_ulp.off");
  std::ofstream(path) << "OFF\n4 4 0\n0 0 1\n1 0 1\n0 1 1\n0.3 0.3 1.0000000000000002\n"
                         "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const CommandResult run = run_ergc("encode " + path + " -o " + test::temp_path("flat.erg"));
  EXPECT_EQ(run.exit_code, 4) << run.err;
  EXPECT_NE(run.err.find("flat along the direction to within the precision of its heights"),
            std::string::npos)
      << run.err;
  std::filesystem::remove(path);
}

TEST(Cli, InfoRefusesTheSketchesDecodeRefuses) {
  // A sketch whose arcs are gone: info used to describe it, decode refused it.
  auto prepared = erg::prepare_mesh(test::make_torus(1.0, 0.35, 32, 16));
  ASSERT_TRUE(prepared.has_value());
  auto graph = erg::build_erg(*prepared, {});
  ASSERT_TRUE(graph.has_value());
  Sketch sketch = encoder::encode_graph(*graph, prepared->topology, {});
  sketch.arcs.clear();
  const std::string path = test::temp_path("no_arcs.erg");
  ASSERT_TRUE(test::write_sketch(path, sketch, {}).is_ok());
  for (const std::string& verb : {"info " + path, "info --json " + path,
                                  "decode " + path + " -o " + test::temp_path("no_arcs.obj")}) {
    const CommandResult run = run_ergc(verb);
    EXPECT_EQ(run.exit_code, 3) << verb;
    EXPECT_EQ(run.err, "ergc: error: " + path +
                           ": sketch: contour 0 bounds 0 patches below it and 0 above (a closed "
                           "surface needs one each)\n")
        << verb;
    EXPECT_TRUE(run.out.empty()) << verb;
  }
  std::filesystem::remove(path);
}

// The hidden temporary files of `dir`: ".NAME.ergc-tmp-HOST-PID-XXXXXXXXXX".
std::vector<std::string> temporaries_in(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code error;  // files come and go while we look: no exceptions
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".ergc-tmp-") != std::string::npos) found.push_back(name);
  }
  return found;
}

TEST(Cli, SignalDuringASingleFileWriteLeavesNothingBehind) {
  // SIGTERM while `ergc repair` writes a large output used to leave the
  // full-size hidden temporary file; only batch mode cleaned up.
  const std::string dir = test::temp_path("signal_dir");
  std::filesystem::create_directories(dir);
  const std::string input = dir + "/big.ply", output = dir + "/big.obj";
  ASSERT_TRUE(ergc::write_mesh(test::make_sphere(1.0, 400, 800), input).is_ok());
  bool caught = false;
  for (int attempt = 0; attempt < 3 && !caught; ++attempt) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::execl(ERGC_BINARY, ERGC_BINARY, "repair", input.c_str(), "-o", output.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    int status = 0;
    pid_t done = 0;
    while ((done = ::waitpid(child, &status, WNOHANG)) == 0 &&
           std::chrono::steady_clock::now() < deadline) {
      if (!temporaries_in(dir).empty()) {
        ::kill(child, SIGTERM);
        caught = true;
        break;
      }
    }
    if (done == 0) {
      ASSERT_EQ(::waitpid(child, &status, 0), child);
    }
    if (!caught) {
      std::filesystem::remove(output);
      continue;
    }
    ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_EQ(temporaries_in(dir), std::vector<std::string>{});
    EXPECT_FALSE(std::filesystem::exists(output));
  }
  EXPECT_TRUE(caught) << "the write was never seen in flight";
  std::filesystem::remove_all(dir);
}

TEST(Cli, StaleTemporariesOfDeadProcessesAreRemoved) {
  // What SIGKILL leaves: a later write into the folder removes the files of
  // processes of this host that no longer exist, and no one else's.
  const std::string dir = test::temp_path("stale_dir");
  std::filesystem::create_directories(dir);
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::string name(host);
  for (char& c : name) {
    if (c == '-' || c == '/' || c == '.') c = '_';
  }
  const std::string dead = dir + "/.old.erg.ergc-tmp-" + name + "-999999999-abcdefghij";
  const std::string alive =
      dir + "/.old.erg.ergc-tmp-" + name + "-" + std::to_string(::getpid()) + "-abcdefghij";
  const std::string other_host = dir + "/.old.erg.ergc-tmp-elsewhere-999999999-abcdefghij";
  for (const std::string& path : {dead, alive, other_host}) std::ofstream(path) << "partial";
  const std::string mesh = dir + "/sphere.off";
  ASSERT_TRUE(ergc::write_mesh(test::make_sphere(1.0, 8, 16), mesh).is_ok());
  ASSERT_EQ(run_ergc("encode " + mesh + " -o " + dir + "/sphere.erg --slices 8").exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dead));
  EXPECT_TRUE(std::filesystem::exists(alive));
  EXPECT_TRUE(std::filesystem::exists(other_host));
  std::filesystem::remove_all(dir);
}

TEST(Cli, EncodeIsDeterministicAcrossProcesses) {
  // A CAD mesh with many collinear contour points: a joint CGAL
  // simplification of a level ordered its contours by handle address, so
  // address-space randomisation changed the bytes from run to run.
  const std::string mesh = test::shared_mesh("good/1002_tray_bottom.STL");
  if (mesh.empty()) GTEST_SKIP() << "corpus not present";
  // The sanitized build checks the fixed slicing, where that simplification
  // runs too: four default encodes of the tray took 440 s under ASan.
  const std::string slicing = test::kSanitizedBuild ? " --slices 32" : "";
  std::string first;
  for (int run = 0; run < 4; ++run) {
    const std::string out = test::temp_path("tray_" + std::to_string(run) + ".erg");
    ASSERT_EQ(run_ergc("encode " + mesh + " -o " + out + slicing).exit_code, 0);
    std::ifstream in(out, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::filesystem::remove(out);
    if (run == 0) {
      first = bytes;
    } else {
      EXPECT_EQ(bytes, first) << "run " << run;
    }
  }
}

// ---------------------------------------------------------------------------
// encode, decode and compare (moved here so that every CLI test is in one file).

class EncodeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (std::filesystem::temp_directory_path() / ("ergc_enc_" + std::to_string(::getpid())))
               .string();
    std::filesystem::create_directories(dir_);
    mesh_ = dir_ + "/torus.off";
    ASSERT_TRUE(ergc::write_mesh(test::make_torus(1.0, 0.35, 48, 24, {1, 0, 0}), mesh_).is_ok());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_, mesh_;
};

TEST_F(EncodeCli, JsonHasTheContractKeysAndInfoReadsTheFileBack) {
  const std::string out = dir_ + "/t.erg";
  const CommandResult run = run_ergc("encode " + mesh_ + " -o " + out + " --slices 12 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"slices", "levels", "refinements", "nodes", "arcs", "loops", "euler",
                          "genus", "morse_ok", "seconds", "bytes", "sections"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  for (const char* key : {"total", "min", "max", "saddle", "degenerate", "handle_like", "macro"}) {
    EXPECT_TRUE(json["nodes"].contains(key)) << key;
  }
  EXPECT_EQ(json["genus"], 1);
  EXPECT_EQ(json["bytes"].get<std::size_t>(), std::filesystem::file_size(out));
  std::size_t sum = 5;
  for (const auto& [name, bytes] : json["sections"].items()) sum += bytes.get<std::size_t>();
  EXPECT_EQ(sum, json["bytes"].get<std::size_t>());

  const CommandResult info = run_ergc("info " + out + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto i = nlohmann::json::parse(info.out);
  EXPECT_EQ(i["genus"], 1);
  EXPECT_EQ(i["original"]["genus_per_component"], nlohmann::json::array({1}));
  EXPECT_EQ(i["nodes"]["total"], json["nodes"]["total"]);
  EXPECT_EQ(i["arcs"], json["arcs"]);
  EXPECT_EQ(i["version"], 5);
  EXPECT_EQ(i["max_error"], 0);  // fixed slicing: no error record
  EXPECT_EQ(json["max_error"], 0);
  EXPECT_EQ(run_ergc("info " + out).exit_code, 0);

  // --draco, --tolerance and --bits produce valid files too.
  for (const char* extra : {"--draco", "--tolerance 0.01", "--sections 2 --bits 16"}) {
    const CommandResult other =
        run_ergc("encode " + mesh_ + " -o " + dir_ + "/o.erg --slices 12 --json " + extra);
    ASSERT_EQ(other.exit_code, 0) << extra << other.err;
    EXPECT_EQ(run_ergc("info " + dir_ + "/o.erg --json").exit_code, 0) << extra;
  }
  EXPECT_EQ(run_ergc("encode " + mesh_ + " -o x.erg --sections 2 --tolerance 0.1").exit_code, 2);
  EXPECT_EQ(run_ergc("encode " + mesh_ + " -o x.erg --bits 40").exit_code, 2);
}

// The default is the error-bounded encoder at 0.02; what it reports, the
// file says, and `ergc compare` of the decoded file measures the same.
TEST_F(EncodeCli, DefaultIsErrorBoundedAndReportsWhatCompareMeasures) {
  const std::string out = dir_ + "/t.erg", decoded = dir_ + "/t.ply";
  const CommandResult run = run_ergc("encode " + mesh_ + " -o " + out + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"bytes", "max_error", "hausdorff_rel", "mean_rel", "direction", "slices",
                          "error_met", "intermediate_sections", "trials"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["max_error"], 0.02);
  EXPECT_TRUE(json["error_met"].get<bool>());
  EXPECT_LE(json["hausdorff_rel"].get<double>(), 0.02);
  EXPECT_EQ(json["direction"], nlohmann::json::array({0.0, 0.0, 1.0}));
  EXPECT_EQ(json["nodes"]["total"], 4);
  EXPECT_EQ(json["loops"], 1);

  const CommandResult info = run_ergc("info " + out + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto i = nlohmann::json::parse(info.out);
  EXPECT_EQ(i["max_error"], 0.02);
  EXPECT_NEAR(i["hausdorff_rel"].get<double>(), json["hausdorff_rel"].get<double>(), 1e-5);
  EXPECT_NEAR(i["mean_rel"].get<double>(), json["mean_rel"].get<double>(), 1e-5);

  ASSERT_EQ(run_ergc("decode " + out + " -o " + decoded).exit_code, 0);
  const CommandResult compared = run_ergc("compare " + mesh_ + " " + decoded + " --json");
  ASSERT_EQ(compared.exit_code, 0) << compared.err;
  const auto c = nlohmann::json::parse(compared.out);
  EXPECT_NEAR(c["hausdorff_rel"].get<double>(), json["hausdorff_rel"].get<double>(), 1e-9);
}

TEST_F(EncodeCli, MaxErrorExcludesAFixedSlicingAndRequireErrorIsExitFour) {
  const std::string out = dir_ + "/t.erg";
  for (const char* fixed : {"--slices 8", "--sections 2", "--tolerance 0.01", "--levels 0,0.1"}) {
    const CommandResult run =
        run_ergc("encode " + mesh_ + " -o " + out + " --max-error 0.02 " + fixed);
    EXPECT_EQ(run.exit_code, 2) << fixed;
  }
  for (const char* bad : {"0", "-0.1", "1", "nan"}) {
    EXPECT_EQ(run_ergc("encode " + mesh_ + " -o " + out + " --max-error " + bad).exit_code, 2)
        << bad;
  }
  EXPECT_FALSE(std::filesystem::exists(out));

  // Out of reach: the closest sketch is written and reported, exit 0; under
  // --require-error exit 4 and nothing is written. (The loop climbs every
  // slicing for this: too slow for the sanitized build.)
  if (test::kSanitizedBuild) GTEST_SKIP() << "the unreachable target runs in the Release suite";
  Mesh coarse = test::make_sphere(1.0, 6, 12);
  const std::string sphere = dir_ + "/sphere.off";
  ASSERT_TRUE(ergc::write_mesh(coarse, sphere).is_ok());
  CommandResult run = run_ergc("encode " + sphere + " -o " + out + " --max-error 0.0002 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto json = nlohmann::json::parse(run.out);
  EXPECT_FALSE(json["error_met"].get<bool>());
  EXPECT_GT(json["hausdorff_rel"].get<double>(), 0.0002);
  std::filesystem::remove(out);
  run = run_ergc("encode " + sphere + " -o " + out + " --max-error 0.0002 --require-error");
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_NE(run.err.find("no sketch found within 0.0002"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// z is one of the candidates, so the chosen sketch is never larger than z's.
TEST_F(EncodeCli, DirectionAutoKeepsTheSmallestSketchAmongZAndThePrincipalAxes) {
  const std::string out = dir_ + "/t.erg";
  CommandResult run = run_ergc("encode " + mesh_ + " -o " + out + " --max-error 0.05 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto along_z = nlohmann::json::parse(run.out);
  run = run_ergc("encode " + mesh_ + " -o " + out + " --max-error 0.05 --direction auto --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto best = nlohmann::json::parse(run.out);
  EXPECT_GE(best["directions_tried"].get<int>(), 2);
  EXPECT_LE(best["directions_tried"].get<int>(), 4);
  EXPECT_TRUE(best["error_met"].get<bool>());
  EXPECT_LE(best["bytes"].get<std::size_t>(), along_z["bytes"].get<std::size_t>());
  EXPECT_EQ(best["loops"], 1);
  const auto d = best["direction"];
  EXPECT_NEAR(std::hypot(d[0].get<double>(), d[1].get<double>(), d[2].get<double>()), 1, 1e-12);
  // The file stores the direction it was sliced along.
  const auto info = nlohmann::json::parse(run_ergc("info " + out + " --json").out);
  EXPECT_EQ(info["direction"], d);
  EXPECT_EQ(run_ergc("graph " + mesh_ + " --direction auto").exit_code, 2);
}

TEST_F(EncodeCli, OpenMeshIsExitFourAndLeavesNoFile) {
  Mesh open = test::make_sphere();
  open.triangles.pop_back();
  const std::string path = dir_ + "/open.off";
  ASSERT_TRUE(ergc::write_mesh(open, path).is_ok());
  const std::string out = dir_ + "/open.erg";
  const CommandResult run = run_ergc("encode " + path + " -o " + out);
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
}

TEST_F(EncodeCli, NeverOverwritesTheInputAndCorruptSketchIsExitThree) {
  const auto before = std::filesystem::file_size(mesh_);
  CommandResult run = run_ergc("encode " + mesh_ + " -o " + mesh_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(std::filesystem::file_size(mesh_), before);

  const std::string out = dir_ + "/c.erg";
  ASSERT_EQ(run_ergc("encode " + mesh_ + " -o " + out + " --slices 8").exit_code, 0);
  std::string bytes;
  {
    std::ifstream in(out, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() / 2] ^= 0x10;
  {
    std::ofstream o(out, std::ios::binary | std::ios::trunc);
    o << bytes;
  }
  run = run_ergc("info " + out);
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
  EXPECT_NE(run.err.find("c.erg"), std::string::npos);
  // A truncated sketch without the .erg extension is still recognized by its magic.
  const std::string renamed = dir_ + "/sketch.bin";
  {
    std::ofstream o(renamed, std::ios::binary);
    o << bytes.substr(0, 20);
  }
  EXPECT_EQ(run_ergc("info " + renamed).exit_code, 3);
}

// The decode and compare verbs through the binary (DESIGN's CLI contract).
using test::temp_path;
using CliRun = test::CommandResult;

TEST(DecodeCli, JsonKeysAndEveryOutputFormat) {
  const std::string erg = temp_path("torus.erg");
  ASSERT_TRUE(test::write_sketch(erg, test::graph_sketch(test::make_torus(), {1, 0, 0}, 32, 4), {})
                  .is_ok());
  for (const char* ext : {"glb", "gltf", "obj", "ply", "off", "stl"}) {
    const std::string out = temp_path(std::string("torus.") + ext);
    const CliRun run = run_ergc("decode " + erg + " -o " + out + " --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    for (const char* key :
         {"vertices", "faces", "closed", "manifold", "euler", "genus", "components",
          "original_genus", "original_components", "topology_ok", "seconds"}) {
      EXPECT_TRUE(json.contains(key)) << key;
    }
    EXPECT_EQ(json["genus"], 1);
    EXPECT_EQ(json["topology_ok"], true);
    auto back = ergc::read_mesh(out);
    ASSERT_TRUE(back.has_value()) << ext << ": " << back.status().message();
    const TopologyReport r = measure_topology(*back);
    EXPECT_TRUE(r.closed) << ext;
    EXPECT_EQ(r.genus.value_or(-1), 1) << ext;
    std::filesystem::remove(out);
  }
  const std::string draco = temp_path("torus_draco.glb");
  EXPECT_EQ(run_ergc("decode " + erg + " -o " + draco + " --draco").exit_code, 0);
  EXPECT_GT(std::filesystem::file_size(draco), 0u);
  std::filesystem::remove(draco);
  EXPECT_EQ(run_ergc("decode " + erg + " -o " + temp_path("x.obj") + " --draco").exit_code, 2);
  EXPECT_EQ(run_ergc("decode " + erg + " -o " + temp_path("x.xyz")).exit_code, 2);
  EXPECT_EQ(run_ergc("decode " + temp_path("missing.erg") + " -o " + temp_path("x.glb")).exit_code,
            3);
  std::filesystem::remove(erg);
}

TEST(DecodeCli, DecimationAndCompressionOptions) {
  const std::string erg = temp_path("budget.erg");
  ASSERT_TRUE(test::write_sketch(erg, test::graph_sketch(test::make_torus())).is_ok());
  const std::string glb = temp_path("budget.glb");
  const CliRun budget = run_ergc("decode " + erg + " -o " + glb + " --triangles 300 --json");
  ASSERT_EQ(budget.exit_code, 0) << budget.err;
  const auto json = nlohmann::json::parse(budget.out);
  EXPECT_LE(json["faces"].get<int>(), 300);
  EXPECT_GT(json["triangles_before_decimation"].get<int>(), 300);
  EXPECT_EQ(json["genus"], 1);
  auto back = ergc::read_mesh(glb);  // Draco, with normals: read back
  ASSERT_TRUE(back.has_value()) << back.status().message();
  EXPECT_EQ(back->triangle_count(), json["faces"].get<std::size_t>());
  // The default GLB is the Draco one, byte for byte; meshopt on request.
  const std::string default_bytes = test::read_bytes(glb);
  EXPECT_NE(default_bytes.find("\"extensionsRequired\":[\"KHR_draco_mesh_compression\"]"),
            std::string::npos);
  const std::string named = temp_path("budget_named.glb");
  ASSERT_EQ(
      run_ergc("decode " + erg + " -o " + named + " --triangles 300 --compress draco").exit_code,
      0);
  EXPECT_EQ(test::read_bytes(named), default_bytes);
  ASSERT_EQ(
      run_ergc("decode " + erg + " -o " + named + " --triangles 300 --compress meshopt").exit_code,
      0);
  EXPECT_NE(test::read_bytes(named).find("EXT_meshopt_compression"), std::string::npos);
  std::filesystem::remove(named);
  // A glTF output is decimated by default, as --decimate does: within
  // half the sketch's error (0.01 of the diagonal here: this sketch records
  // none). --max-error 0 keeps every triangle, and so do the mesh
  // formats unless asked.
  const CliRun full = run_ergc("decode " + erg + " -o " + glb + " --max-error 0 --json");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const auto full_json = nlohmann::json::parse(full.out);
  EXPECT_EQ(full_json["faces"], full_json["triangles_before_decimation"]);
  for (const std::string& ask : {std::string(), std::string(" --decimate")}) {
    for (const char* ext : {".glb", ".gltf"}) {
      const CliRun decimated = run_ergc("decode " + erg + " -o " +
                                        temp_path(std::string("budget") + ext) + ask + " --json");
      ASSERT_EQ(decimated.exit_code, 0) << decimated.err;
      const auto decimated_json = nlohmann::json::parse(decimated.out);
      EXPECT_LT(decimated_json["faces"], full_json["faces"]) << ext << ask;
      EXPECT_EQ(decimated_json["triangles_before_decimation"], full_json["faces"]) << ext << ask;
      EXPECT_GT(decimated_json["decimation_error"].get<double>(), 0) << ext << ask;
      EXPECT_LE(decimated_json["decimation_error"].get<double>(), ergc::kDefaultDecimationError)
          << ext << ask;
    }
  }
  std::filesystem::remove(temp_path("budget.gltf"));
  const CliRun obj = run_ergc("decode " + erg + " -o " + temp_path("budget.obj") + " --json");
  ASSERT_EQ(obj.exit_code, 0) << obj.err;
  EXPECT_EQ(nlohmann::json::parse(obj.out)["faces"], full_json["faces"]);
  const CliRun obj_decimated =
      run_ergc("decode " + erg + " -o " + temp_path("budget.obj") + " --decimate --json");
  ASSERT_EQ(obj_decimated.exit_code, 0) << obj_decimated.err;
  EXPECT_LT(nlohmann::json::parse(obj_decimated.out)["faces"], full_json["faces"]);
  std::filesystem::remove(temp_path("budget.obj"));
  for (const char* bad :
       {" --max-error 0.01 --triangles 100", " --decimate --triangles 100",
        " --decimate --max-error 0.01", " --compress brotli", " --draco --compress none",
        " --position-bits 17", " --max-error -1", " --triangles 0"}) {
    EXPECT_EQ(run_ergc("decode " + erg + " -o " + glb + bad).exit_code, 2) << bad;
  }
  EXPECT_EQ(
      run_ergc("decode " + erg + " -o " + temp_path("x.obj") + " --compress meshopt").exit_code, 2);
  EXPECT_EQ(run_ergc("decode " + erg + " -o " + temp_path("x.ply") + " --no-normals").exit_code, 2);
  // A budget no genus-1 surface can meet is refused, and nothing is written.
  std::filesystem::remove(glb);
  const CliRun tiny = run_ergc("decode " + erg + " -o " + glb + " --triangles 4");
  EXPECT_EQ(tiny.exit_code, 2);
  EXPECT_NE(tiny.err.find("without changing the topology"), std::string::npos) << tiny.err;
  EXPECT_FALSE(std::filesystem::exists(glb));
  std::filesystem::remove(erg);
}

// A progressive golden file (version 4, two chunks): info lists the
// chunks, --max-bytes decodes the longest prefix of whole chunks, a budget
// below chunk 0 is a usage error and a file cut at a chunk's end is corrupt.
TEST(DecodeCli, MaxBytesDecodesTheLongestPrefixOfWholeChunks) {
  const std::string erg = std::string(ERGC_TEST_DATA) + "/torus_v4.erg";
  const CliRun info = run_ergc("info " + erg + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto i = nlohmann::json::parse(info.out);
  const auto& chunks = i["chunks"];
  ASSERT_GT(chunks.size(), 1u);
  EXPECT_EQ(i["chunk_count"], chunks.size());
  EXPECT_EQ(chunks.back()["bytes"], i["bytes"]);
  const std::string out = temp_path("prefix.obj");
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    const auto budget = chunks[k]["bytes"].get<std::size_t>();
    const CliRun run =
        run_ergc("decode " + erg + " -o " + out + " --json --max-bytes " + std::to_string(budget));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    EXPECT_EQ(json["chunks"], chunks.size());
    EXPECT_EQ(json["chunks_used"], k + 1);
    EXPECT_EQ(json["bytes_used"], budget);
    EXPECT_EQ(json["hausdorff_rel"], chunks[k]["hausdorff_rel"]);
    EXPECT_EQ(json["genus"], 1);
    EXPECT_EQ(json["topology_ok"], true);
  }
  const auto first = chunks[0]["bytes"].get<std::size_t>();
  const CliRun below =
      run_ergc("decode " + erg + " -o " + out + " --max-bytes " + std::to_string(first - 1));
  EXPECT_EQ(below.exit_code, 2);
  EXPECT_EQ(below.err, "ergc: error: " + erg + ": a budget of " + std::to_string(first - 1) +
                           " bytes is below the " + std::to_string(first) +
                           " bytes of the first chunk\n");
  EXPECT_EQ(run_ergc("decode " + erg + " -o " + out + " --max-bytes 0").exit_code, 2);
  const std::string cut = temp_path("cut.erg");
  auto bytes = ergc::read_file(erg);
  ASSERT_TRUE(bytes.has_value());
  std::ofstream(cut, std::ios::binary) << bytes->substr(0, first);
  const CliRun truncated = run_ergc("decode " + cut + " -o " + out + " --max-bytes 100000");
  EXPECT_EQ(truncated.exit_code, 3);
  EXPECT_EQ(truncated.err, "ergc: error: " + cut + ": truncated: 1 of " +
                               std::to_string(chunks.size()) + " chunks (byte " +
                               std::to_string(first) + ")\n");
  std::filesystem::remove(cut);
  std::filesystem::remove(out);
}

TEST(DecodeCli, TopologyMismatchIsExitFourAndLeavesNoFile) {
  Sketch s = test::graph_sketch(test::make_torus());
  s.original.genus_per_component = {3};
  const std::string erg = temp_path("liar.erg"), out = temp_path("liar.glb");
  ASSERT_TRUE(test::write_sketch(erg, s, {}).is_ok());
  const CliRun run = run_ergc("decode " + erg + " -o " + out);
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_NE(run.err.find("genus 1"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("original genus 3"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(erg);
}

TEST(CompareCli, KeysAndRequireSameTopology) {
  const std::string a = temp_path("a.off"), b = temp_path("b.off"), c = temp_path("c.off");
  ASSERT_TRUE(ergc::write_mesh(test::make_torus(), a).is_ok());
  ASSERT_TRUE(ergc::write_mesh(test::make_torus(1.0, 0.35, 48, 24), b).is_ok());
  ASSERT_TRUE(ergc::write_mesh(test::make_sphere(), c).is_ok());
  CliRun run = run_ergc("compare " + a + " " + b + " --json --require-same-topology");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"topology_equal", "hausdorff", "hausdorff_rel", "mean", "mean_rel",
                          "diagonal", "self_intersects", "a", "b", "graph_a", "graph_b"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["topology_equal"], true);
  EXPECT_EQ(json["self_intersects"], false);
  EXPECT_LT(json["hausdorff_rel"].template get<double>(), 0.01);
  EXPECT_EQ(json["graph_a"]["loops"], 1);
  run = run_ergc("compare " + a + " " + c + " --json");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(run.out)["topology_equal"], false);
  run = run_ergc("compare " + a + " " + c + " --require-same-topology");
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  for (const auto& f : {a, b, c}) std::filesystem::remove(f);
}

TEST(CompareCli, GuardsAGltfpackPipeline) {
  // Issue 19: gltfpack's -cc output was refused ("Invalid `byteLength'"), so
  // the guard a pipeline puts around gltfpack could not run.
  const std::string dir = std::string(ERGC_TEST_DATA) + "/meshopt/";
  CliRun run = run_ergc("compare " + dir + "eight.off " + dir + "eight_cc.glb --json " +
                        "--require-same-topology");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["topology_equal"], true);
  EXPECT_EQ(json["b"]["faces"], 634);
  EXPECT_LT(json["hausdorff_rel"].get<double>(), 1e-4);
  // -si 0.2 -sa opens the surface: the guard stops the pipeline.
  run = run_ergc("compare " + dir + "eight.off " + dir + "eight_cc_si0.2_sa.glb " +
                 "--require-same-topology");
  EXPECT_EQ(run.exit_code, 4) << run.err;
  // A required extension ergc cannot read: one line naming it and the file.
  const std::string glb = temp_path("vendor.glb");
  {
    std::ifstream in(dir + "eight_cc.glb", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // A name of the same length, so that the GLB's chunk lengths still hold.
    const std::string required = "\"extensionsRequired\":[\"KHR_mesh_quantization\"";
    const std::size_t at = bytes.find(required);
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at + required.size() - 22, 21, "VENDOR_mesh_geometry1");
    std::ofstream(glb, std::ios::binary) << bytes;
  }
  run = run_ergc("compare " + dir + "eight.off " + glb + " --require-same-topology");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_NE(
      run.err.find(glb + ": requires extension VENDOR_mesh_geometry1, which ergc cannot read"),
      std::string::npos)
      << run.err;
  std::filesystem::remove(glb);
}

}  // namespace
}  // namespace ergc
