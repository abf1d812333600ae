// Runs the built ergc binary for the command-line tests.
#pragma once

#include <string>

namespace ergc::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

//! Runs `ergc ARGUMENTS` (ERGC_BINARY) and returns its exit code, stdout and
//! stderr. Arguments go through the shell: quote what needs it.
CommandResult run_ergc(const std::string& arguments);

//! Like run_ergc, with stderr on a pseudo-terminal (as an interactive user
//! sees it); `err` holds what the terminal received.
CommandResult run_ergc_on_terminal(const std::string& arguments);

//! A path in the temporary directory unique to this test process.
std::string temp_path(const std::string& name);

}  // namespace ergc::test
