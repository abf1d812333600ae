// ergc: thin command-line front end. Parsing and reporting only; every
// algorithm lives in the modules.
#include <CLI/CLI.hpp>
#include <csignal>
#include <exception>
#include <iostream>
#include <new>

#include "cli/command_support.h"
#include "cli/compare_command.h"
#include "cli/decode_command.h"
#include "cli/encode_command.h"
#include "cli/graph_command.h"
#include "cli/huge_pages.h"
#include "cli/info_command.h"
#include "cli/repair_command.h"
#include "ergc/version.h"

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f) a write should fail with EFBIG and be
  // reported like a full disk, not kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  ergc::cli::remove_temporaries_on_signals();
  ergc::cli::enable_huge_pages(argv);
  CLI::App app{"ergc " ERGC_VERSION_STRING
               ": extended Reeb graph shape sketches of closed triangle meshes"};
  app.set_version_flag("--version", "ergc " ERGC_VERSION_STRING);
  app.require_subcommand(1);
  int exit_code = 0;
  ergc::cli::add_info_command(app, exit_code);
  ergc::cli::add_graph_command(app, exit_code);
  ergc::cli::add_encode_command(app, exit_code);
  ergc::cli::add_decode_command(app, exit_code);
  ergc::cli::add_compare_command(app, exit_code);
  ergc::cli::add_repair_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 exits 0 for --help and --version; every other parse error is a
    // usage error (exit 2).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "ergc: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ergc: error: internal: " << e.what() << '\n';
    return 1;
  }
  return exit_code;
}
