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

CommandResult run_ergc(const std::string& arguments) {
  const std::string err_path = temp_path("stderr");
  const std::string command = std::string(ERGC_BINARY) + " " + arguments + " 2>" + err_path;
  CommandResult run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
    run.out.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  std::filesystem::remove(err_path);
  return run;
}

CommandResult run_ergc_on_terminal(const std::string& arguments) {
  CommandResult run;
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return run;
  const std::string terminal = ::ptsname(master);
  // Held open here too, so what the child wrote stays readable after it exits.
  const int slave = ::open(terminal.c_str(), O_RDWR | O_NOCTTY);
  const std::string command = std::string(ERGC_BINARY) + " " + arguments + " 2>" + terminal;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    std::array<char, 4096> buffer;
    for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
      run.out.append(buffer.data(), n);
    }
    const int status = ::pclose(pipe);
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    ::fcntl(master, F_SETFL, O_NONBLOCK);
    std::array<char, 4096> buffer_err;
    for (ssize_t n; (n = ::read(master, buffer_err.data(), buffer_err.size())) > 0;) {
      run.err.append(buffer_err.data(), static_cast<std::size_t>(n));
    }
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
