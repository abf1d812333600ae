#include "tests/cli_runner.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace ergc::test {

namespace {

// Runs `ergc ARGUMENTS` with stderr sent to `stderr_path`; fills `out` and
// `exit_code` (-1 when the command could not run).
CommandResult run_with_stderr_to(const std::string& arguments, const std::string& stderr_path) {
  CommandResult run;
  const std::string command = std::string(ERGC_BINARY) + " " + arguments + " 2>" + stderr_path;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
    run.out.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace

CommandResult run_ergc(const std::string& arguments) {
  const std::string err_path = temp_path("stderr");
  CommandResult run = run_with_stderr_to(arguments, err_path);
  std::ifstream err(err_path);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  std::filesystem::remove(err_path);
  return run;
}

CommandResult run_ergc_on_terminal(const std::string& arguments) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return {};
  const std::string terminal = ::ptsname(master);
  // Held open here too, so what the child wrote stays readable after it exits.
  const int slave = ::open(terminal.c_str(), O_RDWR | O_NOCTTY);
  CommandResult run = run_with_stderr_to(arguments, terminal);
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  std::array<char, 4096> buffer;
  for (ssize_t n; (n = ::read(master, buffer.data(), buffer.size())) > 0;) {
    run.err.append(buffer.data(), static_cast<std::size_t>(n));
  }
  if (slave >= 0) ::close(slave);
  ::close(master);
  return run;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ergc_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

}  // namespace ergc::test
