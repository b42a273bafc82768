#pragma once
// Runs the pilepick executable as a user would and captures what it says.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "temp_dir.h"

namespace pilepick::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline CliResult runPilepick(const std::string& args, const TempDir& scratch) {
  const auto out = scratch.path() / "stdout.txt", err = scratch.path() / "stderr.txt";
  const std::string cmd = std::string(PILEPICK_EXE) + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace pilepick::testing
