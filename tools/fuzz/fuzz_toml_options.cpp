// libFuzzer target: the TOML config reader of `kinsph run --config`, the option table's checks
// it applies, and the typed getters every value then goes through. Any input must end in a value or a UsageError — never a crash, a
// sanitizer report or another exception.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "tools/options.hpp"
#include "tools/value_checks.hpp"

namespace {

// The getters the run command applies, over every option name the file may set.
void read_every_value(const kinsph::cli::Options& o) {
  using kinsph::cli::UsageError;
  for (const auto& [name, value] : o.values()) {
    try { (void)o.real(name, 0.0); } catch (const UsageError&) {}
    try { (void)o.integer(name, 0); } catch (const UsageError&) {}
    try { (void)o.flag(name); } catch (const UsageError&) {}
    try { (void)o.choice(name, "a", {"a", "b"}); } catch (const UsageError&) {}
    try { (void)o.reals(name, 9); } catch (const UsageError&) {}
    (void)o.text(name, "");
    (void)kinsph::cli::parse_real(value);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/kinsph-fuzz-toml-" + std::to_string(::getpid()) + ".toml";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  kinsph::cli::Options o(kinsph::cli::options_of("run"));
  try {
    o.read_toml(path);
  } catch (const kinsph::cli::UsageError&) {
    return 0;
  }
  read_every_value(o);
  return 0;
}
