// Batch `ergc encode`: directories, per-file failures, JSON Lines, shards,
// determinism across -j, and interrupts leaving only complete outputs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "container/container.h"
#include "ergc/mesh_io.h"
#include "tests/cli_runner.h"
#include "tests/helpers.h"

namespace ergc {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::read_bytes;
using test::run_ergc;

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> objects;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) objects.push_back(nlohmann::json::parse(line));
  }
  return objects;
}

// Every regular file under `dir`, relative, sorted.
std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path().lexically_relative(dir).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class Batch : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("ergc_batch_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "in" / "sub");
  }
  void TearDown() override { fs::remove_all(root_); }

  // Three good meshes (one in a subdirectory, one gzip-free PLY) and one bad.
  void write_mixed_inputs() {
    ASSERT_TRUE(ergc::write_mesh(test::make_sphere(1.0, 12, 24), in("sphere.off")).is_ok());
    ASSERT_TRUE(
        ergc::write_mesh(test::make_torus(1.0, 0.35, 32, 16, {1, 0, 0}), in("torus.ply")).is_ok());
    ASSERT_TRUE(
        ergc::write_mesh(test::make_sphere(0.5, 10, 20, {3, 0, 0}), in("sub/ball.obj")).is_ok());
    std::ofstream(in("bad.off")) << "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n";
    std::ofstream(in("notes.txt")) << "not a mesh, not picked up\n";
  }

  std::string in(const std::string& relative) const { return (root_ / "in" / relative).string(); }
  std::string path(const std::string& relative) const { return (root_ / relative).string(); }

  fs::path root_;
};

TEST_F(Batch, DirectoryWithABadFileEncodesTheRestAndExitsThree) {
  write_mixed_inputs();
  CommandResult run = run_ergc("encode " + in("") + " -o " + path("out") + " --slices 8 --json");
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_EQ(files_under(path("out")),
            (std::vector<std::string>{"sphere.erg", "sub/ball.erg", "torus.erg"}));
  const std::vector<nlohmann::json> lines = json_lines(run.out);
  ASSERT_EQ(lines.size(), 5u) << run.out;
  std::size_t ok = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(lines[i].contains("file")) << lines[i];
    if (lines[i]["ok"] == true) {
      ++ok;
      for (const char* key : {"nodes", "arcs", "genus", "morse_ok", "seconds", "bytes", "output"}) {
        EXPECT_TRUE(lines[i].contains(key)) << key;
      }
    } else {
      EXPECT_NE(lines[i]["file"].get<std::string>().find("bad.off"), std::string::npos);
      EXPECT_EQ(lines[i]["exit_code"], 3);
      EXPECT_FALSE(lines[i]["error"].get<std::string>().empty());
    }
  }
  EXPECT_EQ(ok, 3u);
  const nlohmann::json& summary = lines[4]["summary"];
  EXPECT_EQ(summary["files"], 4);
  EXPECT_EQ(summary["ok"], 3);
  EXPECT_EQ(summary["failed"], 1);
  EXPECT_GT(summary["bytes"].get<std::uint64_t>(), 0u);
  EXPECT_TRUE(summary.contains("seconds"));

  // Human mode: one error line naming the file, nothing on stderr otherwise
  // (stderr is not a terminal here, so no progress bar).
  run = run_ergc("encode " + in("") + " -o " + path("out2") + " --slices 8 -j 2");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_EQ(run.err.rfind("ergc: error: " + in("bad.off"), 0), 0u) << run.err;
  EXPECT_EQ(files_under(path("out2")).size(), 3u);
}

TEST_F(Batch, HostileFilesAreRefusedAndTheBatchFinishes) {
  // A glTF nesting 20,000 arrays crashed the JSON parser and with it the
  // whole batch; a FIFO blocked it forever.
  write_mixed_inputs();
  std::ofstream(in("deep.gltf")) << R"({"asset":{"version":"2.0"},"extras":)"
                                 << std::string(20000, '[') << std::string(20000, ']') << "}";
  // The scan of a directory takes regular files only; a FIFO named on the
  // command line is read, and refused.
  ASSERT_EQ(::mkfifo(path("fifo.off").c_str(), 0600), 0);
  const CommandResult run = run_ergc("encode " + in("") + " " + path("fifo.off") + " -o " +
                                     path("out") + " --slices 8 --json -j 2");
  EXPECT_EQ(run.exit_code, 3) << run.err;
  const std::vector<nlohmann::json> lines = json_lines(run.out);
  ASSERT_EQ(lines.size(), 7u) << run.out;
  std::set<std::string> refused;
  for (std::size_t i = 0; i < 6; ++i) {
    if (lines[i]["ok"] == false) {
      refused.insert(fs::path(lines[i]["file"].get<std::string>()).filename().string());
      EXPECT_EQ(lines[i]["exit_code"], 3) << lines[i];
    }
  }
  EXPECT_EQ(refused, (std::set<std::string>{"bad.off", "deep.gltf", "fifo.off"}));
  EXPECT_EQ(lines[6]["summary"]["ok"], 3);
  EXPECT_EQ(lines[6]["summary"]["failed"], 3);
}

