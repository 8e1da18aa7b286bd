#pragma once
// Running the built kinsph binary from a test: exit status, stdout and stderr captured through
// files in a per-test scratch folder.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace kinsph_test {

inline const std::string kBinary = std::string(KINSPH_BINARY_DIR) + "/kinsph";

struct CliResult {
  int status;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `kinsph ARGS` with no standard input; `scratch` holds the captured streams.
inline CliResult run_kinsph(const std::string& scratch, const std::string& args) {
  std::filesystem::create_directories(scratch);
  const std::string out = scratch + "/stdout", err = scratch + "/stderr";
  const int raw = std::system((kBinary + " " + args + " >" + out + " 2>" + err + " </dev/null").c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

}  // namespace kinsph_test