TEST_F(Batch, SeveralFilesAndAllGoodExitsZero) {
  write_mixed_inputs();
  const CommandResult run = run_ergc("encode " + in("sphere.off") + " " + in("sub/ball.obj") +
                                     " -o " + path("out") + " --slices 8");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(files_under(path("out")), (std::vector<std::string>{"ball.erg", "sphere.erg"}));
}

TEST_F(Batch, ShardsPartitionTheInputs) {
  write_mixed_inputs();
  std::set<std::string> seen[2];
  for (int i = 0; i < 2; ++i) {
    const CommandResult run = run_ergc("encode " + in("") + " -o " + path("out") +
                                       " --slices 8 --json --shard " + std::to_string(i) + "/2");
    for (const nlohmann::json& line : json_lines(run.out)) {
      if (line.contains("file")) seen[i].insert(line["file"].get<std::string>());
    }
  }
  EXPECT_EQ(seen[0].size() + seen[1].size(), 4u);
  std::set<std::string> all = seen[0];
  all.insert(seen[1].begin(), seen[1].end());
  EXPECT_EQ(all.size(), 4u);  // union is everything, so the intersection is empty
  EXPECT_FALSE(seen[0].empty());
  EXPECT_FALSE(seen[1].empty());
  EXPECT_EQ(run_ergc("encode " + in("") + " -o " + path("out") + " --shard 2/2").exit_code, 2);
  EXPECT_EQ(run_ergc("encode " + in("") + " -o " + path("out") + " --shard x").exit_code, 2);
}

TEST_F(Batch, OutputsDoNotDependOnTheNumberOfJobs) {
  write_mixed_inputs();
  // Under ASan the fixed slicing: the jobs are what is under test, and the
  // error-bounded loop made this test take 144 s there.
  const std::string slicing = test::kSanitizedBuild ? " --slices 32" : "";
  run_ergc("encode " + in("") + " -o " + path("one") + " -j 1" + slicing);
  run_ergc("encode " + in("") + " -o " + path("two") + " -j 2" + slicing);
  const std::vector<std::string> files = files_under(path("one"));
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files_under(path("two")), files);
  for (const std::string& file : files) {
    EXPECT_EQ(read_bytes((root_ / "one" / file).string()),
              read_bytes((root_ / "two" / file).string()))
        << file;
  }
}

TEST_F(Batch, SigtermLeavesOnlyCompleteOutputs) {
  for (int i = 0; i < 80; ++i) {
    const Mesh mesh = i % 2 ? test::make_sphere(1.0, 40, 80) : test::make_torus(1.0, 0.35, 80, 40);
    // Appended, not "m" + ...: GCC 12 misreports that as overlapping (-Wrestrict).
    std::string name = "m";
    name += std::to_string(i) + ".off";
    ASSERT_TRUE(ergc::write_mesh(mesh, in(name)).is_ok());
  }
  const std::string input = in(""), output = path("out");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(ERGC_BINARY, ERGC_BINARY, "encode", input.c_str(), "-o", output.c_str(), "-j", "2",
            "--json", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Signal once the batch is under way (its first output exists): a signal
  // during start-up (before the handlers are installed, e.g. while the
  // binary re-executes itself for huge pages, slow under sanitizers) simply
  // ends the process before it has written anything.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto started = [&] {
    std::error_code error;  // files come and go while we look: no exceptions
    return fs::exists(output, error) && !fs::is_empty(output, error);
  };
  while (!started() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::vector<std::string> files = files_under(output);
  EXPECT_LT(files.size(), 80u);
  for (const std::string& file : files) {
    EXPECT_EQ(file.find(".tmp"), std::string::npos) << file;
    const std::string bytes = read_bytes((fs::path(output) / file).string());
    EXPECT_TRUE(container::decode_sketch(bytes, file).has_value()) << file;
  }
}

}  // namespace
}  // namespace ergc
